// invoc validate: check a problem or model file without solving it.
#include <string>

#include "app/command.h"

namespace invoc::app {

void RegisterValidateCommand(CommandRegistry& registry) {
  std::string& file = registry.Options<std::string>();
  CLI::App* cmd = registry.AddNotYetAvailable(
      "validate", "check a problem or model file against the schema without solving it");
  cmd->add_option("FILE", file, "problem or model file (YAML)")->required();
  cmd->footer(
      "Errors go to stderr as FILE:LINE:COL: message. Exit status: 0 valid, 2 invalid.");
}

}  // namespace invoc::app
