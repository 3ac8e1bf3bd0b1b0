// The plausibility warnings of an identification (dsl/plausibility.h): the file's numbers and
// the recording against the model's scales, and the identified motion's RMSD against the
// recording's extent — what a unit mix-up shows as, so they come first in the warnings.
#ifndef INVOC_PIPELINE_IDENTIFY_WARNINGS_H_
#define INVOC_PIPELINE_IDENTIFY_WARNINGS_H_

#include <string>
#include <vector>

#include "pipeline/identify.h"
#include "pipeline/identify_input.h"

namespace invoc::pipeline {

/// The warnings of an identify input before it is solved: dsl::ProblemWarnings and
/// dsl::RecordingWarnings (a trajectory.csv is in the model's base frame, a column-mapped file
/// in a lab's).
std::vector<std::string> IdentifyPlausibilityWarnings(const IdentifyInput& input);

/// Puts IdentifyPlausibilityWarnings and the RMSD warning (dsl::RmsdWarning, the recording
/// named `recording_name`, else the source file, else "the recording") first in the result's
/// warnings.
void AddPlausibilityWarnings(const IdentifyInput& input, const std::string& recording_name,
                             IdentifyResult* result);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_IDENTIFY_WARNINGS_H_
