// The cost terms themselves (costs/*.cc) and their registry (costs/cost_registry.h), without a
// transcription: each integrand evaluated at a node of the planar two-link arm against closed
// forms — the planar kinematics and inverse dynamics, and time derivatives of them taken by
// central differences along a polynomial joint path.
//
// Tolerances. Closed forms evaluated in double precision: 1e-12 relative. Time derivatives by
// central differences of step δ: truncation δ²/6·|f⁽ᵏ⁺²⁾|-order, round-off ε|f|/δᵏ for the k-th
// derivative. The third derivative (jerk) uses the 4-point stencil with δ = 1e-3: truncation
// δ²/4·|p⁽⁵⁾| ≈ 2.5e-7·O(10) and round-off ≈ 2ε|p|/δ³ ≈ 4.4e-7·0.65 m, so 1e-5 relative;
// the first derivative (torque rate) with δ = 1e-5: ~1e-9, so 1e-7 relative.
#include "costs/cost_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "costs/arm_symbols.h"
#include "dsl/model_loader.h"

namespace invoc::costs {
namespace {

double Rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// The planar arm's parameters from its own file, so the closed forms use the shipped values.
struct Planar {
  models::ArmModel model = dsl::LoadModel("planar-2link");
  double l1 = model.parameters.at("l1"), l2 = model.parameters.at("l2");
  double m1 = model.parameters.at("m1"), m2 = model.parameters.at("m2");
  double I1 = model.parameters.at("I1"), I2 = model.parameters.at("I2");
  double c1 = l1 / 2, c2 = l2 / 2;  // COM at half length (the file's assumption)

  // Point positions in the horizontal plane (z = 0).
  std::vector<double> Hand(const std::vector<double>& q) const {
    return {l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]),
            l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]), 0.0};
  }
  std::vector<double> Elbow(const std::vector<double>& q) const {
    return {l1 * std::cos(q[0]), l1 * std::sin(q[0]), 0.0};
  }
  // M(q) of the two-link arm (e.g. Spong, Hutchinson & Vidyasagar, sec. 7.4).
  std::vector<std::vector<double>> Mass(const std::vector<double>& q) const {
    const double a = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q[1]));
    const double b = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q[1]));
    const double d = I2 + m2 * c2 * c2;
    return {{a, b}, {b, d}};
  }
  // τ = M q̈ + C(q, q̇) q̇ (no gravity in the horizontal plane).
  std::vector<double> Torque(const std::vector<double>& q, const std::vector<double>& qd,
                             const std::vector<double>& qdd) const {
    const auto M = Mass(q);
    const double hh = m2 * l1 * c2 * std::sin(q[1]);
    return {M[0][0] * qdd[0] + M[0][1] * qdd[1] - hh * (2 * qd[0] * qd[1] + qd[1] * qd[1]),
            M[1][0] * qdd[0] + M[1][1] * qdd[1] + hh * qd[0] * qd[0]};
  }
};

// A cubic joint path q(t) = a + b t + c t² + d t³ and its derivatives, so that q⃛ = 6d is the
// path's true third derivative.
struct Path {
  std::vector<double> a{0.5, 1.1}, b{0.7, -0.4}, c{-0.9, 1.3}, d{0.8, 0.6};
  std::vector<double> Q(double t) const { return Eval(t, 0); }
  std::vector<double> Eval(double t, int k) const {
    std::vector<double> out(2);
    for (int i = 0; i < 2; ++i) {
      if (k == 0) out[i] = a[i] + b[i] * t + c[i] * t * t + d[i] * t * t * t;
      if (k == 1) out[i] = b[i] + 2 * c[i] * t + 3 * d[i] * t * t;
      if (k == 2) out[i] = 2 * c[i] + 6 * d[i] * t;
      if (k == 3) out[i] = 6 * d[i];
    }
    return out;
  }
};

// Third time derivative of f(t) by the central 4-point stencil.
std::vector<double> ThirdDerivative(const std::function<std::vector<double>(double)>& f,
                                    double t, double h) {
  const auto p2 = f(t + 2 * h), p1 = f(t + h), m1 = f(t - h), m2 = f(t - 2 * h);
  std::vector<double> out(p2.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = (p2[i] - 2 * p1[i] + 2 * m1[i] - m2[i]) / (2 * h * h * h);
  return out;
}

double SquaredNorm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return s;
}

class PlanarTermTest : public ::testing::Test {
 protected:
  Planar arm;
  Path path;
  ArmSymbols symbols{arm.model};
  const CostRegistry& registry = CostRegistry::Builtin();
  double t = 0.3;

  // The named term with its defaults (and overrides), evaluated on the path's node at t.
  double Term(const std::string& name, const std::map<std::string, std::string>& strings = {}) {
    TermOptions o = registry.Defaults(name);
    for (const auto& [k, v] : strings) o.SetString(k, v);
    const Expr e = registry.Find(name)->integrand(symbols, o);
    ExprVector vars = symbols.State();
    const ExprVector u = symbols.Control();
    vars.insert(vars.end(), u.begin(), u.end());
    std::vector<double> values;
    for (int k = 0; k < 4; ++k)
      for (double v : path.Eval(t, k)) values.push_back(v);
    return core::Evaluate(e, vars, values);
  }
};

TEST_F(PlanarTermTest, HandAndElbowJerkAreTheSquaredThirdDerivativeOfTheClosedFormPosition) {
  const auto hand = ThirdDerivative([&](double s) { return arm.Hand(path.Q(s)); }, t, 1e-3);
  const auto elbow = ThirdDerivative([&](double s) { return arm.Elbow(path.Q(s)); }, t, 1e-3);
  EXPECT_LT(Rel(Term("hand_jerk"), SquaredNorm(hand)), 1e-5) << SquaredNorm(hand);
  EXPECT_LT(Rel(Term("elbow_jerk"), SquaredNorm(elbow)), 1e-5) << SquaredNorm(elbow);
  EXPECT_GT(SquaredNorm(hand), 1.0);  // a non-trivial point of the check
}

TEST_F(PlanarTermTest, PlanarHandJerkKeepsTheAxesGiven) {
  // The arm moves in the x-y plane: the default axes keep all of the jerk, z none of it.
  const double full = Term("hand_jerk");
  EXPECT_LT(Rel(Term("planar_hand_jerk"), full), 1e-12);
  EXPECT_LT(Rel(Term("planar_hand_jerk", {{"axes", "xyz"}}), full), 1e-12);
  EXPECT_EQ(Term("planar_hand_jerk", {{"axes", "z"}}), 0.0);
  const double x = Term("planar_hand_jerk", {{"axes", "x"}});
  const double y = Term("planar_hand_jerk", {{"axes", "y"}});
  EXPECT_LT(Rel(x + y, full), 1e-12);
  EXPECT_GT(x, 0.0);
  EXPECT_GT(y, 0.0);
  EXPECT_THROW(Term("planar_hand_jerk", {{"axes", "xw"}}), std::invalid_argument);
  EXPECT_THROW(Term("planar_hand_jerk", {{"axes", ""}}), std::invalid_argument);
  EXPECT_THROW(Term("hand_jerk", {{"point", "wrist"}}), std::invalid_argument);
}

TEST_F(PlanarTermTest, JointTermsAreSquaredNormsOfTheNodeState) {
  EXPECT_LT(Rel(Term("joint_jerk"), SquaredNorm(path.Eval(t, 3))), 1e-12);
  EXPECT_LT(Rel(Term("joint_acceleration"), SquaredNorm(path.Eval(t, 2))), 1e-12);
}

TEST_F(PlanarTermTest, TorqueTermsFollowTheClosedFormInverseDynamics) {
  auto tau = [&](double s) { return arm.Torque(path.Eval(s, 0), path.Eval(s, 1), path.Eval(s, 2)); };
  const auto tau_t = tau(t);
  EXPECT_LT(Rel(Term("effort"), SquaredNorm(tau_t)), 1e-12);
  // τ̇ by central differences along the path (the cubic path makes q⃛ its true third derivative).
  const double h = 1e-5;
  std::vector<double> rate(2);
  for (int i = 0; i < 2; ++i) rate[i] = (tau(t + h)[i] - tau(t - h)[i]) / (2 * h);
  EXPECT_LT(Rel(Term("torque_change"), SquaredNorm(rate)), 1e-7) << SquaredNorm(rate);
  // absolute_work: Σ √((τᵢ q̇ᵢ)² + ε²) − ε with the default ε.
  const double eps = registry.Defaults("absolute_work").Number("epsilon");
  const auto qd = path.Eval(t, 1);
  double work = 0.0;
  for (int i = 0; i < 2; ++i) work += std::sqrt(std::pow(tau_t[i] * qd[i], 2) + eps * eps) - eps;
  EXPECT_LT(Rel(Term("absolute_work"), work), 1e-12);
}

TEST_F(PlanarTermTest, GeodesicIsTheKineticMetricSpeedAndZeroAtRest) {
  const auto q = path.Eval(t, 0), qd = path.Eval(t, 1);
  const auto M = arm.Mass(q);
  double quad = 0.0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) quad += qd[i] * M[i][j] * qd[j];
  const double eps = registry.Defaults("geodesic").Number("epsilon");
  EXPECT_LT(Rel(Term("geodesic"), std::sqrt(quad + eps * eps) - eps), 1e-12);
  path.b = {0.0, 0.0};
  path.c = {0.0, 0.0};
  path.d = {0.0, 0.0};
  EXPECT_EQ(Term("geodesic"), 0.0);
}

TEST_F(PlanarTermTest, MuscleTermsRefuseAModelWithoutMuscles) {
  for (const char* name : {"muscle_force", "muscle_force_change"}) {
    try {
      Term(name);
      ADD_FAILURE() << name << " accepted a model without muscles";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("planar-2link"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no muscles"), std::string::npos) << e.what();
    }
  }
}

TEST(MuscleTermTest, MuscleTermsAreSquaredForcesAndRates) {
  const models::ArmModel model = dsl::LoadModel("human-arm");
  ASSERT_GT(model.muscles.size(), 0u);
  ArmSymbols symbols(model);
  const auto& registry = CostRegistry::Builtin();
  std::vector<double> f, fd;
  ExprVector vars = symbols.forces(), rates = symbols.force_rates();
  for (std::size_t j = 0; j < vars.size(); ++j) {
    f.push_back(10.0 * std::sin(1.0 + j));
    fd.push_back(-3.0 * std::cos(2.0 + j));
  }
  const Expr force = registry.Find("muscle_force")->integrand(symbols, registry.Defaults("muscle_force"));
  const Expr change =
      registry.Find("muscle_force_change")->integrand(symbols, registry.Defaults("muscle_force_change"));
  EXPECT_LT(Rel(core::Evaluate(force, vars, f), SquaredNorm(f)), 1e-12);
  EXPECT_LT(Rel(core::Evaluate(change, rates, fd), SquaredNorm(fd)), 1e-12);
}

TEST(CostRegistryTest, BuiltinTermsOptionsAndDefaults) {
  const auto& r = CostRegistry::Builtin();
  const std::vector<std::string> names = r.Names();
  // The eleven motion terms and `duration`, the cost of time of a free final time.
  EXPECT_EQ(names.size(), 12u);
  EXPECT_NE(std::find(names.begin(), names.end(), "duration"), names.end());
  for (const std::string& name : names) {
    ASSERT_NE(r.Find(name), nullptr) << name;
    EXPECT_FALSE(r.Find(name)->doc.empty()) << name;
    EXPECT_TRUE(static_cast<bool>(r.Find(name)->integrand)) << name;
    // Common options first, then the term's own.
    const auto all = r.AllOptions(name);
    ASSERT_GE(all.size(), 2u);
    EXPECT_EQ(all[0].key, "weight");
    EXPECT_EQ(all[1].key, "reference");
    EXPECT_EQ(all.size(), 2 + r.Find(name)->options.size()) << name;
    // Every own option has its default filled in.
    const TermOptions d = r.Defaults(name);
    for (const OptionSpec& o : r.Find(name)->options) EXPECT_TRUE(d.Has(o.key)) << name << "." << o.key;
  }
  EXPECT_EQ(r.Find("no_such_term"), nullptr);
  EXPECT_THROW(r.Defaults("no_such_term"), std::out_of_range);
  EXPECT_DOUBLE_EQ(r.Defaults("geodesic").Number("epsilon"), 1e-3);
  EXPECT_EQ(r.Defaults("planar_hand_jerk").String("axes"), "xy");
  EXPECT_EQ(r.Defaults("hand_jerk").String("point"), "hand");
  // Every term and option is in the printed table.
  const std::string table = r.Describe();
  for (const std::string& name : names) EXPECT_NE(table.find(name), std::string::npos) << name;
}

TEST(CostRegistryTest, DuplicatesAndMissingOptionsAreErrors) {
  CostRegistry r;
  r.Register(JointJerkTerm());
  EXPECT_THROW(r.Register(JointJerkTerm()), std::logic_error);
  EXPECT_EQ(r.Names(), std::vector<std::string>{"joint_jerk"});
  TermOptions o;
  o.SetNumber("epsilon", 2.0);
  EXPECT_EQ(o.Number("epsilon"), 2.0);
  try {
    o.Number("missing");
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
  EXPECT_THROW(o.String("epsilon"), std::out_of_range);
}

}  // namespace
}  // namespace invoc::costs
