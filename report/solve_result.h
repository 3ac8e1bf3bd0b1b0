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

/// Writes result.json, trajectory.csv and hand.svg into `dir` (WriteResultSet). Throws
/// std::runtime_error when a file cannot be written.
void WriteSolveResult(const std::filesystem::path& dir, const pipeline::SolveResult& result,
                      const std::string& file);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SOLVE_RESULT_H_
