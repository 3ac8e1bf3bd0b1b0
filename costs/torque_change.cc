// torque_change: ‖τ̇‖² (Uno, Kawato & Suzuki 1989). τ̇ is the exact time derivative of the joint
// torques along the node state (costs/arm_symbols.h: A Ḟ + Ȧ F with muscles, the directional
// derivative of the inverse dynamics without).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo TorqueChangeTerm() {
  return {"torque_change", "squared rate of change of the joint torques |dtau/dt|^2 (N^2 m^2/s^2)",
          {},
          [](ArmSymbols& arm, const TermOptions&) { return SquaredNorm(arm.TorqueRate()); }};
}

}  // namespace invoc::costs
