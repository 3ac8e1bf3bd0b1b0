#include "report/sweep_result.h"

#include <algorithm>
#include <cmath>

#include "report/html_report.h"
#include "report/identify_html.h"
#include "report/result_files.h"
#include "report/svg_plot.h"

namespace invoc::report {
namespace {

nlohmann::json Stats(const pipeline::TimeStats& s) {
  if (s.count == 0) return nullptr;
  return {{"mean", s.mean}, {"median", s.median}, {"min", s.min}, {"max", s.max}};
}

nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) j[names[i]] = v[i];
  return j;
}

}  // namespace

nlohmann::json SweepResultJson(const pipeline::IdentifyInput& input,
                               const pipeline::SweepResult& r, const SweepReportInfo& info) {
  const std::vector<std::string>& names = r.terms;
  nlohmann::json result;
  result["status"] = r.status;
  result["message"] = r.message;
  if (!r.solutions.empty()) {
    result["objective"] = r.solutions.front().objective;
    result["weights"] = TermMap(names, r.solutions.front().weights);
    result["rmsd_mm"] = r.solutions.front().rmsd_mm;
  } else {
    result["objective"] = nullptr;
    result["weights"] = nlohmann::json::object();
  }
  result["iterations"] = r.iterations;
  result["timing"] = {{"total_s", info.total_s},
                      {"setup_s", r.timing.setup_s},
                      {"solver_s", r.timing.solver_s},
                      {"wall_s", r.timing.wall_s},
                      {"per_run_s", Stats(r.timing.per_run)},
                      {"per_solved_run_s", Stats(r.timing.per_solved_run)}};
  nlohmann::json nlp;  // null when unknown
  if (r.has_nlp)
    nlp = {{"variables", r.nlp.variables},
           {"constraints", r.nlp.constraints},
           {"jacobian_nnz", r.nlp.jacobian_nnz},
           {"hessian_nnz", r.nlp.hessian_nnz}};
  result["nlp"] = nlp;
  result["command"] = "sweep";
  result["file"] = info.file;
  result["method"] = input.identify.method;
  result["distance"] = input.identify.distance;
  result["terms"] = names;
  result["init"] = info.init;
  result["seed"] = info.seed;
  result["runs"] = r.total;
  result["runs_done"] = r.done;
  result["complete"] = r.complete();
  result["resumed"] = r.resumed;
  result["succeeded"] = r.succeeded;
  result["failed"] = r.failed();
  result["crashed"] = r.crashed;
  result["interrupted"] = r.interrupted();
  result["success_rate"] = r.done > 0 ? static_cast<double>(r.succeeded) / r.done : 0.0;
  result["parallel"] = {{"mode", r.mode}, {"workers", r.workers}};
  result["cluster_tolerance"] = info.cluster_tolerance;
  nlohmann::json jsol = nlohmann::json::array();
  for (const auto& s : r.solutions)
    jsol.push_back({{"weights", TermMap(names, s.weights)},
                    {"spread", TermMap(names, s.spread)},
                    {"objective", s.objective},
                    {"rmsd_mm", s.rmsd_mm},
                    {"count", s.runs.size()},
                    {"runs", s.runs}});
  result["solutions"] = jsol;
  return result;
}

std::string SweepWeightsSvg(const std::vector<solvers::SweepRun>& runs,
                            const std::vector<std::string>& names, const std::string& title) {
  // The runs coloured by their upper-level objective D relative to the best successful run's
  // D*: a start that ends at another local solution shows as its own colour on every panel.
  double best = INFINITY;
  for (const solvers::SweepRun& r : runs)
    if (r.success && std::isfinite(r.objective)) best = std::min(best, r.objective);
  struct Group {
    const char* label;
    const char* color;
  };
  const Group groups[] = {{"D within 0.1 % of the best", "#1f77b4"},
                          {"D within 10 % of the best", "#ff7f0e"},
                          {"D more than 10 % above the best", "#9467bd"},
                          {"failed", "#d62728"}};
  auto group_of = [&](const solvers::SweepRun& r) {
    if (!r.success || !std::isfinite(r.objective)) return 3;
    // Relative to |D*| with a floor (D* can be ~0 on noise-free data: 1e-9 mm²).
    const double excess = (r.objective - best) / std::max(std::abs(best), 1e-9);
    return excess <= 1e-3 ? 0 : excess <= 0.1 ? 1 : 2;
  };
  int counts[4] = {0, 0, 0, 0};
  for (const solvers::SweepRun& r : runs)
    if (!r.final_weights.empty()) ++counts[group_of(r)];
  SvgFigure fig(std::min<int>(3, std::max<std::size_t>(1, names.size())), 360, 340);
  fig.set_title(title);
  for (std::size_t j = 0; j < names.size(); ++j) {
    LinePlot plot(names[j], "initial weight", "final weight");
    PlotSeries diag{"final = initial", {0.0, 1.0}, {0.0, 1.0}, "#999999", true, false};
    plot.AddSeries(diag);
    for (int g = 0; g < 4; ++g) {
      if (counts[g] == 0) continue;
      PlotSeries p;
      p.name = std::string(groups[g].label) + " (" + std::to_string(counts[g]) + ")";
      p.color = groups[g].color;
      p.line = false;
      for (const solvers::SweepRun& r : runs) {
        if (r.final_weights.size() <= j || r.initial_weights.size() <= j || group_of(r) != g)
          continue;
        p.x.push_back(r.initial_weights[j]);
        p.y.push_back(r.final_weights[j]);
      }
      plot.AddSeries(std::move(p));
    }
    fig.Add(plot);
  }
  return fig.Render();
}

void WriteSweepResult(const std::filesystem::path& dir, const pipeline::IdentifyInput& input,
                      const pipeline::SweepResult& r, const SweepReportInfo& info) {
  const nlohmann::json result = SweepResultJson(input, r, info);
  const std::string label = std::filesystem::path(info.file).filename().string();
  std::vector<std::pair<std::string, std::string>> files = {
      {"weights.svg", SweepWeightsSvg(r.runs, r.terms,
                                      label + ": final against initial weights (" +
                                          std::to_string(r.succeeded) + "/" +
                                          std::to_string(r.done) + " solved; red: not solved)")}};
  // report.html (report/html_report.h): the summary, the distinct solutions, the figure.
  const std::string title = ProblemTitle(input.spec.description, info.file);
  HtmlReport page(title, "sweep", label);
  page.Section("Sweep");
  page.Summary(result);
  std::vector<std::pair<std::string, std::string>> counts;
  for (const char* key : {"runs", "runs_done", "succeeded", "failed", "crashed", "success_rate",
                          "init", "seed", "method", "complete"})
    if (result.contains(key)) counts.push_back({key, result[key].is_number_float()
                                                         ? Cell(result[key].get<double>())
                                                         : result[key].dump()});
  page.KeyValues("runs", counts);
  AddJsonArrayTable(&page, "distinct local solutions, best first", result.value("solutions",
                                                                     nlohmann::json()));
  page.Figure("final against initial weights of every start (weights.svg)", files[0].second);
  page.Figure("the best solution's weights", WeightsSvg(r.terms,
              r.solutions.empty() ? std::vector<double>{} : r.solutions.front().weights, title));
  files.push_back({kReportHtmlName, page.Render()});
  WriteResultSet(dir, std::move(files), result);
}

}  // namespace invoc::report
