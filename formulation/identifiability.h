// Can the candidate cost terms be told apart on this motion? A first-order identifiability
// report at a lower-level solution x* of weights w*.
//
// The lower-level objective is affine in w: f(x | w) = Σᵢ wᵢ Fᵢ(x) + R(x) (R the fixed
// regularisation). Its stationarity condition ∇f(x | w) + Jᵀλ = 0 (J = ∇h, the equality
// constraints) moves with w only through the columns of
//
//   G = [∇F₁ … ∇F_k],   ∇Fᵢ = ∇f(x | w = eᵢ) − ∇f(x | w = 0)   (n × k),
//
// and only through their part in the null space of J: the part in range(Jᵀ) is absorbed by the
// multipliers. With P = I − Jᵀ(JJᵀ)⁻¹J, the first-order change of the optimal motion under a
// weight change δw is zero exactly when P G δw = 0. So:
//
//   * P G always has a near-null vector: w* itself (P G w* = −P ∇R = O(ε)), since scaling all
//     weights does not move the optimum. The simplex Σw = 1 removes that direction; what matters
//     is P G restricted to its tangent space T = {δw : Σδwᵢ = 0}: P G B, B an orthonormal basis
//     of T. Its singular values and condition number measure how well the weights are
//     determined by the motion; the right singular vector of the smallest one (in term
//     coordinates, Σ = 0) is the weakest direction, e.g. "hand_jerk −0.7, torque_change +0.7".
//   * Two terms A, B cannot be told apart when their projected gradients are nearly parallel
//     (|cos| > 0.99): then some weight change mixing A and B moves nothing. Where A and B hold
//     nearly all the weight (≥ 95 %: near an edge or a vertex of the simplex, or just two
//     terms), the relation w_A P∇F_A + w_B P∇F_B = −Σ_rest w_c P∇F_c + O(ε) ≈ 0 makes them
//     parallel whatever the terms are (measured: |cos| = 0.9986 for hand jerk and joint jerk at
//     w = (0.026, 0.969, 0.005) on the human arm, whose weights the report finds well
//     determined); for such a pair the test is instead whether the motion is stationary for
//     both terms alone (‖P∇Fᵢ‖ ≤ 1 % of ‖∇Fᵢ‖ for both), i.e. any mixture of the two gives it.
//
// Fixed variables (x_l = x_u) count as equality constraints; inequality rows (g_l < g_u) are
// ignored (the identify lower level has equality constraints only). The metric is the plain
// Euclidean one of the NLP variables; the terms are normalised at the reference motion, so the
// columns are comparable. No solver is involved: Eigen's sparse LDLᵀ of JJᵀ (dense QR where J
// is rank deficient).
#ifndef INVOC_FORMULATION_IDENTIFIABILITY_H_
#define INVOC_FORMULATION_IDENTIFIABILITY_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/block_nlp.h"

namespace invoc::formulation {

struct IdentifiabilityOptions {
  double parallel_cos = 0.99;  ///< |cos| above which two projected gradients count as parallel
  /// ‖P∇Fᵢ‖/‖∇Fᵢ‖ at or below which the motion counts as stationary for term i alone.
  double stationary_fraction = 0.01;
  /// A pair holding at least this share of the weight is tested by stationarity, not by cos.
  double pair_weight_share = 0.95;
};

/// A pair of terms that the motion cannot tell apart.
struct TermPair {
  int a = 0, b = 0;
  double cos = 0.0;  ///< cosine of their projected gradients
  std::string reason;
};

struct IdentifiabilityReport {
  std::vector<std::string> terms;
  int variables = 0;
  int constraints = 0;            ///< equality rows used (fixed variables included)
  int constraint_rank = 0;
  std::vector<double> gradient_norms;   ///< ‖∇Fᵢ‖
  std::vector<double> projected_norms;  ///< ‖P∇Fᵢ‖
  /// Singular values of P G (k, descending); the smallest is O(ε) by scale invariance.
  std::vector<double> singular_values;
  /// Singular values of P G B on the simplex tangent space (k − 1, descending).
  std::vector<double> simplex_singular_values;
  /// σ_max/σ_min of P G B (∞ when σ_min = 0; 1 for a single weight direction).
  double condition_number = 1.0;
  /// The weakest weight direction (unit, Σ = 0), one entry per term; empty for k < 2.
  std::vector<double> weak_direction;
  std::vector<std::vector<double>> cosines;  ///< k × k cosines of the projected gradients
  std::vector<TermPair> indistinguishable;
  /// "terms A and B cannot be told apart on this motion (…)", one per pair.
  std::vector<std::string> warnings;
};

/// The report from dense G (n × k), the equality-constraint Jacobian J (m × n, sparse) and w*.
IdentifiabilityReport AnalyzeProjectedGradients(const Eigen::MatrixXd& G,
                                                const Eigen::SparseMatrix<double>& J,
                                                const std::vector<double>& weights,
                                                const std::vector<std::string>& terms,
                                                const IdentifiabilityOptions& options = {});

/// The report at x of a finalized lower-level BlockNlp whose weights are the terms' (its
/// weights are restored on return). `weights` is w* (for the support), `terms` the term names.
IdentifiabilityReport AnalyzeIdentifiability(core::BlockNlp& llp, const std::vector<double>& x,
                                             const std::vector<double>& weights,
                                             const std::vector<std::string>& terms,
                                             const IdentifiabilityOptions& options = {});

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_IDENTIFIABILITY_H_
