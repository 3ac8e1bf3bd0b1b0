// invoc sweep: solve the forward problem over a grid of weights (threads, MPI where built).
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct SweepOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterSweepCommand(CommandRegistry& registry) {
  SweepOptions& opts = registry.Options<SweepOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable(
      "sweep", "solve the forward problem over a grid of weights (threads, MPI where built)");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option(
      "--out", opts.out,
      "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->footer(
      "Writes one result per weight vector into --out. Exit status: 0 all solved, 1 some did not "
      "converge, 2 bad input.");
}

}  // namespace invoc::app
