// The Ipopt adapter: solves any core::Nlp
//
//   minimise f(x)  subject to  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u
//
// with Ipopt's interior-point method, using the Nlp's exact gradient, sparse Jacobian and sparse
// lower-triangular Hessian of the Lagrangian σ f + λᵀ g. Quasi-Newton (L-BFGS) Hessians are used
// only when the caller sets `hessian_approximation limited-memory` explicitly.
//
// Solver outcomes are values: Solve() returns a SolveReport whatever happens inside Ipopt (a
// non-converged or failed solve is a status, not an exception). Only this folder includes Ipopt
// headers; this header does not.
#ifndef INVOC_SOLVERS_IPOPT_SOLVER_H_
#define INVOC_SOLVERS_IPOPT_SOLVER_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/nlp.h"

namespace invoc::solvers {

/// Wall-clock seconds spent in one solve.
struct SolveTiming {
  double total_s = 0.0;                 ///< all of Solve(): option set-up, Ipopt, callbacks
  double solver_s = 0.0;                ///< Ipopt's own work: its run minus our callbacks
  double function_evaluations_s = 0.0;  ///< inside the Nlp's f, ∇f, g, J_g and ∇²L, measured
};

/// Sizes of the NLP as Ipopt saw it.
struct NlpSize {
  int variables = 0;
  int constraints = 0;
  long jacobian_nnz = 0;
  long hessian_nnz = 0;  ///< lower triangle
};

/// The outcome of one solve.
struct SolveReport {
  /// "solved", or Ipopt's status word: "solved_to_acceptable_level",
  /// "maximum_iterations_exceeded", "maximum_cpu_time_exceeded", "infeasible_problem_detected",
  /// "restoration_failed", "invalid_number_detected", "user_requested_stop", "invalid_option", ...
  std::string status;
  std::string message;  ///< one human-readable sentence about the status
  int iterations = 0;
  double objective = 0.0;  ///< f(x) at the returned point (unscaled)
  std::vector<double> x;   ///< the returned point
  std::vector<double> g;   ///< g(x) at the returned point
  std::vector<double>
      lambda;  ///< constraint multipliers, sign convention ∇f + J_gᵀλ − z_L + z_U = 0
  std::vector<double> z_lower;  ///< multipliers of x ≥ x_l (≥ 0)
  std::vector<double> z_upper;  ///< multipliers of x ≤ x_u (≥ 0)
  /// max over i of the bound and constraint violations max(g_l − g, g − g_u, x_l − x, x − x_u, 0)
  double constraint_violation = 0.0;
  SolveTiming timing;
  NlpSize nlp;

  bool solved() const { return status == "solved"; }
  /// Several lines: status, iterations, objective, violation, sizes and timing.
  std::string Summary() const;
};

/// One line of Ipopt's iteration log, handed to a progress callback.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;    ///< (unscaled) f at the current iterate
  double inf_pr = 0.0;       ///< primal infeasibility (max constraint violation, scaled problem)
  double inf_du = 0.0;       ///< dual infeasibility (max of the Lagrangian gradient, scaled)
  bool restoration = false;  ///< in Ipopt's feasibility-restoration phase
};

/// Called once per iteration; return false to stop the solve (status "user_requested_stop").
using ProgressCallback = std::function<bool(const IterationInfo&)>;

struct IpoptSolverOptions {
  /// Any Ipopt option by name. The value's type is taken from Ipopt's registry of options
  /// (integer, number or string), so "max_iter" → "100" is an integer and "tol" → "1e-8" a number.
  std::map<std::string, std::string> ipopt;
  int max_iter = -1;           ///< < 0: Ipopt's default (3000)
  double max_cpu_time = -1.0;  ///< seconds; < 0: Ipopt's default (1e6)
  int print_level = 0;         ///< Ipopt's print_level (0: silent, 5: Ipopt's usual log)
  ProgressCallback progress;   ///< optional
};

/// A warm start: the primal point and, optionally, multipliers from an earlier solve. Empty
/// vectors mean "not given": x from Nlp::InitialGuess, multipliers from Ipopt's own estimate.
struct WarmStart {
  std::vector<double> x;
  std::vector<double> lambda;
  std::vector<double> z_lower;  ///< used only with lambda; zeros when empty
  std::vector<double> z_upper;
};

/// Ipopt with invoc's defaults. Options the caller sets (in `ipopt`) override the defaults:
///
///   hessian_approximation exact, print_level 0, linear_solver mumps,
///   mumps_scaling 0, mumps_permuting_scaling 0, mumps_pivot_order 3 (SCOTCH),
///   mumps_mem_percent 100
///
/// The MUMPS options are chosen, not inherited (DESIGN.md, numerics): with Debian's MUMPS the
/// automatic scaling miscounts negative pivots of invoc's KKT matrices and Ipopt then
/// regularises the Hessian in every iteration.
class IpoptSolver {
 public:
  explicit IpoptSolver(IpoptSolverOptions options = {});

  const IpoptSolverOptions& options() const { return options_; }

  /// Solves `nlp` from its initial guess (or `warm`). Never throws for solver outcomes; a
  /// std::exception thrown by the Nlp's callbacks ends the solve with status
  /// "invalid_number_detected" or Ipopt's status and the exception text in `message`.
  /// A non-finite value (NaN, inf) returned by a callback is reported to Ipopt as an evaluation
  /// error, which makes it shorten the step.
  SolveReport Solve(core::Nlp& nlp, const WarmStart& warm = {}) const;

  /// The defaults above, as name → value text.
  static const std::map<std::string, std::string>& Defaults();

 private:
  IpoptSolverOptions options_;
};

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_IPOPT_SOLVER_H_
