// The KKT reformulation on an arm-free optimal control problem: its derivatives against finite
// differences, and known weights recovered from a forward solution.
#include "core/kkt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/derivative_check.h"
#include "core/transcription.h"
#include "solvers/ipopt_solver.h"

namespace invoc {
namespace {

using core::Expr;
using core::ExprVector;

// A pendulum swing-up with a jerk-like control and three candidate terms that shape the motion
// differently: control effort, angular acceleration, and a nonlinear swing term.
core::OcpSpec PendulumSpec(int n, const std::vector<double>& w) {
  const Expr th = Expr::Symbol("th"), om = Expr::Symbol("om"), a = Expr::Symbol("a");
  const Expr u = Expr::Symbol("u");
  core::OcpSpec s;
  s.state = {th, om, a};
  s.control = {u};
  s.dynamics = {om, -sin(th) - 0.2 * om + a, u};
  s.term_names = {"control", "accel", "swing"};
  s.terms = {square(u), square(a), square(om) * (1.0 + square(sin(th)))};
  s.term_scales = {1e-2, 1.0, 1.0};
  s.weights = w;
  s.regularization = Expr(0.0);
  s.start = {th, om, a};
  s.goal = {th - 1.5, om, a};
  s.duration = 3.0;
  s.intervals = n;
  return s;
}

// Upper level: Σ_k (θ_k − θ*_k)² over the nodes, as one node-local block kind.
void AddTrackingObjective(core::BlockNlp* kkt, const core::KktLayout& lay,
                          const core::Transcription& t, const std::vector<double>& theta_data) {
  const Expr th = Expr::Symbol("th_track"), d = Expr::Symbol("th_data");
  const int kind = kkt->AddKind(std::make_shared<core::BlockKind>(
      "tracking", ExprVector{th}, ExprVector{d}, ExprVector{square(th - d)}));
  for (int k = 0; k <= t.intervals(); ++k) {
    core::BlockInstance in;
    in.vars = {lay.x_offset() + t.NodeIndex(k, 0)};
    in.params = {theta_data[k]};
    in.rows = {core::BlockInstance::kObjective};
    in.coefs = {1e4};
    kkt->AddInstance(kind, std::move(in));
  }
}

solvers::SolveReport SolveForward(core::Transcription& t) {
  std::vector<std::vector<double>> guess(t.intervals() + 1, std::vector<double>(4, 0.0));
  for (int k = 0; k <= t.intervals(); ++k) guess[k][0] = 1.5 * k / t.intervals();
  t.SetInitialGuess(guess);
  solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-10";
  return solvers::IpoptSolver(opts).Solve(t.nlp());
}

TEST(KktTest, DerivativesMatchFiniteDifferences) {
  core::Transcription t(PendulumSpec(6, {0.5, 0.3, 0.2}));
  core::KktLayout lay;
  auto kkt = core::BuildKktNlp(t.nlp(), &lay);
  AddTrackingObjective(kkt.get(), lay, t, std::vector<double>(7, 0.4));
  kkt->Finalize();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> dist(-0.8, 0.8);
  std::vector<double> x(kkt->num_variables());
  for (double& v : x) v = dist(rng);
  core::DerivativeCheckOptions opts;
  opts.lambda.resize(kkt->num_constraints());
  for (double& v : opts.lambda) v = dist(rng);
  const auto report = core::CheckDerivatives(*kkt, x.data(), opts);
  // Central differences (step 1e-5 relative) of O(1) functions: truncation ~1e-10, round-off
  // ~1e-11; the checker's 1e-6 tolerance holds with a wide margin.
  EXPECT_TRUE(report.ok()) << report.Summary();
  EXPECT_EQ(report.pattern_violations, 0);
}

TEST(KktTest, StationarityHoldsAtTheForwardSolution) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  core::Transcription t(PendulumSpec(20, w));
  const auto fwd = SolveForward(t);
  ASSERT_TRUE(fwd.solved()) << fwd.Summary();
  core::KktLayout lay;
  auto kkt = core::BuildKktNlp(t.nlp(), &lay);
  kkt->Finalize();
  std::vector<double> x(lay.num_variables());
  std::copy(w.begin(), w.end(), x.begin());
  std::copy(fwd.x.begin(), fwd.x.end(), x.begin() + lay.x_offset());
  std::copy(fwd.lambda.begin(), fwd.lambda.end(), x.begin() + lay.lambda_offset());
  std::vector<double> g(lay.num_constraints());
  kkt->Constraints(x.data(), g.data());
  // Ipopt's multipliers satisfy ∇f + J_hᵀλ = 0 to its tolerance (1e-10, scaled).
  for (int i = 0; i < lay.num_constraints(); ++i)
    EXPECT_NEAR(g[i], 0.0, 1e-7) << kkt->ConstraintName(i);
}

TEST(KktTest, RecoversKnownWeightsOnTheDataGrid) {
  for (const std::vector<double>& w_true :
       {std::vector<double>{0.6, 0.3, 0.1}, std::vector<double>{0.0, 1.0, 0.0}}) {
    core::Transcription t(PendulumSpec(30, w_true));
    const auto fwd = SolveForward(t);
    ASSERT_TRUE(fwd.solved()) << fwd.Summary();
    std::vector<double> theta(t.intervals() + 1);
    for (int k = 0; k <= t.intervals(); ++k) theta[k] = fwd.x[t.NodeIndex(k, 0)];

    // Start from equal weights and the forward solution at those weights.
    const std::vector<double> w0(3, 1.0 / 3);
    t.SetWeights(w0);
    const auto start = SolveForward(t);
    ASSERT_TRUE(start.solved());
    core::KktLayout lay;
    auto kkt = core::BuildKktNlp(t.nlp(), &lay);
    AddTrackingObjective(kkt.get(), lay, t, theta);
    kkt->Finalize();
    auto& x0 = kkt->x0();
    std::copy(w0.begin(), w0.end(), x0.begin());
    std::copy(start.x.begin(), start.x.end(), x0.begin() + lay.x_offset());
    std::copy(start.lambda.begin(), start.lambda.end(), x0.begin() + lay.lambda_offset());
    solvers::IpoptSolverOptions opts;
    opts.ipopt["tol"] = "1e-10";
    const auto inv = solvers::IpoptSolver(opts).Solve(*kkt);
    ASSERT_TRUE(inv.solved()) << inv.Summary();
    // Same grid, same model: the data are exactly reproducible, so the weights come back to
    // the accuracy of the two solves (the forward data carry Ipopt's 1e-10 tolerance).
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(inv.x[i], w_true[i], 1e-4) << "weight " << i;
    EXPECT_LT(inv.objective, 1e-8);
  }
}

}  // namespace
}  // namespace invoc
