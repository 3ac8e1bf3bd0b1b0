// One identification run on a loaded identify input, shared by `invoc identify` (the file's own
// recording) and `invoc pipeline` (each cluster's representative): pipeline::Identify with the
// terminal's progress lines (app/progress_printer.h) unless quiet, the four files
// (report/identify_result.h: result.json, trajectory.csv, paths.svg, single_terms.svg), and the
// summary lines.
#ifndef INVOC_APP_IDENTIFY_RUN_H_
#define INVOC_APP_IDENTIFY_RUN_H_

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/identify_input.h"
#include "pipeline/weight_uncertainty.h"

namespace invoc::app {

struct IdentifyRunOptions {
  std::string file;            ///< the file named in result.json and the figures' titles
  std::string recording_name;  ///< what the recording is (a file name), for messages and JSON
  std::filesystem::path out;   ///< the output folder (created)
  bool quiet = false;          ///< print nothing
  double resample_dt = 0.0;    ///< > 0: also trajectory_uniform.csv at this step (s)
  /// --bootstrap R: the parametric bootstrap after the identification.
  std::optional<pipeline::BootstrapOptions> bootstrap;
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

/// Runs the identification and writes the four files. Throws dsl::InputError for input the
/// problem rejects (FILE:LINE:COL) and std::runtime_error when a file cannot be written.
IdentifyRunSummary RunIdentification(const pipeline::IdentifyInput& input,
                                     const IdentifyRunOptions& options);

}  // namespace invoc::app

#endif  // INVOC_APP_IDENTIFY_RUN_H_
