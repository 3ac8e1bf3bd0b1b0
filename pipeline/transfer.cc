#include "pipeline/transfer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <utility>

#include "formulation/cost_of_time.h"
#include "pipeline/shortest_duration.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The solve's row of the terminal table (app/cmd_transfer.cc prints the header).
std::string RoundRow(const solvers::DurationRound& r, const LimitCloseness& binding) {
  char row[200];
  std::snprintf(row, sizeof row, "  %12.4f  %-10s %5d  %-8s %s %.4f", r.duration,
                r.status.c_str(), r.iterations, binding.kind.c_str(),
                binding.joint.empty() ? "-" : binding.joint.c_str(), binding.ratio);
  return row;
}

/// The header for a terminal: robot, grid, the duration's mode and the weights, the goal, and
/// the head of the table whose row is the solve's RunEvent detail.
std::string SolveHeader(const TransferInput& input, const TransferResult& r) {
  const dsl::ProblemSpec& spec = input.spec;
  const problems::RobotTask& task = input.task.task;
  char buf[256];
  if (r.free_duration) {
    std::snprintf(buf, sizeof buf,
                  "robot %s, %d intervals (%s), T free in [%g, %g] s from %g s (time weight %g), "
                  "terms:",
                  input.task.robot.name.c_str(), spec.intervals, core::SchemeName(spec.scheme),
                  r.duration_min, r.duration_max, r.initial_duration, r.time_weight);
  } else {
    std::snprintf(buf, sizeof buf, "robot %s, %d intervals (%s), T = %g s fixed, terms:",
                  input.task.robot.name.c_str(), spec.intervals, core::SchemeName(spec.scheme),
                  r.initial_duration);
  }
  std::string text = buf;
  const auto w = spec.Weights();
  for (std::size_t i = 0; i < spec.costs.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %s %g", spec.costs[i].name.c_str(), w[i]);
    text += buf;
  }
  std::snprintf(buf, sizeof buf, "\n  goal (%.4f, %.4f, %.4f) m%s\n", task.goal.x(), task.goal.y(),
                task.goal.z(), task.mapped ? " (mapped from the human reach)" : "");
  text += buf;
  text += "  duration (s)  status      iter  binding  joint ratio";
  return text;
}

/// The robot's forward problem of the transfer: the file's terms (plus the cost of time with a
/// free T) and the limits as constraints.
formulation::ReachingSpec TransferSpecFor(const TransferInput& input, const TransferResult& r) {
  const dsl::ProblemSpec& spec = input.spec;
  const models::ArmModel& robot = input.task.robot;
  formulation::ReachingSpec rs =
      dsl::MakeTransferReachingSpec(spec, robot, input.task.task, r.initial_duration);
  rs.limits = spec.limits;  // the file's `bounds` block
  const int n = robot.dof();
  // Velocity bounds at the nodes: the limit × (1 − margin), so that the degree-7 Hermite output
  // between the nodes, which can overshoot the nodes' peak a little, stays within the limit.
  if (rs.velocity_bounds) {
    rs.limits.velocity.resize(n);
    for (int i = 0; i < n; ++i)
      rs.limits.velocity[i] =
          spec.limits.VelocityLimit(robot, i) * (1.0 - input.task.transfer.velocity_margin);
  }
  // Torque limits wherever the model declares one.
  for (int i = 0; i < n; ++i)
    if (std::isfinite(rs.limits.TorqueLimit(robot, i))) rs.limits.torques = true;
  if (r.free_duration) {
    rs.free_duration = true;
    rs.duration_min = r.duration_min;
    rs.duration_max = r.duration_max;
    // The cost of time w_T T / T₀ (T₀: the reference motion's duration), beside the file's
    // terms normalised at T₀ too.
    formulation::AddCostOfTime(&rs, r.time_weight);
  }
  return rs;
}

/// The tightest limit of each kind: velocity and position on the sampled reference against the
/// model's own limits, torque at the nodes (the output samples carry no acceleration).
std::vector<LimitCloseness> Closeness(const TransferResult& r, const models::ArmModel& model,
                                      const formulation::MotionLimits& limits) {
  const int n = model.dof();
  const auto names = model.ActiveJointNames();
  const auto lower = model.LowerLimits(), upper = model.UpperLimits();
  LimitCloseness v{"velocity", "", 0.0, 0.0, 0.0}, p{"position", "", 0.0, 0.0, 0.0},
      t{"torque", "", 0.0, 0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    const double vmax = limits.VelocityLimit(model, i);
    if (std::isfinite(vmax)) {
      for (const auto& qd : r.reference.qd)
        if (std::abs(qd[i]) / vmax > v.ratio || v.joint.empty())
          v = {"velocity", names[i], std::abs(qd[i]) / vmax, std::abs(qd[i]), vmax};
    }
    if (std::isfinite(lower[i]) && std::isfinite(upper[i]) && upper[i] > lower[i]) {
      const double half = 0.5 * (upper[i] - lower[i]);
      for (const auto& q : r.reference.q) {
        const bool near_upper = upper[i] - q[i] < q[i] - lower[i];
        const double d = near_upper ? upper[i] - q[i] : q[i] - lower[i];
        if (1.0 - d / half > p.ratio || p.joint.empty())
          p = {"position", names[i], 1.0 - d / half, q[i], near_upper ? upper[i] : lower[i]};
      }
    }
    const double tmax = limits.TorqueLimit(model, i);
    if (std::isfinite(tmax)) {
      for (const auto& tau : r.motion.tau)
        if (std::abs(tau[i]) / tmax > t.ratio || t.joint.empty())
          t = {"torque", names[i], std::abs(tau[i]) / tmax, std::abs(tau[i]), tmax};
    }
  }
  return {v, p, t};
}

std::string Describe(const LimitCloseness& c) {
  char buf[200];
  const char* unit = c.kind == "velocity" ? "rad/s" : c.kind == "torque" ? "N m" : "rad";
  std::snprintf(buf, sizeof buf, "joint %s's %s limit (%.4g of it: %.4g against %.4g %s)",
                c.joint.c_str(), c.kind.c_str(), c.ratio, c.value, c.limit, unit);
  return buf;
}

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

TransferResult Transfer(const TransferInput& input, const TransferOptions& options,
                        Observer& observer) {
  const Clock::time_point t_begin = Clock::now();
  const dsl::ProblemSpec& spec = input.spec;
  const models::ArmModel& robot = input.task.robot;  // the OCP's joint ranges
  TransferResult r;
  r.robot = robot.name;
  r.joints = robot.ActiveJointNames();
  r.task = input.task.task;
  r.transfer = input.task.transfer;
  r.initial_duration = input.task.initial_duration;
  r.free_duration = r.transfer.free_duration && !(options.fixed_duration > 0.0);
  if (options.fixed_duration > 0.0) {
    r.free_duration = false;
    r.initial_duration = options.fixed_duration;
  }
  if (r.free_duration) {
    // Bounds: the file's discretization.duration map, else [min(0.1 s, T₀), max(max_duration,
    // T₀)]: 0.1 s is no reach a robot arm makes, so it only keeps T away from 0.
    r.duration_min = spec.duration_free ? spec.duration_min : std::min(0.1, r.initial_duration);
    r.duration_max = spec.duration_free ? spec.duration_max
                                        : std::max(r.transfer.max_duration, r.initial_duration);
    r.time_weight = options.time_weight >= 0.0 ? options.time_weight : r.transfer.time_weight;
  }
  r.weights = spec.Weights();
  if (r.free_duration) r.weights.push_back(r.time_weight);
  const int n = robot.dof();
  r.velocity_limits.resize(n);
  for (int i = 0; i < n; ++i) r.velocity_limits[i] = spec.limits.VelocityLimit(robot, i);

  const Clock::time_point t_setup = Clock::now();
  std::unique_ptr<formulation::ReachingProblem> problem;
  try {  // errors of the set-up are the file's, before any solve
    problem = std::make_unique<formulation::ReachingProblem>(TransferSpecFor(input, r));
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(spec.source->where, std::string("source: ") + e.what());
  }
  r.timing.setup_s = Seconds(t_setup, Clock::now());
  solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  solver_options.progress = [&observer](const solvers::IterationInfo& info) {
    return observer.OnIteration(info);
  };
  observer.OnStage("transfer", SolveHeader(input, r));
  const Clock::time_point t_solve = Clock::now();
  core::Nlp& nlp = problem->transcription().nlp();
  solvers::SolveReport report = solvers::IpoptSolver(solver_options).Solve(nlp);
  std::vector<double> x = report.x;
  if (x.empty()) {
    x.resize(nlp.num_variables());
    nlp.InitialGuess(x.data());
  }
  const double T = problem->Duration(x.data());
  const double solve_s = Seconds(t_solve, Clock::now());

  // Output at the controller rate and its execution.
  r.motion = problem->Extract(x.data());
  {
    const auto& tx = problem->transcription();
    const auto nodes = problems::SplitNodes(tx.Times(x.data()), tx.Nodes(x.data()), n,
                                            static_cast<int>(robot.muscles.size()));
    r.reference = problems::SampleReference(nodes, r.transfer.rate);
  }
  Execute(input, *problem, &r);

  // The limit that binds, and the sentence.
  const models::ArmModel model_limits = dsl::LoadProblemModel(spec);
  r.closeness = Closeness(r, model_limits, spec.limits);
  r.binding = {"none", "", 0.0, 0.0, 0.0};
  for (const LimitCloseness& c : r.closeness)
    if (!c.joint.empty() && c.ratio > r.binding.ratio) r.binding = c;
  const double tol = 1e-6 * (1.0 + T);
  if (r.free_duration) {
    if (T <= r.duration_min + tol) r.duration_bound = "min";
    if (T >= r.duration_max - tol) r.duration_bound = "max";
  }
  const LimitCloseness tightest = r.binding;
  if (tightest.ratio < 0.98) r.binding = {"none", "", tightest.ratio, 0.0, 0.0};
  char buf[400];
  if (report.solved()) {
    std::snprintf(buf, sizeof buf, "T = %.4g s (%s); %s", T,
                  !r.free_duration ? "fixed"
                  : r.duration_bound == "max" ? "at transfer.max_duration / duration.max"
                  : r.duration_bound == "min" ? "at its lower bound"
                                              : "free",
                  r.binding.kind == "none"
                      ? ("no limit binds: the tightest is " + Describe(tightest)).c_str()
                      : ("binding: " + Describe(tightest)).c_str());
  } else {
    std::snprintf(buf, sizeof buf,
                  "no motion within the limits found at T %s %.4g s (%s): the solver's last "
                  "iterate is tightest at %s%s",
                  r.free_duration ? "<=" : "=", r.free_duration ? r.duration_max : T,
                  report.status.c_str(), Describe(tightest).c_str(),
                  r.free_duration ? "; raise transfer.max_duration or loosen that limit"
                                  : "; free the duration (transfer.duration: free) or lengthen it");
  }
  r.message = buf;
  // A fixed duration the limits do not allow: how long the motion must at least be.
  if (!r.free_duration && (report.status == solvers::status::kInfeasible ||
                           report.status == solvers::status::kRestorationFailed)) {
    observer.OnStage("shortest-duration", "");
    const ShortestDuration shortest =
        EstimateShortestDuration(TransferSpecFor(input, r), dsl::MakeSolverOptions(spec));
    // The finding alone: the message's own advice (free or lengthen the duration) stands before.
    r.message += "; " + shortest.finding;
  }

  solvers::DurationRound round;
  round.duration = T;
  round.status = report.status;
  round.iterations = report.iterations;
  round.objective = report.objective;
  round.velocity_ratio = r.closeness[0].ratio;
  round.time_s = solve_s;
  round.accepted = report.solved() && r.within_limits;
  r.search.rounds = {round};
  r.search.duration = T;
  r.search.success = round.accepted;
  r.search.message = r.message;
  r.search.report = std::move(report);
  {
    RunEvent event;
    event.index = 0;
    event.total = 1;
    event.status = round.status;
    event.objective = round.objective;
    event.seconds = round.time_s;
    event.detail = RoundRow(round, r.binding);
    observer.OnRun(event);
  }
  const solvers::SolveReport& rep = r.search.report;
  r.status = rep.status;
  if (rep.solved() && !r.within_limits) {
    r.status = "limits_violated";
    r.warnings.push_back("the sampled reference leaves the model's joint or velocity ranges");
  }
  if (!rep.solved()) r.warnings.push_back(r.message);
  for (const std::string& w : r.warnings) observer.OnWarning(w);

  r.term_names = problem->term_names();
  r.start_q = problem->start_q();
  r.goal_q = problem->goal_q();
  r.term_values = problem->NormalizedTermValues(x.data());
  r.iterations_total = round.iterations;
  r.timing.rounds_s = round.time_s;
  r.timing.solver_s = rep.timing.solver_s;
  r.timing.function_evaluations_s = rep.timing.function_evaluations_s;
  r.timing.total_s = Seconds(t_begin, Clock::now());
  return r;
}

}  // namespace invoc::pipeline
