// invoc dtw: dynamic-time-warping distance of two recorded paths.
#include <string>

#include "app/command.h"

namespace invoc::app {
namespace {
struct DtwOptions {
  std::string a, b;
  int window = -1;
};
}  // namespace

void RegisterDtwCommand(CommandRegistry& registry) {
  DtwOptions& opts = registry.Options<DtwOptions>();
  CLI::App* cmd =
      registry.AddNotYetAvailable("dtw", "print the DTW distance of two trajectory CSV files");
  cmd->add_option("A", opts.a, "first trajectory CSV (hand_x,hand_y,hand_z or x,y,z columns)")
      ->required();
  cmd->add_option("B", opts.b, "second trajectory CSV")->required();
  cmd->add_option("--window", opts.window,
                  "Sakoe-Chiba band |i - j| <= W, widened by the length difference");
  cmd->footer(
      "Prints gamma(n, m) of the DTW recurrence with the Euclidean (not squared) local cost on "
      "the position columns, no final root, alone on stdout. Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
