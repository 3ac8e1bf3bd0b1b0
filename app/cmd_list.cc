// invoc list [costs|models|schemes|sources|methods|all]: the registries — cost terms with their
// option tables, the shipped models, the transcription schemes, problem sources and
// identification methods.
#include <cstdio>
#include <iostream>
#include <string>

#include "app/command.h"
#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "dsl/model_catalog.h"
#include "dsl/model_loader.h"
#include "dsl/problem_schema.h"

namespace invoc::app {
namespace {

void PrintCosts() {
  std::cout << "cost terms (options: key (type, default): doc)\n"
            << costs::CostRegistry::Builtin().Describe();
}

void PrintModels() {
  std::cout << "models (in " << dsl::ModelDirectory() << ")\n";
  for (const dsl::ModelEntry& m : dsl::ShippedModels())
    std::printf("  %-16s %s\n", m.name.c_str(), m.description.c_str());
}

void PrintSchemes() {
  std::cout << "schemes (discretization.scheme)\n";
  for (const std::string& name : core::SchemeNames())
    std::printf("  %-16s order %d\n", name.c_str(), core::SchemeOrder(core::ParseScheme(name)));
}

void PrintList(const char* title, const std::vector<std::string>& names) {
  std::cout << title << "\n";
  for (const std::string& n : names) std::cout << "  " << n << "\n";
}

int RunList(const std::string& what) {
  const bool all = what == "all";
  if (all || what == "costs") PrintCosts();
  if (all || what == "models") PrintModels();
  if (all || what == "schemes") PrintSchemes();
  if (all || what == "sources") PrintList("problem sources (source.<kind>)", dsl::SourceKinds());
  if (all || what == "methods")
    PrintList("identification methods (identify.method)", dsl::IdentifyMethods());
  return kExitSuccess;
}

}  // namespace

void RegisterListCommand(CommandRegistry& registry) {
  std::string& what = registry.Options<std::string>();
  what = "all";
  CLI::App* cmd = registry.Add(
      "list",
      "print the registered cost terms (with their option tables), models, schemes, problem "
      "sources and identification methods",
      [&what] { return RunList(what); });
  cmd->add_option("WHAT", what, "costs | models | schemes | sources | methods | all (default)")
      ->check(CLI::IsMember({"costs", "models", "schemes", "sources", "methods", "all"}));
  cmd->footer("Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
