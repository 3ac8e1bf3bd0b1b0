// invoc pipeline: identify on recorded motions, then transfer to a robot, in one run.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct PipelineOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterPipelineCommand(CommandRegistry& registry) {
  PipelineOptions& opts = registry.Options<PipelineOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable(
      "pipeline", "run identify then transfer (source -> weights -> robot motion) from one file");
  cmd->add_option("FILE", opts.file, "pipeline file (YAML)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->footer(
      "Writes each stage's results into --out. Exit status: 0 success, 1 not converged, "
      "2 bad input.");
}

}  // namespace invoc::app
