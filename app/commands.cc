#include <iostream>

#include "app/command.h"

namespace invoc::app {

CLI::App* CommandRegistry::Add(const std::string& name, const std::string& description,
                               RunFunction run) {
  CLI::App* command = app_->add_subcommand(name, description);
  entries_.push_back({command, std::move(run)});
  return command;
}

int CommandRegistry::RunParsed() const {
  for (const Entry& e : entries_)
    if (e.command->parsed()) return e.run();
  std::cerr << app_->help();
  return kExitBadInput;
}

void RegisterAllCommands(CommandRegistry& registry) {
  RegisterSolveCommand(registry);
  RegisterIdentifyCommand(registry);
  RegisterTransferCommand(registry);
  RegisterClusterCommand(registry);
  RegisterSweepCommand(registry);
  RegisterSparsityCommand(registry);
  RegisterValidateCommand(registry);
  RegisterListCommand(registry);
  RegisterModelCommand(registry);
  RegisterCheckCommand(registry);
  RegisterDtwCommand(registry);
  RegisterSynthCommand(registry);
  RegisterPipelineCommand(registry);
}

}  // namespace invoc::app
