// The robot source and the execution model of a transfer: the workspace map and its checks on
// the iCub arm, the degree-7 Hermite reference against exact polynomials, the P controller's lag
// against its closed form.
#include "problems/robot_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"
#include "problems/robot_execution.h"

namespace invoc::problems {
namespace {

Eigen::Vector3d Hand(const models::ArmModel& m, const std::vector<double>& q) {
  const auto p = models::ArmFunctions(m).PointPosition("hand", q);
  return {p[0], p[1], p[2]};
}

TEST(RobotSourceTest, HumanArmReachIsUpperArmPlusForearm) {
  // human-arm: shoulder centre at the base origin (all three shoulder axes pass through it),
  // elbow 0.282 m below, the hand point (wrist centre) 0.269 m further.
  const models::ArmModel human = dsl::LoadModel("human-arm");
  EXPECT_NEAR(ShoulderCentre(human, {0.3, 0.2, 0.1, 1.0, 0.0}).norm(), 0.0, 1e-12);
  EXPECT_NEAR(ArmReach(human), 0.282 + 0.269, 1e-12);
}

TEST(RobotSourceTest, IcubShoulderCentreIsOnAllThreeShoulderAxes) {
  const models::ArmModel icub = dsl::LoadModel("icub-arm");
  const std::vector<double> q = DefaultStartPosture(icub);
  const Eigen::Vector3d c = ShoulderCentre(icub, q);
  // The hand moves on a sphere about c when only the shoulder moves: its distance from c does
  // not depend on the shoulder angles.
  const double r0 = (Hand(icub, q) - c).norm();
  std::vector<double> q2 = q;
  q2[0] -= 0.4, q2[1] += 0.3, q2[2] += 0.5;
  EXPECT_NEAR((Hand(icub, q2) - c).norm(), r0, 1e-9);
  // Upper arm sqrt(0.015² + 0.15228²) = 0.15302 m; forearm with the wrist at 0 about 0.2 m.
  const double reach = ArmReach(icub, q);
  EXPECT_GT(reach, 0.153 + 0.15);
  EXPECT_LT(reach, 0.153 + 0.25);
}

TEST(RobotSourceTest, MappedStartIsTheStartPostureHandAndTheDisplacementIsScaled) {
  const models::ArmModel icub = dsl::LoadModel("icub-arm");
  RobotSourceOptions o;
  o.kind = "icub";
  o.rotation = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  HumanReach h;
  h.start = Eigen::Vector3d(0.20, -0.25, -0.30);  // human-arm frame: x forward, y left, z up
  h.goal = Eigen::Vector3d(0.22, -0.10, -0.15);  // up and inwards
  o.human = h;
  const double human_reach = 0.551;
  const RobotTask t = ResolveRobotTask(icub, o, human_reach);
  EXPECT_TRUE(t.mapped);
  EXPECT_NEAR(t.scale, t.robot_reach / human_reach, 1e-12);
  EXPECT_LT((t.start - Hand(icub, DefaultStartPosture(icub))).norm(), 1e-12);
  const Eigen::Vector3d expected = t.scale * (o.rotation * (*h.goal - *h.start));
  EXPECT_LT((t.goal - t.start - expected).norm(), 1e-12);
  // The goal posture reaches the goal (IK residual below 0.1 mm) within the ranges.
  EXPECT_LT((Hand(icub, t.goal_q) - t.goal).norm(), 1e-4);
  const auto lo = icub.LowerLimits(), hi = icub.UpperLimits();
  for (int i = 0; i < icub.dof(); ++i) {
    EXPECT_GE(t.goal_q[i], lo[i]);
    EXPECT_LE(t.goal_q[i], hi[i]);
  }
}

TEST(RobotSourceTest, TargetsOutsideTheWorkspaceOrTheLimitsAreRejected) {
  const models::ArmModel icub = dsl::LoadModel("icub-arm");
  RobotSourceOptions o;
  const Eigen::Vector3d c = ShoulderCentre(icub, DefaultStartPosture(icub));
  o.goal = c + Eigen::Vector3d(-0.5, 0.0, 0.0);  // 0.5 m in front: beyond the ~0.35 m reach
  try {
    ResolveRobotTask(icub, o);
    FAIL() << "expected a RobotSourceError";
  } catch (const RobotSourceError& e) {
    EXPECT_EQ(e.key(), "goal");
    EXPECT_NE(std::string(e.what()).find("outside the workspace"), std::string::npos) << e.what();
  }
  // Within reach, but behind the back (+x of the root frame): shoulder pitch stops at 5 deg.
  o.goal = c + Eigen::Vector3d(0.25, 0.0, 0.0);
  try {
    ResolveRobotTask(icub, o);
    FAIL() << "expected a RobotSourceError";
  } catch (const RobotSourceError& e) {
    EXPECT_EQ(e.key(), "goal");
    EXPECT_NE(std::string(e.what()).find("within its joint limits"), std::string::npos)
        << e.what();
  }
  // A start posture outside the ranges.
  o.goal = Hand(icub, DefaultStartPosture(icub));
  o.start_q = {0.0, -0.2, 0.0, 1.0};  // shoulder roll below 0
  try {
    ResolveRobotTask(icub, o);
    FAIL() << "expected a RobotSourceError";
  } catch (const RobotSourceError& e) {
    EXPECT_EQ(e.key(), "start_q");
  }
}

// q(t) = Σ aᵢ tⁱ of degree 7 and its derivatives at the nodes: the Hermite reference must
// reproduce it exactly in between (up to rounding).
TEST(RobotSourceTest, HumanPathFileErrorsNameTheKeyFileAndLine) {
  // The human reach is read by the shared trajectory.csv reader: positions (hand_x.. or x,y,z)
  // and an optional t; a malformed row is reported at its line and placed at `human.file`.
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/human_good.csv", bad = dir + "/human_bad.csv";
  {
    std::ofstream(good) << "t,x,y,z\n0,0,0,0\n0.5,0.1,0.2,0.3\n1,0.2,0.4,0.6\n";
    std::ofstream(bad) << "t,x,y,z\n0,0,0,0\n0.5,0.1,zz,0.3\n";
  }
  HumanReach reach;
  ReadHumanPath(good, &reach);
  ASSERT_EQ(reach.path.size(), 3u);
  EXPECT_EQ(reach.t, (std::vector<double>{0, 0.5, 1}));
  EXPECT_DOUBLE_EQ(reach.path[2].z(), 0.6);
  try {
    ReadHumanPath(bad, &reach);
    FAIL() << "expected RobotSourceError";
  } catch (const RobotSourceError& e) {
    EXPECT_EQ(e.key(), "human.file");
    EXPECT_NE(std::string(e.what()).find("human_bad.csv:3"), std::string::npos) << e.what();
  }
}

TEST(RobotExecutionTest, HermiteReferenceReproducesDegreeSevenPolynomials) {
  const double a[8] = {0.1, -0.3, 0.7, 0.2, -0.9, 0.4, 0.35, -0.15};
  auto d = [&](int r, double t) {
    double s = 0;
    for (int i = r; i < 8; ++i) {
      double c = 1;
      for (int k = 0; k < r; ++k) c *= i - k;
      s += a[i] * c * std::pow(t, i - r);
    }
    return s;
  };
  NodeTrajectory nodes;
  const int N = 7;
  for (int k = 0; k <= N; ++k) {
    const double t = 1.3 * k / N;
    nodes.t.push_back(t);
    nodes.q.push_back({d(0, t)});
    nodes.qd.push_back({d(1, t)});
    nodes.qdd.push_back({d(2, t)});
    nodes.qddd.push_back({d(3, t)});
  }
  const SampledTrajectory s = SampleReference(nodes, 100.0);
  ASSERT_EQ(s.t.size(), 131u);  // 0 … 1.30 s at 100 Hz
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    EXPECT_NEAR(s.q[j][0], d(0, s.t[j]), 1e-12) << s.t[j];
    EXPECT_NEAR(s.qd[j][0], d(1, s.t[j]), 1e-10) << s.t[j];
  }
}

TEST(RobotExecutionTest, ControllerLagOfARampIsOneOverKp) {
  // q_ref = v t (|v| below the limit): the discrete P loop q_{j+1} = q_j + Δt kp (q_ref,j − q_j)
  // settles at a lag e = v/kp · 1/(1 − ... ) — in time, (1/kp) + O(Δt): within one 10 ms step.
  SampledTrajectory ref;
  ref.dt = 0.01;
  for (int j = 0; j <= 200; ++j) {
    ref.t.push_back(j * ref.dt);
    ref.q.push_back({0.5 * j * ref.dt});
    ref.qd.push_back({0.5});
  }
  ControllerOptions o;
  o.kp = 20;
  o.settle = 0.0;
  const SampledTrajectory exe = SimulatePController(ref, o);
  std::vector<Eigen::Vector3d> hr, he;
  for (const auto& q : ref.q) hr.emplace_back(q[0], 0, 0);
  for (const auto& q : exe.q) he.emplace_back(q[0], 0, 0);
  const ControllerLag lag = ComputeLag(ref, exe, hr, he);
  EXPECT_NEAR(lag.delay_s, 1.0 / o.kp, 0.01);
  // Saturation: with a limit below the ramp's speed the executed speed is the limit.
  o.velocity_limit = {0.25};
  const SampledTrajectory slow = SimulatePController(ref, o);
  for (const auto& qd : slow.qd) EXPECT_LE(std::abs(qd[0]), 0.25 + 1e-15);
}

TEST(RobotExecutionTest, RelativeLineDeviation) {
  EXPECT_NEAR(RelativeLineDeviation({{0, 0, 0}, {0.5, 0.1, 0}, {1, 0, 0}}), 0.1, 1e-15);
  EXPECT_EQ(RelativeLineDeviation({{0, 0, 0}, {1, 0, 0}}), 0.0);
}

}  // namespace
}  // namespace invoc::problems
