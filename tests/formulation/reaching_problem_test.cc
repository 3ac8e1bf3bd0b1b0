// The forward reaching problem against the Flash–Hogan closed form, its derivatives against
// finite differences for every registered term, and its normalisation contract.
#include "formulation/reaching_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/derivative_check.h"
#include "dsl/model_loader.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

ReachingSpec MinJerkSpec(int n, core::Scheme scheme, double epsilon = 1e-4) {
  ReachingSpec s;
  s.regularization = epsilon;
  s.model = dsl::LoadModel("human-arm");
  TermChoice hand{"hand_jerk", costs::CostRegistry::Builtin().Defaults("hand_jerk"), 1.0, {}};
  s.terms = {hand};
  s.start.q = {0.3, 0.2, 0.0, 1.4, 0.0};
  s.goal.position = {0.40, -0.16, -0.05};
  s.duration = 0.9;
  s.intervals = n;
  s.scheme = scheme;
  return s;
}

solvers::SolveReport Solve(ReachingProblem& p) {
  solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-8";
  opts.max_iter = 500;
  return solvers::IpoptSolver(opts).Solve(p.transcription().nlp());
}

// Max distance (m) of the computed hand nodes from the minimum-jerk trajectory between the
// computed start and end hand positions: x(t) = x₀ + (x_f − x₀)(10s³ − 15s⁴ + 6s⁵).
double MinJerkDeviation(const ReachingProblem& p, const std::vector<double>& x) {
  const Motion m = p.Extract(x.data());
  const auto& hand = m.points.at("hand");
  const double T = m.t.back();
  double worst = 0.0;
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    const double s = m.t[k] / T;
    const double sigma = s * s * s * (10 - 15 * s + 6 * s * s);
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double ref = hand.front()[a] + (hand.back()[a] - hand.front()[a]) * sigma;
      d2 += (hand[k][a] - ref) * (hand[k][a] - ref);
    }
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

TEST(ReachingProblemTest, HandJerkReproducesFlashHoganBelowOneMillimetre) {
  ReachingProblem p(MinJerkSpec(50, core::Scheme::kTrapezoidal));
  const auto r = Solve(p);
  ASSERT_TRUE(r.solved()) << r.Summary();
  const Motion m = p.Extract(r.x.data());
  // The goal constraint holds.
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(m.points.at("hand").back()[a], p.spec().goal.position[a], 1e-8);
  // Issue 4: below 1 mm at N = 50 (the anchor's B2-minjerk, docs/benchmarks.md: 0.059 mm).
  EXPECT_LT(MinJerkDeviation(p, r.x), 1e-3);
}

TEST(ReachingProblemTest, MinJerkDeviationShrinksAtTheSchemeOrder) {
  // Two measures. (a) The deviation from Flash–Hogan shrinks with N; it tends to the small bias
  // of the ε-regularisation (~0.01 mm at ε = 1e-4), not to zero. (b) The discretisation error
  // proper, measured against the N = 200 solution (which shares the ε bias), shrinks at the
  // trapezoidal scheme's order 2: e(N) = C (h² − h₂₀₀²), so doubling N divides it by
  // (1/N² − 1/200²) / (1/(2N)² − 1/200²) = 4.2 (N = 25) and 5.0 (N = 50); the observed ratios
  // must match order 2 within ±25 %.
  ReachingProblem fine(MinJerkSpec(200, core::Scheme::kTrapezoidal));
  const auto rf = Solve(fine);
  ASSERT_TRUE(rf.solved()) << rf.Summary();
  const auto fine_hand = fine.Extract(rf.x.data()).points.at("hand");
  std::vector<double> dev, err;
  for (int n : {25, 50, 100}) {
    ReachingProblem p(MinJerkSpec(n, core::Scheme::kTrapezoidal));
    const auto r = Solve(p);
    ASSERT_TRUE(r.solved()) << "N = " << n << "\n" << r.Summary();
    dev.push_back(MinJerkDeviation(p, r.x));
    const auto hand = p.Extract(r.x.data()).points.at("hand");
    double worst = 0.0;
    for (int k = 0; k <= n; ++k) {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = hand[k][a] - fine_hand[k * (200 / n)][a];
        d2 += d * d;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
    err.push_back(worst);
    std::printf("N = %d: %d iterations, Flash-Hogan deviation %.4f mm, vs N = 200 %.4f mm\n", n,
                r.iterations, 1e3 * dev.back(), 1e3 * err.back());
  }
  EXPECT_GT(dev[0], dev[1]);
  EXPECT_GT(dev[1], dev[2]);
  EXPECT_LT(dev[2], 0.05e-3);
  const double expected[2] = {(1.0 / 625 - 1.0 / 40000) / (1.0 / 2500 - 1.0 / 40000),
                              (1.0 / 2500 - 1.0 / 40000) / (1.0 / 10000 - 1.0 / 40000)};
  for (int i = 0; i < 2; ++i) {
    const double ratio = err[i] / err[i + 1];
    EXPECT_GT(ratio, 0.75 * expected[i]) << "doubling " << i;
    EXPECT_LT(ratio, 1.25 * expected[i]) << "doubling " << i;
  }
}

TEST(ReachingProblemTest, EveryTermHasExactDerivatives) {
  // Every registered term, on the muscle model, checked against central
  // finite differences of the NLP's own functions at the (non-trivial) reference motion.
  const auto& registry = costs::CostRegistry::Builtin();
  for (const std::string& name : registry.Names()) {
    ReachingSpec s = MinJerkSpec(4, core::Scheme::kTrapezoidal);
    s.terms = {TermChoice{name, registry.Defaults(name), 1.0, {}}};
    ReachingProblem p(s);
    core::BlockNlp& nlp = p.transcription().nlp();
    std::vector<double> x(nlp.num_variables());
    nlp.InitialGuess(x.data());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * std::sin(1.0 + i);
    core::DerivativeCheckOptions opts;
    opts.lambda.assign(nlp.num_constraints(), 0.0);
    for (std::size_t i = 0; i < opts.lambda.size(); ++i) opts.lambda[i] = std::cos(0.5 * i);
    // Terms with a smoothed |x| or sqrt (ε = 1e-3) have fourth derivatives of order 1/ε³, so
    // the central-difference truncation error of the Hessian, h²·f⁗/6 with h = 1e-5, reaches
    // ~1e-5 relative there; 1e-6 elsewhere.
    opts.tolerance = (name == "absolute_work" || name == "geodesic") ? 1e-4 : 1e-6;
    const auto report = core::CheckDerivatives(nlp, x.data(), opts);
    EXPECT_TRUE(report.ok()) << name << ":\n" << report.Summary();
  }
}

TEST(ReachingProblemTest, NormalisationDependsOnlyOnWhatARecordingFixes) {
  // A hand goal and the joint goal that the solved motion reached must give the same term
  // references, so weights identified from a recording are not rescaled.
  ReachingSpec hand_goal = MinJerkSpec(20, core::Scheme::kTrapezoidal);
  hand_goal.terms.push_back({"joint_jerk", costs::CostRegistry::Builtin().Defaults("joint_jerk"), 0.5, {}});
  ReachingProblem a(hand_goal);
  const auto r = Solve(a);
  ASSERT_TRUE(r.solved());
  ReachingSpec joint_goal = hand_goal;
  joint_goal.goal = Endpoint{};
  joint_goal.goal.q = a.Extract(r.x.data()).q.back();
  ReachingProblem b(joint_goal);
  for (std::size_t i = 0; i < a.references().size(); ++i)
    EXPECT_NEAR(b.references()[i] / a.references()[i], 1.0, 1e-6) << a.term_names()[i];
}

TEST(ReachingProblemTest, RejectsBadTasks) {
  ReachingSpec s = MinJerkSpec(10, core::Scheme::kTrapezoidal);
  s.start.q = {0.3, 0.2};
  EXPECT_THROW(
      {
        try {
          ReachingProblem p(s);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("expected 5 joint angles"), std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  s = MinJerkSpec(10, core::Scheme::kTrapezoidal);
  s.goal.position = {2.0, 0.0, 0.0};  // 2 m from the shoulder: out of reach
  EXPECT_THROW(ReachingProblem{s}, std::invalid_argument);
  s = MinJerkSpec(10, core::Scheme::kTrapezoidal);
  s.terms[0].name = "hand_jrek";
  EXPECT_THROW(ReachingProblem{s}, std::invalid_argument);
}

}  // namespace
}  // namespace invoc::formulation

namespace invoc::formulation {
namespace {

// Max distance of a path from the chord between its ends, relative to the chord's length.
double RelativeCurvature(const std::vector<std::vector<double>>& p) {
  const auto& a = p.front();
  const auto& b = p.back();
  double len2 = 0.0;
  for (int i = 0; i < 3; ++i) len2 += (b[i] - a[i]) * (b[i] - a[i]);
  double worst = 0.0;
  for (const auto& x : p) {
    double t = 0.0;
    for (int i = 0; i < 3; ++i) t += (x[i] - a[i]) * (b[i] - a[i]);
    t /= len2;
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) d2 += std::pow(x[i] - a[i] - t * (b[i] - a[i]), 2);
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst / std::sqrt(len2);
}

TEST(ReachingProblemTest, TorqueChangeCurvesThePlanarHandPathAndHandJerkDoesNot) {
  // Uno, Kawato & Suzuki (1989): minimum torque change predicts gently curved hand paths for
  // planar reaches, minimum hand jerk straight ones. Reach across the workspace (docs/benchmarks.md,
  // B1 postures), each term alone.
  auto solve = [](const std::string& term) {
    ReachingSpec s;
    s.model = dsl::LoadModel("planar-2link");
    s.terms = {{term, costs::CostRegistry::Builtin().Defaults(term), 1.0, {}}};
    s.start.q = {0.3, 1.9};
    s.goal.q = {0.9, 1.2};
    s.duration = 1.0;
    s.intervals = 50;
    ReachingProblem p(s);
    const auto r = Solve(p);
    EXPECT_TRUE(r.solved()) << term << "\n" << r.Summary();
    return RelativeCurvature(p.Extract(r.x.data()).points.at("hand"));
  };
  const double jerk = solve("hand_jerk"), torque = solve("torque_change");
  std::printf("relative curvature: hand_jerk %.2e, torque_change %.2e\n", jerk, torque);
  // Hand jerk: straight to discretisation accuracy (< 0.1 % of the reach). Torque change: a
  // visible curve, at least 1 % of the reach, and at least ten times the hand-jerk one.
  EXPECT_LT(jerk, 1e-3);
  EXPECT_GT(torque, 1e-2);
  EXPECT_GT(torque, 10 * jerk);
}

}  // namespace
}  // namespace invoc::formulation
