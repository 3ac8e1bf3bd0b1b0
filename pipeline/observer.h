// Progress of a use case, as events. pipeline/ never prints and never writes files: a use case
// tells its observer what happens (each Ipopt iteration, each sweep run, each stage of the kitchen
// pipeline, each warning) and returns a result struct. The command line renders the events as
// lines (app/progress_printer.h); a Python front end or a test implements the same interface.
//
// Events arrive on the calling thread, in order. An observer may ask a running solve to stop by
// returning false from OnIteration (the solve then ends with status "user_stop" and its last
// iterate, as for Ctrl-C).
#ifndef INVOC_PIPELINE_OBSERVER_H_
#define INVOC_PIPELINE_OBSERVER_H_

#include <string>

#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

/// One finished (or failed) run of a sweep, a bootstrap or a pipeline cluster.
struct RunEvent {
  int index = 0;            ///< 0-based run number
  int total = 0;            ///< runs in the whole job
  std::string status;       ///< a word of solvers/solve_status.h, or "worker_crashed"
  double objective = 0.0;   ///< the run's final objective (NaN when none)
  double seconds = 0.0;     ///< the run's wall time
  std::string detail;       ///< one line for the terminal (weights, RMSD, ...); may be empty
};

class Observer {
 public:
  virtual ~Observer();
  /// A stage begins: "load", "cluster", "identify cluster 2", "transfer", ... with one line of
  /// detail (sizes, model, method) for the terminal.
  virtual void OnStage(const std::string& stage, const std::string& detail);
  /// One Ipopt iteration of the solve in progress (forward solve, KKT NLP, a transfer round).
  /// Return false to stop the solve. The nested methods report each outer evaluation as
  /// OnStage("evaluation", line) instead (its line carries the weights) and cannot be stopped
  /// from here: they stop at identify.max_evaluations, identify.max_time or Ctrl-C.
  virtual bool OnIteration(const solvers::IterationInfo& info);
  /// A run of a multi-run job finished.
  virtual void OnRun(const RunEvent& run);
  /// A result the data cannot fully support, a limit the motion breaks, a fallback taken. The
  /// same text is kept in the result struct's warnings.
  virtual void OnWarning(const std::string& text);
};

/// An observer that ignores every event (the default where a caller passes none).
Observer& SilentObserver();

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_OBSERVER_H_
