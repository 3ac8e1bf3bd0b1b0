// The Ipopt adapter on the Hock–Schittkowski zoo, with exact derivatives from SymbolicNlp.
#include "solvers/ipopt_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "solvers/zoo/hs_problems.h"
#include "tests/solvers/test_nlps.h"

namespace invoc::solvers {
namespace {

using core::Expr;
using core::ExprVector;

// Ipopt stops when the scaled KKT error is below tol = 1e-8 (its default). At a non-degenerate
// minimum (second-order sufficiency, strict complementarity, independent active gradients) the
// distance to x* is of the order of the KKT error divided by the curvature, so 1e-6 allows a
// condition factor of 100; the published figures add their own rounding (published_accuracy).
constexpr double kSolutionTolerance = 1e-6;

class ZooTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ZooTest, SolvesToPublishedOptimum) {
  zoo::ZooProblem p = zoo::HockSchittkowskiProblem(GetParam());
  core::SymbolicNlp nlp(p.spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  ASSERT_EQ(r.status, "solved") << r.Summary();
  const double tol = kSolutionTolerance + p.published_accuracy;
  EXPECT_NEAR(r.objective, p.f_star, tol * std::max(1.0, std::abs(p.f_star))) << r.Summary();
  ASSERT_EQ(r.x.size(), p.x_star.size());
  for (std::size_t i = 0; i < r.x.size(); ++i) EXPECT_NEAR(r.x[i], p.x_star[i], tol) << "x" << i;
  // Ipopt relaxes every bound b by bound_relax_factor·max(1, |b|) = 1e-8·max(1, |b|) (its
  // default), so a solution may sit that far outside an active bound (HS071: 25 − 2.5e-7); the
  // largest active bound in the zoo is 40.
  EXPECT_LE(r.constraint_violation, 1e-8 * 50.0);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.nlp.variables, nlp.num_variables());
  EXPECT_EQ(r.nlp.constraints, nlp.num_constraints());
}

TEST_P(ZooTest, MultipliersSatisfyStationarity) {
  // ∇f(x*) + J_g(x*)ᵀλ − z_L + z_U = 0 is Ipopt's sign convention; check it with our own
  // derivatives, to the dual tolerance Ipopt guarantees (dual_inf_tol 1, but tol 1e-8 scaled
  // by s_d ≤ 100 bounds it by 1e-6).
  zoo::ZooProblem p = zoo::HockSchittkowskiProblem(GetParam());
  core::SymbolicNlp nlp(p.spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  ASSERT_EQ(r.status, "solved");
  const int n = nlp.num_variables();
  std::vector<double> grad(n), jac(nlp.JacobianPattern().nnz());
  nlp.ObjectiveGradient(r.x.data(), grad.data());
  nlp.JacobianValues(r.x.data(), jac.data());
  const auto& entries = nlp.JacobianPattern().entries();
  for (std::size_t k = 0; k < entries.size(); ++k)
    grad[entries[k].col] += jac[k] * r.lambda[entries[k].row];
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(grad[i] - r.z_lower[i] + r.z_upper[i], 0.0, 1e-6) << "component " << i;
}

INSTANTIATE_TEST_SUITE_P(HockSchittkowski, ZooTest,
                         ::testing::Values("hs071", "hs035", "hs040", "rosenbrock", "hs006",
                                           "hs021", "hs039", "hs076"));

TEST(IpoptSolver, Hs071SizesAndTiming) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs071").spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  ASSERT_TRUE(r.solved());
  // g₁ = x₁x₂x₃x₄ and g₂ = Σxᵢ² both depend on all four variables; the Lagrangian Hessian's lower
  // triangle is dense (4·5/2 = 10): ∂²(x₁x₂x₃x₄)/∂xᵢ∂xⱼ ≠ 0 for every i ≠ j.
  EXPECT_EQ(r.nlp.jacobian_nnz, 8);
  EXPECT_EQ(r.nlp.hessian_nnz, 10);
  EXPECT_GE(r.timing.total_s, r.timing.solver_s);
  EXPECT_GE(r.timing.total_s, r.timing.function_evaluations_s);
  EXPECT_GT(r.timing.function_evaluations_s, 0.0);
  EXPECT_NE(r.Summary().find("status: solved"), std::string::npos);
}

TEST(IpoptSolver, IterationLimitIsAStatus) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions options;
  options.max_iter = 3;  // Rosenbrock from (−1.2, 1) needs about 20
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, "maximum_iterations");
  EXPECT_EQ(r.iterations, 3);
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.x.size(), 2u);
}

TEST(IpoptSolver, OptionsPassThroughTypedByIpoptsRegistry) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions options;
  options.ipopt["max_iter"] = "2";            // integer option
  options.ipopt["tol"] = "1e-10";             // numeric option
  options.ipopt["mu_strategy"] = "adaptive";  // string option
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, "maximum_iterations");
  EXPECT_EQ(r.iterations, 2);
}

TEST(IpoptSolver, InvalidOptionIsAStatus) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions options;
  options.ipopt["no_such_option"] = "1";
  SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, "invalid_option");
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos);
  options.ipopt.clear();
  options.ipopt["max_iter"] = "many";
  r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, "invalid_option");
}

TEST(IpoptSolver, InvocDefaultsAreAcceptedByThisIpopt) {
  // Every default (the four MUMPS options among them) must be a registered option with a valid
  // value, otherwise Solve() returns "invalid_option".
  EXPECT_EQ(IpoptSolver::Defaults().at("mumps_pivot_order"), "3");
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs035").spec);
  EXPECT_EQ(IpoptSolver().Solve(nlp).status, "solved");
}

TEST(IpoptSolver, QuasiNewtonOnlyWhenAsked) {
  core::SymbolicNlp inner(zoo::HockSchittkowskiProblem("hs071").spec);
  testing::WrappedNlp exact(&inner);
  ASSERT_TRUE(IpoptSolver().Solve(exact).solved());
  EXPECT_GT(exact.hessian_calls, 0);

  testing::WrappedNlp lbfgs(&inner);
  IpoptSolverOptions options;
  options.ipopt["hessian_approximation"] = "limited-memory";
  const SolveReport r = IpoptSolver(options).Solve(lbfgs);
  EXPECT_TRUE(r.solved()) << r.Summary();
  EXPECT_EQ(lbfgs.hessian_calls, 0);
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
}

TEST(IpoptSolver, ProgressCallbackSeesEveryIterationAndCanStop) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs071").spec);
  std::vector<IterationInfo> seen;
  IpoptSolverOptions options;
  options.progress = [&seen](const IterationInfo& info) {
    seen.push_back(info);
    return true;
  };
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  ASSERT_TRUE(r.solved());
  // Ipopt calls back for iterations 0 … iterations (the initial point included).
  ASSERT_EQ(static_cast<int>(seen.size()), r.iterations + 1);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k].iteration, static_cast<int>(k));
  EXPECT_NEAR(seen.back().objective, r.objective, 1e-9);
  EXPECT_LE(seen.back().inf_pr, 1e-8);

  options.progress = [](const IterationInfo& info) { return info.iteration < 2; };
  const SolveReport stopped = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(stopped.status, "user_stop");
  EXPECT_EQ(stopped.iterations, 2);
}

TEST(IpoptSolver, WarmStartFromTheSolutionConvergesFaster) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs071").spec);
  const SolveReport cold = IpoptSolver().Solve(nlp);
  ASSERT_TRUE(cold.solved());
  WarmStart warm{cold.x, cold.lambda, cold.z_lower, cold.z_upper};
  IpoptSolverOptions options;
  // Keep the barrier small and the start where it is (Ipopt's warm-start advice).
  options.ipopt["mu_init"] = "1e-9";
  options.ipopt["warm_start_bound_push"] = "1e-12";
  options.ipopt["warm_start_mult_bound_push"] = "1e-12";
  const SolveReport r = IpoptSolver(options).Solve(nlp, warm);
  ASSERT_TRUE(r.solved()) << r.Summary();
  EXPECT_LT(r.iterations, cold.iterations);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], cold.x[i], 1e-7);
}

// IpoptSession (ipopt_solver.h): solves that share MUMPS's analysis return what fresh solves
// return, to the last bit. The reason is structural, not a tolerance: with invoc's MUMPS
// settings (ICNTL(6) = ICNTL(8) = 0) the analysis reads only the pattern, so a kept analysis
// equals the one a fresh solve would compute, and the factorisations that follow are the same
// arithmetic on the same numbers.
std::vector<SolveReport> SolvesFromStarts(core::Nlp& nlp, const IpoptSolverOptions& o, int count) {
  std::vector<double> x0(nlp.num_variables());
  nlp.InitialGuess(x0.data());
  std::vector<SolveReport> out;
  for (int k = 0; k < count; ++k) {
    WarmStart start;
    start.x = x0;
    for (std::size_t i = 0; i < x0.size(); ++i) start.x[i] += 0.1 * k * (i % 2 ? -1.0 : 1.0);
    out.push_back(IpoptSolver(o).Solve(nlp, start));
  }
  return out;
}

void ExpectSameSolves(const std::vector<SolveReport>& a, const std::vector<SolveReport>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].status, b[k].status) << "solve " << k;
    EXPECT_EQ(a[k].iterations, b[k].iterations) << "solve " << k;
    EXPECT_EQ(a[k].x, b[k].x) << "solve " << k;  // bitwise
    EXPECT_EQ(a[k].lambda, b[k].lambda) << "solve " << k;
  }
}

TEST(IpoptSession, SharedAnalysesGiveTheSameSolvesBitForBit) {
  ASSERT_TRUE(IpoptSession::Active()) << "Ipopt's MUMPS calls do not reach invoc's dmumps_c";
  for (const char* name : {"hs071", "hs076", "rosenbrock"}) {
    core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem(name).spec);
    const std::vector<SolveReport> fresh = SolvesFromStarts(nlp, {}, 4);
    IpoptSession session;
    std::vector<SolveReport> shared;
    {
      const IpoptSession::Scope scope(session);
      shared = SolvesFromStarts(nlp, {}, 4);
    }
    ExpectSameSolves(fresh, shared);
    // One pattern: the first solve analyses, the three others reuse its analysis.
    EXPECT_EQ(session.analyses(), 1) << name;
    EXPECT_EQ(session.shared(), 3) << name;
    for (const SolveReport& r : shared) EXPECT_TRUE(r.solved()) << name << ": " << r.Summary();
  }
}

TEST(IpoptSession, KeepsOnePerPatternUpToItsLimitAndSharesOnlyPatternOnlyAnalyses) {
  core::SymbolicNlp a(zoo::HockSchittkowskiProblem("hs071").spec);
  core::SymbolicNlp b(zoo::HockSchittkowskiProblem("hs076").spec);
  auto alternate = [&](IpoptSession* session, const IpoptSolverOptions& o) {
    std::unique_ptr<IpoptSession::Scope> scope;
    if (session) scope = std::make_unique<IpoptSession::Scope>(*session);
    std::vector<SolveReport> out;
    for (int k = 0; k < 2; ++k)
      for (core::Nlp* nlp : {static_cast<core::Nlp*>(&a), static_cast<core::Nlp*>(&b)})
        out.push_back(IpoptSolver(o).Solve(*nlp));
    return out;
  };
  const std::vector<SolveReport> fresh = alternate(nullptr, {});
  IpoptSession two(2), one(1);
  ExpectSameSolves(fresh, alternate(&two, {}));
  EXPECT_EQ(two.analyses(), 2);  // a, b analysed; the second a and b reuse
  EXPECT_EQ(two.shared(), 2);
  ExpectSameSolves(fresh, alternate(&one, {}));
  EXPECT_EQ(one.analyses(), 4);  // b's instance pushes a's out, and so on
  EXPECT_EQ(one.shared(), 0);
  // Automatic permutation and scaling from the values (ICNTL(6) = 7, ICNTL(8) = 77): the
  // analysis reads the matrix, so it is never shared.
  IpoptSolverOptions values;
  values.ipopt["mumps_permuting_scaling"] = "7";
  values.ipopt["mumps_scaling"] = "77";
  IpoptSession session;
  ExpectSameSolves(alternate(nullptr, values), alternate(&session, values));
  EXPECT_EQ(session.analyses(), 4);
  EXPECT_EQ(session.shared(), 0);
}

TEST(IpoptSolver, WarmStartOfTheWrongLengthIsAStatus) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs071").spec);
  WarmStart warm;
  warm.x = {1.0, 2.0};
  EXPECT_EQ(IpoptSolver().Solve(nlp, warm).status, "invalid_problem");
}

TEST(IpoptSolver, NanDuringTheSolveMakesIpoptShortenTheStep) {
  // f(x) = (x + 3)² − log x: the full Newton step from x = 5 lands at x ≈ −2.75 where log is
  // NaN; Ipopt must back off and still find the minimiser, the positive root of
  // 2x² + 6x − 1 = 0, x* = (−6 + √44)/4.
  const Expr x = Expr::Symbol("x");
  core::SymbolicNlpSpec spec;
  spec.x = {x};
  spec.x0 = {5.0};
  spec.objective = square(x + 3.0) - log(x);
  core::SymbolicNlp nlp(spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  ASSERT_EQ(r.status, "solved") << r.Summary();
  EXPECT_NEAR(r.x[0], (-6.0 + std::sqrt(44.0)) / 4.0, 1e-8);
}

TEST(IpoptSolver, NanAtTheStartEndsWithAStatusNotACrash) {
  const Expr x = Expr::Symbol("x");
  core::SymbolicNlpSpec spec;
  spec.x = {x};
  spec.x0 = {-1.0};  // log(−1) = NaN
  spec.objective = log(x) + square(x);
  core::SymbolicNlp nlp(spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_FALSE(r.solved());
  EXPECT_FALSE(r.status.empty());
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.x.size(), 1u);
}

TEST(IpoptSolver, ExceptionInACallbackIsAStatus) {
  core::SymbolicNlp inner(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  testing::WrappedNlp nlp(&inner);
  nlp.corrupt_gradient = [](const double*, double*) { throw std::runtime_error("boom"); };
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_FALSE(r.solved());
  EXPECT_NE(r.message.find("boom"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace invoc::solvers
