#include "pipeline/solve.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "core/key_error.h"
#include "dsl/plausibility.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string Format(const char* format, const std::string& s, double v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, s.c_str(), v);
  return buf;
}

/// "model M, N intervals (scheme), T = d s, terms: a 1 b 2" (the terminal's header line).
std::string StageDetail(const dsl::ProblemSpec& spec, const formulation::ReachingSpec& reaching) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "model %s, %d intervals (%s), T = %g s, terms:",
                reaching.model.name.c_str(), reaching.intervals, core::SchemeName(reaching.scheme),
                reaching.duration);
  std::string detail = buf;
  const std::vector<double> w = spec.Weights();
  for (std::size_t i = 0; i < spec.costs.size(); ++i) detail += Format(" %s %g", spec.costs[i].name, w[i]);
  return detail;
}

}  // namespace

dsl::InputError LocateBuildError(const dsl::ProblemSpec& spec, const std::invalid_argument& e) {
  if (const auto* keyed = dynamic_cast<const core::KeyError*>(&e))
    return spec.ErrorAtKey(keyed->key(), e.what());
  return spec.ErrorAt(spec.root_where, e.what(), dsl::ErrorCode::kBuild);
}

SolveResult Solve(const dsl::ProblemSpec& spec, const formulation::ReachingSpec& reaching,
                  const SolveOptions& options, Observer& observer) {
  // Set-up: the symbols, the transcription and the compiled node functions.
  const Clock::time_point t_setup = Clock::now();
  std::unique_ptr<formulation::ReachingProblem> problem;
  try {
    problem = std::make_unique<formulation::ReachingProblem>(reaching);
  } catch (const std::invalid_argument& e) {
    throw LocateBuildError(spec, e);
  }
  SolveResult result;
  result.timing.setup_s = Seconds(t_setup, Clock::now());
  // The file's numbers against the model's scales (dsl/plausibility.h): a unit mix-up said
  // before the solve, not discovered after it as "infeasible" or a 40 m/s hand.
  for (const std::string& w : dsl::ProblemWarnings(spec, reaching.model)) {
    result.warnings.push_back(w);
    observer.OnWarning(w);
  }

  observer.OnStage("solve", StageDetail(spec, reaching));
  solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  solver_options.progress = [&observer](const solvers::IterationInfo& it) {
    return observer.OnIteration(it);
  };
  const solvers::IpoptSolver solver(solver_options);
  result.report = solver.Solve(problem->transcription().nlp());
  const solvers::SolveReport& report = result.report;
  result.status = report.status;
  result.message = report.message;
  result.iterations = report.iterations;
  result.timing.solver_s = report.timing.solver_s;
  result.timing.function_evaluations_s = report.timing.function_evaluations_s;

  result.model = reaching.model.name;
  result.joint_names = reaching.model.ActiveJointNames();
  result.scheme = reaching.scheme;
  result.intervals = reaching.intervals;
  result.duration_free = reaching.free_duration;
  result.initial_duration = reaching.duration;
  result.regularization = reaching.regularization;
  result.terms = problem->term_names();
  result.weights = spec.Weights();
  result.start_q = problem->start_q();
  result.goal_q = problem->goal_q();
  // The solver's last iterate; the initial guess where it returned none (report.last_iterate).
  std::vector<double> x = report.x;
  if (x.empty()) {
    core::Nlp& nlp = problem->transcription().nlp();
    x.resize(nlp.num_variables());
    nlp.InitialGuess(x.data());
  }
  // With a free final time the solution's T (the file's duration was its start).
  result.duration = problem->Duration(x.data());
  result.motion = problem->Extract(x.data());
  result.term_values = problem->NormalizedTermValues(x.data());
  result.references = problem->references();
  // Infeasible at the requested duration: how long must the motion at least be?
  if (options.estimate_shortest_duration && !reaching.free_duration &&
      (report.status == solvers::status::kInfeasible ||
       report.status == solvers::status::kRestorationFailed)) {
    observer.OnStage("shortest-duration", "a minimum-time solve of the same problem");
    result.shortest_duration = EstimateShortestDuration(reaching, dsl::MakeSolverOptions(spec));
    result.warnings.push_back(result.shortest_duration->sentence);
    observer.OnWarning(result.shortest_duration->sentence);
  }
  result.timing.total_s = Seconds(options.started, Clock::now());
  return result;
}

}  // namespace invoc::pipeline
