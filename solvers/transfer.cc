#include "solvers/transfer.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace invoc::solvers {

DurationSearchResult SolveWithDurationSearch(
    const std::function<core::Nlp&(double)>& build,
    const std::function<double(double, const SolveReport&)>& velocity_ratio,
    const DurationSearchOptions& options, const IpoptSolver& solver,
    const std::function<void(const DurationRound&)>& progress) {
  if (!(options.initial_duration > 0) || !(options.factor > 1.0))
    throw std::invalid_argument("duration search: need initial duration > 0 and factor > 1");
  DurationSearchResult result;
  double T = options.initial_duration;
  for (int r = 0; r < options.max_rounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    core::Nlp& nlp = build(T);
    SolveReport report = solver.Solve(nlp);
    DurationRound round;
    round.duration = T;
    round.status = report.status;
    round.iterations = report.iterations;
    round.objective = report.objective;
    round.velocity_ratio = report.x.empty() ? 0.0 : velocity_ratio(T, report);
    round.accepted = report.solved() && round.velocity_ratio < 1.0 - options.margin;
    round.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.rounds.push_back(round);
    result.duration = T;
    result.report = std::move(report);
    if (progress) progress(round);
    if (round.accepted) {
      result.success = true;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "T = %.4g s after %d round(s): peak joint speed %.1f %% of its limit", T,
                    r + 1, 100 * round.velocity_ratio);
      result.message = buf;
      return result;
    }
    if (T * options.factor > options.max_duration + 1e-12) break;
    T *= options.factor;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "no duration up to %.4g s gives a solved motion within the velocity limits "
                "(last: T = %.4g s, %s, peak %.1f %%)",
                options.max_duration, result.duration, result.report.status.c_str(),
                result.rounds.empty() ? 0.0 : 100 * result.rounds.back().velocity_ratio);
  result.message = buf;
  return result;
}

}  // namespace invoc::solvers
