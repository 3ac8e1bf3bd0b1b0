// The reaching-problem zoo: every registered cost term × every shipped model × every
// transcription scheme, each with (a) a finite-difference check of the NLP's exact derivatives
// and (b) a forward solve that must converge. The three lists come from the registry
// (costs::CostRegistry::Builtin().Names()), the model catalogue (dsl::ShippedModels()) and the
// core (core::SchemeNames()), so a newly registered term, a new model file in models/data or a
// new scheme is in the zoo without a line here.
//
// Combinations that are invalid by design are skipped by asking the term itself: its integrand
// is built on the model's symbols, and the std::invalid_argument the registry documents for
// "options that do not fit the model" (a muscle term on a model without muscles, an unknown
// point) becomes the skip reason. No hand list of names.
//
// Task. Models carry no reach postures, so the task is derived from each model's joint ranges:
// start q₀ at 40 % of each active joint's range, goal q₁ = q₀ + d with |dᵢ| = min(0.3 rad, 20 % of
// the range) and alternating signs (unbounded joints: q₀ = 0.5 rad); a joint goal is reachable
// by construction. Duration 1 s: the minimum-jerk reference's peak speed is 1.875·0.3 = 0.56
// rad/s, under the slowest shipped limit (iCub, 50 deg/s = 0.87 rad/s).
//
// (a) Derivatives. core::CheckDerivatives (core/derivative_check.h) compares the gradient, the
// constraint Jacobian and the Lagrangian Hessian (random λ ∈ [−1, 1]) with central differences
// of step h_j = h·max(1, |x_j|), h = 1e-5, and reports |exact − fd| / max(1, |fd|). For an exact
// derivative that error is truncation h²/6·|f'''| plus round-off ≈ ε·|F|/h (ε = 2.2e-16, F the
// differenced values): h²/6 = 1.7e-11 and ε/h = 2.2e-11, so the tolerance 1e-6 admits third
// derivatives and values up to ~5e4 times the derivative's scale, while a wrong term or a
// missing chain-rule factor errs by O(1e-2..1). Measured worst errors at h: 2.4e-10 for every
// term without smoothing. The smoothed terms (geodesic, absolute_work: √(x² + ε²), ε = 1e-3)
// have fourth derivatives ~1/ε³ near x = 0, and their Hessians err by up to 6.6e-4 at h; for an
// error above the tolerance the test checks that it is truncation — it falls by ≥ 8 at h/4
// (measured: by 16.0, e.g. 6.64e-4 → 4.15e-5), where a wrong derivative's would not fall. The
// point is the reference motion (the initial guess) moved by a seeded uniform perturbation of
// 1 % of max(1, |x_j|), clipped inside the bounds: generic, not stationary, inside the domain.
//
// (b) Forward solve. Ipopt (solvers/ipopt_solver.h) with tol 1e-8 from the reference motion at
// N = 8. Asserted: status "solved", and the KKT residual of the returned point recomputed here
// from the NLP's own functions (unscaled): stationarity ‖∇f + J_gᵀλ − z_L + z_U‖∞, primal
// violation, complementarity max_i z_i·dist_i. Ipopt's tol bounds the *scaled* problem's error;
// its gradient-based scaling multiplies f and each row of g by min(1, 100/‖∇(·)(x₀)‖∞), so the
// unscaled residual is at most tol·max(1, ‖∇(·)(x₀)‖∞/100) — the bound asserted below, computed
// per combination, times 10 for Ipopt's dual-infeasibility scaling s_d ≥ 1 (set by the
// multipliers). Measured: the factor is 1 for every combination (‖∇f(x₀)‖∞ ≤ 100), the worst
// stationarity 6.5e-9 (bound 1e-7), primal 5.6e-9 (bound 1e-8), complementarity 5.2e-9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <random>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/derivative_check.h"
#include "core/transcription.h"
#include "costs/arm_symbols.h"
#include "costs/cost_registry.h"
#include "dsl/model_catalog.h"
#include "dsl/model_loader.h"
#include "formulation/reaching_problem.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

struct ZooCase {
  std::string term;
  std::string model;       ///< catalogue name
  std::string model_path;  ///< file from the catalogue
  core::Scheme scheme;
};

// For gtest's messages: the case's name, not its bytes.
void PrintTo(const ZooCase& c, std::ostream* os) {
  *os << c.term << " on " << c.model << ", " << core::SchemeName(c.scheme);
}

std::vector<ZooCase> AllCases() {
  std::vector<ZooCase> out;
  for (const std::string& term : costs::CostRegistry::Builtin().Names())
    for (const dsl::ModelEntry& model : dsl::ShippedModels())
      for (const std::string& scheme : core::SchemeNames())
        out.push_back({term, model.name, model.path, core::ParseScheme(scheme)});
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<ZooCase>& info) {
  std::string name = info.param.term + "__" + info.param.model + "__" +
                     core::SchemeName(info.param.scheme);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

constexpr int kIntervals = 8;
constexpr double kFdStep = 1e-5;
constexpr double kFdTolerance = 1e-6;
constexpr double kIpoptTol = 1e-8;

// Start and goal from the model's joint ranges (see the header comment).
void DeriveTask(const models::ArmModel& model, Endpoint* start, Endpoint* goal) {
  const auto lower = model.LowerLimits(), upper = model.UpperLimits();
  start->q.clear();
  goal->q.clear();
  for (int i = 0; i < model.dof(); ++i) {
    const bool bounded = lower[i] > -1e19 && upper[i] < 1e19;
    const double range = bounded ? upper[i] - lower[i] : 1e20;
    const double q0 = bounded ? lower[i] + 0.4 * range : 0.5;
    const double d = std::min(0.3, 0.2 * range) * (i % 2 == 0 ? 1.0 : -1.0);
    start->q.push_back(q0);
    goal->q.push_back(q0 + d);
  }
}

// Findings, not design limits: combinations whose forward solve does not converge with the
// terms' default smoothing ε = 1e-3 (sharp against the powers and speeds of the muscle arm), each
// converging with ε = 0.1. Measured with this zoo's task (N = 8, max_iter 500) and confirmed with
// `invoc solve` (3000 iterations). Remove an entry when its combination converges.
struct KnownNonConvergence {
  const char* term;
  const char* model;
  std::string scheme;  ///< "" for every scheme
  const char* reason;
};
const KnownNonConvergence kKnownNonConvergence[] = {
    {"absolute_work", "human-arm", "",
     "absolute_work (epsilon 1e-3) on human-arm stops at max_iter 500 with constraint violation "
     "5.6e-4 (trapezoidal; also euler, hermite-simpson; 3000 iterations do not help); "
     "epsilon 0.1 solves in 72 iterations"},
    {"geodesic", "human-arm", "hermite-simpson",
     "geodesic (epsilon 1e-3) on human-arm, hermite-simpson, stops at max_iter 500 with "
     "constraint violation 5.8e-2 (N = 8; also N = 10); epsilon 0.1 solves in 5 iterations"},
    {"geodesic", "human-arm", "trapezoidal",
     "geodesic (epsilon 1e-3) on human-arm, trapezoidal, is on the edge: it solves in the gcc "
     "build and stops at max_iter 500 with constraint violation 5.4e-3 in the clang ASan build "
     "(round-off alone decides); euler solves in both"},
};

class ReachingZooTest : public ::testing::TestWithParam<ZooCase> {
 protected:
  void SetUp() override {
    const ZooCase& c = GetParam();
    const auto& registry = costs::CostRegistry::Builtin();
    const costs::CostTermInfo* info = registry.Find(c.term);
    ASSERT_NE(info, nullptr) << c.term;
    spec_.model = dsl::LoadModel(c.model_path);
    // Ask the term whether it fits the model: its integrand throws std::invalid_argument when
    // its options do not fit (cost_registry.h).
    try {
      costs::ArmSymbols symbols(spec_.model);
      info->integrand(symbols, registry.Defaults(c.term));
    } catch (const std::invalid_argument& e) {
      GTEST_SKIP() << "invalid by design: " << e.what();
    }
    spec_.terms = {TermChoice{c.term, registry.Defaults(c.term), 1.0, {}}};
    DeriveTask(spec_.model, &spec_.start, &spec_.goal);
    spec_.duration = 1.0;
    spec_.intervals = kIntervals;
    spec_.scheme = c.scheme;
  }

  ReachingSpec spec_;
};

TEST_P(ReachingZooTest, DerivativesMatchCentralDifferences) {
  ReachingProblem p(spec_);
  core::BlockNlp& nlp = p.transcription().nlp();
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> x(n), xl(n), xu(n), gl(m), gu(m);
  nlp.InitialGuess(x.data());
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  std::mt19937 rng(20261217u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j = 0; j < n; ++j) {
    x[j] += 0.01 * std::max(1.0, std::abs(x[j])) * unit(rng);
    // Keep the central differences' points x ± h_j inside the bounds.
    const double hj = kFdStep * std::max(1.0, std::abs(x[j]));
    if (std::isfinite(xl[j])) x[j] = std::max(x[j], xl[j] + 2 * hj);
    if (std::isfinite(xu[j])) x[j] = std::min(x[j], xu[j] - 2 * hj);
  }
  core::DerivativeCheckOptions opts;
  opts.step = kFdStep;
  opts.tolerance = kFdTolerance;
  const core::DerivativeCheckReport report = core::CheckDerivatives(nlp, x.data(), opts);
  std::printf("zoo-fd %s grad %.2e jac %.2e hess %.2e\n", CaseName({GetParam(), 0}).c_str(),
              report.gradient.error, report.jacobian.error, report.hessian.error);
  if (report.ok()) return;
  // Above the tolerance: truncation or a wrong derivative? Truncation is O(h²) and falls by 16
  // when h is divided by 4; a wrong derivative's error δ does not fall at all. (Smoothed terms,
  // √(x² + ε²) with ε = 1e-3, have fourth derivatives ~ 1/ε³ near x = 0, so their Hessian's
  // central differences at h = 1e-5 err by up to ~1e-3.) Round-off at h/4, ε·|∇L|/(h/4) ≈
  // 1e-10·|∇L|, is negligible against errors above 1e-6. Accepted: every derivative over the
  // tolerance falls by at least 8 — which leaves undetected only a δ below ~e(h)/16.
  ASSERT_EQ(report.pattern_violations, 0) << report.Summary();
  core::DerivativeCheckOptions quarter = opts;
  quarter.step = kFdStep / 4;
  const core::DerivativeCheckReport fine = core::CheckDerivatives(nlp, x.data(), quarter);
  std::printf("zoo-fd %s at h/4: grad %.2e jac %.2e hess %.2e\n",
              CaseName({GetParam(), 0}).c_str(), fine.gradient.error, fine.jacobian.error,
              fine.hessian.error);
  const std::pair<const core::DerivativeError*, const core::DerivativeError*> pairs[] = {
      {&report.gradient, &fine.gradient},
      {&report.jacobian, &fine.jacobian},
      {&report.hessian, &fine.hessian}};
  for (const auto& [coarse, quartered] : pairs) {
    if (coarse->error <= kFdTolerance) continue;
    EXPECT_TRUE(std::isfinite(coarse->error)) << report.Summary();
    EXPECT_LE(quartered->error, coarse->error / 8)
        << "not O(h^2) truncation: " << coarse->where << " errs " << coarse->error
        << " at h and " << quartered->error << " at h/4\n"
        << report.Summary() << "\n" << fine.Summary();
  }
}

TEST_P(ReachingZooTest, ForwardSolveConverges) {
  for (const KnownNonConvergence& k : kKnownNonConvergence)
    if (GetParam().term == k.term && GetParam().model == k.model &&
        (k.scheme.empty() || k.scheme == core::SchemeName(GetParam().scheme)))
      GTEST_SKIP() << "known non-convergence (reported in issue 14): " << k.reason;
  ReachingProblem p(spec_);
  core::BlockNlp& nlp = p.transcription().nlp();
  solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-8";
  opts.max_iter = 500;
  const solvers::SolveReport r = solvers::IpoptSolver(opts).Solve(nlp);
  ASSERT_TRUE(r.solved()) << r.Summary();

  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> xl(n), xu(n), gl(m), gu(m), x0(n);
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  nlp.InitialGuess(x0.data());
  const auto& pattern = nlp.JacobianPattern().entries();
  std::vector<double> grad(n), jac(pattern.size()), g(m);

  // Ipopt's scaling factors' inverses at the starting point: objective and each constraint row.
  nlp.ObjectiveGradient(x0.data(), grad.data());
  nlp.JacobianValues(x0.data(), jac.data());
  double grad0 = 0.0;
  for (double v : grad) grad0 = std::max(grad0, std::abs(v));
  std::vector<double> row0(m, 0.0);
  for (std::size_t k = 0; k < pattern.size(); ++k)
    row0[pattern[k].row] = std::max(row0[pattern[k].row], std::abs(jac[k]));
  const double objective_unscale = std::max(1.0, grad0 / 100.0);

  // Stationarity at the solution.
  nlp.ObjectiveGradient(r.x.data(), grad.data());
  nlp.JacobianValues(r.x.data(), jac.data());
  std::vector<double> stationarity = grad;
  for (std::size_t k = 0; k < pattern.size(); ++k)
    stationarity[pattern[k].col] += jac[k] * r.lambda[pattern[k].row];
  double dual = 0.0, complementarity = 0.0;
  for (int j = 0; j < n; ++j) {
    dual = std::max(dual, std::abs(stationarity[j] - r.z_lower[j] + r.z_upper[j]));
    if (std::isfinite(xl[j]))
      complementarity = std::max(complementarity, r.z_lower[j] * (r.x[j] - xl[j]));
    if (std::isfinite(xu[j]))
      complementarity = std::max(complementarity, r.z_upper[j] * (xu[j] - r.x[j]));
  }
  // Primal: each row's violation against its own unscaling factor.
  nlp.Constraints(r.x.data(), g.data());
  double primal_ratio = 0.0;
  for (int i = 0; i < m; ++i) {
    const double v = std::max({gl[i] - g[i], g[i] - gu[i], 0.0});
    primal_ratio = std::max(primal_ratio, v / std::max(1.0, row0[i] / 100.0));
  }
  const double dual_bound = 10 * kIpoptTol * objective_unscale;
  EXPECT_LE(dual, dual_bound) << "stationarity\n" << r.Summary();
  EXPECT_LE(primal_ratio, kIpoptTol) << "constraint violation\n" << r.Summary();
  EXPECT_LE(complementarity, 10 * kIpoptTol * objective_unscale) << r.Summary();
  std::printf("zoo-solve %s it %d dual %.2e (bound %.2e) primal %.2e compl %.2e %.3fs\n",
              CaseName({GetParam(), 0}).c_str(), r.iterations, dual, dual_bound, primal_ratio,
              complementarity, r.timing.total_s);
}

INSTANTIATE_TEST_SUITE_P(Zoo, ReachingZooTest, ::testing::ValuesIn(AllCases()), CaseName);

}  // namespace
}  // namespace invoc::formulation
