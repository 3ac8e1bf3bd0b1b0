// The forward use case: the optimal reaching motion of a problem file's arm for the file's cost
// weights (formulation/reaching_problem.h solved by Ipopt). Never prints, never writes files:
// `invoc solve` renders the events and report/solve_result.h writes result.json, trajectory.csv
// and hand.svg from the result.
//
// A solver failure is a status in the result (with the last iterate's motion, or the initial
// guess's where Ipopt returned none), not an exception. Ctrl-C and SIGTERM end the solve with
// status "interrupted" when the caller has installed solvers::InstallInterruptHandlers.
#ifndef INVOC_PIPELINE_SOLVE_H_
#define INVOC_PIPELINE_SOLVE_H_

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "formulation/reaching_problem.h"
#include "pipeline/observer.h"
#include "pipeline/shortest_duration.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

struct SolveOptions {
  /// Start of the whole job (loading included), for SolveTiming::total_s.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  /// When a fixed-duration solve ends infeasible: find the shortest duration the limits allow
  /// by a minimum-time solve (pipeline/shortest_duration.h) and say it.
  bool estimate_shortest_duration = true;
};

/// The wall-clock split of a solve (s).
struct SolveTiming {
  double total_s = 0.0;   ///< from SolveOptions::started to the end of Solve()
  double setup_s = 0.0;   ///< building the problem and compiling its derivatives
  double solver_s = 0.0;  ///< Ipopt's own work
  double function_evaluations_s = 0.0;
};

struct SolveResult {
  std::string status;   ///< a word of solvers/solve_status.h (report.status)
  std::string message;  ///< Ipopt's or invoc's reason, "" when solved
  /// The solver's report: iterations, objective, constraint violation, NLP sizes, point.
  solvers::SolveReport report;
  SolveTiming timing;
  int iterations = 0;
  std::string model;                      ///< the model's name
  std::vector<std::string> joint_names;   ///< the active joints (trajectory columns)
  core::Scheme scheme = core::Scheme::kTrapezoidal;
  int intervals = 0;
  double duration = 0.0;          ///< s: the motion's (with a free final time, the solution's T)
  bool duration_free = false;     ///< discretization.duration: {free: true}
  double initial_duration = 0.0;  ///< s: the file's duration (a free T's start and reference)
  double regularization = 0.0;
  std::vector<std::string> terms;         ///< the cost terms, in the file's order
  std::vector<double> weights;            ///< the file's weights, normalised
  std::vector<double> term_values;        ///< each term's normalised value at the motion
  std::vector<double> references;         ///< each term's reference value
  std::vector<double> start_q, goal_q;    ///< the resolved postures
  /// At the solver's last iterate (the initial guess where it returned none).
  formulation::Motion motion;
  /// Plausibility of the file's numbers (dsl/plausibility.h); also sent to Observer::OnWarning.
  std::vector<std::string> warnings;
  /// Set when the solve at a fixed duration ended infeasible (SolveOptions::
  /// estimate_shortest_duration): the minimum-time solve's answer, also a warning.
  std::optional<ShortestDuration> shortest_duration;

  bool solved() const { return report.solved(); }
};

/// Solves the forward problem of `spec` (loaded, limits applied, checked against its model) as
/// `reaching` (dsl::MakeReachingSpec). Events: OnStage("solve", "model M, N intervals (scheme),
/// T = d s, terms: a 1 b 2") once the problem is built, OnIteration per Ipopt iteration (false
/// stops the solve: status "user_stop"), OnStage("shortest-duration", …) and a warning when an
/// infeasible fixed-duration solve is followed by the minimum-time solve. Throws dsl::InputError, placed at the part of the file
/// it concerns, when the problem cannot be built (an unreachable goal, options that do not fit
/// the model).
SolveResult Solve(const dsl::ProblemSpec& spec, const formulation::ReachingSpec& reaching,
                  const SolveOptions& options = {}, Observer& observer = SilentObserver());

/// A std::invalid_argument of formulation::ReachingProblem as a dsl::InputError (code kBuild,
/// the same message) at the part of `spec` it concerns: a core::KeyError's key where the file
/// has it (ProblemSpec::WhereOf: task.start, task.goal, costs.NAME, ...), any other error at the
/// file's root.
dsl::InputError LocateBuildError(const dsl::ProblemSpec& spec, const std::invalid_argument& e);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SOLVE_H_
