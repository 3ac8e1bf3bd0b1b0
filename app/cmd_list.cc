// invoc list [costs|models|schemes|sources|methods|all]: the registries — cost terms with their
// option tables, the shipped models, the transcription schemes, problem sources and
// identification methods. `invoc list symbols FILE`: the symbols of user-defined terms and
// constraints (dsl/node_expression.h) for a problem file's model, or a model's name or file.
#include <cstdio>
#include <iostream>
#include <string>

#include "app/command.h"
#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "dsl/file_kind.h"
#include "dsl/model_catalog.h"
#include "dsl/model_loader.h"
#include "dsl/node_expression.h"
#include "dsl/problem_loader.h"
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

/// When to use a scheme: bench/scheme_convergence_benchmark's measurements (docs/method.md,
/// "Which scheme").
const char* SchemeAdvice(const std::string& name) {
  if (name == "trapezoidal") return "the default: order 2 measured on planar and human arm";
  if (name == "euler")
    return "runs one step early (1.875 D/N: 34 mm at N = 10 for a 19 cm reach); a redundant "
           "arm exploits it (human arm: J/J* 0.05-0.4, 89-47 mm, N = 10-80)";
  if (name == "hermite-simpson")
    return "order 4 on the planar arm; on the human arm below N = 40 its midpoint controls are "
           "exploited (13 mm at N = 10): use from N = 40";
  return "";
}

void PrintSchemes() {
  std::cout << "schemes (discretization.scheme)\n";
  for (const std::string& name : core::SchemeNames())
    std::printf("  %-16s order %d: %s\n", name.c_str(), core::SchemeOrder(core::ParseScheme(name)),
                SchemeAdvice(name));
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

struct ListOptions {
  std::string what = "all";
  std::string file;  ///< for `symbols`
};

int PrintSymbols(const std::string& file) {
  if (file.empty()) throw std::invalid_argument("list symbols: give a problem file or a model");
  const models::ArmModel model = dsl::ModelOfFile(file);
  std::cout << "symbols of expressions (costs: NAME: {expression}, bounds.expressions) for model "
            << model.name << "\n";
  for (const dsl::NodeSymbolInfo& s : dsl::ListNodeSymbols(model)) {
    const std::string size = s.size == 1 ? "scalar" : "vector " + std::to_string(s.size);
    std::printf("  %-22s %-10s %-8s %s\n", s.name.c_str(), size.c_str(),
                s.unit.empty() ? "-" : s.unit.c_str(), s.doc.c_str());
  }
  std::cout << "functions: sqrt exp log sin cos tan tanh atan2(y, x) norm(v) sqnorm(v) dot(a, b) "
               "cross(a, b) sum(v) smooth_abs(x, eps) smooth_max(a, b, eps) "
               "smooth_min(a, b, eps); v[i], [a, b, c]\n";
  return kExitSuccess;
}

int RunList(const ListOptions& options) {
  const std::string& what = options.what;
  if (what == "symbols") return PrintSymbols(options.file);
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
  ListOptions& options = registry.Options<ListOptions>();
  CLI::App* cmd = registry.Add(
      "list",
      "print the registered cost terms (with their option tables), models, schemes, problem "
      "sources and identification methods; `list symbols FILE`: the symbols of expressions",
      [&options] { return RunList(options); });
  cmd->add_option("WHAT", options.what,
                  "costs | models | schemes | sources | methods | all (default) | symbols")
      ->check(CLI::IsMember({"costs", "models", "schemes", "sources", "methods", "all",
                             "symbols"}));
  cmd->add_option("FILE", options.file,
                  "with symbols: a problem file (its model) or a model's name or file");
  cmd->footer("Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
