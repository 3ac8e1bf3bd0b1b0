// The files of `invoc solve` from a pipeline::SolveResult (docs/cli.md, "Contracts"):
// result.json (the contract keys plus model, scheme, intervals, postures, term values and
// references), trajectory.csv and hand.svg, written together with result.json last.
#ifndef INVOC_REPORT_SOLVE_RESULT_H_
#define INVOC_REPORT_SOLVE_RESULT_H_

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/solve.h"

namespace invoc::report {

/// result.json of `invoc solve` for problem file `file`.
nlohmann::json SolveResultJson(const pipeline::SolveResult& result, const std::string& file);

/// report.html of a solve (report/html_report.h): summary, terms, postures, the arm's animation,
/// hand path and speed, joint angles, velocities and torques with `model`'s limits (none drawn
/// when null), weights. `result` is SolveResultJson's; titled ProblemTitle(description, file).
std::string SolveReportHtml(const pipeline::SolveResult& result, const nlohmann::json& json,
                            const std::string& file, const models::ArmModel* model = nullptr,
                            const std::string& description = "");

/// Writes result.json, trajectory.csv, hand.svg, convergence.svg and report.html into `dir`
/// (WriteResultSet), and with resample_dt > 0 trajectory_uniform.csv (TrajectoryFiles).
/// Throws std::runtime_error when a file cannot be written. Returns the names of the files
/// written, result.json first.
std::vector<std::string> WriteSolveResult(const std::filesystem::path& dir, const pipeline::SolveResult& result,
                      const std::string& file, const models::ArmModel* model = nullptr,
                      const std::string& description = "", double resample_dt = 0.0);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SOLVE_RESULT_H_
