// invoc validate FILE: checks a problem file (schema, types, enumerations, cost terms and their
// options, the model and its parameters, joint-angle counts, term options against the model) or
// a model file, without building or solving anything. Prints "FILE: ok", or the error as
// FILE:LINE:COL: message on stderr with exit status 2.
#include <iostream>
#include <string>

#include "app/command.h"
#include "dsl/model_catalog.h"
#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"

namespace invoc::app {
namespace {

int RunValidate(const std::string& file) {
  try {
    if (dsl::IsModelFile(file)) {
      const models::ArmModel model = dsl::LoadModelFile(file);
      std::cout << file << ": ok (model " << model.name << ", " << model.dof() << " joints, "
                << model.muscles.size() << " muscle pairs)\n";
      return kExitSuccess;
    }
    const dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
    models::ArmModel model = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, model);
    // A forward problem (task and duration given) must also make a ReachingSpec.
    if (spec.start && spec.duration) dsl::MakeReachingSpec(spec, std::move(model));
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
  cmd->add_option("FILE", file, "problem or model file (YAML)")->required();
  cmd->footer(
      "Errors go to stderr as FILE:LINE:COL: message. Exit status: 0 valid, 2 invalid.");
}

}  // namespace invoc::app
