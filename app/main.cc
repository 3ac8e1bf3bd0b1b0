// invoc: inverse optimal control of human reaching motions. See docs/cli.md.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/version.h"
#include "core/work_budget.h"
#include "dsl/yaml_error.h"

namespace {

/// The first word of argv that is neither an option nor the value of a global option: what the
/// user meant as the command ("" when there is none).
std::string CommandWord(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (a[0] == '-') {
      // --max-memory SIZE and --max-work STEPS take the next word (not with --opt=value).
      if ((!std::strcmp(a, "--max-memory") || !std::strcmp(a, "--max-work")) && i + 1 < argc) ++i;
      continue;
    }
    return a;
  }
  return "";
}

/// "unknown command 'slove'; did you mean 'solve'?" when no subcommand was recognised and the
/// command word is not one; "" otherwise (CLI11's own message then stands).
std::string UnknownCommandMessage(const CLI::App& app, int argc, char** argv) {
  if (!app.get_subcommands().empty()) return "";
  const std::string word = CommandWord(argc, argv);
  if (word.empty()) return "";
  std::vector<std::string> names;
  for (const CLI::App* c : app.get_subcommands({})) names.push_back(c->get_name());
  for (const std::string& n : names)
    if (n == word) return "";
  std::string message = "invoc: unknown command '" + word + "'";
  const std::string close = invoc::dsl::ClosestMatch(word, names);
  if (!close.empty()) return message + "; did you mean '" + close + "'?";
  message += " (commands:";
  for (const std::string& n : names) message += " " + n;
  return message + ")";
}

}  // namespace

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
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      const std::string unknown = UnknownCommandMessage(app, argc, argv);
      if (!unknown.empty()) {
        std::cerr << unknown << "\nRun with --help for more information.\n";
        return invoc::app::kExitBadInput;
      }
    }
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
