// A derivative checker for any Nlp: compares its exact first and second derivatives with central
// finite differences of its own lower-order functions, and checks that every entry the finite
// differences find non-zero lies in the declared sparsity pattern. It is what `invoc check` runs.
//
// With h_j = step · max(1, |x_j|) and e_j the j-th unit vector:
//
//   ∂f/∂x_j        ≈ (f(x + h_j e_j) − f(x − h_j e_j)) / 2h_j
//   ∂g_i/∂x_j      ≈ (g_i(x + h_j e_j) − g_i(x − h_j e_j)) / 2h_j
//   ∂²L/∂x_i∂x_j   ≈ (∇_i L(x + h_j e_j) − ∇_i L(x − h_j e_j)) / 2h_j,
//                     ∇L = σ ∇f + J_gᵀ λ from the Nlp's exact gradient and Jacobian,
//
// each with truncation error h²/6 · |third derivative| and round-off about ε|value|/h; the default
// h = 1e-5 balances the two (≈ 2e-11 relative to the values' scale), so a correct derivative
// gives errors near 1e-9 or below and the default tolerance 1e-6 leaves a wide margin.
//
// The error of an entry is mixed absolute/relative: |exact − fd| / max(1, |fd|). An entry outside
// the declared pattern counts with exact = 0.
#ifndef INVOC_CORE_DERIVATIVE_CHECK_H_
#define INVOC_CORE_DERIVATIVE_CHECK_H_

#include <string>
#include <vector>

#include "core/nlp.h"

namespace invoc::core {

struct DerivativeCheckOptions {
  double step = 1e-5;       ///< relative finite-difference step
  double tolerance = 1e-6;  ///< an entry's error above this fails the check
  /// Multipliers of the Lagrangian σ f + λᵀ g whose Hessian is checked. Empty λ: pseudo-random
  /// values in [−1, 1] from `seed`, so that no constraint's Hessian is hidden by a zero weight.
  double sigma = 1.0;
  std::vector<double> lambda;
  unsigned seed = 12345;
  int max_reported = 10;  ///< failures listed in `failures`
};

/// The worst entry of one derivative.
struct DerivativeError {
  double error = 0.0;  ///< |exact − fd| / max(1, |fd|)
  double exact = 0.0;
  double finite_difference = 0.0;
  int row = -1;       ///< constraint (Jacobian) or Hessian row; −1 for the gradient
  int col = -1;       ///< variable
  std::string where;  ///< e.g. "d g[2] / d x[3]", with the Nlp's names
};

struct DerivativeCheckReport {
  DerivativeError gradient;
  DerivativeError jacobian;
  DerivativeError hessian;  ///< of the Lagrangian, lower triangle
  /// Entries whose finite difference is non-zero (error > tolerance with exact = 0) but which
  /// the declared Jacobian or Hessian pattern lacks.
  int pattern_violations = 0;
  /// The first max_reported failing entries, one line each.
  std::vector<std::string> failures;
  double tolerance = 0.0;

  bool ok() const {
    return pattern_violations == 0 && gradient.error <= tolerance && jacobian.error <= tolerance &&
           hessian.error <= tolerance;
  }
  /// One line per derivative with the worst error and where it is.
  std::string Summary() const;
};

/// Checks the derivatives of `nlp` at x (num_variables() values). Costs 2n evaluations of the
/// objective, the constraints, the gradient and the Jacobian. Non-finite values count as
/// failures (error = inf).
DerivativeCheckReport CheckDerivatives(Nlp& nlp, const double* x,
                                       const DerivativeCheckOptions& options = {});

}  // namespace invoc::core

#endif  // INVOC_CORE_DERIVATIVE_CHECK_H_
