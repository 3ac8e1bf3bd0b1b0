// Inverse dynamics cross-checks: Orocos KDL's ChainIdSolver_RNE on chains built here from
// docs/models.md's numbers (an independent implementation and an independent transcription of the
// tables), the textbook closed form of the planar 2-link arm, and ID = M q̈ + b with M from the
// body Jacobians.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "models/arm_functions.h"
#include "models/dynamics.h"
#include "models/kinematics.h"
#include "tests/models/test_util.h"

namespace invoc::models {
namespace {
using testing::LoadShipped;
using testing::MaxRelativeError;
using testing::RandomInRange;
using testing::RandomVector;

constexpr double kDeg = M_PI / 180.0;

/// iCub right arm v1 from docs/models.md (iKin DH table, iDyn inertias), all 10 joints as KDL RotZ
/// joints after the fixed H0 segment.
KDL::Chain IcubKdlChain() {
  struct Row { double a, d, alpha, offset; };
  const Row dh[10] = {{0.032, 0, M_PI / 2, 0},           {0, -0.0055, M_PI / 2, -M_PI / 2},
                      {-0.0233647, -0.1433, M_PI / 2, -105 * kDeg},
                      {0, -0.10774, M_PI / 2, -M_PI / 2}, {0, 0, -M_PI / 2, -M_PI / 2},
                      {-0.015, -0.15228, -M_PI / 2, -105 * kDeg},
                      {0.015, 0, M_PI / 2, 0},             {0, -0.1373, M_PI / 2, -M_PI / 2},
                      {0, 0, M_PI / 2, M_PI / 2},          {0.0625, 0.016, 0, M_PI}};
  struct Dyn { int link; double m, cx, cy, cz, ixx, ixy, ixz, iyy, iyz, izz; };
  const Dyn dyn[6] = {
      {3, 0.189, 0.005e-3, 18.7e-3, 1.19e-3, 123.0e-6, 0.021e-6, -0.001e-6, 24.4e-6, 4.22e-6, 113.0e-6},
      {4, 0.179, -0.094e-3, -6.27e-3, -16.6e-3, 137.0e-6, -0.453e-6, 0.203e-6, 83.0e-6, 20.7e-6, 99.3e-6},
      {5, 0.884, 1.79e-3, -62.9e-3, 0.064e-3, 743.0e-6, 63.9e-6, 0.851e-6, 336.0e-6, -3.61e-6, 735.0e-6},
      {6, 0.074, -13.7e-3, -3.71e-3, 1.05e-3, 28.4e-6, -0.502e-6, -0.399e-6, 9.24e-6, -0.371e-6, 29.9e-6},
      {7, 0.525, -0.347e-3, 71.3e-3, -4.76e-3, 766.0e-6, 5.66e-6, 1.40e-6, 164.0e-6, 18.2e-6, 699.0e-6},
      {9, 0.213, 7.73e-3, -8.05e-3, -9.00e-3, 154.0e-6, 12.6e-6, -6.08e-6, 250.0e-6, 17.6e-6, 378.0e-6}};
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                KDL::Frame(KDL::Rotation(0, -1, 0, 0, 0, -1, 1, 0, 0))));
  for (int i = 0; i < 10; ++i) {
    KDL::RigidBodyInertia inertia;
    for (const Dyn& d : dyn)
      if (d.link == i)
        inertia = KDL::RigidBodyInertia(
            d.m, KDL::Vector(d.cx, d.cy, d.cz),
            KDL::RotationalInertia(d.ixx, d.iyy, d.izz, d.ixy, d.ixz, d.iyz));
    // KDL's Segment takes f_tip at joint position 0 (it stores joint.pose(0)⁻¹ · f_tip), so with
    // a joint offset the tip at q = 0 is DH(a, α, d, offset); then pose(q) = Rz(q + offset) ·
    // DH(a, α, d, 0) = Rz(θ) Tz(d) Tx(a) Rx(α).
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ, 1.0, dh[i].offset),
                                  KDL::Frame::DH(dh[i].a, dh[i].alpha, dh[i].d, dh[i].offset),
                                  inertia));
  }
  return chain;
}

/// Human arm from docs/models.md (de Leva fractions, M = 75 kg), each joint a fixed segment to its
/// location followed by a rotation about its axis; the hand is a second body on the forearm
/// frame, added with KDL's own RigidBodyInertia sum.
KDL::Chain HumanKdlChain() {
  const double mass = 75, l1 = 0.282, l2 = 0.269, lh = 0.086;
  auto body = [](double m, double com_z, double rs, double rt, double rl, double len) {
    const double s = m * len * len;
    return KDL::RigidBodyInertia(m, KDL::Vector(0, 0, com_z),
                                 KDL::RotationalInertia(s * rs * rs, s * rt * rt, s * rl * rl));
  };
  const KDL::RigidBodyInertia upper = body(0.0271 * mass, -0.5772 * l1, 0.285, 0.269, 0.158, l1);
  const KDL::RigidBodyInertia fore = body(0.0162 * mass, -0.4574 * l2, 0.276, 0.265, 0.121, l2);
  const KDL::RigidBodyInertia hand =
      body(0.0061 * mass, -(l2 + 0.79 * lh), 0.628, 0.513, 0.401, lh);
  KDL::Chain c;
  auto rot = [&](KDL::Vector axis, KDL::RigidBodyInertia in) {
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Vector(0, 0, 0), axis, KDL::Joint::RotAxis),
                              KDL::Frame::Identity(), in));
  };
  rot(KDL::Vector(0, -1, 0), KDL::RigidBodyInertia());
  rot(KDL::Vector(-1, 0, 0), KDL::RigidBodyInertia());
  rot(KDL::Vector(0, 0, 1), upper);
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0, 0, -l1))));
  rot(KDL::Vector(0, -1, 0), KDL::RigidBodyInertia());
  rot(KDL::Vector(0, 0, -1), fore + hand);
  return c;
}

/// KDL torques for the full joint vector; `active` maps invoc's q to KDL's joint indices.
std::vector<double> KdlTorques(const KDL::Chain& chain, const std::vector<int>& active,
                               const std::vector<double>& q, const std::vector<double>& qd,
                               const std::vector<double>& qdd, const KDL::Vector& gravity) {
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray kq(n), kqd(n), kqdd(n), tau(n);
  for (std::size_t i = 0; i < active.size(); ++i) {
    kq(active[i]) = q[i];
    kqd(active[i]) = qd[i];
    kqdd(active[i]) = qdd[i];
  }
  KDL::ChainIdSolver_RNE solver(chain, gravity);
  KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  EXPECT_GE(solver.CartToJnt(kq, kqd, kqdd, wrenches, tau), 0);
  std::vector<double> out;
  for (int i : active) out.push_back(tau(i));
  return out;
}

double CompareWithKdl(const std::string& model_name, const KDL::Chain& chain,
                      const std::vector<int>& kdl_active) {
  const ArmModel model = LoadShipped(model_name);
  const ArmFunctions f(model);
  std::mt19937 rng(42);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = RandomInRange(model, &rng);
    const auto qd = RandomVector(model.dof(), 2.0, &rng);
    const auto qdd = RandomVector(model.dof(), 5.0, &rng);
    const auto ours = f.InverseDynamics(q, qd, qdd);
    const auto kdl = KdlTorques(chain, kdl_active, q, qd, qdd, KDL::Vector(0, 0, -9.81));
    worst = std::max(worst, MaxRelativeError(ours, kdl));
  }
  return worst;
}

// Both are double-precision RNEA on the same numbers, with different operation orders: they
// agree to a few hundred ulps of the largest torque, far inside 1e-9.
TEST(DynamicsTest, IcubMatchesKdl) {
  const double err = CompareWithKdl("icub-arm", IcubKdlChain(), {3, 4, 5, 6});
  RecordProperty("max_relative_error", std::to_string(err));
  std::printf("icub-arm vs KDL: max relative error %.3g\n", err);
  EXPECT_LT(err, 1e-9);
}

TEST(DynamicsTest, HumanArmMatchesKdl) {
  const double err = CompareWithKdl("human-arm", HumanKdlChain(), {0, 1, 2, 3, 4});
  std::printf("human-arm vs KDL: max relative error %.3g\n", err);
  EXPECT_LT(err, 1e-9);
}

// Textbook closed form (e.g. Spong, Hutchinson, Vidyasagar, §7.4; lc = COM distance, I about the
// COM): M11 = I1 + I2 + m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 c2), M12 = I2 + m2 (lc2² + l1 lc2 c2),
// M22 = I2 + m2 lc2², h = m2 l1 lc2 s2; τ1 = M11 q̈1 + M12 q̈2 − h (2 q̇1 q̇2 + q̇2²),
// τ2 = M12 q̈1 + M22 q̈2 + h q̇1².
TEST(DynamicsTest, Planar2LinkMatchesClosedForm) {
  const ArmModel model = LoadShipped("planar-2link");
  const ArmFunctions f(model);
  const double l1 = 0.31, m1 = 1.93, m2 = 1.52, i1 = 0.04, i2 = 0.06;
  const double lc1 = 0.31 / 2, lc2 = 0.34 / 2;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = RandomVector(2, M_PI, &rng), qd = RandomVector(2, 3, &rng),
               qdd = RandomVector(2, 10, &rng);
    const double c2 = std::cos(q[1]), h = m2 * l1 * lc2 * std::sin(q[1]);
    const double m11 = i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    const double m12 = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2), m22 = i2 + m2 * lc2 * lc2;
    const std::vector<double> expected = {
        m11 * qdd[0] + m12 * qdd[1] - h * (2 * qd[0] * qd[1] + qd[1] * qd[1]),
        m12 * qdd[0] + m22 * qdd[1] + h * qd[0] * qd[0]};
    EXPECT_LT(MaxRelativeError(f.InverseDynamics(q, qd, qdd), expected), 1e-12);
    const auto mass = f.MassMatrix(q);
    EXPECT_LT(MaxRelativeError(mass, {m11, m12, m12, m22}), 1e-12);
  }
}

// RNEA against M(q) q̈ + b(q, q̇), M from Σ m J_vᵀJ_v + J_ωᵀ I J_ω (a different algorithm).
TEST(DynamicsTest, InverseDynamicsEqualsMassTimesAccelerationPlusBias) {
  for (const char* name : {"icub-arm", "human-arm", "planar-2link"}) {
    const ArmModel model = LoadShipped(name);
    const ArmFunctions f(model);
    const int n = model.dof();
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      const auto q = RandomInRange(model, &rng), qd = RandomVector(n, 2, &rng),
                 qdd = RandomVector(n, 5, &rng);
      const auto mass = f.MassMatrix(q);
      const auto bias = f.BiasTorques(q, qd);
      std::vector<double> expected(bias);
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) expected[r] += mass[r * n + c] * qdd[c];
      EXPECT_LT(MaxRelativeError(f.InverseDynamics(q, qd, qdd), expected), 1e-10) << name;
      for (int r = 0; r < n; ++r) {
        EXPECT_GT(mass[r * n + r], 0) << name;
        for (int c = 0; c < n; ++c)
          EXPECT_NEAR(mass[r * n + c], mass[c * n + r], 1e-14) << name;
      }
    }
  }
}

// τ = A F with the human arm's constant moment arms (docs/models.md).
TEST(DynamicsTest, HumanMuscleTorques) {
  const ArmModel model = LoadShipped("human-arm");
  ASSERT_EQ(model.muscles.size(), 7u);
  const JointSymbols s = JointSymbols::Create(model);
  const ExprVector forces = Expr::Symbols("F", 7);
  const core::Function fn("muscles", {s.q, forces}, {MuscleTorques(model, s.q, forces)});
  const std::vector<double> f = {10, 20, 30, 40, 50, 60, 70};
  const auto tau = fn({{0.1, 0.2, 0.3, 0.4, 0.5}, f})[0];
  const std::vector<double> expected = {0.040 * 10 + 0.030 * 60, 0.040 * 20 + 0.020 * 70,
                                        0.020 * 30, 0.025 * 40 + 0.030 * 60 + 0.020 * 70,
                                        0.010 * 50};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(tau[i], expected[i], 1e-12);
}

}  // namespace
}  // namespace invoc::models
