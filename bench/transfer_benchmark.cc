// The transfer's whole time before and after issue 20 (a program printing a table, not Google
// Benchmark: each row is a whole use case). "before": the duration search that the transfer ran
// until issue 20 — solve at T₀, sample at the controller rate, grow T by 1.25 while the peak
// |q̇|/limit ≥ 0.99 (solvers::SolveWithDurationSearch, the robot's OCP rebuilt per round, velocity
// limits as node bounds only); "after": pipeline::Transfer, one solve with the limits as
// constraints and T free (time weight 5). Both on the kitchen example's three motions
// (examples/kitchen-transfer/, the set's hidden weights) and examples/transfer-icub.yaml.
//
//   build/bench/transfer_benchmark [repeats]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "dsl/problem_loader.h"
#include "pipeline/transfer.h"
#include "problems/robot_execution.h"
#include "solvers/transfer.h"

namespace {

using Clock = std::chrono::steady_clock;
using invoc::pipeline::TransferInput;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Before {
  double duration = 0, ratio = 0, seconds = 0;
  int rounds = 0, iterations = 0;
};

// The duration search of the transfer before issue 20 (pipeline/transfer.cc at 71e21a6).
Before RunBefore(const TransferInput& input) {
  const Clock::time_point t0 = Clock::now();
  const auto& robot = input.task.robot;
  const int n = robot.dof();
  std::vector<double> vmax(n);
  for (int i = 0; i < n; ++i) vmax[i] = robot.joints[robot.ActiveJoints()[i]].velocity_limit;
  std::unique_ptr<invoc::formulation::ReachingProblem> problem;
  auto build = [&](double T) -> invoc::core::Nlp& {
    problem = std::make_unique<invoc::formulation::ReachingProblem>(
        invoc::dsl::MakeTransferReachingSpec(input.spec, robot, input.task.task, T));
    return problem->transcription().nlp();
  };
  auto sample = [&](const double* x) {
    const auto& tx = problem->transcription();
    return invoc::problems::SampleReference(
        invoc::problems::SplitNodes(tx.Times(), tx.Nodes(x), n,
                                    static_cast<int>(robot.muscles.size())),
        input.task.transfer.rate);
  };
  auto ratio = [&](double, const invoc::solvers::SolveReport& report) {
    double worst = 0.0;
    for (const auto& qd : sample(report.x.data()).qd)
      for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(qd[i]) / vmax[i]);
    return worst;
  };
  invoc::solvers::DurationSearchOptions options;
  options.initial_duration = input.task.initial_duration;
  options.factor = 1.25;
  options.max_duration = std::max(input.task.transfer.max_duration, options.initial_duration);
  options.margin = 0.01;  // the old default
  const invoc::solvers::IpoptSolver solver(invoc::dsl::MakeSolverOptions(input.spec));
  const auto result = invoc::solvers::SolveWithDurationSearch(build, ratio, options, solver);
  Before b;
  b.duration = result.duration;
  b.rounds = static_cast<int>(result.rounds.size());
  for (const auto& r : result.rounds) b.iterations += r.iterations;
  b.ratio = result.rounds.empty() ? 0.0 : result.rounds.back().velocity_ratio;
  b.seconds = Seconds(t0, Clock::now());
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string root = INVOC_SOURCE_DIR;
  const char* files[] = {"examples/kitchen-transfer/cupboard.yaml",
                         "examples/kitchen-transfer/table.yaml",
                         "examples/kitchen-transfer/drawer.yaml", "examples/transfer-icub.yaml"};
  std::printf("transfer: before (duration search, x1.25) and after (one solve, T free, limits as "
              "constraints); best of %d\n",
              repeats);
  std::printf("%-44s %8s %6s %6s %7s %9s | %8s %6s %7s %9s %9s  %s\n", "file", "T_before",
              "solves", "iter", "ratio", "search_s", "T_after", "iter", "ratio", "solve_s",
              "whole_s", "binding");
  for (const char* f : files) {
    const TransferInput input =
        invoc::pipeline::LoadTransferInput(invoc::dsl::LoadProblemFile(root + "/" + f));
    Before before;
    before.seconds = 1e300;
    for (int k = 0; k < repeats; ++k) {
      const Before b = RunBefore(input);
      if (b.seconds < before.seconds) before = b;
    }
    invoc::pipeline::TransferResult after;
    double after_s = 1e300;
    for (int k = 0; k < repeats; ++k) {
      auto r = invoc::pipeline::Transfer(input, {}, invoc::pipeline::SilentObserver());
      if (r.timing.total_s < after_s) {
        after_s = r.timing.total_s;
        after = std::move(r);
      }
    }
    std::printf("%-44s %8.4f %6d %6d %7.4f %9.4f | %8.4f %6d %7.4f %9.4f %9.4f  %s %s %.4f\n",
                f, before.duration, before.rounds, before.iterations, before.ratio,
                before.seconds, after.search.duration, after.iterations_total,
                after.closeness[0].ratio, after.timing.setup_s + after.timing.rounds_s, after_s,
                after.binding.kind.c_str(), after.binding.joint.c_str(), after.binding.ratio);
  }
  std::printf("search_s: the old search's rounds (build, solve, sample); solve_s: the new build "
              "and solve; whole_s: the whole pipeline::Transfer (also sampling, the simulated "
              "execution and the margins)\n");
  return 0;
}
