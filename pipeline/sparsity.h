// The sparsity use case: where the non-zeros of the forward NLP and of its KKT single-level
// reformulation come from (per block kind and per block of rows and variables), the augmented
// system Ipopt factorises and its fill-in and flop count under the AMD, COLAMD, SYMAMD, METIS and
// nested-dissection orderings (solvers/sparsity_report.h), for each case (intervals, scheme).
//
// An identify file gives both problems as `invoc identify` builds them. A solve file gives its
// forward problem, and the KKT problem of identifying its own reference motion (the distance of
// its identify block, else path): the patterns do not depend on the data. Never prints, never
// writes files: report/sparsity_result.h writes result.json, sparsity.csv and the spy plots.
//
// Which solver setting: for each case every linear-solver setting (SolverSettings: MUMPS's
// orderings mumps_pivot_order 0, 2..7 at the file's scaling, its scalings mumps_scaling at the
// file's ordering, ma27/ma57 when Ipopt's loader finds libhsl.so) is measured in real Ipopt
// solves of the user's problem — the identification as `invoc identify` solves it for an
// identify file (its method; every Ipopt solve of it summed), the forward problem for a solve
// file — with Ipopt's own timing split (solvers/ipopt_statistics.h) and MUMPS's factor size.
// The recommendation: the fastest setting (CPU time of the solve, best of `repeats`: on a shared
// machine wall time follows the load) whose
// status is the file's setting's and whose solution is the same (weights within 1e-6 for an
// identify file, the primal point within 1e-6·max(1, ‖x‖∞) for a solve file); the file's own
// setting unless another is more than 5 % faster (the spread of repeated timings on a shared
// machine). Over several cases: the setting eligible in every case with the least geometric mean
// of its time ratio to the file's setting.
//
// Growth: over the cases of one scheme with ≥ 2 distinct N, each figure y (the file's setting's
// solve CPU time, MUMPS's factor entries and bytes, nnz(L) under AMD) is fitted as y = c·N^p by
// least squares on log y = log c + p log N (FitGrowth).
#ifndef INVOC_PIPELINE_SPARSITY_H_
#define INVOC_PIPELINE_SPARSITY_H_

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "core/pattern_cells.h"
#include "core/transcription.h"
#include "pipeline/identify_input.h"
#include "pipeline/observer.h"
#include "solvers/ipopt_statistics.h"
#include "solvers/sparsity_report.h"

namespace invoc::pipeline {

/// What a sparsity analysis starts from: an identify file's input, or a solve file's forward
/// problem with the distance and fit of its identify block (defaults where absent).
struct SparsityInput {
  IdentifyInput input;
  bool identify_file = false;  ///< the file has a `source:`
};

/// Loads an identify file (pipeline::LoadIdentifyInput) or a solve file. Throws dsl::InputError
/// (FILE:LINE:COL) and problems::DataError (a recording).
SparsityInput LoadSparsityInput(const std::string& file);

struct SparsityCase {
  int intervals = 50;
  core::Scheme scheme = core::Scheme::kTrapezoidal;
};

struct SparsityOptions {
  std::vector<SparsityCase> cases;  ///< empty: the file's own intervals and scheme
  bool orderings = true;            ///< false: count non-zeros only, no symbolic factorisations
  bool solves = true;               ///< false: no solver settings measured
  int repeats = 3;                  ///< solves per setting; the fastest is kept
  /// Settings to measure; empty: SolverSettings().
  std::vector<std::map<std::string, std::string>> settings;
  /// Start of the whole job (loading included), for SparsityResult::total_s.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// One linear-solver setting measured in real solves of one case.
struct SolverSettingResult {
  std::string label;                          ///< e.g. "mumps_pivot_order 5"
  std::map<std::string, std::string> ipopt;   ///< the options over the file's solver.ipopt
  bool available = true;  ///< false: MUMPS used another ordering than asked (not built in)
  std::string note;
  std::string status;
  int iterations = 0;  ///< summed over the Ipopt solves of the problem
  int solves = 0;      ///< Ipopt solves (identify's kkt: the lower level and the KKT steps)
  double wall_s = 0.0; ///< the problem's solve, wall clock (of the kept repeat)
  double cpu_s = 0.0;  ///< the process's CPU time over the solve; the repeats' least is kept
  solvers::IpoptSolveStatistics ipopt_stats;  ///< summed over the solves, of that repeat
  std::vector<double> weights;  ///< identify files: the identified weights
  /// The solution (identify: the lower level's), compared with the file's setting's within the
  /// case (max_x_change); emptied when the case is done (the report does not show it).
  std::vector<double> x;
  double max_weight_change = 0.0;  ///< vs the file's setting (identify files)
  double max_x_change = 0.0;       ///< vs the file's setting, ∞-norm
  bool same_solution = false;      ///< see the file comment
  bool eligible = false;           ///< same status (converged) and same solution
};

/// A report's three patterns as its spy plot draws them (core/pattern_cells.h): the constraint
/// Jacobian, the Hessian's lower triangle and the augmented system's (both mirrored).
struct SpyPatterns {
  core::PatternCells jacobian, hessian, augmented;
};

struct SparsityCaseResult {
  SparsityCase c;
  /// name "forward" and "kkt". Their full patterns (jacobian, hessian, kkt.pattern) are emptied
  /// once the case is analysed — O(nnz) each, kept for every case they made the peak memory
  /// grow with the cases — and what the report draws of them is in forward_spy and kkt_spy.
  solvers::SparsityReport forward;
  solvers::SparsityReport kkt;
  SpyPatterns forward_spy, kkt_spy;
  std::string solved_problem;       ///< "identify (method kkt)" or "forward"
  std::vector<SolverSettingResult> settings;  ///< [0]: the file's own setting
  int recommended = -1;                       ///< index into settings; −1: none measured
};

/// y ≈ c·N^exponent, fitted on log–log (see the file comment).
struct GrowthFit {
  std::string figure;  ///< "solve_cpu_s", "factor_entries", "factor_bytes", "kkt_amd_nnz_l"
  std::string scheme;
  std::vector<double> n, y;
  double exponent = 0.0;
  double coefficient = 0.0;  ///< c
  double r2 = 0.0;           ///< of the log–log fit
};

/// Least squares on (log n, log y); throws std::invalid_argument for fewer than two distinct
/// n or a non-positive value.
GrowthFit FitGrowth(const std::vector<double>& n, const std::vector<double>& y);

/// The settings measured by default: {} (the file's), mumps_pivot_order 0, 2, 3, 4, 5, 6, 7
/// (1 needs a permutation Ipopt does not supply), mumps_scaling 1, 3, 4, 7, 8, 77, and
/// linear_solver ma27, ma57 when available (solvers::IpoptLinearSolvers). `file_ipopt` is the
/// file's solver.ipopt: a setting equal to the file's is left out.
std::vector<std::map<std::string, std::string>> SolverSettings(
    const std::map<std::string, std::string>& file_ipopt);

struct SparsityResult {
  std::string status = "ok";  ///< an analysis has no solver to fail
  std::string model;          ///< the model's name
  bool identify_file = false;
  formulation::Distance distance = formulation::Distance::kPath;
  std::vector<SparsityCaseResult> cases;  ///< in the order of SparsityOptions::cases
  std::map<std::string, std::string> file_ipopt;  ///< the file's solver.ipopt
  std::vector<GrowthFit> growth;  ///< empty without --vary intervals
  /// The setting recommended over all cases (options over the file's solver.ipopt; empty: the
  /// file's own), its label and its geometric-mean time ratio to the file's setting.
  std::map<std::string, std::string> recommended;
  std::string recommended_label;
  double recommended_ratio = 1.0;
  std::vector<std::string> unavailable;  ///< linear solvers not in this build, with why
  double total_s = 0.0;  ///< from SparsityOptions::started to the end of Sparsity()
  std::vector<std::string> warnings;  ///< none today; also sent to Observer::OnWarning
};

/// An observer of a sparsity analysis: the events of every observer, and each case as it is done.
class SparsityObserver : public Observer {
 public:
  virtual void OnSparsityCase(const SparsityCaseResult& c);
  /// Each setting's solves as they are done (before OnSparsityCase of its case).
  virtual void OnSolverSetting(const SparsityCase& c, const SolverSettingResult& s);
};

/// Analyses `input` for every case. Events: OnSparsityCase per case, in order. Throws
/// dsl::InputError at the file's root when a case's problem cannot be built (the cases before it
/// have been reported).
SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options,
                        SparsityObserver& observer);
SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options = {});

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SPARSITY_H_
