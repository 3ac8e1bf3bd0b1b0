#include "pipeline/validate.h"

#include "dsl/file_kind.h"
#include "dsl/plausibility.h"
#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "pipeline/identify_input.h"
#include "problems/trajectory_csv.h"

namespace invoc::pipeline {

ValidateResult Validate(const std::string& file) {
  ValidateResult v;
  const dsl::FileOfAnyKind f = dsl::LoadFileOfAnyKind(file);
  v.kind = f.kind;
  if (f.model) {
    v.model_name = f.model->name;
    v.model_joints = f.model->dof();
    v.model_muscle_pairs = static_cast<int>(f.model->muscles.size());
  }
  if (!f.problem) return v;
  const dsl::ProblemSpec& spec = *f.problem;
  // What each command resolves before it solves, resolved here the same way, so that what
  // validate accepts the command does not refuse: a transfer file's robot task (start within
  // the ranges, goal reachable), a forward problem's postures (inverse kinematics).
  std::vector<std::string>& warnings = v.warnings;
  if (spec.source && spec.source->robot) {
    dsl::ResolveTransferTask(spec);
  } else {
    models::ArmModel model = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, model);
    // The numbers against the model's scales (dsl/plausibility.h), as solve and identify
    // report them in their results.
    warnings = dsl::ProblemWarnings(spec, model);
    if (spec.source) {
      problems::Trajectory trajectory;
      models::Recording recording;
      pipeline::LoadTrackingSource(spec, &trajectory, &recording);
      const bool model_frame = !spec.source->columns && spec.source->format == "csv";
      for (const std::string& w :
           dsl::RecordingWarnings(recording, model, spec.source->file, model_frame))
        warnings.push_back(w);
    }
    if (spec.start && spec.duration) dsl::MakeReachingSpec(spec, std::move(model));
  }
  return v;
}

}  // namespace invoc::pipeline
