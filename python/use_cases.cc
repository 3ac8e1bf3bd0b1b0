// The use cases as Python functions: each loads its input as the command does (app/cmd_*.cc,
// through dsl/), runs the pipeline call with the GIL released and a PyObserver (progress.h), and
// returns a result object (results.h). Errors: invoc.InputError for bad input (located),
// ValueError for a bad method or option, RuntimeError for what cannot run.
#include <chrono>
#include <optional>
#include <utility>

#include <pybind11/stl.h>

#include "dsl/problem_loader.h"
#include "pipeline/identify_input.h"
#include "pipeline/method_registry.h"
#include "problems/tracking_source.h"
#include "python/results.h"
#include "solvers/sweep.h"

namespace invoc::python {
namespace {

using Clock = std::chrono::steady_clock;

/// The identify input of a problem: from its `source:` as `invoc identify` loads it
/// (pipeline::LoadIdentifyInput's steps on the loaded spec), or from a Recording in its place.
pipeline::IdentifyInput MakeInput(const dsl::ProblemSpec& spec,
                                  const std::optional<models::Recording>& given,
                                  const std::string& method) {
  models::ArmModel model = dsl::LoadProblemModel(spec);
  dsl::CheckAgainstModel(spec, model);
  problems::Trajectory trajectory;
  models::Recording recording;
  if (given) {
    recording = *given;
  } else {
    if (!spec.source)
      throw spec.ErrorAt(spec.root_where,
                         "the problem file: identify needs a 'source' (the recorded motion) or "
                         "a recording= argument");
    pipeline::LoadTrackingSource(spec, &trajectory, &recording);
  }
  return pipeline::MakeIdentifyInput(spec, std::move(model), std::move(trajectory),
                                     std::move(recording), method);
}

std::optional<models::Recording> ToRecording(const py::object& recording) {
  if (recording.is_none()) return std::nullopt;
  return recording.cast<const PyRecording&>().recording;
}

std::string RecordingName(const pipeline::IdentifyInput& input, bool given) {
  if (given) return "<numpy recording>";
  return input.spec.source ? input.spec.source->file : std::string();
}

/// Method options from a dict: numbers (int or float) and texts.
pipeline::MethodOptions ToMethodOptions(const py::object& options) {
  pipeline::MethodOptions out;
  if (options.is_none()) return out;
  for (const auto& [key, value] : options.cast<py::dict>()) {
    const std::string name = py::str(key);
    if (py::isinstance<py::str>(value))
      out[name] = pipeline::OptionValue(value.cast<std::string>());
    else if (py::isinstance<py::bool_>(value))
      throw py::type_error("method_options['" + name + "']: a number or a text, not a bool");
    else
      out[name] = pipeline::OptionValue(value.cast<double>());
  }
  return out;
}

/// Runs `body(out, observer)` with the GIL released and an ObserverT on `progress` (progress.h),
/// then sets the result's stopped_by: the frame of every use case but the sweep's.
template <class ObserverT, class Out, class Body>
py::object RunObserved(std::unique_ptr<Out> out, const py::object& progress, const Body& body) {
  ProgressSink sink(progress);
  ObserverT observer(sink);
  {
    py::gil_scoped_release release;
    body(*out, observer);
  }
  out->stopped_by = sink.stop();
  return py::cast(std::move(out));
}

py::object Solve(const py::object& problem, const py::object& progress) {
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<Problem> p = ToProblem(problem);
  auto out = std::make_unique<SolveOut>();
  out->file = p->label;
  return RunObserved<PyObserver<pipeline::Observer>>(
      std::move(out), progress, [&](SolveOut& o, pipeline::Observer& observer) {
        pipeline::SolveOptions options;
        options.started = started;
        models::ArmModel model = dsl::LoadProblemModel(p->spec);
        dsl::CheckAgainstModel(p->spec, model);
        const formulation::ReachingSpec reaching = dsl::MakeReachingSpec(p->spec, std::move(model));
        o.r = pipeline::Solve(p->spec, reaching, options, observer);
      });
}

py::object Identify(const py::object& problem, const py::object& recording,
                    const py::object& method, const py::object& method_options,
                    const py::object& bootstrap, int bootstrap_workers,
                    std::uint64_t bootstrap_seed, const py::object& progress) {
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<Problem> p = ToProblem(problem);
  const std::optional<models::Recording> given = ToRecording(recording);
  const std::string method_name = method.is_none() ? "" : method.cast<std::string>();
  pipeline::IdentifyOptions options;
  options.file = p->label;
  options.started = started;
  options.method_options = ToMethodOptions(method_options);
  if (!bootstrap.is_none()) {
    pipeline::BootstrapOptions b;
    b.replicas = bootstrap.cast<int>();
    b.jobs = bootstrap_workers;
    b.seed = bootstrap_seed;
    options.bootstrap = b;
  }
  return RunObserved<PyObserver<pipeline::Observer>>(
      std::make_unique<IdentifyOut>(), progress,
      [&](IdentifyOut& o, pipeline::Observer& observer) {
        auto input =
            std::make_shared<pipeline::IdentifyInput>(MakeInput(p->spec, given, method_name));
        options.recording_name = RecordingName(*input, given.has_value());
        o.r = pipeline::Identify(*input, options, observer);
        o.input = std::move(input);
      });
}

py::object Sweep(const py::object& problem, const py::object& recording, int inits,
                 const std::string& init, std::uint64_t seed, const py::object& starts,
                 int workers, double cluster_tolerance, const py::object& method_options,
                 const py::object& progress) {
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<Problem> p = ToProblem(problem);
  const std::optional<models::Recording> given = ToRecording(recording);
  auto out = std::make_unique<SweepOut>();
  const solvers::SweepInit kind = solvers::ParseSweepInit(init);  // ValueError when unknown
  pipeline::SweepOptions options;
  options.workers = workers;
  options.cluster_tolerance = cluster_tolerance;
  options.method_options = ToMethodOptions(method_options);
  const std::size_t terms = p->spec.costs.size();
  if (!starts.is_none()) out->starts = ToRows(starts, "starts", static_cast<py::ssize_t>(terms));
  ProgressSink sink(progress);
  PySweepObserver observer(sink);
  {
    py::gil_scoped_release release;
    auto input = std::make_shared<pipeline::IdentifyInput>(MakeInput(p->spec, given, ""));
    if (out->starts.empty())
      out->starts = solvers::SweepStarts(kind, static_cast<int>(terms), inits, seed);
    try {
      out->r = pipeline::Sweep(*input, out->starts, options, observer);
    } catch (const std::runtime_error&) {
      if (!sink.stopped()) throw;
    }
    out->input = std::move(input);
  }
  // A stop from Python ends a sweep at once (its running workers killed): the exception is
  // raised here, as a sweep has no last iterate to return.
  if (sink.stopped()) sink.Reraise();
  out->info.file = p->label;
  out->info.init = starts.is_none() ? solvers::SweepInitName(kind) : "given";
  out->info.seed = seed;
  out->info.cluster_tolerance = cluster_tolerance;
  out->info.total_s = std::chrono::duration<double>(Clock::now() - started).count();
  return py::cast(std::move(out));
}

py::object Transfer(const py::object& problem, const py::object& progress) {
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<Problem> p = ToProblem(problem);
  auto out = std::make_unique<TransferOut>();
  out->file = p->label;
  return RunObserved<PyObserver<pipeline::Observer>>(
      std::move(out), progress, [&](TransferOut& o, pipeline::Observer& observer) {
        o.input = pipeline::LoadTransferInput(p->spec);
        o.r = pipeline::Transfer(o.input, pipeline::TransferOptions{}, observer);
        o.total_s = std::chrono::duration<double>(Clock::now() - started).count();
      });
}

py::object Cluster(const py::object& file, int threads, const py::object& progress) {
  const std::string path = ToPath(file);
  auto out = std::make_unique<ClusterOut>();
  out->file = path;
  return RunObserved<PyObserver<pipeline::Observer>>(
      std::move(out), progress, [&](ClusterOut& o, pipeline::Observer& observer) {
        pipeline::ClusterOptions options;
        options.threads = threads;
        const dsl::ClusterFileSpec spec = dsl::LoadClusterFile(path);
        o.title = spec.title;
        o.r = pipeline::Cluster(spec, problems::LoadTrackingSource(spec.tracking), options,
                                observer);
      });
}

py::object Synthesize(const py::object& file, const py::object& progress) {
  const std::string path = ToPath(file);
  auto out = std::make_unique<SynthOut>();
  out->file = path;
  return RunObserved<PyObserver<pipeline::Observer>>(
      std::move(out), progress, [&](SynthOut& o, pipeline::Observer& observer) {
        o.spec = dsl::LoadSynthFile(path);
        o.r = pipeline::Synthesize(o.spec, pipeline::SynthesizeOptions{}, observer);
      });
}

py::object Sparsity(const py::object& file, const py::object& cases, bool orderings) {
  const std::string path = ToPath(file);
  pipeline::SparsityOptions options;
  options.orderings = orderings;
  if (!cases.is_none()) {
    for (const py::handle c : cases) {
      const auto pair = c.cast<std::pair<int, std::string>>();
      pipeline::SparsityCase sc;
      sc.intervals = pair.first;
      sc.scheme = core::ParseScheme(pair.second);
      options.cases.push_back(sc);
    }
  }
  auto out = std::make_unique<SparsityOut>();
  out->file = path;
  {
    py::gil_scoped_release release;
    const pipeline::SparsityInput input = pipeline::LoadSparsityInput(path);
    out->r = pipeline::Sparsity(input, options);
  }
  return py::cast(std::move(out));
}

py::object KitchenPipeline(const py::object& file, int threads, const py::object& progress) {
  const std::string path = ToPath(file);
  auto out = std::make_unique<KitchenOut>();
  out->file = path;
  return RunObserved<PyKitchenObserver>(
      std::move(out), progress, [&](KitchenOut& o, PyKitchenObserver& observer) {
        pipeline::KitchenPipelineInput input = pipeline::LoadKitchenPipelineInput(path);
        pipeline::KitchenPipelineOptions options;
        options.threads = threads;
        o.r = pipeline::RunKitchenPipeline(input, options, observer);
        o.spec = std::move(input.spec);
        o.files = std::move(observer.files);
      });
}

constexpr const char* kProgressDoc =
    "progress: None or a callable called with one dict per event: {'kind': 'iteration',\n"
    "  'iteration', 'objective', 'inf_pr', 'inf_du', 'restoration'} per Ipopt iteration,\n"
    "  {'kind': 'run', 'index', 'total', 'status', 'objective', 'seconds', 'detail'} per run,\n"
    "  {'kind': 'stage', 'stage', 'detail'}, {'kind': 'warning', 'text'}. The GIL is released\n"
    "  during the run and re-acquired for each call. If it raises (or returns False), or Ctrl-C\n"
    "  arrives, the solve stops at the next iteration with status 'user_stop' and the exception\n"
    "  in result.stopped_by.";

}  // namespace

void RegisterUseCases(py::module_& m) {
  m.def("solve", &Solve, py::arg("problem"), py::kw_only(), py::arg("progress") = py::none(),
        (std::string("solve(problem, *, progress=None) -> SolveResult\n\n"
                     "The optimal reaching motion for the problem's weights (`invoc solve`).\n"
                     "problem: an invoc.Problem, a path, or a dict of problem-file keys.\n") +
         kProgressDoc).c_str());
  m.def("identify", &Identify, py::arg("problem"), py::kw_only(),
        py::arg("recording") = py::none(), py::arg("method") = py::none(),
        py::arg("method_options") = py::none(), py::arg("bootstrap") = py::none(),
        py::arg("bootstrap_workers") = 1, py::arg("bootstrap_seed") = 1,
        py::arg("progress") = py::none(),
        (std::string("identify(problem, *, recording=None, method=None, method_options=None,\n"
                     "         bootstrap=None, bootstrap_workers=1, bootstrap_seed=1,\n"
                     "         progress=None) -> IdentifyResult\n\n"
                     "The convex combination of the problem's cost terms whose optimal motion\n"
                     "reproduces a recording best (`invoc identify`). recording: an\n"
                     "invoc.Recording in place of the problem's `source:`. method: 'kkt',\n"
                     "'nested', 'nested-gradient' (default: identify.method of the problem).\n"
                     "method_options: {name: value} on top of the identify block's.\n"
                     "bootstrap: R replicas of the identified motion with fresh noise identified\n"
                     "again on bootstrap_workers forked processes (--bootstrap R).\n") +
         kProgressDoc).c_str());
  m.def("sweep", &Sweep, py::arg("problem"), py::kw_only(), py::arg("recording") = py::none(),
        py::arg("inits") = 8, py::arg("init") = "vertices", py::arg("seed") = 1,
        py::arg("starts") = py::none(), py::arg("workers") = 1,
        py::arg("cluster_tolerance") = 1e-3, py::arg("method_options") = py::none(),
        py::arg("progress") = py::none(),
        (std::string("sweep(problem, *, recording=None, inits=8, init='vertices', seed=1,\n"
                     "      starts=None, workers=1, cluster_tolerance=1e-3, method_options=None,\n"
                     "      progress=None) -> SweepResult\n\n"
                     "The identification from many initial weights (`invoc sweep`), on `workers`\n"
                     "forked processes. init: 'vertices', 'centre', 'random', 'grid' (with inits\n"
                     "and seed as --inits and --seed), or starts: an (runs, terms) array.\n"
                     "A stop from progress (an exception, False, Ctrl-C) ends the sweep at the\n"
                     "next finished run and raises that exception.\n") +
         kProgressDoc).c_str());
  m.def("transfer", &Transfer, py::arg("problem"), py::kw_only(), py::arg("progress") = py::none(),
        (std::string("transfer(problem, *, progress=None) -> TransferResult\n\n"
                     "The problem's weights on a robot arm (`invoc transfer`, docs/transfer.md).\n") +
         kProgressDoc).c_str());
  m.def("cluster", &Cluster, py::arg("file"), py::kw_only(), py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        "cluster(file, *, threads=0, progress=None) -> ClusterResult\n\n"
        "The motions of a cluster file's tracking source grouped by DTW (`invoc cluster`).");
  m.def("synthesize", &Synthesize, py::arg("file"), py::kw_only(), py::arg("progress") = py::none(),
        (std::string("synthesize(file, *, progress=None) -> SynthesizeResult\n\n"
                     "A synthetic kitchen set from a synth file (`invoc synth`).\n") +
         kProgressDoc).c_str());
  m.def("sparsity", &Sparsity, py::arg("file"), py::kw_only(), py::arg("cases") = py::none(),
        py::arg("orderings") = true,
        "sparsity(file, *, cases=None, orderings=True) -> SparsityResult\n\n"
        "Where the non-zeros of the forward and KKT NLPs come from (`invoc sparsity`). cases:\n"
        "[(intervals, scheme), ...] (default: the file's own); orderings=False counts non-zeros\n"
        "only.");
  m.def("kitchen_pipeline", &KitchenPipeline, py::arg("file"), py::kw_only(),
        py::arg("threads") = 0, py::arg("progress") = py::none(),
        (std::string("kitchen_pipeline(file, *, threads=0, progress=None) -> KitchenPipelineResult\n\n"
                     "tracking -> cluster -> identify per cluster (`invoc pipeline`). Progress\n"
                     "also gets {'kind': 'cluster', 'index', 'folder', 'status', 'rmsd_mm',\n"
                     "'message'} as each cluster is done.\n") +
         kProgressDoc).c_str());
  m.def("method_names", &pipeline::MethodNames, "The registered identification methods.");
}

}  // namespace invoc::python
