// planar_hand_jerk: Σ_{a ∈ axes} (d³p_a/dt³)², the hand jerk projected on a plane (the paper's
// "planar hand jerk", default the horizontal x–y plane of the base frame).
#include <stdexcept>

#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo PlanarHandJerkTerm() {
  return {"planar_hand_jerk",
          "squared jerk of a point projected on the axes given (m^2/s^6)",
          {{"axes", "axes", "xy", "base-frame axes kept, a subset of 'xyz' such as 'xy'"},
           {"point", "string", "hand", "named point of the model"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            const std::string& axes = o.String("axes");
            if (axes.empty()) throw std::invalid_argument("planar_hand_jerk: axes is empty");
            const ExprVector& jerk = arm.Point(o.String("point")).jerk;
            Expr sum(0.0);
            for (char a : axes) {
              if (a < 'x' || a > 'z')
                throw std::invalid_argument(std::string("planar_hand_jerk: axis '") + a +
                                            "' is not one of x, y, z");
              sum += square(jerk[a - 'x']);
            }
            return sum;
          }};
}

}  // namespace invoc::costs
