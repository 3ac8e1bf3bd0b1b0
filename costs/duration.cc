// duration: the integrand 1, whose integral is the final time T (s): with a free duration
// (discretization.duration as a map) the cost of time w · T / ref; with a fixed one a constant.
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo DurationTerm() {
  return {"duration",
          "the movement's duration: integrand 1, integral T (s); a cost of time with a free "
          "duration, a constant with a fixed one",
          {},
          [](ArmSymbols&, const TermOptions&) { return Expr(1.0); }};
}

}  // namespace invoc::costs
