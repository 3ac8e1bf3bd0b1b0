// The per-solve limits every solving command takes on its command line (docs/cli.md):
//
//   --max-iter N         each Ipopt solve (forward, lower level, KKT, inner): solver.max_iter
//   --max-time S         wall-clock seconds: each Ipopt solve (solver.max_wall_time) and, for the
//                        nested methods, the whole outer loop (identify.max_time)
//   --max-evaluations N  nested methods: outer evaluations (identify.max_evaluations)
//
// They override the problem file's keys, so every code path that reads the file's solver
// options honours them (a pipeline's clusters, a sweep's workers, a transfer's rounds).
#ifndef INVOC_APP_SOLVE_LIMITS_H_
#define INVOC_APP_SOLVE_LIMITS_H_

#include <CLI/CLI.hpp>

#include "dsl/problem_loader.h"
#include "solvers/ipopt_solver.h"

namespace invoc::app {

struct SolveLimits {
  int max_iter = -1;         ///< < 0: the file's
  double max_time = -1.0;    ///< s; ≤ 0: the file's
  int max_evaluations = -1;  ///< < 1: the file's
};

/// Adds --max-iter and --max-time (and --max-evaluations when `nested`) to `cmd`.
void AddSolveLimitOptions(CLI::App* cmd, SolveLimits* limits, bool nested);

/// Writes the given limits into the spec (solver block and, where present, identify block).
void ApplySolveLimits(const SolveLimits& limits, dsl::ProblemSpec* spec);
/// The same for an identify block held apart from its spec (IdentifyInput::identify).
void ApplySolveLimits(const SolveLimits& limits, dsl::IdentifySpec* identify);
/// The same for solver options built without a file (invoc check --zoo --solve).
void ApplySolveLimits(const SolveLimits& limits, solvers::IpoptSolverOptions* options);

/// --resample DT (s): the motion also on a uniform time grid, trajectory_uniform.csv
/// (formulation/motion_resample.h); a positive number, checked by CLI11.
void AddResampleOption(CLI::App* cmd, double* resample_dt);

}  // namespace invoc::app

#endif  // INVOC_APP_SOLVE_LIMITS_H_
