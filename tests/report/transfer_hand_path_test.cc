// result.json's hand_path.human_line_deviation_relative (docs/transfer.md): the human path's
// max distance from its start–goal line over the line's length, after the map into the robot
// frame; null without a path between the ends.
#include "report/transfer_result.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace invoc::report {
namespace {

TEST(TransferHandPath, HumanLineDeviationIsThePathsOwnAndSurvivesTheMap) {
  // A bent human reach of three samples: start a = (0, 0, 0), goal (0.4, 0, 0), and a sample
  // at (0.1, 0.03, 0.04), 5 cm from the line (the 3-4-5 triangle): 0.05 / 0.4 = 0.125.
  const std::vector<Eigen::Vector3d> human = {
      {0.0, 0.0, 0.0}, {0.1, 0.03, 0.04}, {0.4, 0.0, 0.0}};
  problems::RobotTask task;
  task.human_path = human;
  // The transfer's map p_B = o + s R p_H with s = 0.64 and R a rotation by 1 rad about
  // (1, 2, 3)/|…|: distances scale by s, the line's length too, so the ratio is unchanged.
  task.scale = 0.64;
  task.rotation = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  task.offset = {0.1, -0.2, 0.3};
  for (const auto& p : human)
    task.human_path_mapped.push_back(task.offset + task.scale * task.rotation * p);
  const nlohmann::json d = HumanLineDeviationRelative(task);
  ASSERT_TRUE(d.is_number()) << d.dump();
  EXPECT_NEAR(d.get<double>(), 0.125, 1e-12);
  // Start and goal only: no path to compare, so no figure (the kitchen motion files alone).
  task.human_path_mapped = {task.human_path_mapped.front(), task.human_path_mapped.back()};
  EXPECT_TRUE(HumanLineDeviationRelative(task).is_null());
}

}  // namespace
}  // namespace invoc::report
