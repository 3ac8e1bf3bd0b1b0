// duration: a cost of time. form linear: the integrand 1, whose integral is the final time T
// (s): with a free duration (discretization.duration as a map) the cost w · T / ref. form
// hyperbolic: the hyperbolic cost of time of Shadmehr et al. (2010, J Neurosci 30:10507),
// J_T = 1 − 1/(1 + βT) = βT/(1 + βT), as the integrand β/(1 + βT) — constant along the motion,
// so that every scheme's quadrature (its weights sum to 1 on the normalised grid) gives J_T
// exactly; T is the symbol ArmSymbols::final_time. With a fixed duration either is a constant.
#include <stdexcept>

#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo DurationTerm() {
  return {"duration",
          "a cost of time: form linear, integrand 1, integral T (s); form hyperbolic, "
          "1 - 1/(1 + beta T) (Shadmehr et al. 2010); with a fixed duration a constant",
          {{"form", "string", "linear",
            "linear (integral T) or hyperbolic (1 - 1/(1 + beta T), discounting time)"},
           {"beta", "number", "1", "hyperbolic: the rate beta (1/s) of the discount, > 0"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            const std::string& form = o.String("form");
            if (form == "linear") return Expr(1.0);
            if (form != "hyperbolic")
              throw std::invalid_argument("form: expected linear or hyperbolic, got '" + form +
                                          "'");
            const double beta = o.Number("beta");
            if (!(beta > 0.0) || !(beta < 1e6))
              throw std::invalid_argument("beta: must be > 0 and < 1e6 (1/s)");
            // ∫₀ᵀ β/(1 + βT) dt = βT/(1 + βT).
            return beta / (1.0 + beta * arm.final_time());
          }};
}

}  // namespace invoc::costs
