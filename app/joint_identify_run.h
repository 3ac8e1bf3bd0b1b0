// One weight vector from several recordings at once (formulation/joint_identify_problem.h): `invoc
// pipeline` with `identify_from: members` identifies each cluster from all its members jointly,
// one KKT lower-level block per member (each with its own duration, start and goal from its own
// smoothed recording), instead of from the medoid alone. Writes into a folder
//   result.json       the contract keys plus weights, rmsd_mm (RMS over the members), members[]
//                     (name, samples, rmsd_mm, start/goal, smoothing), the identifiability report
//                     of the joint problem, single-term RMSDs
//   trajectory.csv    the identified motion of the representative member
//   paths.svg         its recorded vs computed paths
//   single_terms.svg  single-term RMSDs (RMS over the members) next to the identified one
#ifndef INVOC_APP_JOINT_IDENTIFY_RUN_H_
#define INVOC_APP_JOINT_IDENTIFY_RUN_H_

#include <string>
#include <vector>

#include "app/identify_run.h"

namespace invoc::app {

/// `inputs` from pipeline::MakeIdentifyInput, one per member (method kkt), `names` their recordings'
/// names, `representative` the index of the member whose motion is written and drawn. Throws
/// dsl::InputError for input the problem rejects and std::runtime_error when a file cannot be
/// written.
IdentifyRunSummary RunJointIdentification(const std::vector<pipeline::IdentifyInput>& inputs,
                                          const std::vector<std::string>& names,
                                          int representative, const IdentifyRunOptions& options);

}  // namespace invoc::app

#endif  // INVOC_APP_JOINT_IDENTIFY_RUN_H_
