// The files of `invoc sparsity` from a pipeline::SparsityResult: result.json (per case the
// forward and KKT reports: sizes, blocks, regions, the augmented system and its orderings),
// sparsity.csv (one row per case and problem) and spy_<problem>_N<intervals>_<scheme>.svg
// (Jacobian, Hessian and augmented system), written together, result.json last.
#ifndef INVOC_REPORT_SPARSITY_RESULT_H_
#define INVOC_REPORT_SPARSITY_RESULT_H_

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/sparsity.h"

namespace invoc::report {

/// One report as result.json holds it.
nlohmann::json SparsityReportJson(const solvers::SparsityReport& report);
/// result.json of `invoc sparsity` for problem file `file`.
nlohmann::json SparsityResultJson(const pipeline::SparsityResult& result, const std::string& file);
/// sparsity.csv: intervals, scheme, problem, sizes, and nnz(L), fill, flops per ordering.
std::string SparsityCsv(const pipeline::SparsityResult& result);
/// The spy plots, name → SVG, two per case (forward, kkt); titles start with `label`.
std::vector<std::pair<std::string, std::string>> SparsitySpyPlots(
    const pipeline::SparsityResult& result, const std::string& label);

/// solver_settings.csv: one row per case and solver setting (status, iterations, Ipopt's timing
/// split, MUMPS's factor size, whether the solution is the file setting's).
std::string SolverSettingsCsv(const pipeline::SparsityResult& result);
/// The recommended `solver:` block (the file's solver.ipopt with the recommendation over it).
std::string SparsityRecommendedYaml(const pipeline::SparsityResult& result);
/// growth.svg: per figure log₁₀ y against log₁₀ N with the fitted line; "" without fits.
std::string GrowthSvg(const pipeline::SparsityResult& result, const std::string& label);

/// Writes sparsity.csv, solver_settings.csv, growth.svg, report.html, the spy plots and result.json into `dir` (WriteResultSet). Throws
/// std::runtime_error when a file cannot be written.
void WriteSparsityResult(const std::filesystem::path& dir, const pipeline::SparsityResult& result,
                         const std::string& file);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SPARSITY_RESULT_H_
