// absolute_work: Σᵢ |τᵢ q̇ᵢ|, the absolute mechanical power (Berret et al. 2008), with |·| smoothed
// as √(x² + ε²) − ε so that exact second derivatives exist (ε default 1e-3 W).
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo AbsoluteWorkTerm() {
  return {"absolute_work", "absolute joint power sum |tau_i qd_i| (W), smoothed",
          {{"epsilon", "number", "1e-3", "smoothing of |x| as sqrt(x^2 + eps^2) - eps (W)"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            const ExprVector& tau = arm.Torque();
            const double eps = o.Number("epsilon");
            Expr sum(0.0);
            for (int i = 0; i < arm.dof(); ++i) sum += smooth_abs(tau[i] * arm.qd()[i], eps);
            return sum;
          }};
}

}  // namespace invoc::costs
