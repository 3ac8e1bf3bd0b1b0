// IK recovers the joint angles of random FK poses (hand + elbow) within the limits.
#include <random>

#include <gtest/gtest.h>

#include "models/arm_functions.h"
#include "models/inverse_kinematics.h"
#include "tests/models/test_util.h"

namespace invoc::models {
namespace {

Eigen::Vector3d At(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// iCub: 4 active joints, 6 equations. Poses keep 0.2 rad from the limits, where the solution
// is isolated; the elbow point fixes the shoulder pitch and roll, the hand the yaw and elbow.
TEST(InverseKinematicsTest, IcubRecoversRandomPoses) {
  const ArmModel model = testing::LoadShipped("icub-arm");
  const ArmFunctions f(model);
  const InverseKinematics ik(model, {"hand", "elbow"});
  std::mt19937 rng(21);
  const auto lo = model.LowerLimits(), hi = model.UpperLimits();
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = testing::RandomInRange(model, &rng, 0.2);
    const IkResult r = ik.Solve({At(f.PointPosition("hand", q)), At(f.PointPosition("elbow", q))});
    // Residual: the final ρ = 0 polish drives the point error to rounding, so 1e-6 m is loose;
    // joint errors are then residual / σ_min with σ_min ≳ 0.01 m/rad here: 1e-4 rad is loose.
    EXPECT_LT(r.rms_error, 1e-6) << "trial " << trial;
    for (int i = 0; i < model.dof(); ++i) {
      EXPECT_NEAR(r.q[i], q[i], 1e-4) << "trial " << trial << " joint " << i;
      EXPECT_GE(r.q[i], lo[i]);
      EXPECT_LE(r.q[i], hi[i]);
    }
  }
}

// Human arm: the hand point (wrist centre) lies on the pronation axis, so pronation is
// unobservable and stays at the reference; the four other joints are recovered. Elbow flexion is
// kept ≥ 0.3 rad so that shoulder rotation is observable.
TEST(InverseKinematicsTest, HumanArmRecoversShoulderAndElbow) {
  const ArmModel model = testing::LoadShipped("human-arm");
  const ArmFunctions f(model);
  const InverseKinematics ik(model, {"hand", "elbow"});
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    auto q = testing::RandomInRange(model, &rng, 0.3);
    q[0] = std::uniform_real_distribution<double>(-0.5, 1.5)(rng);  // flexion
    q[1] = std::uniform_real_distribution<double>(0.0, 1.2)(rng);   // abduction
    IkOptions opt;
    opt.initial_guess = {0, 0, 0, 0.5, q[4]};
    const IkResult r =
        ik.Solve({At(f.PointPosition("hand", q)), At(f.PointPosition("elbow", q))}, opt);
    EXPECT_LT(r.rms_error, 1e-6) << "trial " << trial;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.q[i], q[i], 1e-4) << "trial " << trial << " joint " << i;
  }
}

}  // namespace
}  // namespace invoc::models
