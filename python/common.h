// What the translation units of the Python module share: numpy conversions, the loaded inputs
// (Problem, Recording), the progress observer and each area's registration function.
//
// Arrays handed to Python are fresh copies (float64, C order) — a result object can be dropped
// or written while the arrays live on. Units are the library's: s, m, rad, N m (docs/python.md).
#ifndef INVOC_PYTHON_COMMON_H_
#define INVOC_PYTHON_COMMON_H_

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "dsl/problem_spec.h"
#include "formulation/reaching_problem.h"
#include "models/recording.h"

namespace invoc::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// --- numpy out (copies) ---
Array Vector(const std::vector<double>& v);
/// rows × cols from nested vectors; `cols` is used when there are no rows.
Array Matrix(const std::vector<std::vector<double>>& rows, py::ssize_t cols = 0);
Array Matrix3(const std::vector<std::array<double, 3>>& rows);
Array Matrix3(const std::vector<Eigen::Vector3d>& rows);
py::list Strings(const std::vector<std::string>& v);

// --- numpy in ---
/// A 1-D float array of length n (n < 0: any); ValueError naming `what` otherwise.
std::vector<double> ToVector(const py::handle& a, const char* what, py::ssize_t n = -1);
/// An N × cols float array (cols < 0: any) as rows; ValueError naming `what` otherwise.
std::vector<std::vector<double>> ToRows(const py::handle& a, const char* what, py::ssize_t cols);

// --- inputs (problems.cc) ---

/// A problem file as loaded and validated by dsl/ (from a file, or from a dict through its YAML
/// text), with the YAML text it came from when it was a dict.
struct Problem {
  dsl::ProblemSpec spec;
  std::string label;  ///< the file as named, or "<dict>"
  std::string yaml;   ///< the text a dict became ("" for a file)
};

/// A Python recording: time (N,), hand (N, 3), elbow (N, 3) or none, m and s.
struct PyRecording {
  models::Recording recording;
};

/// `obj` as a Problem: an invoc.Problem, a path (str or os.PathLike) or a dict (through
/// invoc._yaml.dump and dsl::ParseProblem). Raises invoc.InputError.
std::shared_ptr<Problem> ToProblem(const py::handle& obj);
/// A path argument (str or os.PathLike) as a string.
std::string ToPath(const py::handle& obj);
/// YAML text of a dict (invoc._yaml.dump, block style so that errors have useful lines).
std::string DictToYaml(const py::handle& dict);

// --- motions and recordings as Python objects (results.cc) ---
py::object MotionObject(const formulation::Motion& motion, const std::vector<std::string>& joints);
py::object RecordingObject(const models::Recording& recording);

// --- registration, in module order ---
void RegisterProblems(py::module_& m);
void RegisterProgress(py::module_& m);
void RegisterResults(py::module_& m);
void RegisterUseCases(py::module_& m);
void RegisterModels(py::module_& m);

}  // namespace invoc::python

#endif  // INVOC_PYTHON_COMMON_H_
