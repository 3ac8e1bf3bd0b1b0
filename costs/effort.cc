// effort: ‖τ‖², squared joint torques from the inverse dynamics (N² m²).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo EffortTerm() {
  return {"effort", "squared joint torques |tau|^2 from the inverse dynamics (N^2 m^2)", {},
          [](ArmSymbols& arm, const TermOptions&) { return SquaredNorm(arm.Torque()); }};
}

}  // namespace invoc::costs
