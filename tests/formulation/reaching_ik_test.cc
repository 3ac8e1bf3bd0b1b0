// Reach postures (formulation/reaching_ik.h): a reachable position gives joint angles within the
// limits that put the point there (to ReachPosture's 0.1 mm acceptance, in fact to the IK's own
// accuracy), the same angles for the same inputs, and an unreachable position a message naming
// the caller's key, the point, the model and the distance.
#include "formulation/reaching_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"

namespace invoc::formulation {
namespace {

double Distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

TEST(ReachPostureTest, ReachesAPositionOfAKnownPostureWithinTheLimits) {
  for (const char* name : {"planar-2link", "human-arm", "icub-arm"}) {
    const models::ArmModel model = dsl::LoadModel(name);
    const models::ArmFunctions arm(model);
    const auto lower = model.LowerLimits(), upper = model.UpperLimits();
    // A posture inside the range (40 % of each bounded joint's range), its hand position the
    // target, and a seed 0.2 rad away from it.
    std::vector<double> q_true, seed;
    for (int i = 0; i < model.dof(); ++i) {
      const bool bounded = lower[i] > -1e19 && upper[i] < 1e19;
      q_true.push_back(bounded ? lower[i] + 0.4 * (upper[i] - lower[i]) : 0.5);
      seed.push_back(bounded ? lower[i] + 0.5 * (upper[i] - lower[i]) : 0.7);
    }
    const auto target = arm.PointPosition("hand", q_true);
    const auto q = ReachPosture(model, "hand", target, seed, "task.goal");
    ASSERT_EQ(static_cast<int>(q.size()), model.dof()) << name;
    for (int i = 0; i < model.dof(); ++i) {
      EXPECT_GE(q[i], lower[i]) << name << " joint " << i;
      EXPECT_LE(q[i], upper[i]) << name << " joint " << i;
    }
    // The IK stops at a cost of 1e-14 m² (models/inverse_kinematics.h): 1e-7 m rms.
    EXPECT_LT(Distance(arm.PointPosition("hand", q), target), 1e-6) << name;
    // Deterministic.
    EXPECT_EQ(ReachPosture(model, "hand", target, seed, "task.goal"), q) << name;
  }
}

TEST(ReachPostureTest, PlanarArmFindsTheElbowBranchOfTheSeed) {
  // The planar arm reaches a point with the elbow bent either way (q₂ and −q₂); the seed decides.
  const models::ArmModel model = dsl::LoadModel("planar-2link");
  const models::ArmFunctions arm(model);
  const auto target = arm.PointPosition("hand", {0.3, 1.2});
  const auto up = ReachPosture(model, "hand", target, {0.2, 1.0}, "task.goal");
  EXPECT_NEAR(up[0], 0.3, 1e-6);
  EXPECT_NEAR(up[1], 1.2, 1e-6);
}

TEST(ReachPostureTest, OutOfReachNamesKeyPointModelAndDistance) {
  const models::ArmModel model = dsl::LoadModel("planar-2link");
  // Arm length l1 + l2 = 0.65 m: a point at 1 m is 350 mm beyond reach.
  try {
    ReachPosture(model, "hand", {1.0, 0.0, 0.0}, {0.5, 0.5}, "task.goal");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("task.goal"), std::string::npos) << m;
    EXPECT_NE(m.find("hand"), std::string::npos) << m;
    EXPECT_NE(m.find("planar-2link"), std::string::npos) << m;
    EXPECT_NE(m.find("350.0 mm"), std::string::npos) << m;
  }
  EXPECT_THROW(ReachPosture(model, "hand", {0.1, 0.2}, {0.5, 0.5}, "task.start"),
               std::invalid_argument);
  // Out of the plane by 1 cm: unreachable for the planar arm, 10.0 mm away.
  try {
    ReachPosture(model, "hand", {0.4, 0.1, 0.01}, {0.5, 0.5}, "task.start");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("10.0 mm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace invoc::formulation
