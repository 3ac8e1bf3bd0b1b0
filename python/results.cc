// The result objects (results.h) as Python classes: attributes, numpy arrays, write(folder).
#include <cmath>
#include <limits>
#include <utility>

#include <pybind11/stl.h>

#include "pipeline/method_registry.h"
#include "python/results.h"
#include "report/cluster_result.h"
#include "report/identify_result.h"
#include "report/kitchen_pipeline_result.h"
#include "report/result_files.h"
#include "report/solve_result.h"
#include "report/sparsity_result.h"
#include "report/synth_result.h"
#include "report/transfer_result.h"
#include "report/weight_uncertainty_result.h"
#include "formulation/motion_resample.h"
#include "solvers/sweep.h"

namespace invoc::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::dict NlpDict(const solvers::NlpSize& n) {
  return py::dict(py::arg("variables") = n.variables, py::arg("constraints") = n.constraints,
                  py::arg("jacobian_nnz") = n.jacobian_nnz, py::arg("hessian_nnz") = n.hessian_nnz);
}

/// The solver's report as result.json's contract keys name it.
py::dict ReportDict(const solvers::SolveReport& r) {
  return py::dict(py::arg("status") = r.status, py::arg("message") = r.message,
                  py::arg("iterations") = r.iterations, py::arg("objective") = r.objective,
                  py::arg("constraint_violation") = r.constraint_violation,
                  py::arg("point") = r.last_iterate ? "last_iterate" : "initial_guess",
                  py::arg("nlp") = NlpDict(r.nlp));
}

py::dict IdentifiabilityDict(const formulation::IdentifiabilityReport& r) {
  return py::dict(py::arg("terms") = r.terms, py::arg("condition_number") = r.condition_number,
                  py::arg("weak_direction") = Vector(r.weak_direction),
                  py::arg("singular_values") = Vector(r.singular_values),
                  py::arg("simplex_singular_values") = Vector(r.simplex_singular_values),
                  py::arg("gradient_norms") = Vector(r.gradient_norms),
                  py::arg("projected_norms") = Vector(r.projected_norms),
                  py::arg("cosines") = Matrix(r.cosines, static_cast<py::ssize_t>(r.terms.size())),
                  py::arg("warnings") = r.warnings);
}

/// A result.json object as Python dicts and lists (through the json module: the same keys and
/// numbers as the file, null as None).
py::object JsonObject(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::dict MethodFiguresDict(const pipeline::MethodFigures& figures) {
  py::dict d;
  for (const pipeline::MethodFigure& f : figures.list()) {
    switch (f.kind) {
      case pipeline::MethodFigure::Kind::kNumber: d[py::str(f.name)] = f.number; break;
      case pipeline::MethodFigure::Kind::kInteger: d[py::str(f.name)] = f.integer; break;
      case pipeline::MethodFigure::Kind::kText: d[py::str(f.name)] = f.text; break;
      case pipeline::MethodFigure::Kind::kNull: d[py::str(f.name)] = py::none(); break;
    }
  }
  return d;
}

/// A sampled trajectory (transfer reference or execution): t (N,), q and qd (N, joints).
py::dict SampledDict(const problems::SampledTrajectory& s, std::size_t joints,
                     const std::vector<Eigen::Vector3d>& hand) {
  const auto cols = static_cast<py::ssize_t>(joints);
  return py::dict(py::arg("dt") = s.dt, py::arg("time") = Vector(s.t),
                  py::arg("q") = Matrix(s.q, cols), py::arg("qd") = Matrix(s.qd, cols),
                  py::arg("hand") = Matrix3(hand));
}

py::dict SweepRunDict(const solvers::SweepRun& run) {
  return py::dict(py::arg("index") = run.index,
                  py::arg("initial_weights") = Vector(run.initial_weights),
                  py::arg("final_weights") = Vector(run.final_weights),
                  py::arg("status") = run.status, py::arg("message") = run.message,
                  py::arg("success") = run.success, py::arg("iterations") = run.iterations,
                  py::arg("objective") = run.objective, py::arg("rmsd_mm") = run.rmsd_mm,
                  py::arg("seconds") = run.seconds, py::arg("attempts") = run.attempts);
}

/// One column of the runs (runs × terms; NaN rows for runs without final weights).
Array SweepWeights(const SweepOut& s, bool final_weights) {
  const std::size_t k = s.r.terms.size();
  std::vector<std::vector<double>> rows;
  for (const solvers::SweepRun& run : s.r.runs) {
    const std::vector<double>& w = final_weights ? run.final_weights : run.initial_weights;
    rows.push_back(w.size() == k ? w : std::vector<double>(k, kNaN));
  }
  return Matrix(rows, static_cast<py::ssize_t>(k));
}

py::dict KitchenClusterDict(const pipeline::KitchenCluster& c) {
  return py::dict(py::arg("index") = c.index, py::arg("folder") = c.folder,
                  py::arg("size") = c.size, py::arg("representative") = c.representative,
                  py::arg("members") = c.members, py::arg("terms") = c.terms,
                  py::arg("weights") = Vector(c.weights), py::arg("rmsd_mm") = c.rmsd_mm,
                  py::arg("status") = c.status, py::arg("message") = c.message,
                  py::arg("converged") = c.converged, py::arg("iterations") = c.iterations,
                  py::arg("time_s") = c.time_s, py::arg("type") = c.type,
                  py::arg("type_count") = c.type_count,
                  py::arg("true_weights") =
                      c.has_true_weights ? py::object(Vector(c.true_weights)) : py::none(),
                  py::arg("l1_error") = c.has_true_weights ? c.l1_error : kNaN);
}

py::dict SparsityReportDict(const solvers::SparsityReport& r) {
  return py::dict(py::arg("name") = r.name, py::arg("variables") = r.variables,
                  py::arg("constraints") = r.constraints,
                  py::arg("equality_constraints") = r.equality_constraints,
                  py::arg("fixed_variables") = r.fixed_variables,
                  py::arg("jacobian_nnz") = r.jacobian_nnz, py::arg("hessian_nnz") = r.hessian_nnz,
                  py::arg("ipopt_equality_jacobian_nnz") = r.ipopt_equality_jacobian_nnz,
                  py::arg("ipopt_inequality_jacobian_nnz") = r.ipopt_inequality_jacobian_nnz,
                  py::arg("ipopt_hessian_nnz") = r.ipopt_hessian_nnz);
}

/// The attributes every solving result shares: status, message, stopped_by, warnings.
template <class Out>
void AddCommon(py::class_<Out>& c) {
  c.def_property_readonly("stopped_by", [](const Out& o) { return o.stopped_by; },
                          "the exception that stopped the run from the progress callable "
                          "(KeyboardInterrupt for Ctrl-C), or None");
  c.def_property_readonly("warnings", [](const Out& o) { return o.r.warnings; });
}

/// (N, joints) rows of a motion, or None where the motion does not carry them.
py::object JointRows(const MotionOut& o, const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) return py::none();
  return Matrix(rows, static_cast<py::ssize_t>(o.joints.size()));
}

}  // namespace

py::object MotionObject(const formulation::Motion& motion, const std::vector<std::string>& joints) {
  return py::cast(MotionOut{motion, joints});
}

py::object RecordingObject(const models::Recording& recording) {
  return py::cast(PyRecording{recording});
}

void RegisterResults(py::module_& m) {
  // A motion at the nodes. New fields of formulation::Motion become properties here.
  py::class_<MotionOut>(m, "Motion",
                        "A motion at the OCP's nodes: time (N,) s, q, qd, qdd, qddd (N, joints) "
                        "rad, rad/s, ..., tau (N, joints) N m, muscle forces (N, pairs) N, and "
                        "each named point's path (N, 3) m and velocity in the model's base frame.")
      .def_property_readonly("time", [](const MotionOut& o) { return Vector(o.motion.t); })
      .def_property_readonly("q", [](const MotionOut& o) {
        return Matrix(o.motion.q, static_cast<py::ssize_t>(o.joints.size()));
      })
      .def_property_readonly("joint_names", [](const MotionOut& o) { return o.joints; })
      .def_property_readonly("points",
                             [](const MotionOut& o) {
                               py::dict d;
                               for (const auto& [name, rows] : o.motion.points)
                                 d[py::str(name)] = Matrix(rows, 3);
                               return d;
                             },
                             "point name -> (N, 3) positions (m)")
      .def_property_readonly("hand",
                             [](const MotionOut& o) -> py::object {
                               auto it = o.motion.points.find("hand");
                               if (it == o.motion.points.end()) return py::none();
                               return Matrix(it->second, 3);
                             },
                             "(N, 3) hand path (m), or None when the model has no 'hand' point")
      .def_property_readonly("elbow",
                             [](const MotionOut& o) -> py::object {
                               auto it = o.motion.points.find("elbow");
                               if (it == o.motion.points.end()) return py::none();
                               return Matrix(it->second, 3);
                             },
                             "(N, 3) elbow path (m), or None when the model has no 'elbow' point")
      .def_property_readonly("qd", [](const MotionOut& o) { return JointRows(o, o.motion.qd); },
                             "(N, joints) joint velocities (rad/s), or None")
      .def_property_readonly("qdd", [](const MotionOut& o) { return JointRows(o, o.motion.qdd); },
                             "(N, joints) joint accelerations (rad/s^2), or None")
      .def_property_readonly("qddd", [](const MotionOut& o) { return JointRows(o, o.motion.qddd); },
                             "(N, joints) joint jerks (rad/s^3), or None")
      .def_property_readonly("tau", [](const MotionOut& o) { return JointRows(o, o.motion.tau); },
                             "(N, joints) joint torques ID(q, qd, qdd) (N m), or None")
      .def_property_readonly("muscle_names", [](const MotionOut& o) { return o.motion.muscle_names; })
      .def_property_readonly("forces",
                             [](const MotionOut& o) -> py::object {
                               if (o.motion.forces.empty()) return py::none();
                               return Matrix(o.motion.forces,
                                             static_cast<py::ssize_t>(o.motion.muscle_names.size()));
                             },
                             "(N, muscle pairs) signed net muscle forces (N), or None")
      .def_property_readonly("point_velocities",
                             [](const MotionOut& o) {
                               py::dict d;
                               for (const auto& [name, rows] : o.motion.point_velocities)
                                 d[py::str(name)] = Matrix(rows, 3);
                               return d;
                             },
                             "point name -> (N, 3) velocities (m/s)")
      .def("resample",
           [](const MotionOut& o, double dt) {
             return MotionObject(formulation::ResampleMotion(o.motion, dt), o.joints);
           },
           py::arg("dt"),
           "The motion at t0 + j*dt (s): each quantity cubic Hermite between the nodes with its "
           "derivative where the motion has it, else linear (trajectory_uniform.csv, "
           "docs/report.md). ValueError for a bad dt.")
      .def("__len__", [](const MotionOut& o) { return o.motion.t.size(); });

  py::class_<SolveOut> solve(m, "SolveResult", "The result of invoc.solve (pipeline::Solve).");
  AddCommon(solve);
  solve.def_property_readonly("status", [](const SolveOut& o) { return o.r.status; })
      .def_property_readonly("message", [](const SolveOut& o) { return o.r.message; })
      .def_property_readonly("solved", [](const SolveOut& o) { return o.r.solved(); })
      .def_property_readonly("iterations", [](const SolveOut& o) { return o.r.iterations; })
      .def_property_readonly("objective", [](const SolveOut& o) { return o.r.report.objective; })
      .def_property_readonly("report", [](const SolveOut& o) { return ReportDict(o.r.report); })
      .def_property_readonly("model", [](const SolveOut& o) { return o.r.model; })
      .def_property_readonly("joint_names", [](const SolveOut& o) { return o.r.joint_names; })
      .def_property_readonly("intervals", [](const SolveOut& o) { return o.r.intervals; })
      .def_property_readonly("duration", [](const SolveOut& o) { return o.r.duration; },
                             "s: the motion's (with a free final time, the solution's T)")
      .def_property_readonly("duration_free", [](const SolveOut& o) { return o.r.duration_free; })
      .def_property_readonly("initial_duration", [](const SolveOut& o) { return o.r.initial_duration; })
      .def_property_readonly("shortest_duration", [](const SolveOut& o) -> py::object {
        if (!o.r.shortest_duration || !o.r.shortest_duration->found) return py::none();
        return py::float_(o.r.shortest_duration->seconds);
      }, "after an infeasible fixed-duration solve: the minimum-time solve's duration (s), else None")
      .def_property_readonly("terms", [](const SolveOut& o) { return o.r.terms; })
      .def_property_readonly("weights", [](const SolveOut& o) { return Vector(o.r.weights); })
      .def_property_readonly("term_values", [](const SolveOut& o) { return Vector(o.r.term_values); })
      .def_property_readonly("references", [](const SolveOut& o) { return Vector(o.r.references); })
      .def_property_readonly("start_q", [](const SolveOut& o) { return Vector(o.r.start_q); })
      .def_property_readonly("goal_q", [](const SolveOut& o) { return Vector(o.r.goal_q); })
      .def_property_readonly("motion",
                             [](const SolveOut& o) { return MotionObject(o.r.motion, o.r.joint_names); })
      .def_property_readonly("timing", [](const SolveOut& o) {
        return py::dict(py::arg("total_s") = o.r.timing.total_s, py::arg("setup_s") = o.r.timing.setup_s,
                        py::arg("solver_s") = o.r.timing.solver_s,
                        py::arg("function_evaluations_s") = o.r.timing.function_evaluations_s);
      })
      .def("write", [](const SolveOut& o, const py::object& folder) {
        report::WriteSolveResult(ToPath(folder), o.r, o.file);
      }, py::arg("folder"), "Writes result.json, trajectory.csv and hand.svg as `invoc solve`.");

  py::class_<IdentifyOut> ident(m, "IdentifyResult",
                                "The result of invoc.identify (pipeline::Identify).");
  AddCommon(ident);
  ident.def_property_readonly("status", [](const IdentifyOut& o) { return o.r.report.status; })
      .def_property_readonly("message", [](const IdentifyOut& o) { return o.r.report.message; })
      .def_property_readonly("converged", [](const IdentifyOut& o) { return o.r.converged; })
      .def_property_readonly("method", [](const IdentifyOut& o) { return o.r.method; })
      .def_property_readonly("count_word", [](const IdentifyOut& o) { return o.r.count_word; },
                             "what iterations counts: 'iterations' or 'evaluations'")
      .def_property_readonly("iterations", [](const IdentifyOut& o) { return o.r.report.iterations; })
      .def_property_readonly("objective", [](const IdentifyOut& o) { return o.r.report.objective; },
                             "the upper-level objective D (mm^2) as the method reports it")
      .def_property_readonly("report", [](const IdentifyOut& o) { return ReportDict(o.r.report); })
      .def_property_readonly("terms", [](const IdentifyOut& o) { return o.r.terms; })
      .def_property_readonly("initial_weights",
                             [](const IdentifyOut& o) { return Vector(o.r.initial_weights); })
      .def_property_readonly("weights", [](const IdentifyOut& o) { return Vector(o.r.weights); })
      .def_property_readonly("rmsd_mm", [](const IdentifyOut& o) { return o.r.rmsd_mm; })
      .def_property_readonly("fit_residual_mm", [](const IdentifyOut& o) { return o.r.fit_residual_mm; })
      .def_property_readonly("single_term_rmsd_mm",
                             [](const IdentifyOut& o) { return Vector(o.r.single_term_rmsd_mm); })
      .def_property_readonly("single_term_status",
                             [](const IdentifyOut& o) { return o.r.single_term_status; })
      .def_property_readonly("term_values", [](const IdentifyOut& o) { return Vector(o.r.term_values); })
      .def_property_readonly("references", [](const IdentifyOut& o) { return Vector(o.r.references); })
      .def_property_readonly("start_q", [](const IdentifyOut& o) { return Vector(o.r.start_q); })
      .def_property_readonly("goal_q", [](const IdentifyOut& o) { return Vector(o.r.goal_q); })
      .def_property_readonly("motion", [](const IdentifyOut& o) {
        return MotionObject(o.r.motion, o.input->model.ActiveJointNames());
      }, "the identified motion")
      .def_property_readonly("recording",
                             [](const IdentifyOut& o) { return RecordingObject(o.input->recording); },
                             "the recording as read")
      .def_property_readonly("smoothed",
                             [](const IdentifyOut& o) { return RecordingObject(o.input->smoothed); },
                             "the recording after identify.smoothing (what is compared)")
      .def_property_readonly("identifiability",
                             [](const IdentifyOut& o) { return IdentifiabilityDict(o.r.identifiability); })
      .def_property_readonly("method_figures",
                             [](const IdentifyOut& o) { return MethodFiguresDict(o.r.method_figures); })
      .def_property_readonly("weight_uncertainty",
                             [](const IdentifyOut& o) {
                               return JsonObject(report::WeightUncertaintyJson(o.r.weight_uncertainty));
                             },
                             "result.json's weight_uncertainty: the linearised 95 % region")
      .def_property_readonly("weight_bootstrap",
                             [](const IdentifyOut& o) -> py::object {
                               if (!o.r.bootstrap) return py::none();
                               return JsonObject(report::WeightBootstrapJson(*o.r.bootstrap,
                                                                             o.r.weight_uncertainty));
                             },
                             "result.json's weight_bootstrap (identify(bootstrap=R)), or None")
      .def_property_readonly("bootstrap_weights",
                             [](const IdentifyOut& o) -> py::object {
                               if (!o.r.bootstrap || o.r.bootstrap->weights.empty()) return py::none();
                               return Matrix(o.r.bootstrap->weights,
                                             static_cast<py::ssize_t>(o.r.weights.size()));
                             },
                             "(converged replicas, terms) the bootstrap's cloud, or None")
      .def_property_readonly("range_warnings", [](const IdentifyOut& o) { return o.r.range_warnings; })
      .def_property_readonly("timing", [](const IdentifyOut& o) {
        const pipeline::IdentifyTiming& t = o.r.timing;
        return py::dict(py::arg("total_s") = t.total_s, py::arg("setup_s") = t.setup_s,
                        py::arg("solver_s") = t.solver_s,
                        py::arg("function_evaluations_s") = t.function_evaluations_s,
                        py::arg("identifiability_s") = t.identifiability_s,
                        py::arg("single_terms_s") = t.single_terms_s);
      })
      .def("write", [](const IdentifyOut& o, const py::object& folder) {
        report::WriteIdentifyResult(ToPath(folder), *o.input, o.r);
      }, py::arg("folder"),
      "Writes result.json, trajectory.csv, paths.svg and single_terms.svg as `invoc identify`.");

  py::class_<SweepOut> sweep(m, "SweepResult", "The result of invoc.sweep (pipeline::Sweep).");
  AddCommon(sweep);
  sweep.def_property_readonly("status", [](const SweepOut& o) { return o.r.status; })
      .def_property_readonly("message", [](const SweepOut& o) { return o.r.message; })
      .def_property_readonly("terms", [](const SweepOut& o) { return o.r.terms; })
      .def_property_readonly("total", [](const SweepOut& o) { return o.r.total; })
      .def_property_readonly("done", [](const SweepOut& o) { return o.r.done; })
      .def_property_readonly("succeeded", [](const SweepOut& o) { return o.r.succeeded; })
      .def_property_readonly("crashed", [](const SweepOut& o) { return o.r.crashed; })
      .def_property_readonly("iterations", [](const SweepOut& o) { return o.r.iterations; })
      .def_property_readonly("runs", [](const SweepOut& o) {
        py::list l;
        for (const solvers::SweepRun& run : o.r.runs) l.append(SweepRunDict(run));
        return l;
      }, "every finished run as a dict, by index")
      .def_property_readonly("initial_weights", [](const SweepOut& o) { return SweepWeights(o, false); },
                             "(runs, terms) starts")
      .def_property_readonly("final_weights", [](const SweepOut& o) { return SweepWeights(o, true); },
                             "(runs, terms) weights found (NaN rows where a run gave none)")
      .def_property_readonly("objectives", [](const SweepOut& o) {
        std::vector<double> v;
        for (const solvers::SweepRun& run : o.r.runs) v.push_back(run.objective);
        return Vector(v);
      }, "(runs,) upper-level objective D (mm^2)")
      .def_property_readonly("rmsd_mm", [](const SweepOut& o) {
        std::vector<double> v;
        for (const solvers::SweepRun& run : o.r.runs) v.push_back(run.rmsd_mm);
        return Vector(v);
      }, "(runs,) RMSD (mm)")
      .def_property_readonly("run_status", [](const SweepOut& o) {
        std::vector<std::string> v;
        for (const solvers::SweepRun& run : o.r.runs) v.push_back(run.status);
        return v;
      })
      .def_property_readonly("solutions", [](const SweepOut& o) {
        py::list l;
        for (const solvers::SweepSolution& s : o.r.solutions)
          l.append(py::dict(py::arg("weights") = Vector(s.weights), py::arg("spread") = Vector(s.spread),
                            py::arg("objective") = s.objective, py::arg("rmsd_mm") = s.rmsd_mm,
                            py::arg("runs") = s.runs));
        return l;
      }, "distinct local solutions, best first")
      .def_property_readonly("timing", [](const SweepOut& o) {
        const pipeline::SweepTiming& t = o.r.timing;
        return py::dict(py::arg("total_s") = t.total_s, py::arg("setup_s") = t.setup_s,
                        py::arg("solver_s") = t.solver_s, py::arg("wall_s") = t.wall_s);
      })
      .def("write", [](const SweepOut& o, const py::object& folder) {
        const std::string dir = ToPath(folder);
        // results.jsonl as the command keeps it (a fresh journal with every run), then the
        // summary. The journal's identity is empty: `invoc sweep --resume` cannot continue it.
        std::filesystem::create_directories(dir);
        solvers::SweepOptions jopts;
        jopts.overwrite = true;
        solvers::SweepJournalWriter journal((std::filesystem::path(dir) / "results.jsonl").string(),
                                            o.starts, jopts);
        for (const solvers::SweepRun& run : o.r.runs) journal.Append(run);
        report::WriteSweepResult(dir, *o.input, o.r, o.info);
      }, py::arg("folder"), "Writes results.jsonl, result.json and weights.svg as `invoc sweep`.");

  py::class_<TransferOut> transfer(m, "TransferResult",
                                   "The result of invoc.transfer (pipeline::Transfer).");
  AddCommon(transfer);
  transfer.def_property_readonly("status", [](const TransferOut& o) { return o.r.status; })
      .def_property_readonly("message", [](const TransferOut& o) { return o.r.message; })
      .def_property_readonly("ok", [](const TransferOut& o) { return o.r.ok(); })
      .def_property_readonly("report", [](const TransferOut& o) { return ReportDict(o.r.search.report); },
                             "the last round's solver report")
      .def_property_readonly("duration", [](const TransferOut& o) { return o.r.search.duration; })
      .def_property_readonly("initial_duration", [](const TransferOut& o) { return o.r.initial_duration; })
      .def_property_readonly("rounds", [](const TransferOut& o) { return o.r.search.rounds.size(); },
                             "1: the transfer solves once, the duration free or fixed")
      .def_property_readonly("duration_mode",
                             [](const TransferOut& o) { return o.r.free_duration ? "free" : "fixed"; })
      .def_property_readonly("time_weight", [](const TransferOut& o) { return o.r.time_weight; },
                             "the cost of time's weight (free duration)")
      .def_property_readonly("binding_limit",
                             [](const TransferOut& o) {
                               const pipeline::LimitCloseness& c = o.r.binding;
                               return py::dict(py::arg("kind") = c.kind, py::arg("ratio") = c.ratio,
                                               py::arg("joint") = c.joint,
                                               py::arg("value") = c.value,
                                               py::arg("limit") = c.limit);
                             },
                             "the limit that binds (result.json binding_limit): kind "
                             "('velocity', 'position', 'torque' or 'none'), joint, value / limit "
                             "= ratio")
      .def_property_readonly("iterations", [](const TransferOut& o) { return o.r.iterations_total; })
      .def_property_readonly("robot", [](const TransferOut& o) { return o.r.robot; })
      .def_property_readonly("joint_names", [](const TransferOut& o) { return o.r.joints; })
      .def_property_readonly("velocity_limits", [](const TransferOut& o) { return Vector(o.r.velocity_limits); })
      .def_property_readonly("start_q", [](const TransferOut& o) { return Vector(o.r.start_q); })
      .def_property_readonly("goal_q", [](const TransferOut& o) { return Vector(o.r.goal_q); })
      .def_property_readonly("terms", [](const TransferOut& o) { return o.r.term_names; })
      .def_property_readonly("weights", [](const TransferOut& o) { return Vector(o.r.weights); })
      .def_property_readonly("term_values", [](const TransferOut& o) { return Vector(o.r.term_values); })
      .def_property_readonly("motion", [](const TransferOut& o) { return MotionObject(o.r.motion, o.r.joints); })
      .def_property_readonly("reference", [](const TransferOut& o) {
        return SampledDict(o.r.reference, o.r.joints.size(), o.r.reference_hand);
      }, "the reference at the controller rate: dt, time, q, qd, hand")
      .def_property_readonly("executed", [](const TransferOut& o) {
        return SampledDict(o.r.executed, o.r.joints.size(), o.r.executed_hand);
      }, "the simulated P controller's execution: dt, time, q, qd, hand")
      .def_property_readonly("within_limits", [](const TransferOut& o) { return o.r.within_limits; })
      .def_property_readonly("planned_goal_error", [](const TransferOut& o) { return o.r.planned_goal_error; })
      .def_property_readonly("executed_goal_error", [](const TransferOut& o) { return o.r.executed_goal_error; })
      .def("write", [](const TransferOut& o, const py::object& folder) {
        report::WriteTransferResult(ToPath(folder), o.input, o.r, o.file, o.total_s);
      }, py::arg("folder"),
      "Writes result.json, trajectory.csv, reference_<rate>hz.csv, execution.csv and transfer.svg.");

  py::class_<ClusterOut> cluster(m, "ClusterResult",
                                 "The result of invoc.cluster (pipeline::Cluster).");
  AddCommon(cluster);
  cluster.def_property_readonly("status", [](const ClusterOut& o) { return o.r.status; })
      .def_property_readonly("k", [](const ClusterOut& o) { return o.r.k(); })
      .def_property_readonly("k_chosen_by", [](const ClusterOut& o) { return o.r.k_chosen_by; })
      .def_property_readonly("names", [](const ClusterOut& o) {
        std::vector<std::string> v;
        for (const problems::NamedRecording& n : o.r.motions) v.push_back(n.name);
        return v;
      }, "the motions' names, in the source's order")
      .def_property_readonly("motions", [](const ClusterOut& o) {
        py::list l;
        for (const problems::NamedRecording& n : o.r.motions) l.append(RecordingObject(n.recording));
        return l;
      })
      .def_property_readonly("labels", [](const ClusterOut& o) { return o.r.clusters.labels; })
      .def_property_readonly("sizes", [](const ClusterOut& o) { return o.r.clusters.sizes; })
      .def_property_readonly("silhouette", [](const ClusterOut& o) { return o.r.clusters.silhouette; })
      .def_property_readonly("medoids", [](const ClusterOut& o) { return o.r.clusters.medoids; })
      .def_property_readonly("inertia", [](const ClusterOut& o) { return o.r.clusters.inertia; })
      .def_property_readonly("distances", [](const ClusterOut& o) {
        const problems::DistanceMatrix& d = o.r.clusters.distances;
        const auto n = static_cast<py::ssize_t>(d.n);
        Array a({n, n});
        std::copy(d.values.begin(), d.values.end(), a.mutable_data());
        return a;
      }, "(N, N) DTW distances (m)")
      .def_property_readonly("representatives", [](const ClusterOut& o) {
        py::list l;
        for (const models::Recording& r : o.r.representatives) l.append(RecordingObject(r));
        return l;
      })
      .def("write", [](const ClusterOut& o, const py::object& folder) {
        report::WriteClusterResult(ToPath(folder), o.r, o.file, o.title);
      }, py::arg("folder"),
      "Writes clusters.csv, distances.csv, cluster_<c>.csv, clusters.svg and result.json.");

  py::class_<SynthOut> synth(m, "SynthesizeResult",
                             "The result of invoc.synthesize (pipeline::Synthesize).");
  AddCommon(synth);
  synth.def_property_readonly("status", [](const SynthOut& o) { return o.r.status; })
      .def_property_readonly("message", [](const SynthOut& o) { return o.r.message; })
      .def_property_readonly("solves", [](const SynthOut& o) { return o.r.solves; })
      .def_property_readonly("joints", [](const SynthOut& o) { return o.r.set.joints; },
                             "the tracked body joints (column groups of poses)")
      .def_property_readonly("time", [](const SynthOut& o) { return Vector(o.r.set.time); })
      .def_property_readonly("poses", [](const SynthOut& o) {
        const auto frames = static_cast<py::ssize_t>(o.r.set.poses.size());
        const auto joints = static_cast<py::ssize_t>(o.r.set.joints.size());
        Array a({frames, joints, py::ssize_t{3}});
        double* out = a.mutable_data();
        for (const auto& frame : o.r.set.poses)
          for (const auto& p : frame) out = std::copy(p.begin(), p.end(), out);
        return a;
      }, "(frames, joints, 3) positions (mm, world frame, TUM layout)")
      .def_property_readonly("labels", [](const SynthOut& o) { return o.r.set.labels; })
      .def_property_readonly("segments", [](const SynthOut& o) { return o.r.set.segments.size(); })
      .def("write", [](const SynthOut& o, const py::object& folder) {
        report::WriteSynthResult(ToPath(folder), o.spec, o.r, o.file);
      }, py::arg("folder"), "Writes poses.csv, labels.csv and ground_truth.json as `invoc synth`.");

  py::class_<SparsityOut>(m, "SparsityResult", "The result of invoc.sparsity (pipeline::Sparsity).")
      .def_property_readonly("status", [](const SparsityOut& o) { return o.r.status; })
      .def_property_readonly("model", [](const SparsityOut& o) { return o.r.model; })
      .def_property_readonly("cases", [](const SparsityOut& o) {
        py::list l;
        for (const pipeline::SparsityCaseResult& c : o.r.cases)
          l.append(py::dict(py::arg("intervals") = c.c.intervals,
                            py::arg("scheme") = core::SchemeName(c.c.scheme),
                            py::arg("forward") = SparsityReportDict(c.forward),
                            py::arg("kkt") = SparsityReportDict(c.kkt)));
        return l;
      }, "per case: intervals, scheme, and the forward and KKT NLPs' sizes and non-zeros")
      .def("write", [](const SparsityOut& o, const py::object& folder) {
        report::WriteSparsityResult(ToPath(folder), o.r, o.file);
      }, py::arg("folder"), "Writes result.json, sparsity.csv and the spy plots.");

  py::class_<KitchenOut> kitchen(m, "KitchenPipelineResult",
                                 "The result of invoc.kitchen_pipeline (pipeline::RunKitchenPipeline).");
  AddCommon(kitchen);
  kitchen.def_property_readonly("status", [](const KitchenOut& o) { return o.r.status; })
      .def_property_readonly("terms", [](const KitchenOut& o) { return o.r.terms; })
      .def_property_readonly("k", [](const KitchenOut& o) { return o.r.clustering.k(); })
      .def_property_readonly("labels", [](const KitchenOut& o) { return o.r.clustering.clusters.labels; })
      .def_property_readonly("clusters", [](const KitchenOut& o) {
        py::list l;
        for (const pipeline::KitchenCluster& c : o.r.clusters) l.append(KitchenClusterDict(c));
        return l;
      }, "per cluster: size, members, representative, weights, rmsd_mm, status, ground truth")
      .def_property_readonly("weights", [](const KitchenOut& o) {
        std::vector<std::vector<double>> rows;
        for (const pipeline::KitchenCluster& c : o.r.clusters)
          rows.push_back(c.weights.size() == o.r.terms.size()
                             ? c.weights
                             : std::vector<double>(o.r.terms.size(), kNaN));
        return Matrix(rows, static_cast<py::ssize_t>(o.r.terms.size()));
      }, "(clusters, terms) identified weights (NaN rows for failed clusters)")
      .def_property_readonly("failed_clusters", [](const KitchenOut& o) { return o.r.failed_clusters; })
      .def("write", [](const KitchenOut& o, const py::object& folder) {
        const std::filesystem::path dir = ToPath(folder);
        // As `invoc pipeline`: each cluster's identify files (or the result.json of a cluster
        // that failed), then clusters.csv, summary.md and result.json.
        for (const KitchenClusterFiles& f : o.files) {
          if (f.joint) report::WriteJointIdentifyResult(dir / f.folder, f.inputs, *f.joint);
          if (f.single) report::WriteIdentifyResult(dir / f.folder, f.inputs.front(), *f.single);
        }
        for (const pipeline::KitchenCluster& c : o.r.clusters)
          if (c.failed())
            report::WriteFailedClusterResult(dir / c.folder, o.file + " " + c.folder, c);
        report::WriteKitchenPipelineResult(dir, o.spec, o.r, o.file);
      }, py::arg("folder"),
      "Writes cluster_<c>/ (identify files), clusters.csv, summary.md and result.json.");
}

}  // namespace invoc::python
