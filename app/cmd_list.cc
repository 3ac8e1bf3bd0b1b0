// invoc list: the registries (cost terms, models, problem sources, identification methods).
#include <string>

#include "app/command.h"

namespace invoc::app {

void RegisterListCommand(CommandRegistry& registry) {
  std::string& what = registry.Options<std::string>();
  what = "all";
  CLI::App* cmd = registry.AddNotYetAvailable(
      "list", "print the registered cost terms, models, problem sources and methods with their "
              "option tables");
  cmd->add_option("WHAT", what, "costs | models | sources | methods | all (default: all)")
      ->check(CLI::IsMember({"costs", "models", "sources", "methods", "all"}));
  cmd->footer("Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
