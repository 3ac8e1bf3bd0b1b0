// The sweep use case: the identification of one identify input (pipeline/identify_input.h)
// from many starts — initial weight vectors on the simplex —, each run an independent solve
// through the method registry (pipeline/method_registry.h), on J worker processes forked after
// the set-up or, under mpirun, on the worker ranks (solvers/sweep.h). Run i's result depends
// only on its start, so the results do not depend on J, on the order runs finish in, or on
// whether the sweep was interrupted and resumed.
//
// Never prints, never writes files. The caller keeps the journal: it gives the runs finished
// earlier (SweepOptions::finished) and receives every finished run's record as it finishes
// (SweepObserver::OnSweepRecord), which `invoc sweep` appends to results.jsonl
// (solvers::SweepJournalWriter) and report/sweep_result.h summarises into result.json. The
// worker processes talk to the coordinator through pipes (solvers/sweep.cc): implementation, not
// output. Ctrl-C and SIGTERM stop the sweep when the caller has installed
// solvers::InstallInterruptHandlers (the finished runs are returned, interrupt_signal set).
#ifndef INVOC_PIPELINE_SWEEP_H_
#define INVOC_PIPELINE_SWEEP_H_

#include <string>
#include <vector>

#include "pipeline/identify_input.h"
#include "pipeline/method_registry.h"
#include "pipeline/observer.h"
#include "solvers/sweep.h"

namespace invoc::pipeline {

struct SweepOptions {
  int workers = 1;  ///< worker processes (ignored under MPI: one per rank ≠ 0)
  /// Runs finished earlier (a resumed journal's): skipped, except worker_crashed runs with
  /// fewer than max_attempts attempts, which run again with the next attempt number.
  std::vector<solvers::SweepRun> finished;
  int max_attempts = 2;  ///< attempts per run whose worker crashed
  int stop_after = -1;   ///< ≥ 0: start at most this many new runs (tests of resume)
  /// Run on the MPI ranks (the process was started by mpirun: solvers::SweepMpiLaunched); rank
  /// 0 coordinates and alone gets the results (SweepResult::root).
  bool mpi = false;
  /// Successful runs whose final weights are within this (max norm) are one solution.
  double cluster_tolerance = 1e-3;
  /// Method options on top of those of the identify block (MethodOptionsFromSpec), as for
  /// pipeline::Identify; checked before any worker is made (std::invalid_argument).
  MethodOptions method_options;
};

/// An observer of a sweep: the events of every observer, and two of sweeps.
class SweepObserver : public Observer {
 public:
  /// A finished run's record, before its OnRun event (its attempt number set): a caller that
  /// keeps a journal appends it here. Throwing stops the sweep at once — no further runs, the
  /// running ones killed and not recorded — and Sweep rethrows the exception (a journal that
  /// cannot be written must not lose runs silently).
  virtual void OnSweepRecord(const solvers::SweepRun& run);
  /// Counts and the time estimate: at the start, when a run starts and after every finished run.
  virtual void OnSweepProgress(const solvers::SweepProgress& progress);
};

/// Mean, median, min and max of a set of times (s); `count` 0: none.
struct TimeStats {
  int count = 0;
  double mean = 0.0, median = 0.0, min = 0.0, max = 0.0;
};

struct SweepTiming {
  double total_s = 0.0;   ///< Sweep() itself: set-up, runs, summary
  double setup_s = 0.0;   ///< one worker's set-up (the first's); 0 when none was built
  double solver_s = 0.0;  ///< sum of the runs' times (crashed runs left out)
  double wall_s = 0.0;    ///< the runs' wall time
  TimeStats per_run;      ///< over the runs that did not crash
  TimeStats per_solved_run;
};

struct SweepResult {
  /// "solved" (every run done and solved), "partially_solved" (some solved), "failed".
  std::string status;
  /// "S of D runs solved, K distinct solutions[; interrupted by SIGINT][; the sweep is
  /// incomplete (--resume continues it)]".
  std::string message;
  bool root = true;  ///< false on MPI ranks other than 0: nothing else is set but
  /// refused_status: rank 0 refused the sweep before it began (solvers::RefuseSweepMpi), the
  /// exit status every rank takes (0: not refused).
  int refused_status = 0;
  std::vector<std::string> terms;            ///< the weights' cost terms
  std::vector<solvers::SweepRun> runs;       ///< every finished run (resumed too), by index
  std::vector<solvers::SweepSolution> solutions;  ///< distinct local solutions, best first
  int total = 0;        ///< runs of the sweep (starts)
  int done = 0;         ///< runs finished (runs.size())
  int succeeded = 0;
  int crashed = 0;      ///< worker_crashed runs
  int resumed = 0;      ///< of `finished`, kept
  int completed = 0;    ///< finished in this call
  int retried = 0;      ///< crashed runs given another attempt
  long iterations = 0;  ///< over all finished runs (the method's count: iterations, evaluations)
  bool stopped = false;           ///< stop_after cut the sweep short
  int interrupt_signal = 0;       ///< SIGINT or SIGTERM stopped it
  std::string mode = "processes";  ///< "processes" (forked workers on this machine) or "mpi"
  int workers = 1;
  bool has_nlp = false;           ///< the method NLP's sizes are known
  solvers::NlpSize nlp;           ///< of the first worker's method NLP
  SweepTiming timing;
  std::vector<std::string> warnings;  ///< also sent to Observer::OnWarning

  bool complete() const { return done == total; }
  int failed() const { return done - succeeded; }
  bool interrupted() const { return interrupt_signal != 0; }
};

/// Runs the sweep of `input` from `starts` (solvers::SweepStarts; each of input's weights).
/// Events: OnSweepProgress and, per finished run, OnSweepRecord then OnRun (detail: status, D,
/// RMSD and final weights); OnWarning for notes (crashed runs run again, missing NLP sizes).
/// Solver outcomes are statuses of the runs. Throws std::invalid_argument for an unknown method
/// or a bad method option (before anything runs), std::runtime_error when the sweep cannot run
/// (workers cannot be started, an exception of OnSweepRecord, finished runs of another sweep),
/// dsl::InputError when the problem cannot be built.
SweepResult Sweep(const IdentifyInput& input, const std::vector<std::vector<double>>& starts,
                  const SweepOptions& options, SweepObserver& observer);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SWEEP_H_
