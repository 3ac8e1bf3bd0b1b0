// invoc transfer: re-solve the forward problem with identified weights on a robot arm (iCub) for
// new start and goal positions.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct TransferOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterTransferCommand(CommandRegistry& registry) {
  TransferOptions& opts = registry.Options<TransferOptions>();
  CLI::App* cmd =
      registry.AddNotYetAvailable("transfer",
                                  "re-solve the forward problem with identified weights on a robot "
                                  "arm (iCub) for new start and goal positions");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option(
      "--out", opts.out,
      "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->footer(
      "Writes result.json and trajectory.csv into --out. Exit status: 0 solved, 1 not converged, 2 "
      "bad input.");
}

}  // namespace invoc::app
