// Forward kinematics: the iCub arm against a plain numeric DH product written from docs/models.md's
// table and against KDL's ChainFkSolverPos_recursive; the hand jerk against finite differences;
// the human arm's zero pose and sign conventions.
#include <cmath>
#include <random>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>

#include "core/function.h"
#include "models/arm_functions.h"
#include "models/kinematics.h"
#include "tests/models/test_util.h"

namespace invoc::models {
namespace {
using testing::LoadShipped;

constexpr double kDeg = M_PI / 180.0;

/// H = [[cθ, −sθ cα, sθ sα, A cθ], [sθ, cθ cα, −cθ sα, A sθ], [0, sα, cα, D], [0, 0, 0, 1]].
Eigen::Matrix4d Dh(double a, double d, double alpha, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
               sa = std::sin(alpha);
  Eigen::Matrix4d h;
  h << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
  return h;
}

struct IcubRow { double a, d, alpha, offset; };
const IcubRow kIcub[10] = {{0.032, 0, M_PI / 2, 0},           {0, -0.0055, M_PI / 2, -M_PI / 2},
                           {-0.0233647, -0.1433, M_PI / 2, -105 * kDeg},
                           {0, -0.10774, M_PI / 2, -M_PI / 2}, {0, 0, -M_PI / 2, -M_PI / 2},
                           {-0.015, -0.15228, -M_PI / 2, -105 * kDeg},
                           {0.015, 0, M_PI / 2, 0},             {0, -0.1373, M_PI / 2, -M_PI / 2},
                           {0, 0, M_PI / 2, M_PI / 2},          {0.0625, 0.016, 0, M_PI}};

/// Origins of the frames after link 5 (elbow) and link 9 (hand) of H0·H(0)⋯H(9); q10 = all ten
/// joint angles.
std::pair<Eigen::Vector3d, Eigen::Vector3d> IcubDhProduct(const double q10[10]) {
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h.topLeftCorner<3, 3>() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Eigen::Vector3d elbow;
  for (int i = 0; i < 10; ++i) {
    h = h * Dh(kIcub[i].a, kIcub[i].d, kIcub[i].alpha, q10[i] + kIcub[i].offset);
    if (i == 5) elbow = h.block<3, 1>(0, 3);
  }
  return {elbow, h.block<3, 1>(0, 3)};
}

TEST(KinematicsTest, IcubMatchesDhProductAndKdl) {
  const ArmModel model = LoadShipped("icub-arm");
  ASSERT_EQ(model.dof(), 4);
  const ArmFunctions f(model);
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                KDL::Frame(KDL::Rotation(0, -1, 0, 0, 0, -1, 1, 0, 0))));
  for (const IcubRow& r : kIcub)
    // f_tip at q = 0 (KDL stores joint.pose(0)⁻¹ · f_tip): DH(a, α, d, offset).
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, 1.0, r.offset),
                                  KDL::Frame::DH(r.a, r.alpha, r.d, r.offset)));
  KDL::ChainFkSolverPos_recursive kdl_fk(chain);
  std::mt19937 rng(11);
  double worst_dh = 0, worst_kdl = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const auto q = testing::RandomInRange(model, &rng);
    double q10[10] = {0, 0, 0, q[0], q[1], q[2], q[3], 0, 0, 0};
    const auto [elbow, hand] = IcubDhProduct(q10);
    const auto hand_ours = f.PointPosition("hand", q), elbow_ours = f.PointPosition("elbow", q);
    KDL::JntArray kq(10);
    for (int i = 0; i < 10; ++i) kq(i) = q10[i];
    KDL::Frame hand_kdl, elbow_kdl;
    ASSERT_GE(kdl_fk.JntToCart(kq, hand_kdl), 0);
    ASSERT_GE(kdl_fk.JntToCart(kq, elbow_kdl, 7), 0);  // segments 0 (H0) … 6 (link 5)
    for (int k = 0; k < 3; ++k) {
      worst_dh = std::max({worst_dh, std::abs(hand_ours[k] - hand[k]),
                           std::abs(elbow_ours[k] - elbow[k])});
      worst_kdl = std::max({worst_kdl, std::abs(hand_ours[k] - hand_kdl.p(k)),
                            std::abs(elbow_ours[k] - elbow_kdl.p(k))});
    }
  }
  std::printf("icub FK: max |diff| vs DH product %.3g m, vs KDL %.3g m\n", worst_dh, worst_kdl);
  // Ten 4x4 products of O(0.1 m) entries: rounding is a few 1e-17 m; 1e-12 m leaves margin.
  EXPECT_LT(worst_dh, 1e-12);
  EXPECT_LT(worst_kdl, 1e-12);
}

// docs/models.md, "Conventions": zero pose hangs along −z; flexion swings forward (+x), abduction out to
// the right (−y).
TEST(KinematicsTest, HumanArmConventions) {
  const ArmModel model = LoadShipped("human-arm");
  const ArmFunctions f(model);
  const auto hand0 = f.PointPosition("hand", {0, 0, 0, 0, 0});
  EXPECT_NEAR(hand0[0], 0, 1e-15);
  EXPECT_NEAR(hand0[1], 0, 1e-15);
  EXPECT_NEAR(hand0[2], -(0.282 + 0.269), 1e-15);
  const auto flexed = f.PointPosition("elbow", {M_PI / 2, 0, 0, 0, 0});
  EXPECT_NEAR(flexed[0], 0.282, 1e-15);
  const auto abducted = f.PointPosition("elbow", {0, M_PI / 2, 0, 0, 0});
  EXPECT_NEAR(abducted[1], -0.282, 1e-15);
  // Elbow flexed 90° with the upper arm hanging: the forearm points forward.
  const auto elbow90 = f.PointPosition("hand", {0, 0, 0, M_PI / 2, 0});
  EXPECT_NEAR(elbow90[0], 0.269, 1e-15);
  EXPECT_NEAR(elbow90[2], -0.282, 1e-15);
  // Positive rotation turns the flexed forearm towards the body (+y for a right arm).
  const auto rotated = f.PointPosition("hand", {0, 0, M_PI / 2, M_PI / 2, 0});
  EXPECT_NEAR(rotated[1], 0.269, 1e-15);
}

// p⃛ from the chain rule against the central difference of p(q(t)) along
// q(t) = q0 + a sin(ω t + φ). Stencil (p(t+2h) − 2p(t+h) + 2p(t−h) − p(t−2h)) / (2h³): truncation
// error h²/4 · p⁽⁵⁾, rounding about 3 ε |p| / h³. With |p| < 0.6 m, ω ≤ 2 rad/s, a ≤ 0.4 rad,
// |p⁽⁵⁾| stays below ~10 m/s⁵, so h = 2e-3 gives ≲ 1e-5 (truncation) + ≲ 3e-8 (rounding) m/s³.
TEST(KinematicsTest, HandJerkMatchesFiniteDifferences) {
  for (const char* name : {"human-arm", "icub-arm"}) {
    const ArmModel model = LoadShipped(name);
    const int n = model.dof();
    const JointSymbols s = JointSymbols::Create(model);
    const PointMotion m = PointTimeDerivatives(model, "hand", s);
    const core::Function motion("hand_motion", {s.q, s.qd, s.qdd, s.qddd},
                                {m.position, m.velocity, m.acceleration, m.jerk});
    std::mt19937 rng(5);
    const auto q0 = testing::RandomInRange(model, &rng, 0.4);
    const auto a = testing::RandomVector(n, 0.4, &rng), w = testing::RandomVector(n, 2, &rng),
               phi = testing::RandomVector(n, M_PI, &rng);
    auto state = [&](double t, int order) {
      std::vector<double> v(n);
      for (int i = 0; i < n; ++i) {
        const double x = w[i] * t + phi[i];
        const double wk = std::pow(w[i], order);
        const double trig[4] = {std::sin(x), std::cos(x), -std::sin(x), -std::cos(x)};
        v[i] = (order == 0 ? q0[i] : 0.0) + a[i] * wk * trig[order % 4];
      }
      return v;
    };
    const double t = 0.3, h = 2e-3;
    const auto out = motion({state(t, 0), state(t, 1), state(t, 2), state(t, 3)});
    auto pos = [&](double tt) { return motion({state(tt, 0), state(tt, 1), state(tt, 2), state(tt, 3)})[0]; };
    const auto p2 = pos(t + 2 * h), p1 = pos(t + h), m1 = pos(t - h), m2 = pos(t - 2 * h);
    for (int k = 0; k < 3; ++k) {
      const double fd3 = (p2[k] - 2 * p1[k] + 2 * m1[k] - m2[k]) / (2 * h * h * h);
      EXPECT_NEAR(out[3][k], fd3, 2e-5) << name << " component " << k;
      const double fd1 = (p1[k] - m1[k]) / (2 * h);  // error h²/6 · p⃛
      EXPECT_NEAR(out[1][k], fd1, 1e-5) << name;
      const double fd2 = (p1[k] - 2 * out[0][k] + m1[k]) / (h * h);  // error h²/12 · p⁗
      EXPECT_NEAR(out[2][k], fd2, 1e-5) << name;
    }
  }
}

}  // namespace
}  // namespace invoc::models
