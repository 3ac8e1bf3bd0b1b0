// invoc transfer FILE [--out DIR] [--quiet]: re-solve the forward problem with (identified)
// weights on a robot arm (iCub) for a start and goal on the robot, given directly or mapped from
// a human reach (docs/transfer.md), in one solve with the robot's limits as constraints and the
// duration free (costed by a time weight) or fixed (--duration); the reference is then executed
// by a simulated per-joint P controller. Writes result.json, trajectory.csv (nodes),
// reference_<rate>hz.csv, execution.csv and transfer.svg into DIR (default
// results/<FILE stem>/). Exit status 0 solved within the limits, 1 not (files written), 2 bad
// input.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/progress_printer.h"
#include "app/solve_limits.h"
#include "dsl/problem_loader.h"
#include "pipeline/transfer.h"
#include "report/transfer_result.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct TransferOptions {
  std::string file;
  std::string out;
  bool quiet = false;
  double duration = 0.0;      ///< --duration: T fixed (s)
  double time_weight = -1.0;  ///< --time-weight
  SolveLimits limits;
};

/// The terminal lines of the solve: the header (prefixed with the command and file) and its
/// row, through the CLI's printer (app/progress_printer.h). No Ipopt iteration lines and no
/// warnings: the status line after the solve says the same.
class TransferPrinter : public ProgressPrinter {
 public:
  explicit TransferPrinter(const std::string& file)
      : ProgressPrinter(Options{stdout, 1, false}), file_(file) {}
  void OnStage(const std::string& stage, const std::string& detail) override {
    ProgressPrinter::OnStage(stage, stage == "transfer"
                                        ? "invoc transfer " + file_ + ": " + detail
                                        : detail);
  }
  bool OnIteration(const solvers::IterationInfo&) override { return true; }

 private:
  std::string file_;
};

void PrintSummary(const pipeline::TransferResult& r, const std::filesystem::path& out,
                  double total_s) {
  std::printf("status: %s — %s\n", r.status.c_str(), r.message.c_str());
  if (r.free_duration)
    std::printf("duration: %.4g s, free in [%.4g, %.4g] s from %.4g s, time weight %g (%d "
                "iterations)\n",
                r.search.duration, r.duration_min, r.duration_max, r.initial_duration,
                r.time_weight, r.iterations_total);
  else
    std::printf("duration: %.4g s, fixed (%d iterations)\n", r.search.duration,
                r.iterations_total);
  for (const auto& c : r.closeness)
    if (!c.joint.empty())
      std::printf("tightest %s limit: %s at %.4f of it%s\n", c.kind.c_str(), c.joint.c_str(),
                  c.ratio, c.kind == r.binding.kind && c.joint == r.binding.joint ? " (binds)" : "");
  std::printf("goal error: planned %.3g mm, executed %.3g mm after %.3g s settling\n",
              1e3 * r.planned_goal_error, 1e3 * r.executed_goal_error, r.transfer.settle);
  std::printf("planned vs executed hand path: max %.2f mm, rms %.2f mm (at equal times: max "
              "%.2f mm)\n",
              1e3 * r.path_deviation.max, 1e3 * r.path_deviation.rms,
              1e3 * r.time_deviation.max);
  std::printf("controller lag: %.4f s (least squares), %.4f s at 95 %% (1/kp = %.4f s)\n",
              r.lag.delay_s, r.lag.t95_lag_s, 1 / r.transfer.kp);
  std::printf("limit margins (reference): joints %.3f deg, velocity %.3f deg/s\n",
              kDeg * r.reference_margins.min_joint(), kDeg * r.reference_margins.min_velocity());
  std::printf("time: total %.4f s (setup %.4f s, solve %.4f s)\n", total_s, r.timing.setup_s,
              r.timing.rounds_s);
  std::printf("wrote %s/{result.json, trajectory.csv, %s, execution.csv, transfer.svg}\n",
              out.string().c_str(), report::TransferReferenceName(r).c_str());
}

int RunTransfer(const TransferOptions& opts) {
  namespace fs = std::filesystem;
  const Clock::time_point t_begin = Clock::now();
  pipeline::TransferInput input;
  try {
    dsl::ProblemSpec spec = dsl::LoadProblemFile(opts.file);
    ApplySolveLimits(opts.limits, &spec);
    input = pipeline::LoadTransferInput(std::move(spec));
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  std::vector<fs::path> inputs = InputFilesOf(input.spec);
  const auto& human = input.spec.source->robot->options.human;
  if (human) inputs.emplace_back(human->file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "transfer", out, inputs,
      {"result.json", "trajectory.csv", "execution.csv", "transfer.svg", "report.html"});
  if (!folder) return kExitBadInput;

  TransferPrinter printer(opts.file);
  pipeline::TransferResult result;
  try {
    pipeline::TransferOptions options;
    options.fixed_duration = opts.duration;
    options.time_weight = opts.time_weight;
    result = pipeline::Transfer(input, options,
                                opts.quiet ? pipeline::SilentObserver() : printer);
  } catch (const dsl::InputError& e) {  // the problem cannot be built (before any solve)
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - t_begin).count();
  try {
    report::WriteTransferResult(out, input, result, opts.file, total_s);
  } catch (const std::exception& e) {
    std::cerr << "invoc transfer: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) PrintSummary(result, out, total_s);
  return result.ok() ? kExitSuccess : kExitNotConverged;
}

}  // namespace

void RegisterTransferCommand(CommandRegistry& registry) {
  TransferOptions& opts = registry.Options<TransferOptions>();
  CLI::App* cmd = registry.Add(
      "transfer",
      "re-solve the forward problem with identified weights on a robot arm (iCub) for new start "
      "and goal positions",
      [&opts] { return RunTransfer(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML) with source: robot: or icub:")
      ->required();
  cmd->add_option("--out", opts.out,
                  "output folder (default: results/<FILE stem>)");
  cmd->add_option("--duration", opts.duration,
                  "fix the duration T (s) instead of leaving it free (transfer.duration)")
      ->check(CLI::Range(1e-3, 3600.0));
  cmd->add_option("--time-weight", opts.time_weight,
                  "weight w_T of the cost of time w_T T / T0 with a free T (default: "
                  "transfer.time_weight, 5)")
      ->check(CLI::Range(0.0, 1e6));
  AddSolveLimitOptions(cmd, &opts.limits, false);
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, trajectory.csv (nodes), reference_<rate>hz.csv, execution.csv and "
      "transfer.svg into --out. Exit status: 0 solved within the limits, 1 not (results still "
      "written), 2 bad input.");
}

}  // namespace invoc::app
