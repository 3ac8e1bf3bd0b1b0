// The linearised confidence region of the weights (pipeline/weight_uncertainty.h) on synthetic
// recordings: the planar arm's reach from hidden weights, recorded on the identification's own
// grid, with seeded white Gaussian noise of 1 mm on every coordinate of the hand, smoothed as an
// identify file does by default (degree 10, rest ends) and identified by nested-gradient under
// the time distance. Over the seeds, the 95 % intervals of each eigen-direction must cover the
// hidden weights in 80–100 % of the seeds; the warning must fire for the hand jerk / torque
// change direction of the three-term problem and not for a two-term problem that the motion
// determines well.
#include "pipeline/weight_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "formulation/recording_smoothing.h"
#include "solvers/bilevel_nested.h"
#include "tests/formulation/planar_b1.h"

namespace invoc::pipeline {
namespace {

constexpr int kIntervals = 20;  // a coarse grid: 21 nodes, 21 samples
constexpr int kSmoothing = 10;

formulation::ReachingSpec PlanarSpec(const std::vector<std::string>& names,
                                     const std::vector<double>& w) {
  return testing::PlanarB1Spec(names, w, kIntervals);
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return o;
}

struct Case {
  std::vector<std::string> terms;
  std::vector<double> truth;
  int smoothing = kSmoothing;  // identify.smoothing's degree (0: none)
};

struct Outcome {
  int seeds = 0, identified = 0;
  std::vector<int> covered;         // per direction (best determined first)
  int covered_jointly = 0;          // Mahalanobis distance² ≤ χ²₀.₉₅(k − 1)
  int warned = 0;                   // seeds with at least one non-identifiable direction
  std::vector<double> half_widths;  // of the last seed, per direction
  double weakest_rmsd_per_unit = 0.0;
};

struct Estimate {
  std::vector<double> weights;  // empty: no lower-level point
  WeightUncertainty u;
};

// Smooths `raw`, identifies it by nested-gradient from equal weights and computes the region.
Estimate Identified(const Case& c, const models::Recording& raw, double noise_mm) {
  const int k = static_cast<int>(c.terms.size());
  const std::vector<double> equal(k, 1.0 / k);
  formulation::IdentifySpec spec;
  spec.llp = PlanarSpec(c.terms, equal);
  spec.data = formulation::SmoothRecording(raw, {c.smoothing, true});
  spec.distance = formulation::Distance::kTime;
  formulation::IdentifyProblem problem(spec);
  solvers::NestedOptions nested;
  nested.use_gradient = true;
  nested.inner = Tight();
  nested.max_evaluations = 200;
  const auto id = solvers::SolveNested(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, std::vector<double>* g) { return problem.Distance(x, g); },
      equal, nested);
  Estimate e;
  if (id.inner.x.empty()) return e;
  e.weights = id.weights;
  WeightUncertaintyOptions options;
  options.hand_noise_mm = noise_mm;
  options.smoothing_degree = c.smoothing;
  options.solver = Tight();
  e.u = AnalyzeWeightUncertainty(problem, raw, id.weights, id.inner.x, options);
  return e;
}

Outcome RunSeeds(const Case& c, int seeds, double noise_mm) {
  const int k = static_cast<int>(c.terms.size());
  formulation::ReachingProblem truth(PlanarSpec(c.terms, c.truth));
  const solvers::SolveReport fwd = solvers::IpoptSolver(Tight()).Solve(truth.transcription().nlp());
  EXPECT_TRUE(fwd.solved()) << fwd.Summary();
  const formulation::Motion m = truth.Extract(fwd.x.data());
  models::Recording clean;
  clean.t = m.t;
  for (const auto& v : m.points.at("hand")) clean.hand.push_back({v[0], v[1], v[2]});

  Outcome out;
  out.covered.assign(k - 1, 0);
  // The estimate from the noise-free recording (smoothed alike): what the smoothing's own bias
  // leaves, so that the spread about it can be compared with the region apart from that bias.
  const std::vector<double> w_clean = Identified(c, clean, noise_mm).weights;
  std::vector<double> z_truth, z_clean;  // per seed, best direction: error / sd
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1e-3 * noise_mm);
    models::Recording raw = clean;
    for (auto& p : raw.hand)
      for (double& v : p) v += noise(rng);
    const Estimate est = Identified(c, raw, noise_mm);
    const auto& id = est;
    const WeightUncertainty& u = est.u;
    ++out.seeds;
    if (est.weights.empty()) continue;
    EXPECT_TRUE(u.ok) << u.error;
    if (!u.ok) continue;
    ++out.identified;
    // Coverage along each direction, and jointly: δ = w* − ŵ in the tangent space,
    // δᵀ Cov⁺ δ = Σ_j (u_jᵀδ / s_j)².
    double maha = 0.0;
    std::printf("seed %2d: w =", seed);
    for (int i = 0; i < k; ++i) std::printf(" %.3f", id.weights[i]);
    for (int j = 0; j < k - 1; ++j) {
      const WeightDirection& d = u.directions[j];
      double delta = 0.0, from_clean = 0.0;
      for (int i = 0; i < k; ++i) {
        delta += d.direction[i] * (c.truth[i] - id.weights[i]);
        from_clean += d.direction[i] * (w_clean[i] - id.weights[i]);
      }
      if (j == 0) {
        z_truth.push_back(delta / d.sd);
        z_clean.push_back(from_clean / d.sd);
      }
      if (std::abs(delta) <= d.half_width) ++out.covered[j];
      maha += std::pow(delta / d.sd, 2);
      std::printf(" | dir %d: err %.3f, ±%.3f", j, delta, d.half_width);
    }
    std::printf("%s\n", u.warnings.empty() ? "" : "  (warning)");
    const double chi2 = k == 2 ? 3.841458820694124 : 5.991464547107979;  // χ²₀.₉₅(1), (2)
    if (maha <= chi2) ++out.covered_jointly;
    if (!u.warnings.empty()) ++out.warned;
    out.half_widths.clear();
    for (const auto& d : u.directions) out.half_widths.push_back(d.half_width);
    out.weakest_rmsd_per_unit = u.directions.back().rmsd_mm_per_unit;
  }
  std::printf("%zu terms, %d seeds (%d identified): covered", c.terms.size(), out.seeds,
              out.identified);
  for (int j = 0; j < k - 1; ++j) std::printf(" %d", out.covered[j]);
  std::printf(" per direction, %d jointly; %d warned; weakest direction %.3g mm per unit weight\n",
              out.covered_jointly, out.warned, out.weakest_rmsd_per_unit);
  auto rms = [](const std::vector<double>& v) {
    double s2 = 0.0;
    for (double x : v) s2 += x * x;
    return v.empty() ? 0.0 : std::sqrt(s2 / v.size());
  };
  std::printf("best direction: RMS of error / sd %.3f about the truth, %.3f about the noise-free "
              "estimate (1 if the region is exact); noise-free estimate", rms(z_truth),
              rms(z_clean));
  for (double w : w_clean) std::printf(" %.4f", w);
  std::printf("\n");
  return out;
}

TEST(WeightUncertaintyCoverage, PlanarArmAtOneMillimetreCoversTheTruthAndWarns) {
  const Case c{{"hand_jerk", "joint_jerk", "torque_change"}, {0.5, 0.3, 0.2}};
  const int seeds = 40;
  const Outcome o = RunSeeds(c, seeds, 1.0);
  ASSERT_EQ(o.identified, seeds);
  // 95 % intervals: the count of covering seeds is Binomial(40, 0.95) if the linearisation
  // holds, ≥ 34 with probability 0.99; the issue asks for 80–100 % (≥ 32).
  for (int covered : o.covered) EXPECT_GE(covered, 32);
  EXPECT_GE(o.covered_jointly, 32);
  // The hand jerk / torque change direction is not identifiable at 1 mm on this arm.
  EXPECT_EQ(o.warned, seeds);
}

TEST(WeightUncertaintyCoverage, TwoWellSeparatedTermsDoNotWarn) {
  const Case c{{"joint_jerk", "torque_change"}, {0.6, 0.4}};
  const int seeds = 40;
  const Outcome o = RunSeeds(c, seeds, 1.0);
  ASSERT_EQ(o.identified, seeds);
  EXPECT_EQ(o.warned, 0);
  for (int covered : o.covered) EXPECT_GE(covered, 32);
}

}  // namespace
}  // namespace invoc::pipeline
