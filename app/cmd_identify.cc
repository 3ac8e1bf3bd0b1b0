// invoc identify: solve the inverse problem: the convex combination of cost terms that reproduces a
// recorded motion.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct IdentifyOptions {
  std::string file;
  std::string out;
  std::string method;
};
}  // namespace

void RegisterIdentifyCommand(CommandRegistry& registry) {
  IdentifyOptions& opts = registry.Options<IdentifyOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable("identify",
                                              "solve the inverse problem: the convex combination "
                                              "of cost terms that reproduces a recorded motion");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option(
      "--out", opts.out,
      "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->add_option("--method", opts.method,
                  "bilevel method: kkt | nested | nested-gradient (overrides identify.method)")
      ->check(CLI::IsMember({"kkt", "nested", "nested-gradient"}));
  cmd->footer(
      "Writes result.json (with rmsd_mm and initial_weights) and trajectory.csv into --out. Exit "
      "status: 0 solved, 1 not converged, 2 bad input.");
}

}  // namespace invoc::app
