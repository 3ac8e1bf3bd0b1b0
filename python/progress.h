// Progress of a use case to a Python callable, with the GIL released during the solve.
//
// A use case runs with the GIL released (py::gil_scoped_release in use_cases.cc); each event
// re-acquires it, first runs Python's pending signal handlers (PyErr_CheckSignals: a Ctrl-C
// becomes a KeyboardInterrupt here, on the main thread), then calls `progress(event)` with a
// dict. An exception from either — or the callable returning False — stops the use case
// cleanly: the next OnIteration returns false (the solve ends with status "user_stop" and its
// last iterate), a sweep's next record throws (the sweep stops, its workers killed), and the
// exception is kept in `stop` for the result's `stopped_by`.
#ifndef INVOC_PYTHON_PROGRESS_H_
#define INVOC_PYTHON_PROGRESS_H_

#include <functional>
#include <string>

#include "pipeline/kitchen_pipeline.h"
#include "pipeline/observer.h"
#include "pipeline/sparsity.h"
#include "pipeline/sweep.h"
#include "python/common.h"

namespace invoc::python {

/// The Python side of an observer. Construct and destroy with the GIL held.
class ProgressSink {
 public:
  explicit ProgressSink(py::object callback);
  ~ProgressSink();
  /// Delivers the event `make()` builds (called with the GIL held; an empty `make` only runs
  /// the signal handlers). False: stop.
  bool Deliver(const std::function<py::dict()>& make);
  bool stopped() const { return stopped_; }
  /// The exception that stopped the run (None when none did, or False was returned: then a
  /// RuntimeError naming it).
  py::object stop() const { return stop_value_ ? stop_value_ : py::none(); }
  /// Raises the exception that stopped the run (with its traceback).
  [[noreturn]] void Reraise();

 private:
  py::object callback_;
  bool stopped_ = false;
  py::object stop_type_, stop_value_, stop_trace_;
};

py::dict IterationEvent(const solvers::IterationInfo& info);
py::dict RunEvent(const pipeline::RunEvent& run);

/// The events every observer has, delivered to a sink. Base is pipeline::Observer or one of its
/// extensions (SweepObserver, SparsityObserver, KitchenPipelineObserver).
template <class Base>
class PyObserver : public Base {
 public:
  explicit PyObserver(ProgressSink& sink) : sink_(sink) {}
  void OnStage(const std::string& stage, const std::string& detail) override {
    Deliver([&] { return py::dict(py::arg("kind") = "stage", py::arg("stage") = stage,
                                  py::arg("detail") = detail); });
  }
  bool OnIteration(const solvers::IterationInfo& info) override {
    return Deliver([&] { return IterationEvent(info); });
  }
  void OnRun(const pipeline::RunEvent& run) override {
    Deliver([&] { return RunEvent(run); });
  }
  void OnWarning(const std::string& text) override {
    Deliver([&] { return py::dict(py::arg("kind") = "warning", py::arg("text") = text); });
  }

 protected:
  bool Deliver(const std::function<py::dict()>& make) {
    py::gil_scoped_acquire gil;
    return sink_.Deliver(make);
  }
  ProgressSink& sink_;
};

/// A sweep's observer: a stop makes the next record throw, which stops the sweep.
class PySweepObserver : public PyObserver<pipeline::SweepObserver> {
 public:
  using PyObserver::PyObserver;
  void OnSweepRecord(const solvers::SweepRun& run) override;
};

/// Keeps each cluster's identification (inputs and result) so that the result can write the
/// cluster folders as `invoc pipeline` does.
struct KitchenClusterFiles {
  std::string folder;
  std::vector<pipeline::IdentifyInput> inputs;
  std::optional<pipeline::IdentifyResult> single;
  std::optional<pipeline::JointIdentifyResult> joint;
};

class PyKitchenObserver : public PyObserver<pipeline::KitchenPipelineObserver> {
 public:
  using PyObserver::PyObserver;
  void OnClusterIdentified(const pipeline::KitchenCluster& cluster,
                           const pipeline::ClusterIdentification& id) override;
  void OnClusterDone(const pipeline::KitchenCluster& cluster) override;
  std::vector<KitchenClusterFiles> files;
};

}  // namespace invoc::python

#endif  // INVOC_PYTHON_PROGRESS_H_
