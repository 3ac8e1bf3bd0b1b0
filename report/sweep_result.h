// The summary files of `invoc sweep` from a pipeline::SweepResult: result.json (the distinct
// local solutions with their spread, the success rate, the time per run, and the contract keys
// for the best solution) and weights.svg (final against initial weights, one panel per weight).
// The journal, results.jsonl, is written run by run while the sweep runs
// (solvers::SweepJournalWriter, from SweepObserver::OnSweepRecord).
#ifndef INVOC_REPORT_SWEEP_RESULT_H_
#define INVOC_REPORT_SWEEP_RESULT_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/sweep.h"

namespace invoc::report {

/// What result.json records of the command besides the result: the file as named on the
/// command line, the starts' kind and seed, and the command's whole wall time.
struct SweepReportInfo {
  std::string file;
  std::string init;        ///< solvers::SweepInitName
  std::uint64_t seed = 1;
  double cluster_tolerance = 1e-3;
  double total_s = 0.0;    ///< timing.total_s
};

nlohmann::json SweepResultJson(const pipeline::IdentifyInput& input,
                               const pipeline::SweepResult& result, const SweepReportInfo& info);

/// weights.svg: final against initial weight, one panel per term; solved runs blue, the others
/// red; the diagonal (final = initial) dashed.
std::string SweepWeightsSvg(const std::vector<solvers::SweepRun>& runs,
                            const std::vector<std::string>& names, const std::string& title);

/// Writes weights.svg and result.json into `dir` together (WriteResultSet). Throws
/// std::runtime_error as WriteResultSet does.
void WriteSweepResult(const std::filesystem::path& dir, const pipeline::IdentifyInput& input,
                      const pipeline::SweepResult& result, const SweepReportInfo& info);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SWEEP_RESULT_H_
