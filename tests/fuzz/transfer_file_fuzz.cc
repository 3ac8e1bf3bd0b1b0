// Fuzz target: the transfer file (dsl/robot_source_loader.h, `invoc transfer`) — everything
// `invoc transfer` and `invoc validate` read before solving, through the one function both call
// (dsl::ResolveTransferTask): the problem file with its `source: robot:|icub:` and `transfer:`
// blocks, the robot (a shipped model, a model file, or a URDF between source.robot.base_link and
// tip_link), the human model and its reach, and the task resolved on the robot (start posture,
// goal or mapped human reach — its CSV read — and the goal's inverse kinematics). Relative paths
// resolve against examples/ (the seeds' folder; seeds from elsewhere point back into the
// repository).
#include <string>

#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const dsl::ProblemSpec spec =
        dsl::ParseProblem(text, "fuzz.yaml", std::string(INVOC_SOURCE_DIR) + "/examples");
    if (!spec.source || !spec.source->robot) return;
    dsl::ResolveTransferTask(spec);
  });
  return 0;
}
