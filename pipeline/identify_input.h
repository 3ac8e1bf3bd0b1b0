// What an identification starts from, read from an identify file: the validated spec, the model,
// the recording of `source: tracking:`, the resolved start and goal postures and the
// formulation::IdentifySpec — shared by `invoc identify`, `invoc sweep` and `invoc sparsity`, so that
// all three identify exactly the same problem from the same file.
//
// Duration, start and goal come from the recording where the file does not give them: the
// recording's time span; the first and last rows of its q_<joint> columns where they cover every
// active joint, else inverse kinematics of its first and last hand (and elbow) positions — of the
// smoothed recording (identify.smoothing), not of single noisy frames — the goal seeded at the
// start (docs/dsl.md, "Identify files").
#ifndef INVOC_PIPELINE_IDENTIFY_INPUT_H_
#define INVOC_PIPELINE_IDENTIFY_INPUT_H_

#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "formulation/recording_smoothing.h"
#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "models/arm_model.h"
#include "problems/motion_onset.h"
#include "problems/trajectory_csv.h"

namespace invoc::pipeline {

/// Start and goal postures and where they came from.
struct IdentifyEndpoints {
  std::vector<double> start_q, goal_q;
  std::string from;  ///< "task", "joint columns", "inverse kinematics"
  double ik_error_mm = 0.0;
};

struct IdentifyInput {
  dsl::ProblemSpec spec;
  models::ArmModel model;
  dsl::IdentifySpec identify;          ///< the file's identify block (defaults where absent)
  models::Recording recording;         ///< as read, trimmed to `window` (figures show it)
  /// What the recording is, for messages and result.json's recording.file: the source file,
  /// and for a TUM Kitchen reach its segment, "…/poses.csv segment 10-39" (LoadIdentifyInput;
  /// empty for a recording obtained elsewhere).
  std::string recording_name;
  /// identify.trim: the motion's window found from the hand speed (problems/motion_onset.h);
  /// `trimmed` false: the whole recording (window unset).
  bool trimmed = false;
  problems::MotionWindow window;
  models::Recording smoothed;          ///< after identify.smoothing: compared, gives start/goal
  formulation::SmoothingReport smoothing;   ///< degree used and fit residual (0: none)
  problems::Trajectory trajectory;     ///< as read (joint columns, elbow)
  IdentifyEndpoints endpoints;
  std::vector<double> initial_weights; ///< identify.initial_weights, normalised
  formulation::IdentifySpec problem;         ///< ready for formulation::IdentifyProblem
};

/// Loads an identify file. `method` overrides identify.method when not empty. Throws
/// dsl::InputError (FILE:LINE:COL) for the problem file and problems::DataError (FILE:LINE) for
/// the recording.
IdentifyInput LoadIdentifyInput(const std::string& file, const std::string& method = "");

/// The same from a parsed problem file (its `source:` may be absent) and a recording obtained
/// elsewhere — a cluster's representative in `invoc pipeline`. `trajectory` may be empty (then
/// start and goal come from inverse kinematics of the recording's first and last samples).
IdentifyInput MakeIdentifyInput(dsl::ProblemSpec problem, models::ArmModel model,
                                problems::Trajectory trajectory, models::Recording recording,
                                const std::string& method = "");

/// The recording of a file's `source: tracking:` block (csv, with or without a column map).
void LoadTrackingSource(const dsl::ProblemSpec& spec, problems::Trajectory* trajectory,
                        models::Recording* recording);

/// Start and goal postures from the recording (see the file comment).
IdentifyEndpoints ResolveIdentifyEndpoints(const models::ArmModel& model,
                                           const problems::Trajectory& trajectory,
                                           const models::Recording& recording);

/// Builds formulation::IdentifyProblem, placing a std::invalid_argument it throws at the file's source
/// (a message about the recording) or root, as a dsl::InputError.
std::unique_ptr<formulation::IdentifyProblem> MakeIdentifyProblem(const IdentifyInput& input);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_IDENTIFY_INPUT_H_
