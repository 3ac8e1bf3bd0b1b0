// Structural sparsity: the Sparsity class, and dependency, Jacobian and Hessian patterns against
// dense numeric evaluation at random points.
#include "core/sparsity.h"

#include <gtest/gtest.h>

#include <random>

#include "core/derivative.h"

namespace invoc::core {
namespace {

TEST(Sparsity, SortsDeduplicatesAndFinds) {
  const Sparsity s(3, 4, {{2, 1}, {0, 3}, {2, 1}, {0, 0}});
  ASSERT_EQ(s.nnz(), 3u);
  EXPECT_EQ(s.entries()[0], (Sparsity::Entry{0, 0}));
  EXPECT_EQ(s.entries()[1], (Sparsity::Entry{0, 3}));
  EXPECT_EQ(s.entries()[2], (Sparsity::Entry{2, 1}));
  EXPECT_EQ(s.Find(2, 1), 2);
  EXPECT_EQ(s.Find(1, 1), -1);
  EXPECT_TRUE(s.Contains(0, 3));
  EXPECT_THROW(Sparsity(2, 2, {{2, 0}}), std::out_of_range);
  EXPECT_THROW(Sparsity(2, 2, {{0, -1}}), std::out_of_range);
}

TEST(Sparsity, DenseUnionShiftedSpy) {
  EXPECT_EQ(Sparsity::Dense(2, 3).nnz(), 6u);
  const Sparsity lower = Sparsity::DenseLower(4);
  EXPECT_EQ(lower.nnz(), 10u);  // n(n+1)/2
  for (const auto& e : lower.entries()) EXPECT_GE(e.row, e.col);
  const Sparsity a(2, 2, {{0, 0}}), b(2, 2, {{1, 1}, {0, 0}});
  EXPECT_EQ(a.Union(b), b);
  EXPECT_THROW(a.Union(Sparsity(3, 2, {})), std::invalid_argument);
  const Sparsity shifted = a.Shifted(4, 5, 2, 3);
  EXPECT_EQ(shifted.rows(), 4);
  EXPECT_TRUE(shifted.Contains(2, 3));
  EXPECT_EQ(b.Spy(), "*.\n.*\n");
}

// A chain-structured function: f_i depends on x_i and x_{i+1} only (a banded Jacobian, a
// tridiagonal Hessian of Σ f_i), as in a transcription's defects.
ExprVector Chain(const ExprVector& x) {
  ExprVector f;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) f.push_back(sin(x[i]) * exp(x[i + 1]) + x[i]);
  f.push_back(square(x.back()));
  return f;
}

TEST(SparsityPatterns, JacobianPatternEqualsDenseNumericNonZeros) {
  const int n = 6;
  const ExprVector x = Expr::Symbols("x", n);
  const ExprVector f = Chain(x);
  const SparseExprMatrix jac = SparseJacobian(f, x);
  const std::vector<ExprVector> dense = Jacobian(f, x);
  // At a random point every structurally non-zero entry of this function is numerically
  // non-zero, so the pattern must equal the set of numeric non-zeros exactly.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<double> v(n);
  for (double& w : v) w = u(rng);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double value = Evaluate(dense[i][j], x, v);
      EXPECT_EQ(jac.pattern.Contains(i, j), value != 0.0) << i << ", " << j;
      const long k = jac.pattern.Find(i, j);
      if (k >= 0) {
        EXPECT_EQ(Evaluate(jac.values[k], x, v), value);
      }
    }
  EXPECT_EQ(jac.pattern.nnz(), static_cast<std::size_t>(2 * (n - 1) + 1));
}

TEST(SparsityPatterns, HessianLowerPatternEqualsDenseNumericNonZeros) {
  const int n = 6;
  const ExprVector x = Expr::Symbols("x", n);
  Expr sum = 0.0;
  for (const Expr& fi : Chain(x)) sum += fi;
  const SparseExprMatrix h = SparseHessianLower(sum, x);
  const std::vector<ExprVector> dense = Jacobian(Gradient(sum, x), x);
  const std::vector<double> v = {0.3, 0.5, 0.7, 0.2, 0.9, 0.4};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      EXPECT_EQ(h.pattern.Contains(i, j), Evaluate(dense[i][j], x, v) != 0.0) << i << ", " << j;
  // Tridiagonal: n diagonal entries + (n − 1) sub-diagonal ones.
  EXPECT_EQ(h.pattern.nnz(), static_cast<std::size_t>(2 * n - 1));
}

TEST(SparsityPatterns, AreStructuralNotNumeric) {
  // f = x·y at y = 0: ∂f/∂x = y is numerically 0 there but structurally non-zero.
  const Expr x = Expr::Symbol("x"), y = Expr::Symbol("y"), z = Expr::Symbol("z");
  const SparseExprMatrix jac = SparseJacobian({x * y}, {x, y, z});
  EXPECT_TRUE(jac.pattern.Contains(0, 0));
  EXPECT_TRUE(jac.pattern.Contains(0, 1));
  EXPECT_FALSE(jac.pattern.Contains(0, 2));
  EXPECT_EQ(Evaluate(jac.values[0], {x, y}, {2.0, 0.0}), 0.0);
  // Linear terms have no Hessian entries; x·y has only the mixed one.
  const SparseExprMatrix h = SparseHessianLower(x * y + 3.0 * z, {x, y, z});
  ASSERT_EQ(h.pattern.nnz(), 1u);
  EXPECT_TRUE(h.pattern.Contains(1, 0));
}

TEST(SparsityPatterns, DependencyPatternIgnoresOtherSymbols) {
  const ExprVector x = Expr::Symbols("x", 3);
  const Expr p = Expr::Symbol("p");  // a parameter, not differentiated
  const Sparsity s = DependencyPattern({p * x[2], p, x[0] + x[1]}, x);
  EXPECT_EQ(s.rows(), 3);
  EXPECT_EQ(s.cols(), 3);
  EXPECT_EQ(s.nnz(), 3u);
  EXPECT_TRUE(s.Contains(0, 2));
  EXPECT_TRUE(s.Contains(2, 0));
  EXPECT_TRUE(s.Contains(2, 1));
}

}  // namespace
}  // namespace invoc::core
