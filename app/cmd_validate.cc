// invoc validate FILE: checks a problem file (schema, types, enumerations, cost terms and their
// options, Ipopt options, the model and its parameters, joint-angle counts, term options against
// the model, the postures inverse kinematics gives, a transfer file's robot task) or a model
// file; or a cluster, pipeline or synthetic-set file, by its keys; without building or solving
// anything. Prints "FILE: ok", or the error as
// FILE:LINE:COL: message on stderr with exit status 2.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/command.h"
#include "dsl/model_loader.h"
#include "dsl/pipeline_loader.h"
#include "dsl/problem_loader.h"
#include "dsl/problem_schema.h"
#include "dsl/robot_source_loader.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "dsl/plausibility.h"
#include "pipeline/identify_input.h"
#include "problems/trajectory_csv.h"

namespace invoc::app {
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

int RunValidate(const std::string& file) {
  try {
    // Read once: the problem and model loaders take the parsed file (the cluster, pipeline and
    // synthetic-set loaders read it again, as they read the files it names anyway).
    const YAML::Node root = dsl::LoadYamlFile(file);
    const std::string kind = FileKind(root);
    if (kind == "model") {
      const models::ArmModel model = dsl::ParseModelFile(file, root);
      std::cout << file << ": ok (model " << model.name << ", " << model.dof() << " joints, "
                << model.muscles.size() << " muscle pairs)\n";
      return kExitSuccess;
    }
    if (kind != "problem") {
      // Each loader checks its file whole, including the files it names.
      if (kind == "pipeline") dsl::LoadPipelineFile(file);
      if (kind == "synth") dsl::LoadSynthFile(file);
      if (kind == "cluster") dsl::LoadClusterFile(file);
      std::cout << file << ": ok (" << kind << " file)\n";
      return kExitSuccess;
    }
    const dsl::ProblemSpec spec = dsl::ParseProblemFile(file, root);
    // What each command resolves before it solves, resolved here the same way, so that what
    // validate accepts the command does not refuse: a transfer file's robot task (start within
    // the ranges, goal reachable), a forward problem's postures (inverse kinematics).
    std::vector<std::string> warnings;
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
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    std::cout << file << ": ok";
    if (!warnings.empty())
      std::cout << " (" << warnings.size() << (warnings.size() == 1 ? " warning" : " warnings")
                << ")";
    std::cout << "\n";
    return kExitSuccess;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const problems::DataError& e) {  // an identify file's recording
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void RegisterValidateCommand(CommandRegistry& registry) {
  std::string& file = registry.Options<std::string>();
  CLI::App* cmd = registry.Add("validate",
                               "check a problem or model file against the schema without solving",
                               [&file] { return RunValidate(file); });
  cmd->add_option("FILE", file, "problem, model, cluster, pipeline or synthetic-set file (YAML)")
      ->required();
  cmd->footer(
      "Errors go to stderr as FILE:LINE:COL: message. Exit status: 0 valid, 2 invalid.");
}

}  // namespace invoc::app
