// The set-up and evaluation fast paths against the plain constructions they replace:
// - SparseHessianLower (forward over reverse, partials shared by the columns) against the Jacobian
//   of the gradient by one reverse sweep per row, on a third-order, KKT-like expression;
// - EvalBatch (whole vectors of lanes, an AVX2 or baseline clone) against Eval, bitwise, for every
//   count and for capacities that are and are not whole vectors;
// - the hash-consing pool across its table's growth, and the flat node map;
// - BlockNlp::Finalize's sorted scatter maps against derivatives of the whole problem.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/block_nlp.h"
#include "core/derivative.h"
#include "core/function.h"
#include "core/node_map.h"

namespace invoc::core {
namespace {

// A lower-level-like Lagrangian of 4 variables with every operation, and the KKT-like scalar
// φ = Σⱼ μⱼ ∂L/∂yⱼ whose Hessian holds third derivatives of L.
struct KktLike {
  ExprVector y = Expr::Symbols("y", 4);
  ExprVector mu = Expr::Symbols("mu", 4);
  Expr phi;
  KktLike() {
    const Expr c1 = cos(y[0]), s12 = sin(y[0] + y[1]);
    const Expr px = 0.31 * c1 + 0.34 * cos(y[0] + y[1]), py = 0.31 * sin(y[0]) + 0.34 * s12;
    const Expr L = square(px * y[2] - py * y[3]) + exp(0.1 * y[2]) / (2.0 + square(y[3])) +
                   sqrt(1.0 + square(y[1] * y[2])) + pow(1.5 + tanh(y[0]), 2.5) +
                   atan2(y[3], 3.0 - y[1]) * log(2.0 + square(y[0])) + tan(0.2 * y[2] * y[3]);
    const ExprVector g = Gradient(L, y);
    phi = Expr(0.0);
    for (int j = 0; j < 4; ++j) phi += mu[j] * g[j];
  }
  ExprVector all() const {
    ExprVector a = y;
    a.insert(a.end(), mu.begin(), mu.end());
    return a;
  }
};

TEST(FastPaths, ForwardOverReverseHessianEqualsJacobianOfGradient) {
  KktLike k;
  const ExprVector wrt = k.all();
  const SparseExprMatrix h = SparseHessianLower(k.phi, wrt);
  const ExprVector g = Gradient(k.phi, wrt);
  // The pattern is structural: the lower part of g's dependency pattern.
  std::vector<Sparsity::Entry> lower;
  const Sparsity dependencies = DependencyPattern(g, wrt);
  for (const auto& e : dependencies.entries())
    if (e.row >= e.col) lower.push_back(e);
  EXPECT_EQ(h.pattern.entries(), lower);
  const std::vector<ExprVector> rows = Jacobian(g, wrt);  // one reverse sweep per row
  const Function fast("fast", {wrt}, {h.values});
  ExprVector ref_values;
  for (const auto& e : h.pattern.entries()) ref_values.push_back(rows[e.row][e.col]);
  const Function ref("ref", {wrt}, {ref_values});
  // Both are exact second derivatives of φ; they differ only in how the same products are
  // associated and summed, so in double precision they agree to a few ulps of the largest
  // partial sum. Observed here: at most 1.0e-15 relative (with 1 as the floor of the scale);
  // 1e-13 leaves a margin of 100 while a wrong entry (a missing term) is off by O(1).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> v(wrt.size());
    for (double& x : v) x = u(rng);
    const auto a = fast({v})[0], b = ref({v})[0];
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_LE(std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])), 1e-13)
          << "entry " << i << " trial " << trial;
  }
  // Shared partials make the forward-over-reverse tape no longer than the per-row one.
  EXPECT_LE(fast.tape_length(), ref.tape_length());
}

TEST(FastPaths, BatchLanesEqualSingleEvaluationBitwiseForEveryCount) {
  KktLike k;
  const ExprVector wrt = k.all();
  const ExprVector g = Gradient(k.phi, wrt);
  const Function fn("g", {k.y, k.mu}, {g, {k.phi}});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int capacity : {13, 16}) {  // not, and a whole number of 4-lane vectors
    Workspace batch = fn.MakeWorkspace(capacity);
    Workspace single = fn.MakeWorkspace();
    for (int count = 1; count <= capacity; ++count) {
      std::vector<double> y(4 * count), mu(4 * count), og(8 * count), op(count);
      for (double& x : y) x = u(rng);
      for (double& x : mu) x = u(rng);
      const double* in[2] = {y.data(), mu.data()};
      double* out[2] = {og.data(), op.data()};
      fn.EvalBatch(count, in, out, &batch);
      for (int c = 0; c < count; ++c) {
        std::vector<double> sg(8), sp(1);
        const double* sin_[2] = {y.data() + 4 * c, mu.data() + 4 * c};
        double* sout[2] = {sg.data(), sp.data()};
        fn.Eval(sin_, sout, &single);
        // Same IEEE operations in the same order, never contracted to FMA: bitwise equal.
        for (int i = 0; i < 8; ++i)
          EXPECT_EQ(og[8 * c + i], sg[i]) << "capacity " << capacity << " count " << count;
        EXPECT_EQ(op[c], sp[0]);
      }
    }
  }
}

TEST(FastPaths, HashConsingSurvivesTableGrowth) {
  // More distinct nodes than the pool's initial table holds at its load limit, built twice:
  // the second build finds every node of the first.
  const Expr x = Expr::Symbol("x");
  std::vector<Expr> first;
  for (int i = 0; i < 100000; ++i) first.push_back(x * Expr(1.0 + i) + Expr(0.5 * i));
  for (int i = 0; i < 100000; ++i)
    ASSERT_TRUE((x * Expr(1.0 + i) + Expr(0.5 * i)).same(first[i])) << i;
  EXPECT_TRUE((Expr(-0.0) + x).same(x));  // -0 is the constant 0
}

TEST(FastPaths, NodeMapFindsWhatWasInserted) {
  const ExprVector s = Expr::Symbols("s", 5000);
  internal::NodeMap map;  // grows from its default size
  for (int i = 0; i < 5000; i += 2) EXPECT_TRUE(map.Insert(s[i].node(), i));
  EXPECT_FALSE(map.Insert(s[0].node(), 7));  // present: not replaced
  map.Assign(s[2].node(), 9);
  for (int i = 0; i < 5000; ++i)
    EXPECT_EQ(map.Find(s[i].node()), i % 2 ? -1 : i == 2 ? 9 : i) << i;
  EXPECT_EQ(map.size(), 2500u);
}

TEST(FastPaths, FinalizeScatterMapsMatchWholeProblemDerivatives) {
  // One kind o(y) = (y₀ y₁², sin(y₀) + y₁) over overlapping instances, one of which binds both
  // local variables to one global variable (its off-diagonal Hessian entry counts twice).
  const ExprVector y = Expr::Symbols("y", 2);
  auto kind = std::make_shared<BlockKind>(
      "k", y, ExprVector{}, ExprVector{y[0] * square(y[1]), sin(y[0]) + y[1]});
  BlockNlp nlp(3, 2);
  const std::vector<std::vector<int>> vars = {{0, 1}, {1, 2}, {2, 2}, {2, 0}};
  const int kk = nlp.AddKind(kind);
  for (std::size_t i = 0; i < vars.size(); ++i) {
    BlockInstance in;
    in.vars = vars[i];
    in.rows = {BlockInstance::kObjective, static_cast<int>(i % 2)};
    in.coefs = {1.0 + i, 0.5 - i};
    nlp.AddInstance(kk, in);
  }
  nlp.Finalize();
  // The same problem written whole: f and g as expressions of the 3 global variables.
  const ExprVector x = Expr::Symbols("x", 3);
  const Expr sigma = Expr::Symbol("sigma");
  const ExprVector lam = Expr::Symbols("lambda", 2);
  Expr f(0.0);
  ExprVector g(2, Expr(0.0));
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Expr a = x[vars[i][0]], b = x[vars[i][1]];
    f += (1.0 + i) * (a * square(b));
    g[i % 2] += (0.5 - i) * (sin(a) + b);
  }
  Expr lagrangian = sigma * f;
  for (int r = 0; r < 2; ++r) lagrangian += lam[r] * g[r];
  const std::vector<ExprVector> jac = Jacobian(g, x);
  const std::vector<ExprVector> hess = Jacobian(Gradient(lagrangian, x), x);
  const std::vector<double> xv = {0.3, -0.7, 1.1}, lv = {0.4, -1.3};
  std::vector<double> jv(nlp.JacobianPattern().nnz()), hv(nlp.HessianPattern().nnz());
  nlp.JacobianValues(xv.data(), jv.data());
  nlp.HessianValues(xv.data(), 0.8, lv.data(), hv.data());
  ExprVector all = x;
  all.push_back(sigma);
  all.insert(all.end(), lam.begin(), lam.end());
  const std::vector<double> av = {0.3, -0.7, 1.1, 0.8, 0.4, -1.3};
  // Sums of a few O(1) products in different orders: 1e-14 relative.
  for (std::size_t k = 0; k < jv.size(); ++k) {
    const auto& e = nlp.JacobianPattern().entries()[k];
    EXPECT_NEAR(jv[k], Evaluate(jac[e.row][e.col], x, xv), 1e-14) << e.row << "," << e.col;
  }
  for (std::size_t k = 0; k < hv.size(); ++k) {
    const auto& e = nlp.HessianPattern().entries()[k];
    EXPECT_NEAR(hv[k], Evaluate(hess[e.row][e.col], all, av), 1e-14) << e.row << "," << e.col;
  }
  EXPECT_EQ(nlp.HessianPattern().nnz(), 6u);  // dense lower triangle of 3 × 3
}

}  // namespace
}  // namespace invoc::core
