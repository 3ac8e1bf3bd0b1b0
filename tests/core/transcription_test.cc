// The block-assembled transcription against two independent references: a whole-problem
// SymbolicNlp written here from the scheme's formulas (same maths, different assembly), and
// central finite differences of the NLP's own function values.
#include "core/transcription.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/nlp.h"

namespace invoc::core {
namespace {

// A small nonlinear OCP: a damped pendulum with a jerk-like control, a nonlinear path
// constraint and a nonlinear goal, so that every block kind has non-trivial second derivatives.
struct Pendulum {
  Expr th = Expr::Symbol("th"), om = Expr::Symbol("om"), a = Expr::Symbol("a");
  Expr u = Expr::Symbol("u");
  Expr goal_param = Expr::Symbol("goal");

  OcpSpec Spec(Scheme scheme, int n) const {
    OcpSpec s;
    s.state = {th, om, a};
    s.control = {u};
    s.dynamics = {om, -sin(th) - 0.1 * om + a, u};
    s.term_names = {"u2", "swing"};
    s.terms = {square(u), square(sin(th)) * square(om)};
    s.term_scales = {0.5, 2.0};
    s.weights = {0.7, 0.3};
    s.regularization = 1e-3 * square(a);
    s.path = {};
    s.start = {th - 0.1, om, a};
    s.goal = {cos(th) - goal_param, om};
    s.parameters = {goal_param};
    s.parameter_values = {std::cos(1.2)};
    s.duration = 2.0;
    s.intervals = n;
    s.scheme = scheme;
    return s;
  }
};

// Whole-problem expressions from the scheme's formulas, written independently of BlockNlp.
SymbolicNlpSpec WholeProblem(const OcpSpec& o, const Transcription& t) {
  const int n = o.intervals, ns = o.state.size(), nu = o.control.size(), nz = ns + nu;
  const int nvar = t.nlp().num_variables();
  SymbolicNlpSpec w;
  w.x = Expr::Symbols("X", nvar);
  const double h = o.duration / n;
  ExprVector node_syms = o.state;
  node_syms.insert(node_syms.end(), o.control.begin(), o.control.end());
  node_syms.insert(node_syms.end(), o.parameters.begin(), o.parameters.end());
  auto at = [&](const ExprVector& e, const ExprVector& z) {
    ExprVector to = z;
    for (double v : o.parameter_values) to.push_back(Expr(v));
    return Substitute(e, node_syms, to);
  };
  auto node = [&](int k) {
    return ExprVector(w.x.begin() + k * nz, w.x.begin() + (k + 1) * nz);
  };
  auto integrand = [&](const ExprVector& z) {
    Expr l = at({o.regularization}, z)[0];
    const ExprVector terms = at(o.terms, z);
    for (std::size_t i = 0; i < terms.size(); ++i)
      l += o.weights[i] * o.term_scales[i] * terms[i];
    return l;
  };
  Expr f(0.0);
  ExprVector defects;
  for (int k = 0; k < n; ++k) {
    const ExprVector z0 = node(k), z1 = node(k + 1);
    const ExprVector f0 = at(o.dynamics, z0), f1 = at(o.dynamics, z1);
    switch (o.scheme) {
      case Scheme::kTrapezoidal:
        f += h / 2 * (integrand(z0) + integrand(z1));
        for (int i = 0; i < ns; ++i) defects.push_back(z1[i] - z0[i] - h / 2 * (f0[i] + f1[i]));
        break;
      case Scheme::kEuler:
        f += h * integrand(z1);
        for (int i = 0; i < ns; ++i) defects.push_back(z1[i] - z0[i] - h * f1[i]);
        break;
      case Scheme::kHermiteSimpson: {
        ExprVector zc;
        for (int i = 0; i < ns; ++i) zc.push_back((z0[i] + z1[i]) / 2 + h / 8 * (f0[i] - f1[i]));
        for (int j = 0; j < nu; ++j) zc.push_back(w.x[t.MidpointIndex(k, j)]);
        const ExprVector fc = at(o.dynamics, zc);
        f += h / 6 * (integrand(z0) + 4 * integrand(zc) + integrand(z1));
        for (int i = 0; i < ns; ++i)
          defects.push_back(z1[i] - z0[i] - h / 6 * (f0[i] + 4 * fc[i] + f1[i]));
        break;
      }
    }
  }
  w.objective = f;
  w.constraints = defects;
  const ExprVector start = at(o.start, node(0)), goal = at(o.goal, node(n));
  w.constraints.insert(w.constraints.end(), start.begin(), start.end());
  if (o.scheme == Scheme::kEuler) w.constraints.push_back(node(0)[ns]);
  w.constraints.insert(w.constraints.end(), goal.begin(), goal.end());
  return w;
}

class TranscriptionTest : public ::testing::TestWithParam<Scheme> {};

TEST_P(TranscriptionTest, MatchesWholeProblemAssembly) {
  Pendulum p;
  const OcpSpec spec = p.Spec(GetParam(), 7);
  Transcription t(spec);
  SymbolicNlp whole(WholeProblem(spec, t));
  BlockNlp& nlp = t.nlp();
  ASSERT_EQ(nlp.num_variables(), whole.num_variables());
  ASSERT_EQ(nlp.num_constraints(), whole.num_constraints());
  const int n = nlp.num_variables(), m = nlp.num_constraints();

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  std::vector<double> x(n), lambda(m);
  for (double& v : x) v = dist(rng);
  for (double& v : lambda) v = dist(rng);

  EXPECT_NEAR(nlp.Objective(x.data()), whole.Objective(x.data()), 1e-12);
  std::vector<double> g1(m), g2(m), gr1(n), gr2(n);
  nlp.Constraints(x.data(), g1.data());
  whole.Constraints(x.data(), g2.data());
  for (int i = 0; i < m; ++i) EXPECT_NEAR(g1[i], g2[i], 1e-12) << nlp.ConstraintName(i);
  nlp.ObjectiveGradient(x.data(), gr1.data());
  whole.ObjectiveGradient(x.data(), gr2.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(gr1[i], gr2[i], 1e-12) << nlp.VariableName(i);

  // Jacobians: compare as dense matrices (the patterns may differ by structural zeros).
  auto dense = [](const Sparsity& s, const std::vector<double>& v, bool symmetric) {
    std::vector<std::vector<double>> d(s.rows(), std::vector<double>(s.cols(), 0.0));
    for (std::size_t k = 0; k < s.nnz(); ++k) {
      d[s.entries()[k].row][s.entries()[k].col] += v[k];
      if (symmetric && s.entries()[k].row != s.entries()[k].col)
        d[s.entries()[k].col][s.entries()[k].row] += v[k];
    }
    return d;
  };
  std::vector<double> j1(nlp.JacobianPattern().nnz()), j2(whole.JacobianPattern().nnz());
  nlp.JacobianValues(x.data(), j1.data());
  whole.JacobianValues(x.data(), j2.data());
  const auto dj1 = dense(nlp.JacobianPattern(), j1, false);
  const auto dj2 = dense(whole.JacobianPattern(), j2, false);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) EXPECT_NEAR(dj1[i][j], dj2[i][j], 1e-12);

  std::vector<double> h1(nlp.HessianPattern().nnz()), h2(whole.HessianPattern().nnz());
  nlp.HessianValues(x.data(), 0.8, lambda.data(), h1.data());
  whole.HessianValues(x.data(), 0.8, lambda.data(), h2.data());
  const auto dh1 = dense(nlp.HessianPattern(), h1, true);
  const auto dh2 = dense(whole.HessianPattern(), h2, true);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) EXPECT_NEAR(dh1[i][j], dh2[i][j], 1e-11);
  // Structural pattern: the block assembly declares no entry the whole problem lacks — except,
  // for implicit Euler, node 0's integrand block, which is in the pattern with weight β₀ = 0.
  const int nz = t.node_size();
  for (const auto& e : nlp.HessianPattern().entries()) {
    if (GetParam() == Scheme::kEuler && e.row < nz && e.col < nz) continue;
    EXPECT_TRUE(whole.HessianPattern().Contains(e.row, e.col))
        << nlp.VariableName(e.row) << " x " << nlp.VariableName(e.col);
  }
}

TEST_P(TranscriptionTest, DerivativesMatchFiniteDifferences) {
  Pendulum p;
  Transcription t(p.Spec(GetParam(), 5));
  BlockNlp& nlp = t.nlp();
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  std::vector<double> x(n), lambda(m);
  for (double& v : x) v = dist(rng);
  for (double& v : lambda) v = dist(rng);
  // Central differences with step 1e-5: truncation O(h²·f''') ≈ 1e-10 for these O(1)
  // functions, round-off O(ε/h) ≈ 1e-11; 1e-7 leaves a wide margin.
  const double step = 1e-5, tol = 1e-7;
  std::vector<double> grad(n), jac(nlp.JacobianPattern().nnz());
  nlp.ObjectiveGradient(x.data(), grad.data());
  nlp.JacobianValues(x.data(), jac.data());
  std::vector<double> gp(m), gm(m);
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += step;
    xm[j] -= step;
    EXPECT_NEAR(grad[j], (nlp.Objective(xp.data()) - nlp.Objective(xm.data())) / (2 * step), tol);
    nlp.Constraints(xp.data(), gp.data());
    nlp.Constraints(xm.data(), gm.data());
    for (int i = 0; i < m; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * step);
      const long k = nlp.JacobianPattern().Find(i, j);
      if (k < 0) EXPECT_EQ(fd, 0.0) << "non-zero outside the pattern at " << i << "," << j;
      else EXPECT_NEAR(jac[k], fd, tol);
    }
  }
  // Hessian of the Lagrangian against differences of the Lagrangian gradient.
  const double sigma = 1.3;
  auto lagrangian_gradient = [&](const std::vector<double>& xv) {
    std::vector<double> gr(n), jv(nlp.JacobianPattern().nnz());
    nlp.ObjectiveGradient(xv.data(), gr.data());
    nlp.JacobianValues(xv.data(), jv.data());
    for (double& v : gr) v *= sigma;
    for (std::size_t k = 0; k < jv.size(); ++k) {
      const auto& e = nlp.JacobianPattern().entries()[k];
      gr[e.col] += lambda[e.row] * jv[k];
    }
    return gr;
  };
  std::vector<double> hess(nlp.HessianPattern().nnz());
  nlp.HessianValues(x.data(), sigma, lambda.data(), hess.data());
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += step;
    xm[j] -= step;
    const auto lp = lagrangian_gradient(xp), lm = lagrangian_gradient(xm);
    for (int i = j; i < n; ++i) {
      const double fd = (lp[i] - lm[i]) / (2 * step);
      const long k = nlp.HessianPattern().Find(i, j);
      if (k < 0) EXPECT_NEAR(fd, 0.0, 1e-9) << "outside the pattern at " << i << "," << j;
      else EXPECT_NEAR(hess[k], fd, tol) << nlp.VariableName(i) << " x " << nlp.VariableName(j);
    }
  }
}

TEST_P(TranscriptionTest, SetWeightsChangesOnlyTheObjective) {
  Pendulum p;
  Transcription t(p.Spec(GetParam(), 6));
  std::vector<double> x(t.nlp().num_variables(), 0.3);
  const std::vector<double> integrals = t.TermIntegrals(x.data());
  const double reg = t.RegularizationIntegral(x.data());
  // f = Σ wᵢ (σᵢ ∫ℓᵢ) + ∫r for any weights.
  t.SetWeights({0.2, 0.9});
  EXPECT_NEAR(t.nlp().Objective(x.data()), 0.2 * integrals[0] + 0.9 * integrals[1] + reg, 1e-12);
  t.SetWeights({1.0, 0.0});
  EXPECT_NEAR(t.nlp().Objective(x.data()), integrals[0] + reg, 1e-12);
}

TEST(TranscriptionTest, NodeFunctionsAreCompiledOncePerKind) {
  // Set-up does not grow with N: the same four block kinds whatever the number of intervals.
  Pendulum p;
  Transcription small(p.Spec(Scheme::kTrapezoidal, 5));
  Transcription large(p.Spec(Scheme::kTrapezoidal, 200));
  ASSERT_EQ(small.nlp().num_kinds(), large.nlp().num_kinds());
  for (int k = 0; k < small.nlp().num_kinds(); ++k)
    EXPECT_EQ(small.nlp().kind(k).hessian_function().tape_length(),
              large.nlp().kind(k).hessian_function().tape_length());
  EXPECT_EQ(large.nlp().num_instances(large.node_kind()), 201);
}

TEST(TranscriptionTest, RejectsInconsistentSpecs) {
  Pendulum p;
  OcpSpec s = p.Spec(Scheme::kTrapezoidal, 4);
  s.dynamics.pop_back();
  EXPECT_THROW(Transcription{s}, std::invalid_argument);
  s = p.Spec(Scheme::kTrapezoidal, 0);
  EXPECT_THROW(Transcription{s}, std::invalid_argument);
  s = p.Spec(Scheme::kTrapezoidal, 4);
  s.duration = -1;
  EXPECT_THROW(Transcription{s}, std::invalid_argument);
  EXPECT_THROW(ParseScheme("rk4"), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Schemes, TranscriptionTest,
                         ::testing::Values(Scheme::kTrapezoidal, Scheme::kEuler,
                                           Scheme::kHermiteSimpson),
                         [](const auto& info) {
                           std::string n = SchemeName(info.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace invoc::core
