#include "report/transfer_result.h"

#include <cmath>
#include <cstdio>

#include "report/html_report.h"
#include "report/identify_html.h"
#include "report/result_files.h"
#include "report/svg_plot.h"

namespace invoc::report {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

nlohmann::json Vec(const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; }

nlohmann::json Margins(const problems::LimitMargins& m, const std::vector<std::string>& joints) {
  nlohmann::json o = nlohmann::json::object();
  for (std::size_t i = 0; i < joints.size(); ++i)
    o[joints[i]] = {{"lower_deg", kDeg * m.lower[i]},
                    {"upper_deg", kDeg * m.upper[i]},
                    {"velocity_deg_s", kDeg * m.velocity[i]}};
  return nlohmann::json{{"joints", o},
                        {"min_joint_deg", kDeg * m.min_joint()},
                        {"min_velocity_deg_s", kDeg * m.min_velocity()}};
}

}  // namespace

nlohmann::json HumanLineDeviationRelative(const problems::RobotTask& task) {
  if (task.human_path_mapped.size() < 3) return nullptr;
  return problems::RelativeLineDeviation(task.human_path_mapped);
}

nlohmann::json TransferResultJson(const pipeline::TransferInput& input,
                                  const pipeline::TransferResult& r, const std::string& file,
                                  double total_s) {
  const dsl::ProblemSpec& spec = input.spec;
  ResultTiming timing;
  timing.setup_s = r.timing.setup_s;
  timing.solver_s = r.timing.solver_s;
  timing.function_evaluations_s = r.timing.function_evaluations_s;
  timing.total_s = total_s;
  nlohmann::json j = ResultJson(r.search.report, r.term_names, r.weights, timing);
  j["status"] = r.status;
  j["message"] = r.message;
  j["command"] = "transfer";
  j["file"] = file;
  j["model"] = r.robot;
  j["scheme"] = core::SchemeName(spec.scheme);
  j["intervals"] = spec.intervals;
  j["regularization"] = spec.regularization;
  j["duration"] = r.search.duration;
  j["initial_duration"] = r.initial_duration;
  j["weights_file"] = spec.source->robot->weights_file;
  j["joint_names"] = r.joints;
  j["start_q"] = r.start_q;
  j["goal_q"] = r.goal_q;
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& round : r.search.rounds)
    rounds.push_back({{"duration", round.duration}, {"status", round.status},
                      {"iterations", round.iterations}, {"objective", round.objective},
                      {"velocity_ratio", round.velocity_ratio}, {"time_s", round.time_s},
                      {"accepted", round.accepted}});
  j["duration_rounds"] = rounds;  // one: the transfer solves once (issue 20)
  j["duration_mode"] = r.free_duration ? "free" : "fixed";
  if (r.free_duration) {
    j["duration_bounds"] = {r.duration_min, r.duration_max};
    j["time_weight"] = r.time_weight;
    j["duration_at_bound"] = r.duration_bound;
  }
  auto closeness = [](const pipeline::LimitCloseness& c) {
    nlohmann::json out = {{"kind", c.kind}, {"ratio", c.ratio}};
    if (!c.joint.empty()) {
      out["joint"] = c.joint;
      out["value"] = c.value;
      out["limit"] = c.limit;
    }
    return out;
  };
  j["binding_limit"] = closeness(r.binding);
  nlohmann::json tightest = nlohmann::json::array();
  for (const auto& c : r.closeness)
    if (!c.joint.empty()) tightest.push_back(closeness(c));
  j["limit_closeness"] = tightest;
  j["iterations_total"] = r.iterations_total;
  j["timing"]["rounds_s"] = r.timing.rounds_s;
  nlohmann::json term_values = nlohmann::json::object();
  for (std::size_t i = 0; i < r.term_names.size() && i < r.term_values.size(); ++i)
    term_values[r.term_names[i]] = r.term_values[i];
  j["term_values"] = term_values;
  const problems::RobotTask& task = r.task;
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
  const dsl::TransferSpec& tr = r.transfer;
  j["controller"] = {{"rate_hz", tr.rate}, {"kp", tr.kp}, {"settle_s", tr.settle}};
  j["deviation"] = {{"path_max_mm", 1e3 * r.path_deviation.max},
                    {"path_rms_mm", 1e3 * r.path_deviation.rms},
                    {"time_max_mm", 1e3 * r.time_deviation.max},
                    {"time_rms_mm", 1e3 * r.time_deviation.rms},
                    {"planned_goal_error_mm", 1e3 * r.planned_goal_error},
                    {"executed_goal_error_mm", 1e3 * r.executed_goal_error}};
  j["lag"] = {{"delay_s", r.lag.delay_s}, {"t95_lag_s", r.lag.t95_lag_s},
              {"one_over_kp_s", 1 / tr.kp}};
  j["limit_margins"] = {{"reference", Margins(r.reference_margins, r.joints)},
                        {"executed", Margins(r.executed_margins, r.joints)}};
  j["within_limits"] = r.within_limits;
  j["hand_path"] = {{"line_deviation_relative", problems::RelativeLineDeviation(r.reference_hand)},
                    {"human_line_deviation_relative", HumanLineDeviationRelative(task)},
                    {"human_path_samples", task.human_path_mapped.size()}};
  return j;
}

std::string TransferReferenceName(const pipeline::TransferResult& r) {
  char name[64];
  std::snprintf(name, sizeof name, "reference_%ghz.csv", r.transfer.rate);
  return name;
}

std::string SampledTrajectoryCsv(const problems::SampledTrajectory& s,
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

std::string TransferFigureSvg(const pipeline::TransferResult& r, const std::string& title) {
  struct Series {
    std::string name;
    std::vector<Eigen::Vector3d> path;
    bool dashed;
  };
  const problems::RobotTask& task = r.task;
  std::vector<Series> series;
  if (!task.human_path_mapped.empty()) {
    char name[96];
    std::snprintf(name, sizeof name, "human (scaled x%.3g)", task.scale);
    series.push_back({name, task.human_path_mapped, true});
  } else {
    series.push_back({"start-goal line", {task.start, task.goal}, true});
  }
  series.push_back({"robot planned", r.reference_hand, false});
  series.push_back({"robot executed", r.executed_hand, false});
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
  const problems::SampledTrajectory& reference = r.reference;
  LinePlot speed("joint speed / velocity limit (reference)", "t (s)", "|dq/dt| / limit");
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    std::vector<double> t, ratio;
    for (std::size_t k = 0; k < reference.t.size(); ++k) {
      t.push_back(reference.t[k]);
      ratio.push_back(std::abs(reference.qd[k][i]) / r.velocity_limits[i]);
    }
    speed.AddSeries(r.joints[i], t, ratio);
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

void WriteTransferResult(const std::filesystem::path& dir, const pipeline::TransferInput& input,
                         const pipeline::TransferResult& r, const std::string& file,
                         double total_s) {
  const nlohmann::json j = TransferResultJson(input, r, file, total_s);
  const std::string title = std::filesystem::path(file).filename().string() + " (" + r.status +
                            ", T = " + std::to_string(r.search.duration).substr(0, 5) + " s)";
  // Together, result.json last (report/result_files.h).
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", TrajectoryCsv(r.motion, r.joints)},
      {TransferReferenceName(r), SampledTrajectoryCsv(r.reference, r.reference_hand, r.joints)},
      {"execution.csv", SampledTrajectoryCsv(r.executed, r.executed_hand, r.joints)},
      {"transfer.svg", TransferFigureSvg(r, title)}};
  // report.html (report/html_report.h).
  const std::string name = ProblemTitle(input.spec.description, file);
  HtmlReport page(name, "transfer", std::filesystem::path(file).filename().string());
  page.Section("Transfer onto " + r.robot);
  page.Summary(j);
  for (const char* key : {"limit_margins", "deviation", "deviations", "lag", "controller"})
    if (j.contains(key) && j[key].is_object()) page.KeyValues(key, JsonRows(j[key]));
  page.Animation("the robot's planned motion", r.motion);
  page.Figure("the human's and the robot's paths and joint speeds against their limits "
              "(transfer.svg)",
              files.back().second);
  page.Figure("the robot's joints (planned)", JointFiguresSvg(r.motion, r.joints, {}, name));
  files.push_back({kReportHtmlName, page.Render()});
  WriteResultSet(dir, std::move(files), j);
}

}  // namespace invoc::report
