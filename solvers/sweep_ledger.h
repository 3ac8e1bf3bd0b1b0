// Internal to solvers/sweep*.cc: the bookkeeping a sweep's writer (the only thread or rank that
// touches the results file) shares between the threaded and the MPI sweep — resume, appending
// result lines, progress figures.
#ifndef INVOC_SOLVERS_SWEEP_LEDGER_H_
#define INVOC_SOLVERS_SWEEP_LEDGER_H_

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solvers/sweep.h"

namespace invoc::solvers::internal {

class SweepLedger {
 public:
  /// Opens the results file: with `resume`, keeps its complete lines (rewritten without a torn
  /// tail) and checks they belong to these starts; without, truncates it. Throws
  /// std::runtime_error.
  SweepLedger(const std::vector<std::vector<double>>& starts, const SweepOptions& options,
              int parallel);
  ~SweepLedger();
  SweepLedger(const SweepLedger&) = delete;
  SweepLedger& operator=(const SweepLedger&) = delete;

  /// Run indices still to do, ascending, cut to stop_after.
  const std::vector<int>& pending() const { return pending_; }
  bool stopped() const { return stopped_; }

  void Started();
  /// Appends the run's line (flushed) and reports progress.
  void Finished(const SweepRun& run);
  void Report();
  SweepOutcome Outcome(int workers) const;

 private:
  std::map<int, SweepRun> runs_;
  std::vector<int> pending_;
  const SweepOptions& options_;
  std::FILE* file_ = nullptr;
  int total_, resumed_ = 0, completed_ = 0, running_ = 0, failed_ = 0, parallel_;
  double run_seconds_ = 0.0;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace invoc::solvers::internal

#endif  // INVOC_SOLVERS_SWEEP_LEDGER_H_
