// elbow_jerk: ‖d³p_BE/dt³‖², the squared jerk of the elbow point.
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo ElbowJerkTerm() {
  return {"elbow_jerk", "squared Cartesian jerk of the elbow point (m^2/s^6)",
          {{"point", "string", "elbow", "named point used as the elbow"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            return SquaredNorm(arm.Point(o.String("point")).jerk);
          }};
}

}  // namespace invoc::costs
