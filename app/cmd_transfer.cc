// invoc transfer FILE [--out DIR] [--quiet]: re-solve the forward problem with (identified)
// weights on a robot arm (iCub) for a start and goal on the robot, given directly or mapped from
// a human reach (docs/transfer.md). The duration grows from the human one until the joint
// velocity limits hold on the output sampled at the controller rate; the reference is then
// executed by a simulated per-joint P controller. Writes result.json, trajectory.csv (nodes),
// reference_<rate>hz.csv, execution.csv and transfer.svg into DIR (default
// results/<FILE stem>/). Exit status 0 solved within the limits, 1 not (files written), 2 bad
// input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/result_files.h"
#include "app/solve_limits.h"
#include "app/svg_plot.h"
#include "costs/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "problems/robot_execution.h"
#include "problems/robot_source.h"
#include "solvers/ipopt_solver.h"
#include "solvers/transfer.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct TransferOptions {
  std::string file;
  std::string out;
  bool quiet = false;
  SolveLimits limits;
};

nlohmann::json Vec(const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; }

/// t, q_<joint>…, qd_<joint>…, hand_x, hand_y, hand_z per sample.
std::string SampledCsv(const problems::SampledTrajectory& s,
                       const std::vector<Eigen::Vector3d>& hand,
                       const std::vector<std::string>& joints) {
  std::string out = "t";
  for (const auto& j : joints) out += ",q_" + j;
  for (const auto& j : joints) out += ",qd_" + j;
  out += ",hand_x,hand_y,hand_z\n";
  char buf[64];
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6f", s.t[k]);
    out += buf;
    for (double v : s.q[k]) std::snprintf(buf, sizeof buf, ",%.12g", v), out += buf;
    for (double v : s.qd[k]) std::snprintf(buf, sizeof buf, ",%.12g", v), out += buf;
    for (int a = 0; a < 3; ++a) std::snprintf(buf, sizeof buf, ",%.12g", hand[k][a]), out += buf;
    out += "\n";
  }
  return out;
}

/// Fig. 8 of the paper: hand paths relative to their start, and the joint speeds against their
/// limits.
std::string TransferFigureSvg(const problems::RobotTask& task,
                              const std::vector<Eigen::Vector3d>& planned,
                              const std::vector<Eigen::Vector3d>& executed,
                              const problems::SampledTrajectory& reference,
                              const std::vector<double>& vlim,
                              const std::vector<std::string>& joints, const std::string& title) {
  struct Series {
    std::string name;
    std::vector<Eigen::Vector3d> path;
    bool dashed;
  };
  std::vector<Series> series;
  if (!task.human_path_mapped.empty()) {
    char name[96];
    std::snprintf(name, sizeof name, "human (scaled x%.3g)", task.scale);
    series.push_back({name, task.human_path_mapped, true});
  } else {
    series.push_back({"start-goal line", {task.start, task.goal}, true});
  }
  series.push_back({"robot planned", planned, false});
  series.push_back({"robot executed", executed, false});
  SvgFigure fig(2);
  fig.set_title(title);
  const char* axis[3] = {"x", "y", "z"};
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& pl : planes) {
    LinePlot plot(std::string("hand path relative to start, ") + axis[pl[0]] + "-" + axis[pl[1]],
                  std::string(axis[pl[0]]) + " (mm)", std::string(axis[pl[1]]) + " (mm)");
    plot.set_equal_aspect(true);
    for (const Series& s : series) {
      PlotSeries ps;
      ps.name = s.name;
      ps.dashed = s.dashed;
      for (const Eigen::Vector3d& p : s.path) {
        ps.x.push_back(1e3 * (p[pl[0]] - s.path.front()[pl[0]]));
        ps.y.push_back(1e3 * (p[pl[1]] - s.path.front()[pl[1]]));
      }
      plot.AddSeries(ps);
    }
    fig.Add(plot);
  }
  LinePlot speed("joint speed / velocity limit (reference)", "t (s)", "|dq/dt| / limit");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    std::vector<double> t, r;
    for (std::size_t k = 0; k < reference.t.size(); ++k) {
      t.push_back(reference.t[k]);
      r.push_back(std::abs(reference.qd[k][i]) / vlim[i]);
    }
    speed.AddSeries(joints[i], t, r);
  }
  if (!reference.t.empty()) {
    PlotSeries limit;
    limit.name = "limit";
    limit.dashed = true;
    limit.color = "#999999";
    limit.x = {0.0, reference.t.back()};
    limit.y = {1.0, 1.0};
    speed.AddSeries(limit);
  }
  fig.Add(speed);
  return fig.Render();
}

int RunTransfer(const TransferOptions& opts) {
  namespace fs = std::filesystem;
  const Clock::time_point t_begin = Clock::now();

  dsl::ProblemSpec spec;
  models::ArmModel robot;
  problems::RobotTask task;
  dsl::TransferSpec tr;
  double initial_duration = 0.0;
  try {
    spec = dsl::LoadProblemFile(opts.file);
    ApplySolveLimits(opts.limits, &spec);
    // The same resolution as `invoc validate` (dsl/robot_source_loader.h).
    dsl::TransferTask resolved = dsl::ResolveTransferTask(spec);
    robot = std::move(resolved.robot);  // the OCP's joint ranges
    task = std::move(resolved.task);
    tr = resolved.transfer;
    initial_duration = resolved.initial_duration;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  std::vector<fs::path> inputs = InputFilesOf(spec);
  const auto& human = spec.source->robot->options.human;
  if (human) inputs.emplace_back(human->file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "transfer", out, inputs, {"result.json", "trajectory.csv", "execution.csv", "transfer.svg"});
  if (!folder) return kExitBadInput;
  const std::vector<std::string> joints = robot.ActiveJointNames();
  const int n = robot.dof();
  std::vector<double> vlim(n);
  {
    const auto active = robot.ActiveJoints();
    for (int i = 0; i < n; ++i) vlim[i] = robot.joints[active[i]].velocity_limit;
  }
  const std::string point = spec.source->robot->options.point;

  // The duration search: a ReachingProblem per duration (set-up measured separately).
  std::unique_ptr<costs::ReachingProblem> problem;
  double setup_s = 0.0;
  auto build = [&](double T) -> core::Nlp& {
    const Clock::time_point t0 = Clock::now();
    problem = std::make_unique<costs::ReachingProblem>(
        dsl::MakeTransferReachingSpec(spec, robot, task, T));
    setup_s += Seconds(t0, Clock::now());
    return problem->transcription().nlp();
  };
  auto sample = [&](const double* x) {
    const auto& tx = problem->transcription();
    const auto nodes = problems::SplitNodes(tx.Times(), tx.Nodes(x), n,
                                            static_cast<int>(robot.muscles.size()));
    return problems::SampleReference(nodes, tr.rate);
  };
  auto velocity_ratio = [&](double, const solvers::SolveReport& r) {
    const problems::SampledTrajectory s = sample(r.x.data());
    double worst = 0.0;
    for (const auto& qd : s.qd)
      for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(qd[i]) / vlim[i]);
    return worst;
  };
  try {
    build(initial_duration);  // errors of the set-up are the file's (exit 2), before any solve
  } catch (const std::invalid_argument& e) {
    std::cerr << spec.ErrorAt(spec.source->where, std::string("source: ") + e.what()).what()
              << "\n";
    return kExitBadInput;
  }

  solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  const solvers::IpoptSolver solver(solver_options);
  solvers::DurationSearchOptions search;
  search.initial_duration = initial_duration;
  search.factor = tr.duration_factor;
  search.max_duration = std::max(tr.max_duration, initial_duration);
  search.margin = tr.velocity_margin;
  if (!opts.quiet) {
    std::printf("invoc transfer %s: robot %s, %d intervals (%s), start T = %g s, terms:",
                opts.file.c_str(), robot.name.c_str(), spec.intervals,
                core::SchemeName(spec.scheme), initial_duration);
    const auto w = spec.Weights();
    for (std::size_t i = 0; i < spec.costs.size(); ++i)
      std::printf(" %s %g", spec.costs[i].name.c_str(), w[i]);
    std::printf("\n  goal (%.4f, %.4f, %.4f) m%s\n", task.goal.x(), task.goal.y(), task.goal.z(),
                task.mapped ? " (mapped from the human reach)" : "");
    std::printf("  round  duration (s)  status      iter  peak |dq/dt|/limit\n");
  }
  bool first = true;
  auto build_once = [&](double T) -> core::Nlp& {
    if (first) {  // built above for the initial duration
      first = false;
      return problem->transcription().nlp();
    }
    return build(T);
  };
  int round_no = 0;
  const solvers::DurationSearchResult result = solvers::SolveWithDurationSearch(
      build_once, velocity_ratio, search, solver, [&](const solvers::DurationRound& r) {
        if (opts.quiet) return;
        std::printf("  %5d  %12.4f  %-10s %5d  %.4f%s\n", ++round_no, r.duration,
                    r.status.c_str(), r.iterations, r.velocity_ratio,
                    r.accepted ? "  accepted" : "");
        std::fflush(stdout);
      });
  const solvers::SolveReport& report = result.report;
  std::vector<double> x = report.x;
  if (x.empty()) {
    core::Nlp& nlp = problem->transcription().nlp();
    x.resize(nlp.num_variables());
    nlp.InitialGuess(x.data());
  }

  // Output at the controller rate, its execution, and the figures.
  const costs::Motion motion = problem->Extract(x.data());
  const problems::SampledTrajectory reference = sample(x.data());
  problems::ControllerOptions control;
  control.kp = tr.kp;
  control.velocity_limit = vlim;
  control.settle = tr.settle;
  const problems::SampledTrajectory executed = problems::SimulatePController(reference, control);
  const auto& arm = problem->arm();
  const auto ref_hand = problems::PointPath(arm, point, reference.q);
  const auto exe_hand = problems::PointPath(arm, point, executed.q);
  const problems::Deviation path_dev = problems::PathDeviation(ref_hand, exe_hand);
  const problems::Deviation time_dev = problems::TimeDeviation(ref_hand, exe_hand);
  const problems::ControllerLag lag =
      problems::ComputeLag(reference, executed, ref_hand, exe_hand);
  // Margins against the model's own ranges (not the shrunk ones the OCP used).
  const models::ArmModel model_limits = dsl::LoadProblemModel(spec);
  const auto lower = model_limits.LowerLimits(), upper = model_limits.UpperLimits();
  const problems::LimitMargins ref_margin =
      problems::ComputeLimitMargins(reference, lower, upper, vlim);
  const problems::LimitMargins exe_margin =
      problems::ComputeLimitMargins(executed, lower, upper, vlim);
  const bool within_limits = ref_margin.min_joint() >= 0 && ref_margin.min_velocity() >= 0;
  const double goal_error = (ref_hand.back() - task.goal).norm();
  const double exe_goal_error = (exe_hand.back() - task.goal).norm();

  ResultTiming timing;
  timing.setup_s = setup_s;
  for (const auto& r : result.rounds) (void)r;
  timing.solver_s = report.timing.solver_s;
  timing.function_evaluations_s = report.timing.function_evaluations_s;
  timing.total_s = Seconds(t_begin, Clock::now());

  const std::vector<std::string> names = problem->term_names();
  nlohmann::json j = ResultJson(report, names, spec.Weights(), timing);
  std::string status = report.status;
  if (report.solved() && !result.success) status = "velocity_limits_not_met";
  if (report.solved() && result.success && !within_limits) status = "limits_violated";
  j["status"] = status;
  j["message"] = result.message;
  j["command"] = "transfer";
  j["file"] = opts.file;
  j["model"] = robot.name;
  j["scheme"] = core::SchemeName(spec.scheme);
  j["intervals"] = spec.intervals;
  j["regularization"] = spec.regularization;
  j["duration"] = result.duration;
  j["initial_duration"] = initial_duration;
  j["weights_file"] = spec.source->robot->weights_file;
  j["joint_names"] = joints;
  j["start_q"] = problem->start_q();
  j["goal_q"] = problem->goal_q();
  int total_iterations = 0;
  double total_solver_s = 0.0;
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& r : result.rounds) {
    total_iterations += r.iterations;
    total_solver_s += r.time_s;
    rounds.push_back({{"duration", r.duration}, {"status", r.status},
                      {"iterations", r.iterations}, {"objective", r.objective},
                      {"velocity_ratio", r.velocity_ratio}, {"time_s", r.time_s},
                      {"accepted", r.accepted}});
  }
  j["duration_rounds"] = rounds;
  j["iterations_total"] = total_iterations;
  j["timing"]["rounds_s"] = total_solver_s;
  nlohmann::json term_values = nlohmann::json::object();
  {
    const auto values = problem->NormalizedTermValues(x.data());
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
      term_values[names[i]] = values[i];
  }
  j["term_values"] = term_values;
  j["task"] = {{"start_hand", Vec(task.start)},
               {"goal_hand", Vec(task.goal)},
               {"mapped", task.mapped},
               {"scale", task.scale},
               {"offset", Vec(task.offset)},
               {"robot_reach_m", task.robot_reach},
               {"human_reach_m", task.human_reach},
               {"shoulder", Vec(task.shoulder)},
               {"goal_ik_error_mm", 1e3 * task.goal_ik_error}};
  if (task.human_duration) j["task"]["human_duration"] = *task.human_duration;
  j["controller"] = {{"rate_hz", tr.rate}, {"kp", tr.kp}, {"settle_s", tr.settle}};
  j["deviation"] = {
      {"path_max_mm", 1e3 * path_dev.max},   {"path_rms_mm", 1e3 * path_dev.rms},
      {"time_max_mm", 1e3 * time_dev.max},   {"time_rms_mm", 1e3 * time_dev.rms},
      {"planned_goal_error_mm", 1e3 * goal_error},
      {"executed_goal_error_mm", 1e3 * exe_goal_error}};
  j["lag"] = {{"delay_s", lag.delay_s}, {"t95_lag_s", lag.t95_lag_s}, {"one_over_kp_s", 1 / tr.kp}};
  auto margins = [&](const problems::LimitMargins& m) {
    nlohmann::json o = nlohmann::json::object();
    for (int i = 0; i < n; ++i)
      o[joints[i]] = {{"lower_deg", kDeg * m.lower[i]},
                      {"upper_deg", kDeg * m.upper[i]},
                      {"velocity_deg_s", kDeg * m.velocity[i]}};
    return nlohmann::json{{"joints", o},
                          {"min_joint_deg", kDeg * m.min_joint()},
                          {"min_velocity_deg_s", kDeg * m.min_velocity()}};
  };
  j["limit_margins"] = {{"reference", margins(ref_margin)}, {"executed", margins(exe_margin)}};
  j["within_limits"] = within_limits;
  j["hand_path"] = {{"line_deviation_relative", problems::RelativeLineDeviation(ref_hand)},
                    {"human_line_deviation_relative",
                     problems::RelativeLineDeviation(task.human_path_mapped)}};

  char ref_name[64];
  std::snprintf(ref_name, sizeof ref_name, "reference_%ghz.csv", tr.rate);
  try {
    // Together, result.json last (app/result_files.h).
    std::vector<std::pair<std::string, std::string>> files = {
        {"trajectory.csv", TrajectoryCsv(motion, joints)},
        {ref_name, SampledCsv(reference, ref_hand, joints)},
        {"execution.csv", SampledCsv(executed, exe_hand, joints)},
        {"transfer.svg",
         TransferFigureSvg(task, ref_hand, exe_hand, reference, vlim, joints,
                           fs::path(opts.file).filename().string() + " (" + status + ", T = " +
                               std::to_string(result.duration).substr(0, 5) + " s)")}};
    WriteResultSet(out, std::move(files), j);
  } catch (const std::exception& e) {
    std::cerr << "invoc transfer: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) {
    std::printf("status: %s — %s\n", status.c_str(), result.message.c_str());
    std::printf("duration: %.4g s (from %.4g s, %zu rounds, %d iterations in all)\n",
                result.duration, initial_duration, result.rounds.size(), total_iterations);
    std::printf("goal error: planned %.3g mm, executed %.3g mm after %.3g s settling\n",
                1e3 * goal_error, 1e3 * exe_goal_error, tr.settle);
    std::printf("planned vs executed hand path: max %.2f mm, rms %.2f mm (at equal times: max "
                "%.2f mm)\n",
                1e3 * path_dev.max, 1e3 * path_dev.rms, 1e3 * time_dev.max);
    std::printf("controller lag: %.4f s (least squares), %.4f s at 95 %% (1/kp = %.4f s)\n",
                lag.delay_s, lag.t95_lag_s, 1 / tr.kp);
    std::printf("limit margins (reference): joints %.3f deg, velocity %.3f deg/s\n",
                kDeg * ref_margin.min_joint(), kDeg * ref_margin.min_velocity());
    std::printf("time: total %.4f s (setup %.4f s, solves %.4f s)\n", timing.total_s, setup_s,
                total_solver_s);
    std::printf("wrote %s/{result.json, trajectory.csv, %s, execution.csv, transfer.svg}\n",
                out.string().c_str(), ref_name);
  }
  return report.solved() && result.success && within_limits ? kExitSuccess : kExitNotConverged;
}

}  // namespace

void RegisterTransferCommand(CommandRegistry& registry) {
  TransferOptions& opts = registry.Options<TransferOptions>();
  CLI::App* cmd = registry.Add(
      "transfer",
      "re-solve the forward problem with identified weights on a robot arm (iCub) for new start "
      "and goal positions",
      [&opts] { return RunTransfer(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML) with source: robot: or icub:")
      ->required();
  cmd->add_option("--out", opts.out,
                  "output folder (default: results/<FILE stem>)");
  AddSolveLimitOptions(cmd, &opts.limits, false);
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, trajectory.csv (nodes), reference_<rate>hz.csv, execution.csv and "
      "transfer.svg into --out. Exit status: 0 solved within the limits, 1 not (results still "
      "written), 2 bad input.");
}

}  // namespace invoc::app
