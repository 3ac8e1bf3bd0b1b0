// ∂x*/∂w on the active set (solvers/lower_level_sensitivity.h) against central differences of
// Ipopt re-solves: a small weighted BlockNlp with an active bound, an active inequality row, an
// inactive row and an equality row; the planar reaching problem with and without an active
// elbow-velocity limit; and the classification of weakly active constraints.
#include "solvers/lower_level_sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/expr.h"
#include "formulation/reaching_problem.h"
#include "solvers/bilevel_nested.h"
#include "solvers/ipopt_solver.h"
#include "tests/formulation/planar_b1.h"

namespace invoc::solvers {
namespace {

using core::BlockInstance;
using core::BlockKind;
using core::Expr;
using core::ExprVector;

// Ipopt to 1e-12 with bounds not relaxed (bound_relax_factor 0): the returned point is then on
// its active bounds up to the barrier's slack μ/z ~ 1e-13, not offset by 1e-8.
IpoptSolverOptions Tight() {
  IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-12";
  o.ipopt["bound_relax_factor"] = "0";
  o.max_iter = 500;
  return o;
}

// minimise w₀ F₀ + w₁ F₁ over x ∈ R⁴,
//   F₀ = (x₀ − 2)² + (x₁ + 1)² + x₂² + (x₃ − 0.3)² + 0.1 x₀⁴,
//   F₁ = (x₀ + 1)² + (x₁ − 2)² + (x₂ − 0.2)² + x₃² + x₀ x₁,
// s.t. x₀² + x₁ + x₂ = 1 (equality), x₀ − x₁ ≤ 0 (F₀ pulls it to 3: active), x₂ + x₃ ≤ 10
// (inactive), x₂ ≥ 0.5 (both terms pull x₂ below: active), −5 ≤ x₃ ≤ 5 (inactive).
std::unique_ptr<core::BlockNlp> SmallNlp() {
  const ExprVector y = Expr::Symbols("y", 4);
  const Expr f0 = square(y[0] - 2.0) + square(y[1] + 1.0) + square(y[2]) + square(y[3] - 0.3) +
                  0.1 * pow(y[0], 4);
  const Expr f1 = square(y[0] + 1.0) + square(y[1] - 2.0) + square(y[2] - 0.2) + square(y[3]) +
                  y[0] * y[1];
  auto kind = std::make_shared<BlockKind>(
      "small", y, ExprVector{},
      ExprVector{f0, f1, square(y[0]) + y[1] + y[2], y[0] - y[1], y[2] + y[3]});
  auto nlp = std::make_unique<core::BlockNlp>(4, 3);
  nlp->SetNumWeights(2);
  const int k = nlp->AddKind(kind);
  BlockInstance in;
  in.vars = {0, 1, 2, 3};
  in.rows = {BlockInstance::kObjective, BlockInstance::kObjective, 0, 1, 2};
  in.coefs = {1, 1, 1, 1, 1};
  in.weight_index = {0, 1, BlockInstance::kUnweighted, BlockInstance::kUnweighted,
                     BlockInstance::kUnweighted};
  nlp->AddInstance(k, in);
  const double inf = std::numeric_limits<double>::infinity();
  nlp->x_lower() = {-inf, -inf, 0.5, -5.0};
  nlp->x_upper() = {inf, inf, inf, 5.0};
  nlp->g_lower() = {1.0, -inf, -inf};
  nlp->g_upper() = {1.0, 0.0, 10.0};
  nlp->x0() = {0.0, 0.0, 1.0, 0.0};
  nlp->Finalize();
  return nlp;
}

// ∂x*/∂wᵢ by central differences of re-solves (warm-started at the solution), step h in wᵢ.
std::vector<double> FiniteDifference(core::BlockNlp& nlp, const std::vector<double>& w, int i,
                                     double h, const SolveReport& at) {
  const WarmStart warm{at.x, at.lambda, at.z_lower, at.z_upper};
  std::vector<double> wp = w, wm = w;
  wp[i] += h;
  wm[i] -= h;
  nlp.SetWeights(wp);
  const SolveReport p = IpoptSolver(Tight()).Solve(nlp, warm);
  nlp.SetWeights(wm);
  const SolveReport m = IpoptSolver(Tight()).Solve(nlp, warm);
  nlp.SetWeights(w);
  EXPECT_TRUE(p.solved() && m.solved()) << p.status << " " << m.status;
  std::vector<double> d(at.x.size());
  for (std::size_t j = 0; j < d.size(); ++j) d[j] = (p.x[j] - m.x[j]) / (2 * h);
  return d;
}

TEST(LowerLevelSensitivity, SmallNlpWithActiveBoundAndRowMatchesResolves) {
  auto nlp = SmallNlp();
  const std::vector<double> w = {0.6, 0.4};
  nlp->SetWeights(w);
  const SolveReport s = IpoptSolver(Tight()).Solve(*nlp);
  ASSERT_TRUE(s.solved()) << s.Summary();
  // The constraints the problem was built to have active are: x₀ = x₁ and x₂ = 0.5.
  EXPECT_NEAR(s.x[0] - s.x[1], 0.0, 1e-9);
  EXPECT_NEAR(s.x[2], 0.5, 1e-9);
  Sensitivity sens;
  std::string error;
  ASSERT_TRUE(LowerLevelSensitivity(*nlp, s.x, s.lambda, s.z_lower, s.z_upper, &sens, &error))
      << error;
  EXPECT_EQ(sens.active.equality_rows, 1);
  EXPECT_EQ(sens.active.active_inequality_rows, 1);
  EXPECT_EQ(sens.active.inactive_inequality_rows, 1);
  EXPECT_EQ(sens.active.active_bounds, 1);
  EXPECT_EQ(sens.active.fixed_variables, 0);
  EXPECT_EQ(sens.active.weakly_active, 0) << sens.message;
  EXPECT_FALSE(sens.one_sided());
  EXPECT_EQ(sens.active.held, std::vector<int>{2});
  EXPECT_EQ(sens.active.rows, (std::vector<int>{0, 1}));
  for (int i = 0; i < 2; ++i) {
    // h = 1e-5: the active set holds (the multipliers are O(1)); truncation O(h²) ~ 1e-10,
    // solver noise 1e-12/1e-5 = 1e-7.
    const std::vector<double> fd = FiniteDifference(*nlp, w, i, 1e-5, s);
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(sens.dx_dw[i * 4 + j], fd[j], 1e-6 * (1 + std::abs(fd[j])))
          << "dx" << j << "/dw" << i;
  }
  // The held variable does not move, and the active row x₀ − x₁ = 0 stays: dx₀ = dx₁.
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(sens.dx_dw[i * 4 + 2], 0.0);
    EXPECT_NEAR(sens.dx_dw[i * 4 + 0], sens.dx_dw[i * 4 + 1], 1e-12);
  }
  // Treating the active set as the old code did (every row an equality, bounds ignored) gives
  // a different, wrong derivative: the bound matters.
  nlp->x_lower()[2] = -std::numeric_limits<double>::infinity();
  nlp->g_upper()[2] = nlp->g_lower()[2] = s.x[2] + s.x[3];  // row 2 as an equality
  Sensitivity wrong;
  ASSERT_TRUE(LowerLevelSensitivity(*nlp, s.x, s.lambda, {}, {}, &wrong, &error)) << error;
  EXPECT_GT(std::abs(wrong.dx_dw[2]), 1e-3);
}

TEST(LowerLevelSensitivity, HypergradientIsTheChainRuleThroughTheSensitivity) {
  auto nlp = SmallNlp();
  const std::vector<double> w = {0.3, 0.7};
  nlp->SetWeights(w);
  const SolveReport s = IpoptSolver(Tight()).Solve(*nlp);
  ASSERT_TRUE(s.solved());
  // D(x) = Σ x_j², ∂D/∂x = 2x; dD/dw by central differences of re-solves.
  std::vector<double> dD_dx(4), dD_dw;
  for (int j = 0; j < 4; ++j) dD_dx[j] = 2 * s.x[j];
  ActiveSet active;
  std::string error;
  ASSERT_TRUE(Hypergradient(*nlp, s.x, s.lambda, s.z_lower, s.z_upper, dD_dx, &dD_dw, &active,
                            &error))
      << error;
  EXPECT_EQ(active.active_bounds, 1);
  for (int i = 0; i < 2; ++i) {
    const std::vector<double> fd = FiniteDifference(*nlp, w, i, 1e-5, s);
    double expect = 0.0;
    for (int j = 0; j < 4; ++j) expect += dD_dx[j] * fd[j];
    EXPECT_NEAR(dD_dw[i], expect, 1e-6 * (1 + std::abs(expect)));
  }
}

TEST(LowerLevelSensitivity, WeakActivityIsCountedAndNamed) {
  auto nlp = SmallNlp();
  // A point on the bound x₂ = 0.5 and on the row x₀ − x₁ = 0 with zero multipliers: both
  // active, both weakly; x₃ = 5 on its upper bound with z_U = 1: active, strictly.
  const std::vector<double> x = {0.5, 0.5, 0.5, 5.0};
  const std::vector<double> lambda = {0.3, 0.0, 0.0};
  const std::vector<double> zl = {0, 0, 0, 0}, zu = {0, 0, 0, 1.0};
  const ActiveSet a = FindActiveSet(*nlp, x, lambda, zl, zu, {});
  EXPECT_EQ(a.active_inequality_rows, 1);
  EXPECT_EQ(a.active_bounds, 2);
  EXPECT_EQ(a.weakly_active, 2);
  ASSERT_EQ(a.weakly_active_names.size(), 2u);
  Sensitivity sens;
  std::string error;
  ASSERT_TRUE(LowerLevelSensitivity(*nlp, x, lambda, zl, zu, &sens, &error)) << error;
  EXPECT_TRUE(sens.one_sided());
  EXPECT_NE(sens.message.find("one-sided"), std::string::npos) << sens.message;
}

// B1's lower level, N = 20, weights (0.5, 0.3, 0.2), an elbow velocity limit (∞: none).
formulation::ReachingSpec PlanarSpec(double elbow_velocity_limit) {
  formulation::ReachingSpec s = testing::PlanarB1Spec(
      {"hand_jerk", "joint_jerk", "torque_change"}, {0.5, 0.3, 0.2}, 20);
  s.velocity_bounds = std::isfinite(elbow_velocity_limit);
  for (auto& j : s.model.joints) j.velocity_limit = models::kNoLimit;
  s.model.joints[1].velocity_limit = elbow_velocity_limit;
  return s;
}

void CheckReaching(double elbow_velocity_limit, int expect_min_bounds) {
  formulation::ReachingProblem p(PlanarSpec(elbow_velocity_limit));
  core::BlockNlp& nlp = p.transcription().nlp();
  const std::vector<double> w = nlp.weights();
  const SolveReport s = IpoptSolver(Tight()).Solve(nlp);
  ASSERT_TRUE(s.solved()) << s.Summary();
  Sensitivity sens;
  std::string error;
  ASSERT_TRUE(LowerLevelSensitivity(nlp, s.x, s.lambda, s.z_lower, s.z_upper, &sens, &error))
      << error;
  std::printf("elbow limit %g rad/s: %s\n", elbow_velocity_limit, sens.message.c_str());
  EXPECT_GE(sens.active.active_bounds, expect_min_bounds);
  EXPECT_EQ(sens.active.weakly_active, 0) << sens.message;
  const int n = nlp.num_variables();
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> fd = FiniteDifference(nlp, w, i, 1e-5, s);
    double scale = 0.0, worst = 0.0;
    for (int j = 0; j < n; ++j) scale = std::max(scale, std::abs(fd[j]));
    for (int j = 0; j < n; ++j)
      worst = std::max(worst, std::abs(sens.dx_dw[static_cast<std::size_t>(i) * n + j] - fd[j]));
    std::printf("  dx/dw%d: max |fd| %.4g, max |ift - fd| %.3g\n", i, scale, worst);
    // Relative to the largest entry: truncation O(h²) and solver noise 1e-12/h ~ 1e-7.
    EXPECT_LT(worst, 1e-5 * scale) << "weight " << i;
  }
}

TEST(LowerLevelSensitivity, PlanarReachWithoutLimitsMatchesResolves) {
  CheckReaching(models::kNoLimit, 0);
}

TEST(LowerLevelSensitivity, PlanarReachWithActiveElbowVelocityLimitMatchesResolves) {
  // 70 °/s: the unconstrained reach peaks at ~1.3 rad/s at the elbow (0.7 rad in 1 s,
  // minimum-jerk peak 1.875 · 0.7), so the limit 1.2217 rad/s is active around mid-reach.
  CheckReaching(70.0 * M_PI / 180.0, 1);
}

}  // namespace
}  // namespace invoc::solvers
