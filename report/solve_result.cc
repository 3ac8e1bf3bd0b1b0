#include "report/solve_result.h"

#include <utility>
#include <vector>

#include "report/html_report.h"
#include "report/result_files.h"

namespace invoc::report {

nlohmann::json SolveResultJson(const pipeline::SolveResult& r, const std::string& file) {
  ResultTiming timing;
  timing.total_s = r.timing.total_s;
  timing.setup_s = r.timing.setup_s;
  timing.solver_s = r.timing.solver_s;
  timing.function_evaluations_s = r.timing.function_evaluations_s;
  nlohmann::json result = ResultJson(r.report, r.terms, r.weights, timing);
  result["command"] = "solve";
  result["file"] = file;
  result["model"] = r.model;
  result["scheme"] = core::SchemeName(r.scheme);
  result["intervals"] = r.intervals;
  result["duration"] = r.duration;  // the motion's; with a free final time the solution's T
  result["duration_free"] = r.duration_free;
  result["initial_duration"] = r.initial_duration;
  result["regularization"] = r.regularization;
  result["joint_names"] = r.joint_names;
  result["start_q"] = r.start_q;
  result["goal_q"] = r.goal_q;
  result["warnings"] = r.warnings;  // plausibility of the file's numbers (dsl/plausibility.h)
  // After an infeasible fixed-duration solve: the minimum-time solve's answer (else null).
  result["shortest_duration"] = nullptr;
  if (r.shortest_duration) {
    const pipeline::ShortestDuration& d = *r.shortest_duration;
    result["shortest_duration"] = {{"found", d.found},
                                   {"seconds", d.found ? nlohmann::json(d.seconds) : nullptr},
                                   {"binding", d.binding},
                                   {"status", d.status},
                                   {"iterations", d.iterations},
                                   {"searched_s", {d.searched_min, d.searched_max}}};
  }
  nlohmann::json term_values = nlohmann::json::object(), references = nlohmann::json::object();
  for (std::size_t i = 0; i < r.terms.size() && i < r.term_values.size(); ++i)
    term_values[r.terms[i]] = r.term_values[i];
  for (std::size_t i = 0; i < r.terms.size() && i < r.references.size(); ++i)
    references[r.terms[i]] = r.references[i];
  result["term_values"] = term_values;
  result["references"] = references;
  return result;
}

std::string SolveReportHtml(const pipeline::SolveResult& r, const nlohmann::json& result,
                            const std::string& file, const models::ArmModel* model,
                            const std::string& description) {
  const std::string title = ProblemTitle(description, file);
  HtmlReport page(title, "solve", std::filesystem::path(file).filename().string());
  page.Section("Result");
  page.Summary(result);
  std::vector<std::vector<std::string>> terms;
  for (std::size_t i = 0; i < r.terms.size(); ++i)
    terms.push_back({r.terms[i], i < r.weights.size() ? Cell(r.weights[i]) : "–",
                     i < r.term_values.size() ? Cell(r.term_values[i]) : "–",
                     i < r.references.size() ? Cell(r.references[i]) : "–"});
  page.Table("cost terms", {"term", "weight", "normalised value", "reference"}, terms);
  std::vector<std::vector<std::string>> postures;
  for (std::size_t j = 0; j < r.joint_names.size(); ++j)
    postures.push_back({r.joint_names[j], j < r.start_q.size() ? Cell(r.start_q[j]) : "–",
                        j < r.goal_q.size() ? Cell(r.goal_q[j]) : "–"});
  page.Table("postures (rad)", {"joint", "start", "goal"}, postures);
  page.Section("Motion");
  page.Animation("the arm", r.motion);
  page.Figure("hand path and speed", HandFigureSvg({{"computed", r.motion}}, title));
  page.Figure("joints", JointFiguresSvg(r.motion, r.joint_names,
                                        model ? ModelJointLimits(*model) : JointLimits{}, title));
  page.Figure("weights", WeightsSvg(r.terms, r.weights, title));
  const std::string convergence = ConvergenceSvg(r.report.history, title + ": Ipopt's iterations");
  if (!convergence.empty()) page.Figure("Ipopt's convergence (convergence.svg)", convergence);
  return page.Render();
}

std::vector<std::string> WriteSolveResult(const std::filesystem::path& dir, const pipeline::SolveResult& r,
                      const std::string& file, const models::ArmModel* model,
                      const std::string& description, double resample_dt) {
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  const std::string title = ProblemTitle(description, file);
  nlohmann::json result = SolveResultJson(r, file);
  std::vector<std::pair<std::string, std::string>> files =
      TrajectoryFiles(r.motion, r.joint_names, resample_dt);
  files.emplace_back("hand.svg",
                     HandFigureSvg({{"computed", r.motion}}, title + " (" + r.status + ")"));
  files.emplace_back(kReportHtmlName, SolveReportHtml(r, result, file, model, description));
  if (std::string svg = ConvergenceSvg(r.report.history, title + ": Ipopt's iterations");
      !svg.empty())
    files.push_back({"convergence.svg", std::move(svg)});
  std::vector<std::string> names = {"result.json"};
  for (const auto& f : files) names.push_back(f.first);
  WriteResultSet(dir, std::move(files), result);
  return names;
}

}  // namespace invoc::report
