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
#include "solvers/solve_status.h"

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

/// One line of Ipopt's iteration log, handed to a progress callback.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;    ///< (unscaled) f at the current iterate
  double inf_pr = 0.0;       ///< primal infeasibility (max constraint violation, scaled problem)
  double inf_du = 0.0;       ///< dual infeasibility (max of the Lagrangian gradient, scaled)
  double mu = 0.0;           ///< the barrier parameter μ (bounds the complementarity gap)
  bool restoration = false;  ///< in Ipopt's feasibility-restoration phase
};

/// The outcome of one solve.
struct SolveReport {
  /// A word of the status vocabulary (solvers/solve_status.h): "solved", "acceptable",
  /// "maximum_iterations", "maximum_cpu_time", "maximum_time", "restoration_failed",
  /// "infeasible", "invalid_number", "evaluation_error", "user_stop", "invalid_option", ...
  std::string status;
  std::string message;  ///< one human-readable sentence about the status
  int iterations = 0;
  double objective = 0.0;  ///< f(x) at the returned point (unscaled)
  /// The returned point: Ipopt's last iterate (finalize_solution) whatever the status, or the
  /// starting point when Ipopt handed back none (see `last_iterate`).
  std::vector<double> x;
  /// True when x is the point Ipopt returned; false when Ipopt stopped before it had one (an
  /// invalid option, or a failure Ipopt does not finalize) and x is the starting point.
  bool last_iterate = false;
  std::vector<double> g;   ///< g(x) at the returned point
  std::vector<double>
      lambda;  ///< constraint multipliers, sign convention ∇f + J_gᵀλ − z_L + z_U = 0
  std::vector<double> z_lower;  ///< multipliers of x ≥ x_l (≥ 0)
  std::vector<double> z_upper;  ///< multipliers of x ≤ x_u (≥ 0)
  /// max over i of the bound and constraint violations max(g_l − g, g − g_u, x_l − x, x − x_u, 0)
  double constraint_violation = 0.0;
  SolveTiming timing;
  NlpSize nlp;
  /// Every iteration's line of Ipopt's log (objective, infeasibilities, μ), in order: the
  /// convergence figure of the reports.
  std::vector<IterationInfo> history;

  bool solved() const { return status == status::kSolved; }
  /// solved or acceptable (Converged in solvers/solve_status.h).
  bool converged() const { return Converged(status); }
  /// Several lines: status, iterations, objective, violation, sizes and timing.
  std::string Summary() const;
};


/// Called once per iteration; return false to stop the solve (status "user_stop"). An exception
/// thrown from it stops the solve too, with status "evaluation_error" and its text in message.
using ProgressCallback = std::function<bool(const IterationInfo&)>;

struct IpoptSolverOptions {
  /// Any Ipopt option by name. The value's type is taken from Ipopt's registry of options
  /// (integer, number or string), so "max_iter" → "100" is an integer and "tol" → "1e-8" a number.
  std::map<std::string, std::string> ipopt;
  int max_iter = -1;           ///< < 0: Ipopt's default (3000)
  double max_cpu_time = -1.0;  ///< seconds; < 0: Ipopt's default (1e6)
  /// Wall-clock seconds; ≤ 0: none. Ipopt 3.11 has no max_wall_time, so invoc checks it itself
  /// once per iteration (in intermediate_callback) and stops with status "maximum_time".
  double max_wall_time = -1.0;
  int print_level = 0;         ///< Ipopt's print_level (0: silent, 5: Ipopt's usual log)
  /// A file for Ipopt's log (its `output_file`, at `file_print_level` from `ipopt`), set by the
  /// calling program — never from an input file: `ipopt` refuses every file option
  /// (IsFileIpoptOption), so that a problem file cannot make Ipopt write anywhere. Empty: none.
  std::string log_file;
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

/// Whether Ipopt option `name` names a file that Ipopt would open: `output_file` (written or
/// truncated), `option_file_name` (read), and in later Ipopt versions the runtime libraries
/// (`hsllib`, `pardisolib`). They are refused wherever options come from — a problem file must
/// not make invoc write or read files outside what the user named on the command line.
bool IsFileIpoptOption(const std::string& name);

/// Checks one Ipopt option against the registry of the installed Ipopt without solving or
/// printing: "" when `name` is a known option, not a file option, and `value` a valid setting
/// (an integer or number in the option's range, one of its strings); otherwise the reason,
/// e.g. "unknown Ipopt option 'tool'; did you mean 'tol'?" or "invalid value '-1' for Ipopt
/// option 'tol' (a number, 0 < tol)". The problem loaders call it so that what `invoc validate`
/// accepts the solve does not refuse.
std::string CheckIpoptOption(const std::string& name, const std::string& value);

/// The linear solvers this Ipopt build can use, in the registry's order (mumps alone in Debian's
/// Ipopt 3.11 without libhsl.so): the values of the registry's `linear_solver` that are linked in
/// (MUMPS, WSMP) or that Ipopt's linear-solver loader finds (the HSL solvers in libhsl.so,
/// Pardiso in libpardiso.so). CheckIpoptOption and IpoptSolver::Solve refuse the others with
/// this list ("invalid value 'ma57' for Ipopt option 'linear_solver': not available in this
/// Ipopt build (available: mumps)").
std::vector<std::string> IpoptLinearSolvers();

/// The names of every option in the installed Ipopt's registry, sorted (for "did you mean").
const std::vector<std::string>& IpoptOptionNames();

/// Shares MUMPS's symbolic analysis across Ipopt solves of matrices with one sparsity pattern:
/// the solves of a sweep worker (the lower level, the KKT NLP and the verifying re-solve, from
/// every start) or of one identification (the lower level, its re-solves, the single terms).
///
/// Why not Ipopt's own warm start: with `warm_start_same_structure yes` Ipopt 3.11's
/// ReOptimizeTNLP keeps its spaces and the triplet structure, but its MUMPS interface still
/// analyses again on every solve (MumpsSolverInterface::InitializeImpl sets
/// have_symbolic_factorization_ = false unconditionally, and MultiSolve analyses whenever that
/// flag is false), and it also keeps the first solve's gradient-based NLP scaling
/// (OrigIpoptNLP::InitializeStructures calls DetermineScaling only without that option), which
/// would change the later solves. So every solve stays a fresh Ipopt solve and the sharing is
/// done one level down: invoc defines `dmumps_c`, which the executable exports and Ipopt's
/// libipopt therefore calls, and passes every call through to MUMPS's (dlsym RTLD_NEXT) except
/// while a session is current on the calling thread (Scope). Then
///   - job −2 (Ipopt ends its MUMPS instance) of an instance that holds an analysis keeps the
///     instance (its C structure; MUMPS's Fortran side is keyed by its instance number) instead
///     of ending it, at most `max_kept` of them (the oldest is ended);
///   - job 1 (analysis) of a matrix whose order, entries' positions (IRN, JCN), SYM, PAR, ICNTL
///     and CNTL equal a kept instance's ends Ipopt's fresh instance and hands Ipopt the kept one
///     with Ipopt's own inputs (ICNTL, CNTL, N, NZ, IRN, JCN, A, RHS) and the outputs of its
///     analysis (INFO, INFOG, RINFO, RINFOG): MUMPS then factorises on the kept analysis.
/// Only analyses that depend on the pattern alone are shared: ICNTL(6) = 0 (no permutation from
/// the values), ICNTL(8) = 0 (no scaling), ICNTL(7) ≠ 1 (no user ordering), ICNTL(12) ≤ 1,
/// assembled centralised in-core input without Schur complement — invoc's defaults
/// (IpoptSolver::Defaults); any other setting is passed through and analysed as usual. With
/// those settings MUMPS's analysis reads no values, so a shared one is one a fresh solve could
/// have computed: on the Hock–Schittkowski problems the results are the same to the last bit
/// (tests/solvers/ipopt_solver_test.cc); on B1/B2-inverse sweep runs iterations and statuses are
/// equal and the weights agree to 1.3e-12, the spread that fresh solves of the same start show
/// from run to run in one process (docs/benchmarks.md, "Sweeps"). Kept instances
/// hold their last factors until the session ends: memory grows by at most `max_kept` factors.
/// Not thread-safe (neither is MUMPS): one session per thread, current on that thread only.
class IpoptSession {
 public:
  explicit IpoptSession(int max_kept = 4);
  ~IpoptSession();  ///< ends the kept MUMPS instances
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;

  struct State;  ///< the kept instances (solvers/ipopt_solver.cc)

  /// Makes `session` the current one of this thread while it lives (scopes nest).
  class Scope {
   public:
    explicit Scope(IpoptSession& session);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    State* outer_;
  };

  long analyses() const;  ///< MUMPS analyses run while current
  long shared() const;    ///< analyses not run: a kept one was handed over
  /// True when Ipopt's calls to MUMPS reach invoc's dmumps_c (the executable exports it), so
  /// that a session can share; false e.g. in a module loaded with its own MUMPS binding.
  static bool Active();

 private:
  State* state_;
};

/// Ipopt with invoc's defaults. Options the caller sets (in `ipopt`) override the defaults:
///
///   hessian_approximation exact, print_level 0, linear_solver mumps,
///   mumps_scaling 0, mumps_permuting_scaling 0, mumps_pivot_order 3 (SCOTCH),
///   mumps_mem_percent 100
///
/// The MUMPS options are chosen, not inherited (docs/benchmarks.md, "The anchor's figures"): with Debian's MUMPS the
/// automatic scaling miscounts negative pivots of invoc's KKT matrices and Ipopt then
/// regularises the Hessian in every iteration.
///
/// Ipopt reads no options file: not even an `ipopt.opt` in the current folder (Ipopt's default
/// would read it and let a planted file change the result); a file option (IsFileIpoptOption)
/// in `ipopt` ends the solve with status "invalid_option".
class IpoptSolver {
 public:
  explicit IpoptSolver(IpoptSolverOptions options = {});

  const IpoptSolverOptions& options() const { return options_; }

  /// Solves `nlp` from its initial guess (or `warm`). Never throws for solver outcomes: a
  /// std::exception thrown by the Nlp's functions or the progress callback is caught before it
  /// reaches Ipopt and ends the solve with status "evaluation_error", the exception text in
  /// `message`. A non-finite value (NaN, inf) returned by a function is reported to Ipopt as an
  /// evaluation error: at a trial point Ipopt shortens the step; at the starting point it stops
  /// with "invalid_number".
  SolveReport Solve(core::Nlp& nlp, const WarmStart& warm = {}) const;

  /// The defaults above, as name → value text.
  static const std::map<std::string, std::string>& Defaults();

 private:
  IpoptSolverOptions options_;
};

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_IPOPT_SOLVER_H_
