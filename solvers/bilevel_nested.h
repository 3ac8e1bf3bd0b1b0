// Nested bilevel methods: an NLopt outer loop over the weight simplex {w ≥ 0, Σw = 1}, the
// lower level solved by Ipopt inside (warm-started from the previous inner solution).
//
//   nested           derivative-free outer loop (default LN_AUGLAG around BOBYQA)
//   nested-gradient  gradient-based outer loop (default LD_SLSQP) with the exact hypergradient
//                    of the implicit function theorem: at the llp solution (x*, λ*),
//
//                      [H  Jᵀ] [a]   [∇D(x*)]
//                      [J  0 ] [b] = [  0   ],     dD/dwᵢ = −aᵀ ∇ₓFᵢ(x*),
//
//                    H = ∇²ₓₓL, J = ∇h, Fᵢ the (scaled) integral of term i: one sparse LU
//                    factorisation (UMFPACK) of the llp KKT matrix per outer iteration, on
//                    the active set of the llp's inequalities and bounds
//                    (solvers/lower_level_sensitivity.h).
#ifndef INVOC_SOLVERS_BILEVEL_NESTED_H_
#define INVOC_SOLVERS_BILEVEL_NESTED_H_

#include <functional>
#include <string>
#include <vector>

#include "core/block_nlp.h"
#include "solvers/ipopt_solver.h"
#include "solvers/lower_level_sensitivity.h"

namespace invoc::solvers {

/// The upper-level objective D(x) of a lower-level solution x; fills ∂D/∂x when `gradient` is
/// not null.
using UpperObjective = std::function<double(const std::vector<double>& x,
                                            std::vector<double>* gradient)>;

struct NestedOptions {
  bool use_gradient = false;   ///< nested-gradient when true
  std::string algorithm;       ///< NLopt algorithm name (e.g. "LN_COBYLA"); empty: the default
  int max_evaluations = 300;   ///< outer objective evaluations
  double xtol_rel = 1e-8;      ///< relative tolerance on the weights
  double ftol_abs = 1e-12;     ///< absolute tolerance on D (mm²)
  /// Wall-clock limit of the whole outer loop (s); 0: none. NLopt's maxtime, checked between
  /// evaluations, and each inner solve limited to what is left (status "maximum_time").
  double max_time_s = 0.0;
  IpoptSolverOptions inner;    ///< lower-level solver options
  /// The step of the fallback check (see NestedResult::fallback_check), in weight units.
  double fallback_step = 1e-3;
  /// Called after each outer evaluation with (evaluation, weights, D).
  std::function<void(int, const std::vector<double>&, double)> progress;
};

struct NestedResult {
  /// A word of solvers/solve_status.h: "solved", "maximum_evaluations", "maximum_time",
  /// "evaluation_error" (an evaluation threw; NLopt was stopped), "lower_level_failed" (no inner
  /// solve converged), "invalid_option" (an algorithm the method cannot use), "failed", …
  std::string status;
  std::string message;
  /// The best weights found, always a convex combination (the search runs over n − 1 free
  /// weights, wₙ = 1 − Σ the others): those of the best evaluation whose inner solve converged
  /// (so with a limit reached, the best so far), else NLopt's last point.
  std::vector<double> weights;
  double objective = 0.0;        ///< D at the returned weights
  int evaluations = 0;
  int inner_failures = 0;        ///< lower-level solves that did not converge
  SolveReport inner;             ///< the lower-level solve at the returned weights
  double total_s = 0.0;
  double inner_s = 0.0;          ///< time in lower-level solves
  double hypergradient_s = 0.0;  ///< time in the KKT factorisations
  /// Gradient evaluations at a lower-level solution with weakly active constraints (strict
  /// complementarity fails: the hypergradient there is one-sided; see Hypergradient).
  int one_sided_gradients = 0;
  /// Gradient evaluations whose reduced KKT matrix could not be factorised (the gradient
  /// handed to NLopt there was 0).
  int hypergradient_failures = 0;
  /// nested-gradient: the hypergradient at the returned weights, checked once more after the
  /// loop. "two-sided" (strict complementarity holds on the active set: the derivative of the
  /// implicit function), "one-sided" (weakly active constraints: a kink of x*(w), the
  /// derivative only for directions that keep them active), "failed" (singular), or empty
  /// (nested, or no converged evaluation).
  std::string gradient_at_result;
  std::vector<std::string> weakly_active_at_result;  ///< the first 5 names, when one-sided
  /// The fallback when the gradient at the result is not two-sided: D is evaluated (lower level
  /// re-solved, warm-started) at a step of `fallback_step` along each edge direction of the
  /// simplex, eₖ − eₗ, from the returned weights; "no descent" when none lowers D, else
  /// "descent along ..." (the weights are returned unchanged: they are not shown a minimum).
  /// Empty when not needed.
  std::string fallback_check;
  int fallback_solves = 0;
};

/// Runs the nested method from w0 (projected onto the simplex). The lower level's weights are
/// left at the returned weights. Never throws for solver outcomes.
NestedResult SolveNested(core::BlockNlp& lower, const UpperObjective& upper,
                         const std::vector<double>& w0, const NestedOptions& options);

/// The NLopt algorithm a nested method uses when none is named: LD_SLSQP with gradients,
/// LN_AUGLAG (BOBYQA inside) without.
std::string DefaultNloptAlgorithm(bool use_gradient);

/// dD/dw at a lower-level solution (x, λ, z_L, z_U) from ∂D/∂x: dD/dw = (∂x*/∂w)ᵀ ∂D/∂x with
/// ∂x*/∂w from one sparse factorisation of the llp KKT matrix on the active set
/// (solvers/lower_level_sensitivity.h). Returns false with `error` set if the matrix is
/// singular. `active` (may be null) receives the active set; where it has weakly active
/// constraints (active->weakly_active > 0) the result is a one-sided derivative — the
/// hypergradient is not defined there, the caller decides. Empty z vectors: bounds judged by
/// the primal distance only.
bool Hypergradient(core::BlockNlp& lower, const std::vector<double>& x,
                   const std::vector<double>& lambda, const std::vector<double>& z_lower,
                   const std::vector<double>& z_upper, const std::vector<double>& dD_dx,
                   std::vector<double>* dD_dw, ActiveSet* active, std::string* error);
/// The same without bound multipliers and active-set report.
bool Hypergradient(core::BlockNlp& lower, const std::vector<double>& x,
                   const std::vector<double>& lambda, const std::vector<double>& dD_dx,
                   std::vector<double>* dD_dw, std::string* error);

/// The names NLopt algorithms may be given by (for validation and `invoc list`).
std::vector<std::string> NloptAlgorithmNames();

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_BILEVEL_NESTED_H_
