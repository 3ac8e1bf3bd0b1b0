// invoc sparsity: report the NLP's sizes, Jacobian and Hessian sparsity patterns and the KKT matrix
// fill-in.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct SparsityOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterSparsityCommand(CommandRegistry& registry) {
  SparsityOptions& opts = registry.Options<SparsityOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable(
      "sparsity",
      "report the NLP's sizes, Jacobian and Hessian sparsity patterns and the KKT matrix fill-in");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option(
      "--out", opts.out,
      "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->footer(
      "Writes the sparsity report and spy plots (SVG) into --out. Exit status: 0 success, 2 bad "
      "input.");
}

}  // namespace invoc::app
