// A zoo of Hock–Schittkowski test problems with their published optima, as SymbolicNlpSpec, shared
// by the tests, the benchmarks and `invoc check --zoo`.
//
// Source: W. Hock, K. Schittkowski, "Test Examples for Nonlinear Programming Codes", Lecture
// Notes in Economics and Mathematical Systems 187, Springer 1981 (problem numbers as there).
#ifndef INVOC_SOLVERS_ZOO_HS_PROBLEMS_H_
#define INVOC_SOLVERS_ZOO_HS_PROBLEMS_H_

#include <string>
#include <vector>

#include "core/nlp.h"

namespace invoc::solvers::zoo {

/// A problem with known answer: minimise spec.objective s.t. spec's constraints and bounds.
struct ZooProblem {
  std::string name;            ///< "hs071", "rosenbrock", ...
  std::string description;     ///< one line: the objective and constraints in words
  core::SymbolicNlpSpec spec;  ///< includes the collection's starting point x0
  double f_star = 0.0;         ///< published optimal objective
  std::vector<double> x_star;  ///< published solution
  /// Accuracy of the published figures (absolute, per component of x* and for f*): the number of
  /// digits the collection prints.
  double published_accuracy = 1e-7;
};

/// HS071, HS035, HS040, Rosenbrock, HS006, HS021, HS039, HS076. Each call builds new symbols.
std::vector<ZooProblem> HockSchittkowskiProblems();

/// One problem by name; throws std::invalid_argument for an unknown name.
ZooProblem HockSchittkowskiProblem(const std::string& name);

}  // namespace invoc::solvers::zoo

#endif  // INVOC_SOLVERS_ZOO_HS_PROBLEMS_H_
