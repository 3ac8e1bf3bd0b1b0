// Sensitivity of a lower-level solution to the weights, on the active set.
//
// The lower level is a weighted core::BlockNlp
//
//   minimise f(x | w) = Σᵢ wᵢ Fᵢ(x) + R(x)   s.t.  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u,
//
// with a solution (x*, λ*, z_L*, z_U*) in Ipopt's sign convention ∇f + ∇g λ − z_L + z_U = 0.
// Near w*, if the active set does not change, the solution is the solution of the equality-
// constrained problem in which
//
//   * equality rows (g_l = g_u) and inequality rows at one of their sides are equalities A,
//   * inequality rows strictly inside (g_l < g < g_u) drop out (their multiplier is 0),
//   * variables at a bound (and fixed variables, x_l = x_u) are held at it: dx_j = 0,
//
// and the implicit function theorem on its KKT conditions gives, for the free variables F,
//
//   [H_FF  J_AFᵀ] [∂x_F/∂wᵢ]   [−∇_F Fᵢ]
//   [J_AF  0    ] [∂λ_A/∂wᵢ] = [   0   ],      H = ∇²ₓₓ(f + λᵀg),  J = ∂g/∂x,
//
// ∇Fᵢ = ∇f(x | w = eᵢ) − ∇f(x | w = 0) (f is affine in w): one sparse LU factorisation
// (UMFPACK) and one solve per weight.
//
// Strict complementarity: the derivative above is the derivative of x*(w) only when every active
// constraint has a non-zero multiplier. An active constraint whose multiplier is below
// `multiplier_tol` is *weakly active*: a weight change can make it inactive (or keep it active)
// depending on the direction, x*(w) has a kink there and the result is the one-sided derivative
// for the directions that keep it active. The count is reported; the caller decides.
#ifndef INVOC_SOLVERS_LOWER_LEVEL_SENSITIVITY_H_
#define INVOC_SOLVERS_LOWER_LEVEL_SENSITIVITY_H_

#include <string>
#include <vector>

#include "core/block_nlp.h"

namespace invoc::solvers {

struct SensitivityOptions {
  /// A side of a row or a bound is active when the constraint is within
  /// activity_tol · (1 + |bound|) of it. Ipopt ends with slacks ~ μ/multiplier (μ ≤ tol/10 at
  /// its default tol 1e-8) and relaxes bounds by 1e-8 relative: 1e-6 separates the two cases.
  double activity_tol = 1e-6;
  /// An active constraint whose |multiplier| is at or below this is weakly active.
  double multiplier_tol = 1e-7;
};

/// The active set at the solution, by kind.
struct ActiveSet {
  int equality_rows = 0;             ///< g_l = g_u
  int active_inequality_rows = 0;    ///< g_l < g_u, at a side
  int inactive_inequality_rows = 0;  ///< g_l < g_u, strictly inside: dropped
  int fixed_variables = 0;           ///< x_l = x_u
  int active_bounds = 0;             ///< variables at one of their bounds (held there)
  /// Active inequality rows and bounds whose multiplier is at or below multiplier_tol (when
  /// multipliers were given): the derivative is one-sided there.
  int weakly_active = 0;
  std::vector<int> rows;              ///< the rows kept as equalities, ascending
  std::vector<int> held;              ///< the variables held (fixed or at a bound), ascending
  std::vector<std::string> weakly_active_names;  ///< the first 5, by the NLP's names
};

struct Sensitivity {
  int variables = 0;
  int weights = 0;
  /// ∂x/∂w, column by weight: dx_dw[i * variables + j] = ∂x_j/∂w_i.
  std::vector<double> dx_dw;
  ActiveSet active;
  /// One sentence on the active set; it says when the derivative is one-sided.
  std::string message;
  bool one_sided() const { return active.weakly_active > 0; }
};

/// The active set at (x, λ, z_L, z_U). Empty z vectors: bound multipliers unknown (bounds are
/// then judged by the primal distance only and never counted weakly active).
ActiveSet FindActiveSet(core::BlockNlp& nlp, const std::vector<double>& x,
                        const std::vector<double>& lambda, const std::vector<double>& z_lower,
                        const std::vector<double>& z_upper, const SensitivityOptions& options);

/// ∂x*/∂w at a lower-level solution (see the file comment). Returns false with `error` set when
/// the reduced KKT matrix is singular (or cannot be factorised); the weights of `nlp` are
/// restored on return.
bool LowerLevelSensitivity(core::BlockNlp& nlp, const std::vector<double>& x,
                           const std::vector<double>& lambda, const std::vector<double>& z_lower,
                           const std::vector<double>& z_upper, Sensitivity* out,
                           std::string* error, const SensitivityOptions& options = {});

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_LOWER_LEVEL_SENSITIVITY_H_
