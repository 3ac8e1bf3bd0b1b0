// invoc validate FILE: checks a problem file (schema, types, enumerations, cost terms and their
// options, Ipopt options, the model and its parameters, joint-angle counts, term options against
// the model, the postures inverse kinematics gives, a transfer file's robot task) or a model
// file; or a cluster, pipeline or synthetic-set file, by its keys; without building or solving
// anything. Prints "FILE: ok", or the error as
// FILE:LINE:COL: message on stderr with exit status 2.
#include <iostream>
#include <string>
#include <vector>

#include "app/command.h"
#include "dsl/input_error.h"
#include "pipeline/validate.h"
#include "problems/csv_reader.h"

namespace invoc::app {
namespace {

int RunValidate(const std::string& file) {
  try {
    const pipeline::ValidateResult v = pipeline::Validate(file);
    if (v.kind == "model") {
      std::cout << file << ": ok (model " << v.model_name << ", " << v.model_joints
                << " joints, " << v.model_muscle_pairs << " muscle pairs)\n";
      return kExitSuccess;
    }
    if (v.kind != "problem") {
      std::cout << file << ": ok (" << v.kind << " file)\n";
      return kExitSuccess;
    }
    const std::vector<std::string>& warnings = v.warnings;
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
