#include "pipeline/validate.h"

#include <algorithm>

#include "dsl/model_loader.h"
#include "dsl/pipeline_loader.h"
#include "dsl/plausibility.h"
#include "dsl/problem_loader.h"
#include "dsl/problem_schema.h"
#include "dsl/robot_source_loader.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "pipeline/identify_input.h"
#include "problems/trajectory_csv.h"

namespace invoc::pipeline {
namespace {

/// The top-level keys of the other kinds (dsl/source_loader.cc ParseClusterFile and
/// LoadSynthFile, dsl/pipeline_loader.cc, dsl/model_loader.cc).
std::vector<std::string> OtherKindsKeys() {
  std::vector<std::string> keys = {"title",   "description", "source",       "cluster",
                                   "model",   "problem",     "ground_truth", "identify_from",
                                   "seed",    "intervals",   "regularization", "tracker",
                                   "subjects", "motions",    "solver"};
  const std::vector<std::string>& model = dsl::ModelFileKeys();
  keys.insert(keys.end(), model.begin(), model.end());
  return keys;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// The kind of a YAML file by its top-level keys. A problem file whenever a key only problem
/// files have is present (task, costs, discretization, identify, ...), or a key no kind knows
/// that is close to one ("cost" for "costs"), so that a problem file's typo gets the problem
/// schema's "did you mean"; else "pipeline" (`problem`), "synth" (`subjects` or `motions`),
/// "cluster" (`source`), "model" (`joints`); else "problem", whose loader says what is missing.
std::string FileKind(const YAML::Node& root) {
  if (!root.IsMap()) return "problem";
  const std::vector<std::string> others = OtherKindsKeys();
  std::vector<std::string> problem_only;  // model, source, solver, ... are shared
  for (const std::string& k : dsl::SectionKeys(""))
    if (!Contains(others, k)) problem_only.push_back(k);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (Contains(problem_only, key) ||
        (!Contains(others, key) && !dsl::ClosestMatch(key, problem_only).empty()))
      return "problem";
  }
  if (root["problem"]) return "pipeline";
  if (root["subjects"] || root["motions"]) return "synth";
  if (root["source"]) return "cluster";
  if (root["joints"]) return "model";
  return "problem";
}

}  // namespace

ValidateResult Validate(const std::string& file) {
  ValidateResult v;
  const YAML::Node root = dsl::LoadYamlFile(file);
  const std::string kind = FileKind(root);
  v.kind = kind;
  if (kind == "model") {
    const models::ArmModel model = dsl::ParseModelFile(file, root);
    v.model_name = model.name;
    v.model_joints = model.dof();
    v.model_muscle_pairs = static_cast<int>(model.muscles.size());
    return v;
  }
  if (kind != "problem") {
    // Each loader checks its file whole, including the files it names.
    if (kind == "pipeline") dsl::LoadPipelineFile(file);
    if (kind == "synth") dsl::LoadSynthFile(file);
    if (kind == "cluster") dsl::LoadClusterFile(file);
    return v;
  }
  const dsl::ProblemSpec spec = dsl::ParseProblemFile(file, root);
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
