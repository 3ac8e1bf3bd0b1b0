// invoc dtw A.csv B.csv [--window W] [--normalize-start]: the DTW distance of two recorded hand
// paths (docs/cli.md, "Contracts"): γ(n, m) of the recurrence
//   γ(i, j) = ‖a_i − b_j‖ + min(γ(i−1, j), γ(i, j−1), γ(i−1, j−1))
// on the position columns (hand_x,hand_y,hand_z, else x,y,z), no final root, printed alone on
// stdout with 17 significant digits. Exit status 0, or 2 for bad input (message on stderr).
#include <cstdio>
#include <iostream>
#include <string>

#include "app/command.h"
#include "core/work_budget.h"
#include "problems/dtw.h"
#include "problems/trajectory_csv.h"

namespace invoc::app {
namespace {
struct DtwOptions {
  std::string a, b;
  int window = -1;
  bool normalize_start = false;
};

int RunDtw(const DtwOptions& opts) {
  try {
    // DTW compares two paths in whatever frame they share and names no arm: no reach bound
    // (the speed and time-step checks still catch a wrong unit).
    const problems::Trajectory a = problems::ReadTrajectoryCsv(opts.a, 0.0);
    const problems::Trajectory b = problems::ReadTrajectoryCsv(opts.b, 0.0);
    problems::DtwOptions o;
    o.window = opts.window;
    o.normalize_start = opts.normalize_start;
    std::printf("%.17g\n", problems::Dtw(a.hand, b.hand, o));
    return kExitSuccess;
  } catch (const problems::DataError& e) {
    std::cerr << "invoc dtw: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const core::WorkBudgetError& e) {  // n·m cells beyond --max-work
    std::cerr << "invoc dtw: --window: " << e.what() << "\n";
    return kExitBadInput;
  }
}
}  // namespace

void RegisterDtwCommand(CommandRegistry& registry) {
  DtwOptions& opts = registry.Options<DtwOptions>();
  CLI::App* cmd = registry.Add("dtw", "print the DTW distance of two trajectory CSV files",
                               [&opts] { return RunDtw(opts); });
  cmd->add_option("A", opts.a, "first trajectory CSV (hand_x,hand_y,hand_z or x,y,z columns)")
      ->required();
  cmd->add_option("B", opts.b, "second trajectory CSV")->required();
  cmd->add_option("--window", opts.window,
                  "Sakoe-Chiba band |i - j| <= W, widened by the length difference; bounds the "
                  "work (n x (2W + 1) cells, checked against --max-work)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--normalize-start", opts.normalize_start,
                "subtract each path's first point before comparing");
  cmd->footer(
      "Prints gamma(n, m) of the DTW recurrence with the Euclidean (not squared) local cost on "
      "the position columns, no final root, alone on stdout. Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
