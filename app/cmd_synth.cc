// invoc synth: synthetic demonstrations with known weights.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct SynthOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterSynthCommand(CommandRegistry& registry) {
  SynthOptions& opts = registry.Options<SynthOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable(
      "synth",
      "generate synthetic demonstrations: forward solves with known weights, written as "
      "trajectory CSV files for identify");
  cmd->add_option("FILE", opts.file, "problem file with a synthetic source (YAML)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->footer("Exit status: 0 success, 1 a forward solve did not converge, 2 bad input.");
}

}  // namespace invoc::app
