// Symbolic derivatives of every operation up to third order, against closed forms and central
// finite differences; composed expressions; Jacobians, Hessians and directional derivatives.
//
// Tolerances. Symbolic derivatives evaluated in double precision agree with closed forms to a few
// ulps of the values involved: 1e-12 relative. A central difference with step h has truncation
// error h²/6·|f'''| and round-off about ε|f|/h (ε = 2.2e-16); with h = 1e-4 that is
// ≈ 1.7e-9·|f'''| + 2.2e-12·|f|. At the points below the derivatives are O(1)–O(10), so the
// finite-difference checks use 1e-7 relative (mixed with absolute for values near zero).
#include "core/derivative.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace invoc::core {
namespace {

constexpr double kClosedFormTol = 1e-12;
constexpr double kFdStep = 1e-4;
constexpr double kFdTol = 1e-7;

double Near(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// d/dx of a scalar expression, symbolic.
Expr D(const Expr& f, const Expr& x) { return Gradient(f, {x})[0]; }

// Central difference of an expression in one symbol around v.
double CentralDifference(const Expr& f, const Expr& x, double v, double h = kFdStep) {
  return (Evaluate(f, {x}, {v + h}) - Evaluate(f, {x}, {v - h})) / (2 * h);
}

struct UnaryCase {
  const char* name;
  std::function<Expr(const Expr&)> op;
  // f, f', f'', f''' in closed form.
  std::function<double(double)> f, d1, d2, d3;
  std::vector<double> points;
};

std::vector<UnaryCase> UnaryCases() {
  const double p = 3.7, q = -2.5;
  return {
      {"neg",
       [](const Expr& x) { return -x; },
       [](double x) { return -x; },
       [](double) { return -1.0; },
       [](double) { return 0.0; },
       [](double) { return 0.0; },
       {-1.3, 0.4}},
      {"square",
       [](const Expr& x) { return square(x); },
       [](double x) { return x * x; },
       [](double x) { return 2 * x; },
       [](double) { return 2.0; },
       [](double) { return 0.0; },
       {-1.3, 0.4}},
      {"sqrt",
       [](const Expr& x) { return sqrt(x); },
       [](double x) { return std::sqrt(x); },
       [](double x) { return 0.5 / std::sqrt(x); },
       [](double x) { return -0.25 * std::pow(x, -1.5); },
       [](double x) { return 0.375 * std::pow(x, -2.5); },
       {0.4, 2.2}},
      {"pow3.7",
       [p](const Expr& x) { return pow(x, p); },
       [p](double x) { return std::pow(x, p); },
       [p](double x) { return p * std::pow(x, p - 1); },
       [p](double x) { return p * (p - 1) * std::pow(x, p - 2); },
       [p](double x) { return p * (p - 1) * (p - 2) * std::pow(x, p - 3); },
       {0.4, 1.7}},
      {"pow-2.5",
       [q](const Expr& x) { return pow(x, q); },
       [q](double x) { return std::pow(x, q); },
       [q](double x) { return q * std::pow(x, q - 1); },
       [q](double x) { return q * (q - 1) * std::pow(x, q - 2); },
       [q](double x) { return q * (q - 1) * (q - 2) * std::pow(x, q - 3); },
       {0.8, 1.7}},
      {"exp",
       [](const Expr& x) { return exp(x); },
       [](double x) { return std::exp(x); },
       [](double x) { return std::exp(x); },
       [](double x) { return std::exp(x); },
       [](double x) { return std::exp(x); },
       {-1.3, 0.4, 1.1}},
      {"log",
       [](const Expr& x) { return log(x); },
       [](double x) { return std::log(x); },
       [](double x) { return 1 / x; },
       [](double x) { return -1 / (x * x); },
       [](double x) { return 2 / (x * x * x); },
       {0.6, 2.2}},
      {"sin",
       [](const Expr& x) { return sin(x); },
       [](double x) { return std::sin(x); },
       [](double x) { return std::cos(x); },
       [](double x) { return -std::sin(x); },
       [](double x) { return -std::cos(x); },
       {-1.3, 0.4, 2.9}},
      {"cos",
       [](const Expr& x) { return cos(x); },
       [](double x) { return std::cos(x); },
       [](double x) { return -std::sin(x); },
       [](double x) { return -std::cos(x); },
       [](double x) { return std::sin(x); },
       {-1.3, 0.4, 2.9}},
      // tan' = 1 + t², tan'' = 2t(1 + t²), tan''' = 2(1 + t²)(1 + 3t²), t = tan x.
      {"tan",
       [](const Expr& x) { return tan(x); },
       [](double x) { return std::tan(x); },
       [](double x) { return 1 + std::pow(std::tan(x), 2); },
       [](double x) {
         double t = std::tan(x);
         return 2 * t * (1 + t * t);
       },
       [](double x) {
         double t = std::tan(x);
         return 2 * (1 + t * t) * (1 + 3 * t * t);
       },
       {-0.9, 0.4}},
      // tanh' = 1 − t², tanh'' = −2t(1 − t²), tanh''' = −2(1 − t²)(1 − 3t²), t = tanh x.
      {"tanh",
       [](const Expr& x) { return tanh(x); },
       [](double x) { return std::tanh(x); },
       [](double x) { return 1 - std::pow(std::tanh(x), 2); },
       [](double x) {
         double t = std::tanh(x);
         return -2 * t * (1 - t * t);
       },
       [](double x) {
         double t = std::tanh(x);
         return -2 * (1 - t * t) * (1 - 3 * t * t);
       },
       {-0.9, 0.4, 1.5}},
      // smooth_abs(x) = √(x² + e²) − e: s' = x/s, s'' = e²/s³, s''' = −3x e²/s⁵, s = √(x² + e²).
      {"smooth_abs",
       [](const Expr& x) { return smooth_abs(x, 0.5); },
       [](double x) { return std::sqrt(x * x + 0.25) - 0.5; },
       [](double x) { return x / std::sqrt(x * x + 0.25); },
       [](double x) { return 0.25 / std::pow(x * x + 0.25, 1.5); },
       [](double x) { return -0.75 * x / std::pow(x * x + 0.25, 2.5); },
       {-0.7, 0.0, 0.3}},
  };
}

TEST(Derivative, UnaryOperationsToThirdOrderMatchClosedForms) {
  const Expr x = Expr::Symbol("x");
  for (const UnaryCase& c : UnaryCases()) {
    const Expr f = c.op(x);
    const Expr d1 = D(f, x), d2 = D(d1, x), d3 = D(d2, x);
    for (double v : c.points) {
      SCOPED_TRACE(std::string(c.name) + " at " + std::to_string(v));
      EXPECT_LE(Near(Evaluate(f, {x}, {v}), c.f(v)), kClosedFormTol);
      EXPECT_LE(Near(Evaluate(d1, {x}, {v}), c.d1(v)), kClosedFormTol);
      EXPECT_LE(Near(Evaluate(d2, {x}, {v}), c.d2(v)), kClosedFormTol);
      EXPECT_LE(Near(Evaluate(d3, {x}, {v}), c.d3(v)), kClosedFormTol);
    }
  }
}

TEST(Derivative, UnaryOperationsToThirdOrderMatchFiniteDifferences) {
  // Each order against the central difference of the order below it, so all three orders are
  // checked independently of the closed forms.
  const Expr x = Expr::Symbol("x");
  for (const UnaryCase& c : UnaryCases()) {
    const Expr f = c.op(x);
    const Expr d1 = D(f, x), d2 = D(d1, x), d3 = D(d2, x);
    for (double v : c.points) {
      SCOPED_TRACE(std::string(c.name) + " at " + std::to_string(v));
      EXPECT_LE(Near(Evaluate(d1, {x}, {v}), CentralDifference(f, x, v)), kFdTol);
      EXPECT_LE(Near(Evaluate(d2, {x}, {v}), CentralDifference(d1, x, v)), kFdTol);
      EXPECT_LE(Near(Evaluate(d3, {x}, {v}), CentralDifference(d2, x, v)), kFdTol);
    }
  }
}

TEST(Derivative, PolynomialDerivativesFoldToExactConstants) {
  const Expr x = Expr::Symbol("x");
  EXPECT_TRUE(D(D(square(x), x), x).is_constant(2.0));
  EXPECT_TRUE(D(D(D(square(x), x), x), x).is_zero());
  EXPECT_TRUE(D(3.0 * x, x).is_constant(3.0));
  EXPECT_TRUE(D(Expr(5.0), x).is_zero());
  EXPECT_TRUE(D(Expr::Symbol("y"), x).is_zero());
}

struct BinaryCase {
  const char* name;
  std::function<Expr(const Expr&, const Expr&)> op;
  // Closed-form gradient (∂a, ∂b) and Hessian (∂aa, ∂ab, ∂bb).
  std::function<std::array<double, 5>(double, double)> derivs;
};

TEST(Derivative, BinaryOperationsMatchClosedFormsAndFiniteDifferences) {
  const std::vector<BinaryCase> cases = {
      {"add", [](const Expr& a, const Expr& b) { return a + b; },
       [](double, double) {
         return std::array<double, 5>{1, 1, 0, 0, 0};
       }},
      {"sub", [](const Expr& a, const Expr& b) { return a - b; },
       [](double, double) {
         return std::array<double, 5>{1, -1, 0, 0, 0};
       }},
      {"mul", [](const Expr& a, const Expr& b) { return a * b; },
       [](double a, double b) {
         return std::array<double, 5>{b, a, 0, 1, 0};
       }},
      // a/b: ∂a = 1/b, ∂b = −a/b², ∂aa = 0, ∂ab = −1/b², ∂bb = 2a/b³.
      {"div", [](const Expr& a, const Expr& b) { return a / b; },
       [](double a, double b) {
         return std::array<double, 5>{1 / b, -a / (b * b), 0, -1 / (b * b), 2 * a / (b * b * b)};
       }},
      // atan2(y = a, x = b), r² = a² + b²: ∂a = b/r², ∂b = −a/r², ∂aa = −2ab/r⁴,
      // ∂ab = (a² − b²)/r⁴, ∂bb = 2ab/r⁴.
      {"atan2", [](const Expr& a, const Expr& b) { return atan2(a, b); },
       [](double a, double b) {
         const double r2 = a * a + b * b, r4 = r2 * r2;
         return std::array<double, 5>{b / r2, -a / r2, -2 * a * b / r4, (a * a - b * b) / r4,
                                      2 * a * b / r4};
       }},
  };
  const Expr a = Expr::Symbol("a"), b = Expr::Symbol("b");
  const ExprVector ab = {a, b};
  for (const BinaryCase& c : cases) {
    const Expr f = c.op(a, b);
    const ExprVector g = Gradient(f, ab);
    const ExprVector ga = Gradient(g[0], ab), gb = Gradient(g[1], ab);
    // Third derivatives: all eight ∂³f/∂u∂v∂w, u, v, w ∈ {a, b}.
    std::vector<Expr> third;
    for (const Expr& h : {ga[0], ga[1], gb[0], gb[1]})
      for (const Expr& t : Gradient(h, ab)) third.push_back(t);
    for (const auto& point : {std::pair{0.7, -1.3}, {-0.4, 2.1}, {1.5, 0.6}}) {
      // Plain variables, not a structured binding: C++17 lambdas cannot capture those (clang).
      const double va = point.first, vb = point.second;
      SCOPED_TRACE(std::string(c.name) + " at (" + std::to_string(va) + ", " + std::to_string(vb) +
                   ")");
      auto ev = [&](const Expr& e) { return Evaluate(e, ab, {va, vb}); };
      const auto d = c.derivs(va, vb);
      EXPECT_LE(Near(ev(g[0]), d[0]), kClosedFormTol);
      EXPECT_LE(Near(ev(g[1]), d[1]), kClosedFormTol);
      EXPECT_LE(Near(ev(ga[0]), d[2]), kClosedFormTol);
      EXPECT_LE(Near(ev(ga[1]), d[3]), kClosedFormTol);
      EXPECT_LE(Near(ev(gb[0]), d[3]), kClosedFormTol);  // symmetry of the Hessian
      EXPECT_LE(Near(ev(gb[1]), d[4]), kClosedFormTol);
      // Each order against central differences of the order below, in both directions.
      const double h = kFdStep;
      auto fd = [&](const Expr& e, int dir) {
        const double ha = dir == 0 ? h : 0.0, hb = dir == 1 ? h : 0.0;
        return (Evaluate(e, ab, {va + ha, vb + hb}) - Evaluate(e, ab, {va - ha, vb - hb})) /
               (2 * h);
      };
      for (int j = 0; j < 2; ++j) {
        EXPECT_LE(Near(ev(g[j]), fd(f, j)), kFdTol);
        EXPECT_LE(Near(ev(ga[j]), fd(g[0], j)), kFdTol);
        EXPECT_LE(Near(ev(gb[j]), fd(g[1], j)), kFdTol);
      }
      const Expr* second[4] = {&ga[0], &ga[1], &gb[0], &gb[1]};
      for (int s = 0; s < 4; ++s)
        for (int j = 0; j < 2; ++j)
          EXPECT_LE(Near(ev(third[2 * s + j]), fd(*second[s], j)), kFdTol);
    }
  }
}

// A composed expression in three variables with every operation, differentiated three times.
Expr Composed(const ExprVector& x) {
  return sin(x[0] * x[1]) * exp(-square(x[2])) + log(1.0 + square(x[0])) / sqrt(2.0 + x[1]) +
         atan2(x[1], x[0] + 3.0) * tanh(x[2] - x[0]) + pow(2.5 + cos(x[2]), 1.5) - tan(0.3 * x[1]) +
         smooth_max(x[0], x[2], 0.1);
}

TEST(Derivative, ComposedExpressionGradientHessianAndThirdOrder) {
  const ExprVector x = Expr::Symbols("x", 3);
  const Expr f = Composed(x);
  const ExprVector g = Gradient(f, x);
  const std::vector<ExprVector> hess = Jacobian(g, x);
  const std::vector<double> v = {0.3, -0.6, 0.8};
  auto shifted = [&](int j, double h) {
    std::vector<double> w = v;
    w[j] += h;
    return w;
  };
  auto fd = [&](const Expr& e, int j) {
    return (Evaluate(e, x, shifted(j, kFdStep)) - Evaluate(e, x, shifted(j, -kFdStep))) /
           (2 * kFdStep);
  };
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(Near(Evaluate(g[i], x, v), fd(f, i)), kFdTol) << "gradient " << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(Near(Evaluate(hess[i][j], x, v), fd(g[i], j)), kFdTol) << "H " << i << j;
      // Symmetric as values (the graph of ∂²f/∂xᵢ∂xⱼ and ∂²f/∂xⱼ∂xᵢ may differ).
      EXPECT_LE(Near(Evaluate(hess[i][j], x, v), Evaluate(hess[j][i], x, v)), kClosedFormTol);
      for (int k = 0; k < 3; ++k) {
        const Expr t = Gradient(hess[i][j], x)[k];
        EXPECT_LE(Near(Evaluate(t, x, v), fd(hess[i][j], k)), kFdTol) << "T " << i << j << k;
      }
    }
  }
}

TEST(Derivative, SparseHessianLowerMatchesDenseJacobianOfGradient) {
  const ExprVector x = Expr::Symbols("x", 3);
  const Expr f = Composed(x);
  const SparseExprMatrix h = SparseHessianLower(f, x);
  const std::vector<ExprVector> dense = Jacobian(Gradient(f, x), x);
  const std::vector<double> v = {0.3, -0.6, 0.8};
  for (std::size_t k = 0; k < h.pattern.nnz(); ++k) {
    const auto& e = h.pattern.entries()[k];
    EXPECT_GE(e.row, e.col);
    EXPECT_LE(Near(Evaluate(h.values[k], x, v), Evaluate(dense[e.row][e.col], x, v)),
              kClosedFormTol);
  }
  EXPECT_EQ(h.pattern.nnz(), 6u);  // every pair of variables interacts in Composed
}

TEST(Derivative, DirectionalEqualsJacobianTimesVector) {
  const ExprVector x = Expr::Symbols("x", 3);
  const ExprVector f = {Composed(x), x[0] * x[1] * x[2], sin(x[2]) + 4.0};
  const ExprVector v = Expr::Symbols("v", 3);
  const ExprVector jv = Directional(f, x, v);
  const std::vector<ExprVector> jac = Jacobian(f, x);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ExprVector all = x;
  all.insert(all.end(), v.begin(), v.end());
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> vals(6);
    for (double& w : vals) w = u(rng);
    for (int i = 0; i < 3; ++i) {
      double expected = 0.0;
      for (int j = 0; j < 3; ++j) expected += Evaluate(jac[i][j], all, vals) * vals[3 + j];
      EXPECT_LE(Near(Evaluate(jv[i], all, vals), expected), kClosedFormTol) << "row " << i;
    }
  }
}

TEST(Derivative, DirectionalDerivativeIsATimeDerivative) {
  // τ(q) = sin(q₀)·q₁² along a path q(t) = (t², 1 + t): dτ/dt = ∂τ/∂q · q̇, with q̇ symbolic,
  // against the central difference in t of τ(q(t)).
  const ExprVector q = Expr::Symbols("q", 2), qd = Expr::Symbols("qd", 2);
  const Expr tau = sin(q[0]) * square(q[1]);
  const Expr tau_dot = Directional(tau, q, qd);
  auto tau_at = [&](double tv) { return Evaluate(tau, q, {tv * tv, 1 + tv}); };
  const double tv = 0.7;
  const double fd = (tau_at(tv + kFdStep) - tau_at(tv - kFdStep)) / (2 * kFdStep);
  ExprVector all = q;
  all.insert(all.end(), qd.begin(), qd.end());
  EXPECT_LE(Near(Evaluate(tau_dot, all, {tv * tv, 1 + tv, 2 * tv, 1.0}), fd), kFdTol);
}

TEST(Derivative, DerivativesReuseSharedSubexpressions) {
  // f = s⁴ for a deep shared s: the gradient must not copy s once per use. With s built from
  // n additions and sines, ∂f/∂x has O(n) nodes, not O(2ⁿ).
  const Expr x = Expr::Symbol("x");
  Expr s = x;
  for (int i = 0; i < 60; ++i) s = sin(s) + s;  // each level uses s twice
  const Expr g = D(s, x);
  EXPECT_LT(CountNodes({g}), 60u * 12u);
}

TEST(Derivative, RejectsNonSymbols) {
  const Expr x = Expr::Symbol("x");
  EXPECT_THROW(Gradient(square(x), {x + 1.0}), std::invalid_argument);
  EXPECT_THROW(Directional(square(x), {x}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace invoc::core
