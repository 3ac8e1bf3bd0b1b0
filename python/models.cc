// invoc.Model: a loaded arm model's compiled kinematics and dynamics (models/arm_functions.h) on
// numpy arrays, for checking against one's own model code. Rows are samples: q, q̇, q̈ of shape
// (N, dof) or (dof,) for one sample; the result has the same leading shape.
#include <memory>
#include <utility>

#include <pybind11/stl.h>

#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "models/arm_functions.h"
#include "python/common.h"

namespace invoc::python {
namespace {

struct PyModel {
  std::shared_ptr<const models::ArmFunctions> f;
};

PyModel FromArm(models::ArmModel model) {
  return PyModel{std::make_shared<const models::ArmFunctions>(model)};
}

/// The rows of a (dof,) or (N, dof) array, and whether it was one sample.
std::vector<std::vector<double>> Samples(const py::handle& a, const char* what, int dof,
                                         bool* single) {
  const Array arr = Array::ensure(a);
  if (arr && arr.ndim() == 1) {
    *single = true;
    return {ToVector(a, what, dof)};
  }
  *single = false;
  return ToRows(a, what, dof);
}

/// Rows as an (N, cols) array, or the single row as (cols,).
py::object Shaped(const std::vector<std::vector<double>>& rows, py::ssize_t cols, bool single) {
  if (single) return Vector(rows.front());
  return Matrix(rows, cols);
}

py::dict ForwardKinematics(const PyModel& m, const py::handle& q) {
  const models::ArmModel& model = m.f->model();
  bool single = false;
  const auto qs = Samples(q, "q", model.dof(), &single);
  const std::size_t points = model.points.size();
  std::vector<std::vector<std::vector<double>>> per_point(points);
  {
    py::gil_scoped_release release;
    for (const std::vector<double>& row : qs) {
      const std::vector<double> p = m.f->PointPositions(row);
      for (std::size_t i = 0; i < points; ++i)
        per_point[i].push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
    }
  }
  py::dict d;
  for (std::size_t i = 0; i < points; ++i)
    d[py::str(model.points[i].name)] = Shaped(per_point[i], 3, single);
  return d;
}

py::object InverseDynamics(const PyModel& m, const py::handle& q, const py::handle& qd,
                           const py::handle& qdd) {
  const int dof = m.f->model().dof();
  bool s1 = false, s2 = false, s3 = false;
  const auto qs = Samples(q, "q", dof, &s1);
  const auto qds = Samples(qd, "qd", dof, &s2);
  const auto qdds = Samples(qdd, "qdd", dof, &s3);
  if (qs.size() != qds.size() || qs.size() != qdds.size() || s1 != s2 || s1 != s3)
    throw py::value_error("inverse_dynamics: q, qd and qdd must have the same shape");
  std::vector<std::vector<double>> tau;
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < qs.size(); ++k)
      tau.push_back(m.f->InverseDynamics(qs[k], qds[k], qdds[k]));
  }
  return Shaped(tau, dof, s1);
}

py::object MassMatrix(const PyModel& m, const py::handle& q) {
  const int dof = m.f->model().dof();
  const std::vector<double> row = ToVector(q, "q", dof);
  const std::vector<double> mm = m.f->MassMatrix(row);
  Array a({py::ssize_t{dof}, py::ssize_t{dof}});
  std::copy(mm.begin(), mm.end(), a.mutable_data());
  return a;
}

}  // namespace

void RegisterModels(py::module_& m) {
  py::class_<PyModel>(m, "Model",
                      "An arm model's compiled kinematics and dynamics. Model(name_or_path) loads\n"
                      "a shipped model ('human-arm', 'planar-2link', 'icub-right-arm', ...) or a\n"
                      "model file; Model.of(problem) the model of a problem with its parameter\n"
                      "overrides. Units: rad, rad/s, rad/s^2, m, N m.")
      .def(py::init([](const py::object& name) { return FromArm(dsl::LoadModel(ToPath(name))); }),
           py::arg("name_or_path"))
      .def_static("of", [](const py::object& problem) {
        return FromArm(dsl::LoadProblemModel(ToProblem(problem)->spec));
      }, py::arg("problem"), "The model of a problem (invoc.Problem, path or dict).")
      .def_property_readonly("name", [](const PyModel& p) { return p.f->model().name; })
      .def_property_readonly("dof", [](const PyModel& p) { return p.f->model().dof(); },
                             "the number of active joints")
      .def_property_readonly("joint_names",
                             [](const PyModel& p) { return p.f->model().ActiveJointNames(); })
      .def_property_readonly("points", [](const PyModel& p) {
        std::vector<std::string> v;
        for (const models::Point& pt : p.f->model().points) v.push_back(pt.name);
        return v;
      }, "the named points, in the model's order")
      .def("forward_kinematics", &ForwardKinematics, py::arg("q"),
           "forward_kinematics(q) -> {point: positions}\n\n"
           "q: (dof,) or (N, dof) rad. Each named point's position in the base frame, (3,) or\n"
           "(N, 3) m.")
      .def("inverse_dynamics", &InverseDynamics, py::arg("q"), py::arg("qd"), py::arg("qdd"),
           "inverse_dynamics(q, qd, qdd) -> tau\n\n"
           "tau = M(q) qdd + C(q, qd) qd + g(q) (recursive Newton-Euler, the model's gravity), N m;\n"
           "arguments (dof,) or (N, dof), result the same shape.")
      .def("mass_matrix", &MassMatrix, py::arg("q"), "M(q), (dof, dof) kg m^2, for q of shape (dof,).");
}

}  // namespace invoc::python
