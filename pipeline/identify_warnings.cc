#include "pipeline/identify_warnings.h"

#include "dsl/plausibility.h"

namespace invoc::pipeline {
namespace {

std::string RecordingName(const IdentifyInput& input, const std::string& name) {
  if (!name.empty()) return name;
  return input.spec.source ? input.spec.source->file : std::string("the recording");
}

}  // namespace

std::vector<std::string> IdentifyPlausibilityWarnings(const IdentifyInput& input) {
  std::vector<std::string> w = dsl::ProblemWarnings(input.spec, input.model);
  // trajectory.csv is in the model's base frame; a column-mapped file in a lab's.
  const bool model_frame = input.spec.source && !input.spec.source->columns &&
                           input.spec.source->format == "csv";
  const std::vector<std::string> rec = dsl::RecordingWarnings(
      input.recording, input.model, RecordingName(input, ""), model_frame);
  w.insert(w.end(), rec.begin(), rec.end());
  return w;
}

void AddPlausibilityWarnings(const IdentifyInput& input, const std::string& recording_name,
                             IdentifyResult* result) {
  std::vector<std::string> plausibility = IdentifyPlausibilityWarnings(input);
  const std::string rmsd =
      dsl::RmsdWarning(result->rmsd_mm, input.recording, RecordingName(input, recording_name));
  if (!rmsd.empty()) plausibility.push_back(rmsd);
  result->warnings.insert(result->warnings.begin(), plausibility.begin(), plausibility.end());
}

}  // namespace invoc::pipeline
