// One identification run on a loaded identify input, shared by `invoc identify` (the file's own
// recording) and `invoc pipeline` (each cluster's representative): solves the inverse problem
// with the input's method (kkt, nested, nested-gradient), computes the RMSD, the identifiability
// report and each single term's optimum, and writes into a folder
//   result.json       the contract keys plus weights, rmsd_mm, single-term RMSDs, ...
//   trajectory.csv    the identified motion
//   paths.svg         recorded vs computed paths (Fig. 6)
//   single_terms.svg  single-term RMSDs next to the identified one (Fig. 7)
#ifndef INVOC_APP_IDENTIFY_RUN_H_
#define INVOC_APP_IDENTIFY_RUN_H_

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/identify_input.h"
#include "formulation/identifiability.h"

namespace invoc::app {

struct IdentifyRunOptions {
  std::string file;            ///< the file named in result.json and the figures' titles
  std::string recording_name;  ///< what the recording is (a file name), for messages and JSON
  std::filesystem::path out;   ///< the output folder (created)
  bool quiet = false;          ///< print nothing
  /// Start of the command, for timing.total_s (loading included).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// What a run found (the full result.json in `result`).
struct IdentifyRunSummary {
  std::string status;
  bool converged = false;
  std::vector<std::string> terms;
  std::vector<double> weights;
  double rmsd_mm = 0.0;
  int iterations = 0;
  double total_s = 0.0;
  nlohmann::json result;
};

/// term → value (null where not finite), for result.json.
nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v);
/// The identifiability report as result.json writes it.
nlohmann::json IdentifiabilityJson(const formulation::IdentifiabilityReport& report);
/// formulation::AnalyzeIdentifiability at the solution, never throwing: a failed analysis gives an
/// empty report with the reason as a warning and *ok = false, so that the results already
/// computed are still written (result.json then says identifiability.status "failed").
formulation::IdentifiabilityReport IdentifiabilityOrWarning(core::BlockNlp& llp, const std::vector<double>& x,
                                                      const std::vector<double>& weights,
                                                      const std::vector<std::string>& terms,
                                                      bool* ok);

/// Runs the identification and writes the four files. Throws dsl::InputError for input the
/// problem rejects (FILE:LINE:COL) and std::runtime_error when a file cannot be written.
IdentifyRunSummary RunIdentification(const pipeline::IdentifyInput& input, const IdentifyRunOptions& options);

}  // namespace invoc::app

#endif  // INVOC_APP_IDENTIFY_RUN_H_
