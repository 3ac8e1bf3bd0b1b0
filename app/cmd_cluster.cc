// invoc cluster: cluster recorded motions (DTW + k-means) and identify the weights of each
// cluster's barycentre.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct ClusterOptions {
  std::string file;
  std::string out;
};
}  // namespace

void RegisterClusterCommand(CommandRegistry& registry) {
  ClusterOptions& opts = registry.Options<ClusterOptions>();
  CLI::App* cmd = registry.AddNotYetAvailable("cluster",
                                              "cluster recorded motions (DTW + k-means) and "
                                              "identify the weights of each cluster's barycentre");
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option(
      "--out", opts.out,
      "output folder for result.json and trajectory.csv (default: results/<FILE stem>)");
  cmd->footer(
      "Writes one result per cluster into --out. Exit status: 0 solved, 1 not converged, 2 bad "
      "input.");
}

}  // namespace invoc::app
