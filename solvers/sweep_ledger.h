// Internal to solvers/sweep*.cc: the bookkeeping a sweep's writer (the only thread or rank that
// touches the results file) shares between the threaded and the MPI sweep — resume, appending
// result lines, progress figures.
#ifndef INVOC_SOLVERS_SWEEP_LEDGER_H_
#define INVOC_SOLVERS_SWEEP_LEDGER_H_

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "solvers/sweep.h"

namespace invoc::solvers::internal {

class SweepLedger {
 public:
  /// Opens the results file: with `resume`, reads and validates it (ReadSweepJournal), checks
  /// that it belongs to this sweep (header, identity, starts) and rewrites it without a torn
  /// tail; without, refuses a file with runs unless `overwrite`, then starts a new one. Runs
  /// whose worker crashed, with attempts left, are pending again. Throws std::runtime_error.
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
  /// Appends the run's line (one checked write, fdatasync'd) and reports progress. On a failed
  /// write the file is cut back to its last complete line and std::runtime_error is thrown;
  /// every later call throws too (the sweep stops at the first failed write).
  void Finished(const SweepRun& run);
  void Report();
  SweepOutcome Outcome(int workers) const;

 private:
  void Append(const std::string& line);

  std::map<int, SweepRun> runs_;
  std::map<int, SweepRun> retry_;  ///< crashed runs given another attempt, until it finishes
  std::map<int, int> attempts_;    ///< index → attempt number of its next run
  std::vector<int> pending_;
  const SweepOptions& options_;
  int fd_ = -1;
  long long size_ = 0;             ///< bytes of complete lines in the file
  std::string write_error_;        ///< set by the first failed write
  int total_, resumed_ = 0, completed_ = 0, running_ = 0, failed_ = 0, parallel_;
  int timed_ = 0;                  ///< completed runs that count for the time estimate
  double run_seconds_ = 0.0;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace invoc::solvers::internal

#endif  // INVOC_SOLVERS_SWEEP_LEDGER_H_
