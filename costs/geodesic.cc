// geodesic: √(q̇ᵀ M(q) q̇ + ε²) − ε, the speed in the kinetic-energy metric (Biess, Liebermann &
// Flash 2007); its integral is the length of the joint path in that metric. The square root is
// smoothed at rest (ε, default 1e-3 in √(kg) m/s) so that the integrand is C∞.
#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo GeodesicTerm() {
  return {"geodesic",
          "kinetic-energy-metric speed sqrt(qd' M(q) qd), smoothed at rest",
          {{"epsilon", "number", "1e-3", "smoothing of the square root at rest"}},
          [](ArmSymbols& arm, const TermOptions& o) {
            const auto& m = arm.MassMatrix();
            const ExprVector& qd = arm.qd();
            Expr quad(0.0);
            for (int i = 0; i < arm.dof(); ++i)
              for (int j = 0; j < arm.dof(); ++j) quad += qd[i] * m[i][j] * qd[j];
            const double eps = o.Number("epsilon");
            return sqrt(quad + eps * eps) - eps;
          }};
}

}  // namespace invoc::costs
