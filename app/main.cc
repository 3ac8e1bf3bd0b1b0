// invoc: inverse optimal control of human reaching motions. See docs/cli.md.
#include <exception>
#include <iostream>

#include "app/command.h"
#include "app/version.h"

int main(int argc, char** argv) {
  CLI::App app{"invoc — inverse optimal control of human reaching motions", "invoc"};
  app.set_version_flag("--version", std::string("invoc ") + invoc::app::kVersion);
  app.require_subcommand(0, 1);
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
