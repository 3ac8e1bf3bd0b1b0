// The files of `invoc synth` from a pipeline::SynthesizeResult (docs/sources.md): poses.csv and
// labels.csv in the TUM Kitchen layout (problems::TumKitchenFiles) and ground_truth.json (the
// motion types with their hidden weights, each segment's type, start, goal, duration, warp),
// written together, ground_truth.json last with the others' manifest.
#ifndef INVOC_REPORT_SYNTH_RESULT_H_
#define INVOC_REPORT_SYNTH_RESULT_H_

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "dsl/source_loader.h"
#include "pipeline/synthesize.h"

namespace invoc::report {

/// ground_truth.json of the set made from synth file `file` (its spec and its path as given).
nlohmann::json SynthGroundTruthJson(const dsl::SynthFileSpec& file,
                                    const pipeline::SynthesizeResult& result,
                                    const std::string& path);

/// Writes poses.csv, labels.csv and ground_truth.json into `dir` (WriteResultSet). Throws
/// std::runtime_error when a file cannot be written.
void WriteSynthResult(const std::filesystem::path& dir, const dsl::SynthFileSpec& file,
                      const pipeline::SynthesizeResult& result, const std::string& path);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SYNTH_RESULT_H_
