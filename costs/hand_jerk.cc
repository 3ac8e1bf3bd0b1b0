// hand_jerk: ‖d³p_BH/dt³‖², the squared jerk of the hand in the base frame (Flash & Hogan 1985).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo HandJerkTerm() {
  return {"hand_jerk",
          "squared Cartesian jerk of a point (m^2/s^6), |d^3 p/dt^3|^2 (Flash & Hogan)",
          {{"point", "string", "hand", "named point of the model whose jerk is penalised"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            return SquaredNorm(arm.Point(o.String("point")).jerk);
          }};
}

}  // namespace invoc::costs
