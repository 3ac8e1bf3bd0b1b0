// The duration search of a transfer to a robot (docs/transfer.md): the robot's OCP is solved at
// the human duration first; while the velocity limits are active or violated on the sampled
// output, the duration is multiplied by a factor and the OCP solved again.
//
//   T₀ = initial,  T_{r+1} = factor · T_r   while  ρ(x*(T_r)) ≥ 1 − margin,
//
// with ρ the largest ratio |q̇ᵢ(t)| / q̇ᵢ,max over the joints and the output samples (the caller
// measures it: it knows the interpolation and the controller rate). A round whose solve fails is
// also retried at a longer duration (a too-short duration can make the bounded OCP infeasible).
// Knows only core::Nlp: the caller builds the problem for each duration.
#ifndef INVOC_SOLVERS_TRANSFER_H_
#define INVOC_SOLVERS_TRANSFER_H_

#include <functional>
#include <string>
#include <vector>

#include "core/nlp.h"
#include "solvers/ipopt_solver.h"

namespace invoc::solvers {

struct DurationSearchOptions {
  double initial_duration = 1.0;  ///< s (the human duration)
  double factor = 1.25;           ///< growth per round, > 1
  double max_duration = 30.0;     ///< s; the search stops (unsuccessful) beyond it
  double margin = 0.01;           ///< accept when ρ < 1 − margin
  int max_rounds = 30;
};

/// One solve of the search.
struct DurationRound {
  double duration = 0.0;
  std::string status;
  int iterations = 0;
  double objective = 0.0;
  double velocity_ratio = 0.0;  ///< ρ on the sampled output
  double time_s = 0.0;          ///< wall-clock of the solve (and the check)
  bool accepted = false;
};

struct DurationSearchResult {
  bool success = false;        ///< a duration with a solved OCP and ρ < 1 − margin was found
  std::string message;
  double duration = 0.0;       ///< of the last round (the accepted one on success)
  SolveReport report;          ///< of the last round
  std::vector<DurationRound> rounds;
};

/// `build(T)` returns the OCP's Nlp for duration T (it must stay valid until the next call or
/// the end of the search); `velocity_ratio(T, report)` returns ρ of the solution. `progress`
/// (optional) is called after each round.
DurationSearchResult SolveWithDurationSearch(
    const std::function<core::Nlp&(double)>& build,
    const std::function<double(double, const SolveReport&)>& velocity_ratio,
    const DurationSearchOptions& options, const IpoptSolver& solver,
    const std::function<void(const DurationRound&)>& progress = {});

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_TRANSFER_H_
