// joint_acceleration: ‖q̈‖² (rad²/s⁴).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo JointAccelerationTerm() {
  return {"joint_acceleration", "squared joint acceleration |q''|^2 (rad^2/s^4)", {},
          [](ArmSymbols& arm, const TermOptions&) { return SquaredNorm(arm.qdd()); }};
}

}  // namespace invoc::costs
