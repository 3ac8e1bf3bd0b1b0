// The extension module invoc._invoc (the package python/invoc/ re-exports it): the areas in the
// order their types are needed — inputs and errors, progress, result classes, the use cases,
// models.
#include "python/common.h"

PYBIND11_MODULE(_invoc, m) {
  m.doc() =
      "invoc: inverse optimal control of human reaching motions (docs/python.md). The use cases\n"
      "of pipeline/ as functions returning result objects with numpy arrays.";
  invoc::python::RegisterProblems(m);
  invoc::python::RegisterProgress(m);
  invoc::python::RegisterResults(m);
  invoc::python::RegisterUseCases(m);
  invoc::python::RegisterModels(m);
}
