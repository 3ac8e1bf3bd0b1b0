#include "app/solve_limits.h"

namespace invoc::app {

void AddSolveLimitOptions(CLI::App* cmd, SolveLimits* limits, bool nested) {
  cmd->add_option("--max-iter", limits->max_iter,
                  "iteration limit of each Ipopt solve (overrides solver.max_iter)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-time", limits->max_time,
                  std::string("wall-clock limit in seconds of each Ipopt solve (overrides "
                              "solver.max_wall_time)") +
                      (nested ? "; nested methods: also of the whole outer loop "
                                "(identify.max_time)"
                              : ""))
      ->check(CLI::PositiveNumber);
  if (nested)
    cmd->add_option("--max-evaluations", limits->max_evaluations,
                    "nested methods: limit of outer evaluations (overrides "
                    "identify.max_evaluations; 1..1000000, the file key's range and the method "
                    "table's)")
        ->check(CLI::Range(1, 1000000));
}

void ApplySolveLimits(const SolveLimits& limits, dsl::IdentifySpec* id) {
  if (limits.max_time > 0) id->max_time = limits.max_time;
  if (limits.max_evaluations >= 1) id->max_evaluations = limits.max_evaluations;
}

void ApplySolveLimits(const SolveLimits& limits, dsl::ProblemSpec* spec) {
  if (limits.max_iter >= 0) spec->solver.max_iter = limits.max_iter;
  if (limits.max_time > 0) spec->solver.max_wall_time = limits.max_time;
  if (spec->identify) ApplySolveLimits(limits, &*spec->identify);
}

void ApplySolveLimits(const SolveLimits& limits, solvers::IpoptSolverOptions* options) {
  if (limits.max_iter >= 0) options->max_iter = limits.max_iter;
  if (limits.max_time > 0) options->max_wall_time = limits.max_time;
}

void AddResampleOption(CLI::App* cmd, double* resample_dt) {
  cmd->add_option("--resample", *resample_dt,
                  "also write trajectory_uniform.csv: every column of trajectory.csv at t0 + j*DT "
                  "(s), cubic Hermite between the nodes (docs/report.md)")
      ->check(CLI::PositiveNumber)
      ->type_name("DT");
}

}  // namespace invoc::app
