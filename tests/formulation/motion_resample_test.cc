// The motion on a uniform time grid (formulation/motion_resample.h): cubic Hermite interpolation
// reproduces cubics exactly and converges as h⁴ on smooth motions; the grid's ends are as stated;
// on an arm's motion the interpolated hand agrees with the forward kinematics of the interpolated
// joint angles; bad steps and motions are refused.
#include "formulation/motion_resample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"

namespace invoc::formulation {
namespace {

// A one-joint motion with q = f(t) and its derivatives at n + 1 uniform nodes on [0, T].
Motion OneJoint(int n, double T, const std::function<double(double, int)>& f) {
  Motion m;
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    m.t.push_back(t);
    m.q.push_back({f(t, 0)});
    m.qd.push_back({f(t, 1)});
    m.qdd.push_back({f(t, 2)});
    m.qddd.push_back({f(t, 3)});
    m.tau.push_back({f(t, 1)});  // no derivative given: interpolated linearly
  }
  return m;
}

TEST(MotionResampleTest, ReproducesACubicExactly) {
  // q = t³ − 2t² + 0.5t: Hermite interpolation is exact for cubics (q with q̇), q̇ is quadratic
  // (with q̈), q̈ linear (with q⃛); only round-off remains.
  auto f = [](double t, int d) {
    switch (d) {
      case 0: return t * t * t - 2 * t * t + 0.5 * t;
      case 1: return 3 * t * t - 4 * t + 0.5;
      case 2: return 6 * t - 4;
      default: return 6.0;
    }
  };
  const Motion r = ResampleMotion(OneJoint(7, 1.3, f), 0.0137);
  ASSERT_GT(r.t.size(), 90u);
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    const double t = r.t[j];
    EXPECT_NEAR(t, 0.0137 * j, 1e-12);
    EXPECT_NEAR(r.q[j][0], f(t, 0), 1e-12) << t;
    EXPECT_NEAR(r.qd[j][0], f(t, 1), 1e-12) << t;
    EXPECT_NEAR(r.qdd[j][0], f(t, 2), 1e-12) << t;
    EXPECT_NEAR(r.qddd[j][0], 6.0, 1e-12) << t;
  }
}

TEST(MotionResampleTest, ConvergesAsTheFourthPowerOfTheNodeSpacing) {
  auto f = [](double t, int d) {
    const double w = 3.0;  // derivative d of sin(w t)
    return std::pow(w, d) * std::sin(w * t + d * M_PI / 2);
  };
  auto max_error = [&](int n) {
    const Motion r = ResampleMotion(OneJoint(n, 1.0, f), 1e-3);
    double e = 0.0;
    for (std::size_t j = 0; j < r.t.size(); ++j) e = std::max(e, std::abs(r.q[j][0] - f(r.t[j], 0)));
    return e;
  };
  // Hermite's error bound h⁴/384 max|q⁗| = h⁴ 81/384: halving h divides the error by ≈ 16.
  const double e10 = max_error(10), e20 = max_error(20);
  EXPECT_LT(e10, 81.0 / 384 * 1e-4 * 1.0001);
  EXPECT_GT(e10 / e20, 13.0);
  EXPECT_LT(e10 / e20, 19.0);
}

TEST(MotionResampleTest, TheGridEndsAtTheLastMultipleOfTheStep) {
  auto f = [](double t, int d) { return d == 0 ? t : d == 1 ? 1.0 : 0.0; };
  const Motion m = OneJoint(4, 1.0, f);
  // 1.0 s is ten steps of 0.1 s (to round-off): the last node is the last sample.
  const Motion a = ResampleMotion(m, 0.1);
  ASSERT_EQ(a.t.size(), 11u);
  EXPECT_DOUBLE_EQ(a.t.back(), 1.0);
  EXPECT_DOUBLE_EQ(a.q.back()[0], 1.0);
  // 0.3 s: samples at 0, 0.3, 0.6, 0.9.
  const Motion b = ResampleMotion(m, 0.3);
  ASSERT_EQ(b.t.size(), 4u);
  EXPECT_NEAR(b.t.back(), 0.9, 1e-15);
  // Torques have no derivative column: linear between nodes (here constant 1).
  for (const auto& row : b.tau) EXPECT_DOUBLE_EQ(row[0], 1.0);
}

TEST(MotionResampleTest, TheHandAgreesWithTheKinematicsOfTheJoints) {
  // A planar two-link reach q(t) = q₀ + (q₁ − q₀) s(t), s the minimum-jerk profile; the hand
  // and its velocity at the nodes from the forward kinematics (velocity by central differences
  // of it along q(t), ε = 1e-6 s: error ~1e-10 m/s). Both interpolants approximate the same
  // smooth curve to O(h⁴): with h = 0.025 s the hand's fourth derivative (≲ 2e3 m/s⁴ here)
  // bounds each by ~1e-6 m, and they must agree to 1e-5 m.
  const models::ArmModel model = dsl::LoadModel("planar-2link");
  const models::ArmFunctions arm(model);
  const double T = 1.0;
  const std::vector<double> q0 = {0.2, 1.4}, q1 = {0.9, 0.6};
  auto q_at = [&](double t, int d) {
    const double s = t / T;
    const double p[4] = {10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5),
                         (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4)) / T,
                         (60 * s - 180 * s * s + 120 * s * s * s) / (T * T),
                         (60 - 360 * s + 360 * s * s) / (T * T * T)};
    std::vector<double> q(2);
    for (int i = 0; i < 2; ++i) q[i] = (d == 0 ? q0[i] : 0.0) + (q1[i] - q0[i]) * p[d];
    return q;
  };
  Motion m;
  const int n = 40;
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    m.t.push_back(t);
    m.q.push_back(q_at(t, 0));
    m.qd.push_back(q_at(t, 1));
    m.qdd.push_back(q_at(t, 2));
    m.qddd.push_back(q_at(t, 3));
    m.points["hand"].push_back(arm.PointPosition("hand", q_at(t, 0)));
    const double eps = 1e-6;
    const auto a = arm.PointPosition("hand", q_at(t + eps, 0));
    const auto b = arm.PointPosition("hand", q_at(t - eps, 0));
    std::vector<double> v(3);
    for (int c = 0; c < 3; ++c) v[c] = (a[c] - b[c]) / (2 * eps);
    m.point_velocities["hand"].push_back(v);
  }
  const Motion r = ResampleMotion(m, 0.004);
  ASSERT_EQ(r.t.size(), 251u);
  double worst = 0.0;
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    const auto p = arm.PointPosition("hand", r.q[j]);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - r.points.at("hand")[j][c]));
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(r.point_velocities.at("hand").size(), r.t.size());
}

TEST(MotionResampleTest, RefusesBadStepsAndMotions) {
  auto f = [](double t, int) { return t; };
  const Motion m = OneJoint(4, 1.0, f);
  for (double dt : {0.0, -0.1, double(NAN), double(INFINITY)}) EXPECT_THROW(ResampleMotion(m, dt), std::invalid_argument);
  EXPECT_THROW(ResampleMotion(m, 1e-8), std::invalid_argument);  // 10⁸ samples
  Motion one;
  one.t = {0.0};
  one.q = {{0.0}};
  EXPECT_THROW(ResampleMotion(one, 0.1), std::invalid_argument);
  Motion back = m;
  back.t[2] = back.t[1];
  try {
    ResampleMotion(back, 0.1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("node 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace invoc::formulation
