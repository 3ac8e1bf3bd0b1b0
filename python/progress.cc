// The observer that calls a Python callable (progress.h).
#include "python/progress.h"

#include <stdexcept>
#include <utility>

namespace invoc::python {

ProgressSink::ProgressSink(py::object callback) : callback_(std::move(callback)) {
  if (!callback_.is_none() && !PyCallable_Check(callback_.ptr()))
    throw py::type_error("progress must be a callable taking one event dict, or None");
}

ProgressSink::~ProgressSink() = default;

bool ProgressSink::Deliver(const std::function<py::dict()>& make) {
  if (stopped_) return false;
  try {
    // A Ctrl-C since the last event: Python's handler runs here (on the main thread), raising
    // KeyboardInterrupt into this try.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!make || callback_.is_none()) return true;
    const py::object answer = callback_(make());
    if (answer.ptr() == Py_False) {
      stopped_ = true;
      stop_type_ = py::reinterpret_borrow<py::object>(PyExc_RuntimeError);
      stop_value_ = stop_type_("the progress callable returned False");
      stop_trace_ = py::none();
      return false;
    }
    return true;
  } catch (py::error_already_set& e) {
    stopped_ = true;
    stop_type_ = e.type();
    stop_value_ = e.value();
    stop_trace_ = e.trace();
    return false;
  }
}

void ProgressSink::Reraise() {
  PyErr_Restore(stop_type_.inc_ref().ptr(), stop_value_.inc_ref().ptr(),
                stop_trace_.is_none() ? nullptr : stop_trace_.inc_ref().ptr());
  throw py::error_already_set();
}

py::dict IterationEvent(const solvers::IterationInfo& info) {
  return py::dict(py::arg("kind") = "iteration", py::arg("iteration") = info.iteration,
                  py::arg("objective") = info.objective, py::arg("inf_pr") = info.inf_pr,
                  py::arg("inf_du") = info.inf_du, py::arg("restoration") = info.restoration);
}

py::dict RunEvent(const pipeline::RunEvent& run) {
  return py::dict(py::arg("kind") = "run", py::arg("index") = run.index,
                  py::arg("total") = run.total, py::arg("status") = run.status,
                  py::arg("objective") = run.objective, py::arg("seconds") = run.seconds,
                  py::arg("detail") = run.detail);
}

void PySweepObserver::OnSweepRecord(const solvers::SweepRun&) {
  py::gil_scoped_acquire gil;
  // Signals are seen here too: a sweep's coordinator gets no Ipopt iterations.
  sink_.Deliver(nullptr);
  if (sink_.stopped()) throw std::runtime_error("stopped from Python");
}

void PyKitchenObserver::OnClusterIdentified(const pipeline::KitchenCluster& cluster,
                                            const pipeline::ClusterIdentification& id) {
  KitchenClusterFiles f;
  f.folder = cluster.folder;
  if (id.inputs) f.inputs = *id.inputs;
  if (id.single) f.single = *id.single;
  if (id.joint) f.joint = *id.joint;
  files.push_back(std::move(f));
}

void PyKitchenObserver::OnClusterDone(const pipeline::KitchenCluster& cluster) {
  Deliver([&] {
    return py::dict(py::arg("kind") = "cluster", py::arg("index") = cluster.index,
                    py::arg("folder") = cluster.folder, py::arg("status") = cluster.status,
                    py::arg("rmsd_mm") = cluster.rmsd_mm, py::arg("message") = cluster.message);
  });
}

void RegisterProgress(py::module_&) {}

}  // namespace invoc::python
