// Internal to solvers/sweep*.cc: the bookkeeping a sweep's writer (the only thread or rank that
// touches the results file) shares between the threaded and the MPI sweep — resume, appending
// result lines, progress figures.
#ifndef INVOC_SOLVERS_SWEEP_LEDGER_H_
#define INVOC_SOLVERS_SWEEP_LEDGER_H_

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solvers/sweep.h"

namespace invoc::solvers::internal {

class SweepLedger {
 public:
  /// With a results file: opens it (SweepJournalWriter: with `resume`, reads and validates it;
  /// without, refuses a file with runs unless `overwrite`). Without one: takes the runs of
  /// options.finished, checked against the starts. Runs whose worker crashed, with attempts
  /// left, are pending again. Throws std::runtime_error.
  SweepLedger(const std::vector<std::vector<double>>& starts, const SweepOptions& options,
              int parallel);
  ~SweepLedger();
  SweepLedger(const SweepLedger&) = delete;
  SweepLedger& operator=(const SweepLedger&) = delete;

  /// Run indices still to do, ascending, cut to stop_after.
  const std::vector<int>& pending() const { return pending_; }
  bool stopped() const { return stopped_; }

  void Started();
  /// A run that was started but will not be recorded (interrupted, or the sweep stopped).
  void Abandoned();
  /// Appends the run's line to the results file (SweepJournalWriter::Append), hands the run to
  /// options.on_finished, and reports progress. A failed write or an exception of on_finished
  /// propagates (the sweep stops: every caller stops handing out runs).
  void Finished(const SweepRun& run);
  void Report();
  SweepOutcome Outcome(int workers) const;

 private:
  std::map<int, SweepRun> runs_;
  std::map<int, SweepRun> retry_;  ///< crashed runs given another attempt, until it finishes
  std::map<int, int> attempts_;    ///< index → attempt number of its next run
  std::vector<int> pending_;
  const SweepOptions& options_;
  std::unique_ptr<SweepJournalWriter> journal_;  ///< when options.results_path is set
  int total_, resumed_ = 0, completed_ = 0, running_ = 0, failed_ = 0, parallel_;
  int timed_ = 0;                  ///< completed runs that count for the time estimate
  double run_seconds_ = 0.0;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point begin_;
};

/// True when `run`'s index is one of `starts` and its initial weights are that start's (1e-12).
bool SameStart(const SweepRun& run, const std::vector<std::vector<double>>& starts);

}  // namespace invoc::solvers::internal

#endif  // INVOC_SOLVERS_SWEEP_LEDGER_H_
