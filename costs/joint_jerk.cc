// joint_jerk: ‖q⃛‖², the squared jerk of the joint angles (rad²/s⁶).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo JointJerkTerm() {
  return {"joint_jerk", "squared joint jerk |q'''|^2 (rad^2/s^6)", {},
          [](ArmSymbols& arm, const TermOptions&) { return SquaredNorm(arm.qddd()); }};
}

}  // namespace invoc::costs
