// invoc validate FILE: checks a problem file (schema, types, enumerations, cost terms and their
// options, Ipopt options, the model and its parameters, joint-angle counts, term options against
// the model, the postures inverse kinematics gives, a transfer file's robot task) or a model
// file; or a cluster, pipeline or synthetic-set file, by its keys; without building or solving
// anything. Prints "FILE: ok", or the error as
// FILE:LINE:COL: message on stderr with exit status 2.
#include <iostream>
#include <string>

#include "app/command.h"
#include "dsl/model_catalog.h"
#include "dsl/model_loader.h"
#include "dsl/pipeline_loader.h"
#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"

namespace invoc::app {
namespace {

/// The kind of a YAML file by its top-level keys: "pipeline" (`problem`), "synth" (`subjects`
/// or `motions`), "cluster" (`source` without `costs`), else "problem" (or a model file).
std::string FileKind(const std::string& file) {
  YAML::Node root;
  try {
    root = dsl::LoadYamlFile(file);
  } catch (const dsl::InputError&) {
    return "problem";  // the problem loader reports why
  }
  if (!root.IsMap()) return "problem";
  if (root["problem"]) return "pipeline";
  if (root["subjects"] || root["motions"]) return "synth";
  if (root["source"] && !root["costs"]) return "cluster";
  return "problem";
}

int RunValidate(const std::string& file) {
  try {
    const std::string kind = FileKind(file);
    if (kind != "problem") {
      // Each loader checks its file whole, including the files it names.
      if (kind == "pipeline") dsl::LoadPipelineFile(file);
      if (kind == "synth") dsl::LoadSynthFile(file);
      if (kind == "cluster") dsl::LoadClusterFile(file);
      std::cout << file << ": ok (" << kind << " file)\n";
      return kExitSuccess;
    }
    if (dsl::IsModelFile(file)) {
      const models::ArmModel model = dsl::LoadModelFile(file);
      std::cout << file << ": ok (model " << model.name << ", " << model.dof() << " joints, "
                << model.muscles.size() << " muscle pairs)\n";
      return kExitSuccess;
    }
    const dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
    // What each command resolves before it solves, resolved here the same way, so that what
    // validate accepts the command does not refuse: a transfer file's robot task (start within
    // the ranges, goal reachable), a forward problem's postures (inverse kinematics).
    if (spec.source && spec.source->robot) {
      dsl::ResolveTransferTask(spec);
    } else {
      models::ArmModel model = dsl::LoadProblemModel(spec);
      dsl::CheckAgainstModel(spec, model);
      if (spec.start && spec.duration) dsl::MakeReachingSpec(spec, std::move(model));
    }
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << file << ": ok\n";
  return kExitSuccess;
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
