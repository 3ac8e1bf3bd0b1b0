// Fuzz target: the transfer file (dsl/robot_source_loader.h, `invoc transfer`) — everything
// `invoc transfer` reads before it solves: the problem file with its `source: robot:|icub:` and
// `transfer:` blocks, the robot (a shipped model, a model file, or a URDF between
// source.robot.base_link and tip_link), the human model and its reach, and the task resolved on
// the robot (start posture, goal or mapped human reach — its CSV read — and the goal's inverse
// kinematics). A RobotSourceError is placed at its key as the CLI does. Relative paths resolve
// against examples/ (the seeds' folder; seeds from elsewhere point back into the repository).
#include <cmath>
#include <stdexcept>
#include <string>

#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "problems/robot_source.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const dsl::ProblemSpec spec =
        dsl::ParseProblem(text, "fuzz.yaml", std::string(INVOC_SOURCE_DIR) + "/examples");
    if (!spec.source || !spec.source->robot) return;
    const models::ArmModel robot = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, robot);
    const dsl::TransferSpec tr = spec.transfer ? *spec.transfer : dsl::TransferSpec{};
    const models::ArmModel ocp = problems::ShrinkJointRanges(robot, tr.joint_margin * M_PI / 180);
    const dsl::RobotSourceSpec& src = *spec.source->robot;
    // As app/cmd_transfer.cc catches, no wider: an error it would not place is a finding.
    double human_reach = 0.0;
    if (src.options.human && !src.options.scale && !(src.options.human->reach > 0)) {
      try {
        human_reach = problems::ArmReach(dsl::LoadHumanModel(spec));
      } catch (const std::invalid_argument& e) {
        throw dsl::RobotSourceErrorAt(spec, problems::RobotSourceError("human", e.what()));
      }
    }
    try {
      problems::ResolveRobotTask(ocp, src.options, human_reach);
    } catch (const problems::RobotSourceError& e) {
      throw dsl::RobotSourceErrorAt(spec, e);
    }
  });
  return 0;
}
