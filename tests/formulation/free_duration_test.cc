// Free final time (issue 20): the forward problem with T a decision variable against an
// independent computation — a golden-section search over fixed durations, each solved with the
// same cost — and the free-T NLP's exact derivatives against finite differences in every scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/derivative_check.h"
#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "formulation/reaching_problem.h"
#include "planar_b1.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

constexpr double kT0 = 1.0;     // initial T and the reference motion's duration (s)
constexpr double kTStar = 0.8;  // the continuous optimum the weight below is chosen for (s)

// B1's planar reach with joint jerk and the time cost, ε = 0 (joint jerk leaves no null space):
// with the references fixed at T0, the continuous objective is F(T) = (T0/T)⁵ + w T/T0 — joint
// jerk of a minimum-jerk motion scales as T⁻⁵ and the reference motion *is* the joint
// minimum-jerk motion — whose minimum T* = T0 (5/w)^(1/6) is 0.8 s for w = 5 (T0/T*)⁶.
//
// The hyperbolic cost of time (form hyperbolic, β = 2/s): g(T) = βT/(1 + βT), normalised by its
// value g(T0) on the reference motion, F(T) = (T0/T)⁵ + w g(T)/g(T0), stationary where
// 5 T0⁵/T⁶ = w g'(T)/g(T0), g'(T) = β/(1 + βT)²: w = 5 T0⁵/T*⁶ · g(T0)/g'(T*) puts the minimum
// at T* = 0.8 s too (F' < 0 at 0.5 s and > 0 from 0.8 s to 1.2 s: one minimum in the bracket).
constexpr double kBeta = 2.0;  // 1/s
double G(double T) { return kBeta * T / (1.0 + kBeta * T); }
double DG(double T) { return kBeta / ((1.0 + kBeta * T) * (1.0 + kBeta * T)); }

ReachingSpec Spec(core::Scheme scheme, int intervals, bool hyperbolic = false) {
  const double w = hyperbolic ? 5.0 * std::pow(kT0, 5) / std::pow(kTStar, 6) * G(kT0) / DG(kTStar)
                              : 5.0 * std::pow(kT0 / kTStar, 6);
  ReachingSpec s = testing::PlanarB1Spec({"joint_jerk", "duration"}, {1.0, w}, intervals);
  if (hyperbolic) {
    s.terms[1].options.SetString("form", "hyperbolic");
    s.terms[1].options.SetNumber("beta", kBeta);
  }
  s.regularization = 0.0;
  s.scheme = scheme;
  s.duration = kT0;
  return s;
}

solvers::SolveReport Solve(ReachingProblem& p) {
  solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-11";
  opts.max_iter = 500;
  return solvers::IpoptSolver(opts).Solve(p.transcription().nlp());
}

// Golden-section search for the minimum of a unimodal f on [a, b] down to a bracket of `tol`.
double GoldenSection(const std::function<double(double)>& f, double a, double b, double tol) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a), fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

void ExpectFreeMatchesSearch(core::Scheme scheme, bool hyperbolic = false) {
  ReachingSpec free_spec = Spec(scheme, 30, hyperbolic);
  free_spec.free_duration = true;
  free_spec.duration_min = 0.3;
  free_spec.duration_max = 3.0;
  ReachingProblem free_problem(free_spec);
  const auto r = Solve(free_problem);
  ASSERT_TRUE(r.solved()) << r.Summary();
  const double t_free = free_problem.Duration(r.x.data());

  // The fixed problems get the free problem's references as given values, so that every one of
  // them has the same cost (an 'auto' reference would be recomputed at each fixed T).
  const std::vector<double> refs = free_problem.references();
  // ∫ 1 dt = T0 over the reference motion; hyperbolic: g(T0) = 2/3, exact in every scheme.
  EXPECT_NEAR(refs[1], hyperbolic ? G(kT0) : kT0, 1e-12);
  int solves = 0;
  auto fixed_objective = [&](double T) {
    ReachingSpec s = Spec(scheme, 30, hyperbolic);
    s.duration = T;
    for (std::size_t i = 0; i < refs.size(); ++i) s.terms[i].reference = refs[i];
    ReachingProblem p(s);
    const auto rf = Solve(p);
    EXPECT_TRUE(rf.solved()) << "T = " << T << ": " << rf.Summary();
    ++solves;
    return rf.objective;
  };
  // Bracket [0.5, 1.2] s around the continuous optimum 0.8 s; 1e-7 s is far inside the 1e-4
  // asked: the objective's flatness at its minimum (F'' ≈ 30/T*² ... ≈ 100) and Ipopt's 1e-11
  // make the search's own error ~1e-6 s.
  const double t_search = GoldenSection(fixed_objective, 0.5, 1.2, 1e-7);
  const double f_search = fixed_objective(t_search);
  std::printf("%s: free T = %.7f s, objective %.9f; search T = %.7f s, objective %.9f (%d "
              "fixed solves)\n",
              core::SchemeName(scheme), t_free, r.objective, t_search, f_search, solves);
  EXPECT_NEAR(t_free, t_search, 1e-4) << core::SchemeName(scheme) << " after " << solves;
  EXPECT_NEAR(r.objective, f_search, 1e-4 * std::abs(f_search)) << core::SchemeName(scheme);
  // And the continuous optimum within the discretisation's error at N = 30 (a few per mille).
  EXPECT_NEAR(t_free, kTStar, 0.01 * kTStar) << core::SchemeName(scheme);
  // The motion's times end at T.
  EXPECT_DOUBLE_EQ(free_problem.Extract(r.x.data()).t.back(), t_free);
}

TEST(FreeDurationTest, TrapezoidalMatchesAGoldenSectionSearchOverFixedDurations) {
  ExpectFreeMatchesSearch(core::Scheme::kTrapezoidal);
}

TEST(FreeDurationTest, HermiteSimpsonMatchesAGoldenSectionSearchOverFixedDurations) {
  ExpectFreeMatchesSearch(core::Scheme::kHermiteSimpson);
}

TEST(FreeDurationTest, EulerMatchesAGoldenSectionSearchOverFixedDurations) {
  ExpectFreeMatchesSearch(core::Scheme::kEuler);
}

TEST(FreeDurationTest, HyperbolicCostOfTimeMatchesAGoldenSectionSearch) {
  ExpectFreeMatchesSearch(core::Scheme::kTrapezoidal, true);
  ExpectFreeMatchesSearch(core::Scheme::kHermiteSimpson, true);
}

TEST(FreeDurationTest, HyperbolicTermIsExactAndItsOptionsChecked) {
  // The term's integral at a fixed T is g(T) = βT/(1 + βT) to rounding (its integrand is
  // constant, the quadrature weights sum to 1), its exact derivatives in T with a free T.
  for (const std::string& name : core::SchemeNames()) {
    ReachingSpec s = Spec(core::ParseScheme(name), 6, true);
    s.duration = 0.7;
    s.terms[1].reference = 1.0;
    ReachingProblem fixed(s);
    std::vector<double> x(fixed.transcription().nlp().num_variables());
    fixed.transcription().nlp().InitialGuess(x.data());
    EXPECT_NEAR(fixed.NormalizedTermValues(x.data())[1], G(0.7), 1e-14) << name;
    s.free_duration = true;
    s.duration_min = 0.2;
    s.duration_max = 2.0;
    ReachingProblem free(s);
    core::BlockNlp& nlp = free.transcription().nlp();
    x.assign(nlp.num_variables(), 0.0);
    nlp.InitialGuess(x.data());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * std::sin(2.0 + i);
    x.back() = 0.9;
    EXPECT_NEAR(free.NormalizedTermValues(x.data())[1], G(0.9), 1e-14) << name;
    core::DerivativeCheckOptions opts;
    opts.lambda.assign(nlp.num_constraints(), 0.3);
    const auto report = core::CheckDerivatives(nlp, x.data(), opts);
    EXPECT_TRUE(report.ok()) << name << ":\n" << report.Summary();
  }
  auto error = [](const std::string& key, const std::string& value) -> std::string {
    ReachingSpec s = Spec(core::Scheme::kTrapezoidal, 4, true);
    if (key == "beta") s.terms[1].options.SetNumber("beta", std::stod(value));
    else s.terms[1].options.SetString(key, value);
    try {
      ReachingProblem p(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("form", "exponential").find("form: expected linear or hyperbolic"),
            std::string::npos);
  EXPECT_NE(error("beta", "0").find("beta: must be > 0"), std::string::npos);
}

TEST(FreeDurationTest, ExactDerivativesInEveryScheme) {
  // The muscle arm (path equalities A(q)F = ID), torque limits (path inequalities), a hand goal
  // and the ε terms: every block kind of the transcription carries T. At a perturbed point
  // (T = 0.93 s, not the initial 0.9 s), against central differences.
  for (const std::string& name : core::SchemeNames()) {
    ReachingSpec s;
    s.model = dsl::LoadModel("human-arm");
    const auto& registry = costs::CostRegistry::Builtin();
    s.terms = {{"hand_jerk", registry.Defaults("hand_jerk"), 1.0, {}},
               {"duration", registry.Defaults("duration"), 0.5, {}}};
    s.start.q = {0.3, 0.2, 0.0, 1.4, 0.0};
    s.goal.position = {0.40, -0.16, -0.05};
    s.duration = 0.9;
    s.free_duration = true;
    s.duration_min = 0.2;
    s.duration_max = 3.0;
    s.intervals = 4;
    s.scheme = core::ParseScheme(name);
    s.limits.torques = true;
    ReachingProblem p(s);
    core::BlockNlp& nlp = p.transcription().nlp();
    ASSERT_EQ(p.transcription().DurationIndex(), nlp.num_variables() - 1);
    std::vector<double> x(nlp.num_variables());
    nlp.InitialGuess(x.data());
    ASSERT_DOUBLE_EQ(x.back(), 0.9);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * std::sin(1.0 + i);
    x.back() = 0.93;
    core::DerivativeCheckOptions opts;
    opts.lambda.assign(nlp.num_constraints(), 0.0);
    for (std::size_t i = 0; i < opts.lambda.size(); ++i) opts.lambda[i] = std::cos(0.5 * i);
    const auto report = core::CheckDerivatives(nlp, x.data(), opts);
    EXPECT_TRUE(report.ok()) << name << ":\n" << report.Summary();
    // The objective's T-derivative is not trivially zero (the check would then see nothing).
    std::vector<double> grad(x.size());
    nlp.ObjectiveGradient(x.data(), grad.data());
    EXPECT_GT(std::abs(grad.back()), 1e-3) << name;
  }
}

TEST(FreeDurationTest, FileKeysAndTheirErrors) {
  const std::string head =
      "model: planar-2link\n"
      "task: { start: { q: [0.3, 1.9] }, goal: { q: [0.9, 1.2] } }\n"
      "costs: [joint_jerk, duration]\n";
  const dsl::ProblemSpec spec = dsl::ParseProblem(
      head + "discretization: { duration: { free: true, min: 0.4, max: 2.5 } }\n", "t.yaml", ".");
  EXPECT_TRUE(spec.duration_free);
  EXPECT_DOUBLE_EQ(spec.duration_min, 0.4);
  EXPECT_DOUBLE_EQ(spec.duration_max, 2.5);
  EXPECT_DOUBLE_EQ(*spec.duration, std::sqrt(0.4 * 2.5));  // the documented default: 1.0 s
  const ReachingSpec r = dsl::MakeReachingSpec(spec, dsl::LoadModel("planar-2link"));
  EXPECT_TRUE(r.free_duration);
  const dsl::ProblemSpec fixed = dsl::ParseProblem(
      head + "discretization: { duration: { free: false, initial: 0.7 } }\n", "t.yaml", ".");
  EXPECT_FALSE(fixed.duration_free);
  EXPECT_DOUBLE_EQ(*fixed.duration, 0.7);
  auto error = [&](const std::string& d) -> std::string {
    try {
      dsl::ParseProblem(head + "discretization: { duration: " + d + " }\n", "t.yaml", ".");
    } catch (const dsl::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("{ min: 0.4, max: 2.5, initial: 3 }").find(
                "t.yaml:4:60: discretization.duration.initial: must lie in [min, max]"),
            std::string::npos)
      << error("{ min: 0.4, max: 2.5, initial: 3 }");
  EXPECT_NE(error("{ min: 0.4 }").find("discretization.duration"), std::string::npos)
      << error("{ min: 0.4 }");
  EXPECT_NE(error("{ min: 2, max: 1 }").find("discretization.duration.max: must exceed min"),
            std::string::npos);
  EXPECT_NE(error("{ mn: 0.4, max: 2 }").find("did you mean 'min'"), std::string::npos)
      << error("{ mn: 0.4, max: 2 }");
}

}  // namespace
}  // namespace invoc::formulation
