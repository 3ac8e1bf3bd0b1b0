// Inputs: invoc.InputError (dsl::InputError and problems::DataError with their location),
// invoc.Problem (a problem file, or a dict through the same loader) and invoc.Recording (numpy
// arrays as a recorded motion), and the numpy conversions every area uses.
#include <filesystem>
#include <stdexcept>
#include <utility>

#include <pybind11/stl.h>

#include "dsl/problem_loader.h"
#include "dsl/input_error.h"
#include "problems/csv_reader.h"
#include "python/common.h"

namespace invoc::python {
namespace {

/// invoc.InputError, made once by RegisterProblems (a module-lifetime reference).
PyObject* g_input_error = nullptr;

/// Raises invoc.InputError(str) with file, line, column, message, code and key attributes.
void SetInputError(const std::string& what, const std::string& file, int line, int column,
                   const std::string& message, dsl::ErrorCode code = dsl::ErrorCode::kInvalid,
                   const std::string& key = std::string()) {
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object e = type(what);
  e.attr("file") = file;
  e.attr("line") = line;
  e.attr("column") = column;
  e.attr("message") = message;
  e.attr("code") = dsl::ErrorCodeName(code);
  e.attr("key") = key;
  PyErr_SetObject(g_input_error, e.ptr());
}

}  // namespace

Array Vector(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

Array Matrix(const std::vector<std::vector<double>>& rows, py::ssize_t cols) {
  if (!rows.empty()) cols = static_cast<py::ssize_t>(rows.front().size());
  Array a({static_cast<py::ssize_t>(rows.size()), cols});
  double* out = a.mutable_data();
  for (const std::vector<double>& r : rows) {
    if (static_cast<py::ssize_t>(r.size()) != cols)
      throw std::logic_error("invoc: a ragged matrix cannot become an array");
    out = std::copy(r.begin(), r.end(), out);
  }
  return a;
}

Array Matrix3(const std::vector<std::array<double, 3>>& rows) {
  Array a({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  double* out = a.mutable_data();
  for (const auto& r : rows) out = std::copy(r.begin(), r.end(), out);
  return a;
}

Array Matrix3(const std::vector<Eigen::Vector3d>& rows) {
  Array a({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  double* out = a.mutable_data();
  for (const Eigen::Vector3d& r : rows) out = std::copy(r.data(), r.data() + 3, out);
  return a;
}

py::list Strings(const std::vector<std::string>& v) {
  py::list l;
  for (const std::string& s : v) l.append(s);
  return l;
}

std::vector<double> ToVector(const py::handle& obj, const char* what, py::ssize_t n) {
  const Array a = Array::ensure(obj);
  if (!a || a.ndim() != 1 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string(what) + ": expected a 1-D array of floats" +
                          (n >= 0 ? " of length " + std::to_string(n) : std::string()));
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

std::vector<std::vector<double>> ToRows(const py::handle& obj, const char* what, py::ssize_t cols) {
  const Array a = Array::ensure(obj);
  if (!a || a.ndim() != 2 || (cols >= 0 && a.shape(1) != cols))
    throw py::value_error(std::string(what) + ": expected a 2-D array of floats (N, " +
                          (cols >= 0 ? std::to_string(cols) : std::string("columns")) + ")");
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    rows[static_cast<std::size_t>(i)].assign(a.data(i, 0), a.data(i, 0) + a.shape(1));
  return rows;
}

std::string ToPath(const py::handle& obj) {
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  const py::module_ os = py::module_::import("os");
  return os.attr("fspath")(obj).cast<std::string>();
}

std::string DictToYaml(const py::handle& dict) {
  return py::module_::import("invoc._yaml").attr("dump")(dict).cast<std::string>();
}

std::shared_ptr<Problem> ToProblem(const py::handle& obj) {
  if (py::isinstance<Problem>(obj)) return obj.cast<std::shared_ptr<Problem>>();
  auto p = std::make_shared<Problem>();
  if (py::isinstance<py::dict>(obj)) {
    p->yaml = DictToYaml(obj);
    p->label = "<dict>";
    const std::string text = p->yaml;
    py::gil_scoped_release release;
    p->spec = dsl::ParseProblem(text, p->label, std::filesystem::current_path().string());
    return p;
  }
  p->label = ToPath(obj);
  const std::string file = p->label;
  py::gil_scoped_release release;
  p->spec = dsl::LoadProblemFile(file);
  return p;
}

namespace {

std::shared_ptr<Problem> ProblemFromDict(const py::dict& d, const py::object& directory) {
  auto p = std::make_shared<Problem>();
  p->yaml = DictToYaml(d);
  p->label = "<dict>";
  const std::string dir =
      directory.is_none() ? std::filesystem::current_path().string() : ToPath(directory);
  p->spec = dsl::ParseProblem(p->yaml, p->label, dir);
  return p;
}

PyRecording MakeRecording(const py::handle& t, const py::handle& hand, const py::handle& elbow) {
  PyRecording r;
  r.recording.t = ToVector(t, "Recording: time");
  const py::ssize_t n = static_cast<py::ssize_t>(r.recording.t.size());
  auto points = [n](const py::handle& a, const char* what) {
    std::vector<std::vector<double>> rows = ToRows(a, what, 3);
    if (static_cast<py::ssize_t>(rows.size()) != n)
      throw py::value_error(std::string(what) + ": " + std::to_string(rows.size()) +
                            " rows for " + std::to_string(n) + " times");
    std::vector<std::array<double, 3>> out(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) out[i] = {rows[i][0], rows[i][1], rows[i][2]};
    return out;
  };
  r.recording.hand = points(hand, "Recording: hand");
  if (!elbow.is_none()) r.recording.elbow = points(elbow, "Recording: elbow");
  return r;
}

}  // namespace

void RegisterProblems(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "invoc.InputError",
      "Bad input, with its location: file, line, column (1-based; 0 = unknown) and message;\n"
      "code names the kind (invalid, syntax, unknown-key, missing-key, bad-type, out-of-range,\n"
      "unknown-name, build) and key the dotted path of the key concerned ('' for none).\n"
      "str(e) reads 'FILE:LINE:COL: message' as the command line prints it. For a problem\n"
      "given as a dict, file is '<dict>' and line/column refer to Problem.yaml.",
      PyExc_ValueError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dsl::InputError& e) {
      SetInputError(e.what(), e.file(), e.line(), e.column(), e.message(), e.code(), e.key());
    } catch (const problems::DataError& e) {
      SetInputError(e.what(), e.file(), e.line(), 0, e.message());
    }
  });

  py::class_<Problem, std::shared_ptr<Problem>>(
      m, "Problem",
      "A problem file, loaded and validated by the same loader as the command line\n"
      "(docs/dsl.md). Make one with invoc.load_problem(path) or invoc.problem_from_dict(d).")
      .def_property_readonly("file", [](const Problem& p) { return p.label; },
                             "the file as named, or '<dict>'")
      .def_property_readonly("directory", [](const Problem& p) { return p.spec.directory; },
                             "where relative paths in the problem resolve")
      .def_property_readonly("yaml", [](const Problem& p) { return p.yaml; },
                             "the YAML text a dict became ('' for a file): error lines refer to it")
      .def_property_readonly("model", [](const Problem& p) { return p.spec.model; })
      .def_property_readonly("description", [](const Problem& p) { return p.spec.description; })
      .def_property_readonly("intervals", [](const Problem& p) { return p.spec.intervals; })
      .def_property_readonly("terms",
                             [](const Problem& p) {
                               py::list l;
                               for (const dsl::CostSpec& c : p.spec.costs) l.append(c.name);
                               return l;
                             },
                             "the cost terms, in the file's order")
      .def_property_readonly("weights", [](const Problem& p) { return Vector(p.spec.Weights()); },
                             "the file's weights (1/n where none is given), not normalised")
      .def_property_readonly("has_source", [](const Problem& p) { return p.spec.source.has_value(); })
      .def("__repr__", [](const Problem& p) {
        return "<invoc.Problem " + p.label + ": model " + p.spec.model + ", " +
               std::to_string(p.spec.costs.size()) + " terms>";
      });

  m.def("load_problem", [](const py::object& path) { return ToProblem(py::str(ToPath(path))); },
        py::arg("path"),
        "Loads and validates a problem file (the keys of docs/dsl.md). Raises invoc.InputError\n"
        "(file, line, column, message) as `invoc validate` reports it.");
  m.def("problem_from_dict", &ProblemFromDict, py::arg("problem"), py::arg("directory") = py::none(),
        "A problem from a dict with the keys of a problem file: the dict becomes block YAML\n"
        "(Problem.yaml) and goes through the file loader, so the schema and its errors are the\n"
        "same (invoc.InputError with file '<dict>' and the line of Problem.yaml). Relative paths\n"
        "(model files, recordings) resolve against `directory` (default: the working directory).");

  py::class_<PyRecording>(
      m, "Recording",
      "A recorded motion from numpy arrays: time (N,) in s, hand (N, 3) and optionally elbow\n"
      "(N, 3) in m in the model's base frame. Pass it to identify() or sweep() instead of the\n"
      "problem's `source:`.")
      .def(py::init(&MakeRecording), py::arg("time"), py::arg("hand"),
           py::arg("elbow") = py::none())
      .def_property_readonly("time", [](const PyRecording& r) { return Vector(r.recording.t); })
      .def_property_readonly("hand", [](const PyRecording& r) { return Matrix3(r.recording.hand); })
      .def_property_readonly("elbow",
                             [](const PyRecording& r) -> py::object {
                               if (r.recording.elbow.empty()) return py::none();
                               return Matrix3(r.recording.elbow);
                             })
      .def("__len__", [](const PyRecording& r) { return r.recording.t.size(); });
}

}  // namespace invoc::python
