// Fuzz target: the problem-file compiler (dsl/problem_loader.h) — parse and validate, load the
// model with the file's overrides, check the terms against it, and, for planar models, build
// the forward problem (symbols, transcription, normalisation, initial guess; ReachingProblem
// documents std::invalid_argument for what only building finds, e.g. an unreachable goal).
// Relative paths resolve against examples/, where the seeds come from.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    dsl::ProblemSpec spec =
        dsl::ParseProblem(text, "fuzz.yaml", std::string(INVOC_SOURCE_DIR) + "/examples");
    dsl::MakeSolverOptions(spec);
    if (spec.identify) dsl::InitialWeights(spec);
    models::ArmModel model = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, model);
    if (!spec.duration || !spec.start || !spec.goal) return;
    // The cost of building grows with N and the model's size, its code paths do not: build
    // planar models at N <= 4 only, so that an input takes milliseconds (a human-arm problem
    // takes seconds under ASan, which would leave a minute's fuzzing a few dozen inputs).
    if (model.dof() > 2) return;
    spec.intervals = std::min(spec.intervals, 4);
    const formulation::ReachingSpec reaching = dsl::MakeReachingSpec(spec, std::move(model));
    try {
      formulation::ReachingProblem problem(reaching);
    } catch (const std::invalid_argument&) {
    }
  });
  return 0;
}
