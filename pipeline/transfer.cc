#include "pipeline/transfer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The round's row of the terminal table (app/cmd_transfer.cc prints the header).
std::string RoundRow(int number, const solvers::DurationRound& r) {
  char row[160];
  std::snprintf(row, sizeof row, "  %5d  %12.4f  %-10s %5d  %.4f%s", number, r.duration,
                r.status.c_str(), r.iterations, r.velocity_ratio,
                r.accepted ? "  accepted" : "");
  return row;
}

/// The duration search's header for a terminal: robot, grid, start duration and weights, the
/// goal, and the head of the table whose rows are the rounds' RunEvent details.
std::string SearchHeader(const TransferInput& input) {
  const dsl::ProblemSpec& spec = input.spec;
  const problems::RobotTask& task = input.task.task;
  char buf[256];
  std::snprintf(buf, sizeof buf, "robot %s, %d intervals (%s), start T = %g s, terms:",
                input.task.robot.name.c_str(), spec.intervals, core::SchemeName(spec.scheme),
                input.task.initial_duration);
  std::string text = buf;
  const auto w = spec.Weights();
  for (std::size_t i = 0; i < spec.costs.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %s %g", spec.costs[i].name.c_str(), w[i]);
    text += buf;
  }
  std::snprintf(buf, sizeof buf, "\n  goal (%.4f, %.4f, %.4f) m%s\n", task.goal.x(), task.goal.y(),
                task.goal.z(), task.mapped ? " (mapped from the human reach)" : "");
  text += buf;
  text += "  round  duration (s)  status      iter  peak |dq/dt|/limit";
  return text;
}

/// The duration search's problems: one ReachingProblem per duration, its set-up time summed.
class TransferProblems {
 public:
  TransferProblems(const TransferInput& input) : input_(input) {}

  core::Nlp& Build(double duration) {
    const Clock::time_point t0 = Clock::now();
    problem_ = std::make_unique<formulation::ReachingProblem>(
        dsl::MakeTransferReachingSpec(input_.spec, input_.task.robot, input_.task.task, duration));
    setup_s_ += Seconds(t0, Clock::now());
    return problem_->transcription().nlp();
  }

  /// The reference at the controller rate for the OCP point x.
  problems::SampledTrajectory Sample(const double* x) const {
    const auto& tx = problem_->transcription();
    const auto nodes = problems::SplitNodes(tx.Times(), tx.Nodes(x), input_.task.robot.dof(),
                                            static_cast<int>(input_.task.robot.muscles.size()));
    return problems::SampleReference(nodes, input_.task.transfer.rate);
  }

  formulation::ReachingProblem& problem() { return *problem_; }
  double setup_s() const { return setup_s_; }

 private:
  const TransferInput& input_;
  std::unique_ptr<formulation::ReachingProblem> problem_;
  double setup_s_ = 0.0;
};

/// Execution of the reference, deviations, lag and margins (the figures of docs/transfer.md).
void Execute(const TransferInput& input, formulation::ReachingProblem& problem,
             TransferResult* r) {
  const dsl::TransferSpec& tr = input.task.transfer;
  problems::ControllerOptions control;
  control.kp = tr.kp;
  control.velocity_limit = r->velocity_limits;
  control.settle = tr.settle;
  r->executed = problems::SimulatePController(r->reference, control);
  const std::string& point = input.spec.source->robot->options.point;
  const auto& arm = problem.arm();
  r->reference_hand = problems::PointPath(arm, point, r->reference.q);
  r->executed_hand = problems::PointPath(arm, point, r->executed.q);
  r->path_deviation = problems::PathDeviation(r->reference_hand, r->executed_hand);
  r->time_deviation = problems::TimeDeviation(r->reference_hand, r->executed_hand);
  r->lag = problems::ComputeLag(r->reference, r->executed, r->reference_hand, r->executed_hand);
  // Margins against the model's own ranges (not the shrunk ones the OCP used).
  const models::ArmModel model_limits = dsl::LoadProblemModel(input.spec);
  const auto lower = model_limits.LowerLimits(), upper = model_limits.UpperLimits();
  r->reference_margins =
      problems::ComputeLimitMargins(r->reference, lower, upper, r->velocity_limits);
  r->executed_margins =
      problems::ComputeLimitMargins(r->executed, lower, upper, r->velocity_limits);
  r->within_limits =
      r->reference_margins.min_joint() >= 0 && r->reference_margins.min_velocity() >= 0;
  r->planned_goal_error = (r->reference_hand.back() - r->task.goal).norm();
  r->executed_goal_error = (r->executed_hand.back() - r->task.goal).norm();
}

}  // namespace

TransferInput LoadTransferInput(dsl::ProblemSpec spec) {
  TransferInput input;
  input.task = dsl::ResolveTransferTask(spec);
  input.spec = std::move(spec);
  return input;
}

TransferResult Transfer(const TransferInput& input, const TransferOptions&, Observer& observer) {
  const Clock::time_point t_begin = Clock::now();
  const dsl::ProblemSpec& spec = input.spec;
  const models::ArmModel& robot = input.task.robot;  // the OCP's joint ranges
  const double initial_duration = input.task.initial_duration;
  TransferResult r;
  r.robot = robot.name;
  r.joints = robot.ActiveJointNames();
  r.task = input.task.task;
  r.transfer = input.task.transfer;
  r.initial_duration = initial_duration;
  r.weights = spec.Weights();
  const int n = robot.dof();
  r.velocity_limits.resize(n);
  {
    const auto active = robot.ActiveJoints();
    for (int i = 0; i < n; ++i) r.velocity_limits[i] = robot.joints[active[i]].velocity_limit;
  }

  TransferProblems problems(input);
  try {
    problems.Build(initial_duration);  // errors of the set-up are the file's, before any solve
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(spec.source->where, std::string("source: ") + e.what());
  }
  auto velocity_ratio = [&](double, const solvers::SolveReport& report) {
    const problems::SampledTrajectory s = problems.Sample(report.x.data());
    double worst = 0.0;
    for (const auto& qd : s.qd)
      for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(qd[i]) / r.velocity_limits[i]);
    return worst;
  };
  solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  solver_options.progress = [&observer](const solvers::IterationInfo& info) {
    return observer.OnIteration(info);
  };
  const solvers::IpoptSolver solver(solver_options);
  solvers::DurationSearchOptions search;
  search.initial_duration = initial_duration;
  search.factor = r.transfer.duration_factor;
  search.max_duration = std::max(r.transfer.max_duration, initial_duration);
  search.margin = r.transfer.velocity_margin;
  observer.OnStage("transfer", SearchHeader(input));
  bool first = true;
  auto build_once = [&](double T) -> core::Nlp& {
    if (first) {  // built above for the initial duration
      first = false;
      return problems.problem().transcription().nlp();
    }
    return problems.Build(T);
  };
  int round_no = 0;
  r.search = solvers::SolveWithDurationSearch(
      build_once, velocity_ratio, search, solver, [&](const solvers::DurationRound& round) {
        RunEvent event;
        event.index = round_no++;
        event.status = round.status;
        event.objective = round.objective;
        event.seconds = round.time_s;
        event.detail = RoundRow(round_no, round);
        observer.OnRun(event);
      });
  const solvers::SolveReport& report = r.search.report;
  std::vector<double> x = report.x;
  formulation::ReachingProblem& problem = problems.problem();
  if (x.empty()) {
    core::Nlp& nlp = problem.transcription().nlp();
    x.resize(nlp.num_variables());
    nlp.InitialGuess(x.data());
  }

  // Output at the controller rate and its execution.
  r.motion = problem.Extract(x.data());
  r.reference = problems.Sample(x.data());
  Execute(input, problem, &r);

  r.status = report.status;
  if (report.solved() && !r.search.success) r.status = "velocity_limits_not_met";
  if (report.solved() && r.search.success && !r.within_limits) r.status = "limits_violated";
  r.message = r.search.message;
  if (report.solved() && !r.search.success) r.warnings.push_back(r.search.message);
  if (report.solved() && r.search.success && !r.within_limits)
    r.warnings.push_back("the sampled reference leaves the model's joint or velocity ranges");
  for (const std::string& w : r.warnings) observer.OnWarning(w);

  r.term_names = problem.term_names();
  r.start_q = problem.start_q();
  r.goal_q = problem.goal_q();
  r.term_values = problem.NormalizedTermValues(x.data());
  for (const auto& round : r.search.rounds) {
    r.iterations_total += round.iterations;
    r.timing.rounds_s += round.time_s;
  }
  r.timing.setup_s = problems.setup_s();
  r.timing.solver_s = report.timing.solver_s;
  r.timing.function_evaluations_s = report.timing.function_evaluations_s;
  r.timing.total_s = Seconds(t_begin, Clock::now());
  return r;
}

}  // namespace invoc::pipeline
