// Expression graph: hash-consing, canonical order of commutative operands, constant folding,
// trivial simplifications, and direct evaluation of every operation.
#include "core/expr.h"

#include <gtest/gtest.h>

#include <cmath>

namespace invoc::core {
namespace {

TEST(Expr, DefaultIsTheConstantZero) {
  EXPECT_TRUE(Expr().is_zero());
  EXPECT_TRUE(Expr().same(Expr(0.0)));
  EXPECT_TRUE(Expr(-0.0).same(Expr(0.0)));  // -0 and +0 are one constant
}

TEST(Expr, SymbolsAreDistinctWhateverTheirNames) {
  const Expr a = Expr::Symbol("q");
  const Expr b = Expr::Symbol("q");
  EXPECT_FALSE(a.same(b));
  EXPECT_EQ(a.symbol_name(), "q");
  const std::vector<Expr> v = Expr::Symbols("x", 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2].symbol_name(), "x_2");
  EXPECT_THROW(a.constant_value(), std::logic_error);
  EXPECT_THROW(Expr(1.0).symbol_name(), std::logic_error);
}

TEST(HashConsing, BuildingTheSameExpressionTwiceAddsNoNodes) {
  const Expr x = Expr::Symbol("x"), y = Expr::Symbol("y");
  auto build = [&] { return sin(x * y) + exp(x) / (y - 3.0) + pow(x, 2.5) * atan2(y, x); };
  const Expr first = build();
  const std::size_t pool = PoolSize();
  const Expr second = build();
  EXPECT_EQ(PoolSize(), pool);
  EXPECT_TRUE(first.same(second));
}

TEST(HashConsing, CommutativeOperationsAreOneNode) {
  const Expr a = Expr::Symbol("a"), b = Expr::Symbol("b");
  EXPECT_TRUE((a * b).same(b * a));
  EXPECT_TRUE((a + b).same(b + a));
  // Not commutative: a − b and b − a, a / b and b / a, atan2(a, b) and atan2(b, a) differ.
  EXPECT_FALSE((a - b).same(b - a));
  EXPECT_FALSE((a / b).same(b / a));
  EXPECT_FALSE(atan2(a, b).same(atan2(b, a)));
}

TEST(HashConsing, SharedSubexpressionsAreCountedOnce) {
  const Expr a = Expr::Symbol("a"), b = Expr::Symbol("b");
  const Expr s = a + b;
  // sin(a+b) * cos(a+b): nodes a, b, a+b, sin, cos, * → 6, with a+b shared.
  EXPECT_EQ(CountNodes({sin(s) * cos(s)}), 6u);
  // (a+b)·(a+b) is square(a+b): a, b, +, square.
  EXPECT_EQ(CountNodes({s * s}), 4u);
  EXPECT_EQ((s * s).op(), Op::kSquare);
  // Two roots sharing everything count the union.
  EXPECT_EQ(CountNodes({sin(s), sin(s), s}), 4u);
}

TEST(Simplification, NeutralAndAbsorbingElements) {
  const Expr x = Expr::Symbol("x");
  EXPECT_TRUE((x + 0.0).same(x));
  EXPECT_TRUE((0.0 + x).same(x));
  EXPECT_TRUE((x - 0.0).same(x));
  EXPECT_TRUE((x * 1.0).same(x));
  EXPECT_TRUE((1.0 * x).same(x));
  EXPECT_TRUE((x * 0.0).is_zero());
  EXPECT_TRUE((0.0 * x).is_zero());
  EXPECT_TRUE((x / 1.0).same(x));
  EXPECT_TRUE((0.0 / x).is_zero());
  EXPECT_TRUE((x - x).is_zero());
  EXPECT_TRUE((x / x).is_constant(1.0));
  EXPECT_TRUE((-(-x)).same(x));
  EXPECT_TRUE((0.0 - x).same(-x));
  EXPECT_TRUE((x * -1.0).same(-x));
  EXPECT_TRUE(pow(x, 1.0).same(x));
  EXPECT_TRUE(pow(x, 0.0).is_constant(1.0));
  EXPECT_TRUE(pow(x, 2.0).same(square(x)));
  EXPECT_TRUE(pow(x, 0.5).same(sqrt(x)));
  EXPECT_TRUE(square(sqrt(x)).same(x));
  EXPECT_TRUE(square(-x).same(square(x)));
}

TEST(Simplification, ConstantsFold) {
  EXPECT_TRUE((Expr(2.0) + Expr(3.0)).is_constant(5.0));
  EXPECT_TRUE((Expr(2.0) * Expr(3.0)).is_constant(6.0));
  EXPECT_TRUE((Expr(2.0) - Expr(3.0)).is_constant(-1.0));
  EXPECT_TRUE((Expr(3.0) / Expr(4.0)).is_constant(0.75));
  EXPECT_TRUE((-Expr(2.0)).is_constant(-2.0));
  EXPECT_TRUE(sin(Expr(0.5)).is_constant(std::sin(0.5)));
  EXPECT_TRUE(exp(Expr(0.5)).is_constant(std::exp(0.5)));
  EXPECT_TRUE(log(Expr(0.5)).is_constant(std::log(0.5)));
  EXPECT_TRUE(atan2(Expr(1.0), Expr(2.0)).is_constant(std::atan2(1.0, 2.0)));
  EXPECT_TRUE(pow(Expr(2.0), 3.5).is_constant(std::pow(2.0, 3.5)));
  // Constant factors gather in front: 2·(3·x) is 6·x, one product node.
  const Expr x = Expr::Symbol("x");
  EXPECT_TRUE((2.0 * (3.0 * x)).same(6.0 * x));
  EXPECT_TRUE((x * 2.0).same(2.0 * x));
  EXPECT_TRUE((x + x).same(2.0 * x));
}

// Evaluate against the C library, operation by operation.
TEST(Evaluate, EveryOperation) {
  const Expr a = Expr::Symbol("a"), b = Expr::Symbol("b");
  const double va = 0.7, vb = -1.3;
  auto ev = [&](const Expr& e) { return Evaluate(e, {a, b}, {va, vb}); };
  EXPECT_DOUBLE_EQ(ev(a + b), va + vb);
  EXPECT_DOUBLE_EQ(ev(a - b), va - vb);
  EXPECT_DOUBLE_EQ(ev(a * b), va * vb);
  EXPECT_DOUBLE_EQ(ev(a / b), va / vb);
  EXPECT_DOUBLE_EQ(ev(-a), -va);
  EXPECT_DOUBLE_EQ(ev(square(b)), vb * vb);
  EXPECT_DOUBLE_EQ(ev(sqrt(a)), std::sqrt(va));
  EXPECT_DOUBLE_EQ(ev(pow(a, 3.7)), std::pow(va, 3.7));
  EXPECT_DOUBLE_EQ(ev(exp(b)), std::exp(vb));
  EXPECT_DOUBLE_EQ(ev(log(a)), std::log(va));
  EXPECT_DOUBLE_EQ(ev(sin(b)), std::sin(vb));
  EXPECT_DOUBLE_EQ(ev(cos(b)), std::cos(vb));
  EXPECT_DOUBLE_EQ(ev(tan(b)), std::tan(vb));
  EXPECT_DOUBLE_EQ(ev(tanh(b)), std::tanh(vb));
  EXPECT_DOUBLE_EQ(ev(atan2(a, b)), std::atan2(va, vb));
  EXPECT_THROW(Evaluate(a + b, {a}, {1.0}), std::invalid_argument);
}

TEST(SmoothHelpers, AreCloseToTheirNonSmoothOriginals) {
  const Expr x = Expr::Symbol("x"), y = Expr::Symbol("y");
  const double eps = 1e-3;
  const Expr sa = smooth_abs(x, eps), sm = smooth_max(x, y, eps);
  // smooth_abs(0) = √(ε²) − ε = 0 exactly; 0 ≤ |x| − smooth_abs(x) ≤ ε.
  EXPECT_EQ(Evaluate(sa, {x}, {0.0}), 0.0);
  for (double v : {-2.0, -1e-3, 1e-4, 0.5, 3.0}) {
    const double d = std::abs(v) - Evaluate(sa, {x}, {v});
    EXPECT_GE(d, -1e-15);
    EXPECT_LE(d, eps);
  }
  // max(x, y) ≤ smooth_max ≤ max(x, y) + ε/2.
  for (auto [u, v] : {std::pair{1.0, 2.0}, {2.0, 1.0}, {0.3, 0.3}, {-1.0, -1.0005}}) {
    const double s = Evaluate(sm, {x, y}, {u, v});
    EXPECT_GE(s, std::max(u, v) - 1e-15);
    EXPECT_LE(s, std::max(u, v) + eps / 2 + 1e-15);
  }
}

TEST(Expr, ToStringRendersInfix) {
  const Expr x = Expr::Symbol("x");
  EXPECT_EQ(ToString(x - 1.0), "(x - 1)");  // commutative operands are ordered by id instead
  EXPECT_EQ(ToString(sin(x)), "sin(x)");
  EXPECT_EQ(ToString(pow(x, 3.0)), "pow(x, 3)");
}

TEST(Expr, ArityAndNames) {
  EXPECT_EQ(Arity(Op::kSymbol), 0);
  EXPECT_EQ(Arity(Op::kSin), 1);
  EXPECT_EQ(Arity(Op::kAtan2), 2);
  EXPECT_STREQ(OpName(Op::kMul), "mul");
}

}  // namespace
}  // namespace invoc::core
