#include "report/solve_result.h"

#include <utility>
#include <vector>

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
  result["duration"] = r.duration;
  result["regularization"] = r.regularization;
  result["joint_names"] = r.joint_names;
  result["start_q"] = r.start_q;
  result["goal_q"] = r.goal_q;
  nlohmann::json term_values = nlohmann::json::object(), references = nlohmann::json::object();
  for (std::size_t i = 0; i < r.terms.size() && i < r.term_values.size(); ++i)
    term_values[r.terms[i]] = r.term_values[i];
  for (std::size_t i = 0; i < r.terms.size() && i < r.references.size(); ++i)
    references[r.terms[i]] = r.references[i];
  result["term_values"] = term_values;
  result["references"] = references;
  return result;
}

void WriteSolveResult(const std::filesystem::path& dir, const pipeline::SolveResult& r,
                      const std::string& file) {
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", TrajectoryCsv(r.motion, r.joint_names)},
      {"hand.svg", HandFigureSvg({{"computed", r.motion}},
                                 std::filesystem::path(file).filename().string() + " (" +
                                     r.status + ")")}};
  WriteResultSet(dir, std::move(files), SolveResultJson(r, file));
}

}  // namespace invoc::report
