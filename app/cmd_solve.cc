// invoc solve: solve the forward problem: the optimal reaching motion for given cost weights.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct SolveOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterSolveCommand(CommandRegistry& registry) {
  SolveOptions& opts = registry.Options<SolveOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable("solve", "solve the forward problem: the optimal reaching motion for given cost weights");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option("--out", opts.out,
                  "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->footer("Writes result.json and trajectory.csv into --out. Exit status: 0 solved, 1 the solver did not converge (results still written), 2 bad input.");
}

}  // namespace invoc::app
