// invoc: inverse optimal control of human reaching motions. See docs/cli.md.
#include <exception>
#include <iostream>

#include "app/command.h"
#include "app/version.h"
#include "core/work_budget.h"

int main(int argc, char** argv) {
  CLI::App app{"invoc — inverse optimal control of human reaching motions", "invoc"};
  app.set_version_flag("--version", std::string("invoc ") + invoc::app::kVersion);
  app.require_subcommand(0, 1);
  // Global limits on the work a command may plan (core/work_budget.h, docs/cli.md): accepted
  // before or after the subcommand (fallthrough is inherited by the subcommands added below).
  app.fallthrough();
  app.add_option_function<std::string>(
         "--max-memory",
         [](const std::string& v) {
           try {
             invoc::core::SetMaxMemory(invoc::core::ParseMemorySize(v));
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--max-memory", e.what());
           }
         },
         "memory a workload may plan for, e.g. 8G, 512M (default 2G); sizes computed from "
         "the input are checked against it before anything is allocated")
      ->type_name("SIZE");
  app.add_option_function<double>(
         "--max-work",
         [](double v) {
           try {
             invoc::core::SetMaxWork(v);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--max-work", e.what());
           }
         },
         "elementary steps a workload may plan for (DTW cells, controller samples x joints; "
         "default 2e11, a few minutes)")
      ->type_name("STEPS");
  invoc::app::CommandRegistry registry(&app);
  invoc::app::RegisterAllCommands(registry);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; everything else is bad input.
    const int code = app.exit(e);
    return code == 0 ? invoc::app::kExitSuccess : invoc::app::kExitBadInput;
  }
  try {
    return registry.RunParsed();
  } catch (const std::exception& e) {
    std::cerr << "invoc: " << e.what() << '\n';
    return invoc::app::kExitBadInput;
  }
}
