// The derivative checker (core/derivative_check.h): silent on correct derivatives, loud on wrong
// values and on patterns that miss entries. It lives here, not in tests/core/, because it runs
// over the problem zoo of solvers/zoo.
#include "core/derivative_check.h"

#include <gtest/gtest.h>

#include <random>

#include "solvers/zoo/hs_problems.h"
#include "tests/solvers/test_nlps.h"

namespace invoc::core {
namespace {

// At a point perturbed from the start, to avoid special values (zeros, bounds) of x0.
std::vector<double> TestPoint(const Nlp& nlp, unsigned seed) {
  std::vector<double> x(nlp.num_variables());
  nlp.InitialGuess(x.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.05, 0.3);
  for (double& v : x) v += d(rng);
  return x;
}

TEST(DerivativeCheck, ExactDerivativesOfTheZooPass) {
  for (solvers::zoo::ZooProblem& p : solvers::zoo::HockSchittkowskiProblems()) {
    SymbolicNlp nlp(p.spec);
    const std::vector<double> x = TestPoint(nlp, 1);
    const DerivativeCheckReport r = CheckDerivatives(nlp, x.data());
    EXPECT_TRUE(r.ok()) << p.name << "\n" << r.Summary();
    // The errors of exact derivatives are the FD error, h²/6·f''' + ε f/h ≈ 1e-10 at these
    // scales (values below ~1e3): far below the tolerance.
    EXPECT_LT(r.gradient.error, 1e-7) << p.name;
    EXPECT_LT(r.jacobian.error, 1e-7) << p.name;
    EXPECT_LT(r.hessian.error, 1e-7) << p.name;
    EXPECT_EQ(r.pattern_violations, 0);
  }
}

TEST(DerivativeCheck, CatchesAWrongGradientAndSaysWhere) {
  SymbolicNlp inner(solvers::zoo::HockSchittkowskiProblem("hs071").spec);
  testing::WrappedNlp nlp(&inner);
  // A plausible bug: ∂f/∂x₂ off by 1e-3 relative — far above FD error, far below "obvious".
  nlp.corrupt_gradient = [](const double*, double* g) { g[2] *= 1.0 + 1e-3; };
  const std::vector<double> x = TestPoint(nlp, 2);
  const DerivativeCheckReport r = CheckDerivatives(nlp, x.data());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.gradient.col, 2);
  EXPECT_EQ(r.gradient.where, "d f / d v2");  // the Nlp's own variable names
  EXPECT_GT(r.gradient.error, 1e-4);
  EXPECT_FALSE(r.failures.empty());
  EXPECT_NE(r.Summary().find("FAILED"), std::string::npos);
  // The Hessian check uses the (corrupted) gradient's differences, so its column 2 is off too;
  // the Jacobian is untouched.
  EXPECT_LT(r.jacobian.error, 1e-7);
}

TEST(DerivativeCheck, CatchesAWrongHessianEntry) {
  SymbolicNlp inner(solvers::zoo::HockSchittkowskiProblem("hs040").spec);
  testing::WrappedNlp nlp(&inner);
  nlp.corrupt_hessian = [](double* values) { values[0] += 0.01; };
  const std::vector<double> x = TestPoint(nlp, 3);
  const DerivativeCheckReport r = CheckDerivatives(nlp, x.data());
  EXPECT_FALSE(r.ok());
  const auto& e0 = inner.HessianPattern().entries()[0];
  EXPECT_EQ(r.hessian.row, e0.row);
  EXPECT_EQ(r.hessian.col, e0.col);
  EXPECT_NEAR(r.hessian.exact - r.hessian.finite_difference, 0.01, 1e-6);
  EXPECT_LT(r.gradient.error, 1e-7);
}

TEST(DerivativeCheck, CatchesAnEntryMissingFromTheJacobianPattern) {
  SymbolicNlp inner(solvers::zoo::HockSchittkowskiProblem("hs071").spec);
  // Drop (1, 3), ∂(Σx²)/∂x₃ = 2x₃ ≠ 0, from the declared pattern.
  std::vector<Sparsity::Entry> entries;
  for (const auto& e : inner.JacobianPattern().entries())
    if (!(e.row == 1 && e.col == 3)) entries.push_back(e);
  const Sparsity reduced(2, 4, entries);
  testing::WrappedNlp nlp(&inner);
  nlp.jacobian_pattern_override = &reduced;
  const std::vector<double> x = TestPoint(nlp, 4);
  const DerivativeCheckReport r = CheckDerivatives(nlp, x.data());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.pattern_violations, 1);
  EXPECT_EQ(r.jacobian.row, 1);
  EXPECT_EQ(r.jacobian.col, 3);
  EXPECT_EQ(r.jacobian.exact, 0.0);
  EXPECT_NEAR(r.jacobian.finite_difference, 2.0 * x[3], 1e-8);
}

TEST(DerivativeCheck, NonFiniteValuesFail) {
  const Expr x = Expr::Symbol("x");
  SymbolicNlpSpec spec;
  spec.x = {x};
  spec.objective = log(x);
  SymbolicNlp nlp(spec);
  const double at = -1.0;
  const DerivativeCheckReport r = CheckDerivatives(nlp, &at);
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace invoc::core
