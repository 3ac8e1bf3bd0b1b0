// `invoc pipeline` with `identify_from: members`: pipeline::JointIdentify (one weight vector from
// all of a cluster's members, pipeline/joint_identify.h) and its four files
// (report::WriteJointIdentifyResult). Prints nothing.
#ifndef INVOC_APP_JOINT_IDENTIFY_RUN_H_
#define INVOC_APP_JOINT_IDENTIFY_RUN_H_

#include <string>
#include <vector>

#include "app/identify_run.h"

namespace invoc::app {

/// `inputs` from MakeIdentifyInput, one per member (method kkt), `names` their recordings'
/// names, `representative` the index of the member whose motion is written and drawn. Throws
/// dsl::InputError for input the problem rejects and std::runtime_error when a file cannot be
/// written.
IdentifyRunSummary RunJointIdentification(const std::vector<pipeline::IdentifyInput>& inputs,
                                          const std::vector<std::string>& names,
                                          int representative, const IdentifyRunOptions& options);

}  // namespace invoc::app

#endif  // INVOC_APP_JOINT_IDENTIFY_RUN_H_
