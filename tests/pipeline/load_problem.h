// Loading a problem file of the source tree for the pipeline tests, as the command line does
// before it calls a use case: the file, its model checked against the file, and the forward
// problem (dsl::MakeReachingSpec). Shared by the pipeline tests that load a file.
#ifndef INVOC_TESTS_PIPELINE_LOAD_PROBLEM_H_
#define INVOC_TESTS_PIPELINE_LOAD_PROBLEM_H_

#include <string>
#include <utility>

#include "dsl/problem_loader.h"
#include "formulation/reaching_problem.h"

namespace invoc::pipeline::testing {

/// The absolute path of `relative` (e.g. "examples/planar-reach.yaml") in the source tree.
inline std::string SourcePath(const std::string& relative) {
  return std::string(INVOC_SOURCE_DIR) + "/" + relative;
}

struct LoadedProblem {
  dsl::ProblemSpec spec;
  formulation::ReachingSpec reaching;
};

/// The forward problem of the file at `path` (absolute; SourcePath for one of the tree).
inline LoadedProblem LoadForwardProblem(const std::string& path) {
  LoadedProblem l;
  l.spec = dsl::LoadProblemFile(path);
  models::ArmModel model = dsl::LoadProblemModel(l.spec);
  dsl::CheckAgainstModel(l.spec, model);
  l.reaching = dsl::MakeReachingSpec(l.spec, std::move(model));
  return l;
}

}  // namespace invoc::pipeline::testing

#endif  // INVOC_TESTS_PIPELINE_LOAD_PROBLEM_H_
