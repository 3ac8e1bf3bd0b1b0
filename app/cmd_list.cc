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
#include "dsl/source_registry.h"
#include "pipeline/method_registry.h"

namespace invoc::app {
namespace {

void PrintCosts() {
  std::cout << "cost terms (options: key (type, default): doc)\n"
            << costs::CostRegistry::Builtin().Describe();
}

void PrintModels() {
  std::string folders;
  for (const std::string& f : dsl::ModelSearchPath()) folders += (folders.empty() ? "" : ":") + f;
  std::cout << "models (in " << folders << ")\n";
  for (const dsl::ModelEntry& m : dsl::ShippedModels())
    std::printf("  %-16s %s\n", m.name.c_str(), m.description.c_str());
}

void PrintSchemes() {
  std::cout << "schemes (discretization.scheme)\n";
  for (const std::string& name : core::SchemeNames())
    std::printf("  %-16s order %d\n", name.c_str(), core::SchemeOrder(core::ParseScheme(name)));
}

/// A method option's default as the option table gives it.
std::string DefaultText(const pipeline::MethodOption& o) {
  if (o.default_value.is_text) return o.default_value.text.empty() ? "''" : o.default_value.text;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", o.default_value.number);
  return buf;
}

void PrintSources() {
  std::cout << "problem sources (dsl/source_registry.h; source.tracking by its format)\n";
  for (const dsl::SourceInfo& s : dsl::SourceRegistry::Builtin().All())
    std::printf("  %-16s %s\n  %-16s   %s; read by %s\n", s.name.c_str(), s.doc.c_str(), "",
                s.written.c_str(), s.commands.c_str());
}

void PrintMethods() {
  std::cout << "identification methods (identify.method; options: name (type, default): doc)\n";
  for (const std::string& name : pipeline::MethodNames()) {
    const pipeline::MethodInfo* m = pipeline::FindMethod(name);
    std::printf("  %-16s %s\n", name.c_str(), m->doc.c_str());
    for (const pipeline::MethodOption& o : m->options)
      std::printf("      %s (%s, %s): %s\n", o.name.c_str(), pipeline::OptionTypeName(o.type),
                  DefaultText(o).c_str(), o.doc.c_str());
  }
}

int RunList(const std::string& what) {
  const bool all = what == "all";
  if (all || what == "costs") PrintCosts();
  if (all || what == "models") PrintModels();
  if (all || what == "schemes") PrintSchemes();
  if (all || what == "sources") PrintSources();
  if (all || what == "methods") PrintMethods();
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
