// Synthetic recovery on the human arm (issue 5, "What must show"): forward solves with known
// weights — a simplex vertex and an interior point of (hand_jerk, joint_jerk, torque_change) —
// recorded on one grid, identified by the KKT reformulation from the hand path alone on
// another, with and without 1 mm Gaussian noise (fixed seed). The identifiability report at the
// solution explains which directions of the weights the hand path leaves loose.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "formulation/identifiability.h"
#include "formulation/identify_problem.h"
#include "dsl/model_loader.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

const std::vector<std::string> kTerms = {"hand_jerk", "joint_jerk", "torque_change"};

/// start q (0.1, 0.1, 0.3, 1.6, 0), goal hand (0.42, −0.05, −0.08), T = 1.1 s.
ReachingSpec HumanSpec(int n, const std::vector<double>& w) {
  ReachingSpec s;
  s.model = dsl::LoadModel("human-arm");
  const auto& reg = costs::CostRegistry::Builtin();
  for (std::size_t i = 0; i < kTerms.size(); ++i)
    s.terms.push_back({kTerms[i], reg.Defaults(kTerms[i]), w[i], {}});
  s.start.q = {0.1, 0.1, 0.3, 1.6, 0.0};
  s.goal.position = {0.42, -0.05, -0.08};
  s.duration = 1.1;
  s.intervals = n;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

solvers::IpoptSolverOptions Options(const char* tol) {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = tol;
  o.max_iter = 300;
  return o;
}

Recording Record(ReachingProblem& p, const std::vector<double>& x, double noise_mm,
                 unsigned seed) {
  const Motion m = p.Extract(x.data());
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1e-3 * noise_mm);
  Recording r;
  r.t = m.t;
  for (const auto& v : m.points.at("hand"))
    r.hand.push_back({v[0] + noise(rng), v[1] + noise(rng), v[2] + noise(rng)});
  return r;
}

struct Outcome {
  std::string status;
  std::vector<double> w;
  double rmsd_mm = 0.0;
  IdentifiabilityReport ident;
};

Outcome Identify(const std::vector<double>& w_true, int n_data, int n_identify, double noise_mm,
                 Distance distance) {
  const auto t0 = std::chrono::steady_clock::now();
  ReachingProblem fwd(HumanSpec(n_data, w_true));
  const auto r = solvers::IpoptSolver(Options("1e-10")).Solve(fwd.transcription().nlp());
  EXPECT_TRUE(r.solved()) << r.Summary();
  IdentifySpec spec;
  spec.llp = HumanSpec(n_identify, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  spec.data = Record(fwd, r.x, noise_mm, 20111026u);
  spec.distance = distance;
  IdentifyProblem problem(spec);
  const auto t1 = std::chrono::steady_clock::now();
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& l) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, l));
      },
      Options("1e-8"), Options("1e-8"));
  const auto t2 = std::chrono::steady_clock::now();
  Outcome out;
  out.status = result.upper.status;
  if (result.upper.x.empty()) return out;
  out.w = problem.Weights(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  out.rmsd_mm = problem.RmsdMm(problem.reaching().Extract(x.data()));
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  out.ident = AnalyzeIdentifiability(llp, x, out.w, kTerms);
  const double setup = std::chrono::duration<double>(t1 - t0).count();
  const double solve = std::chrono::duration<double>(t2 - t1).count();
  std::printf("w_true (%.2f, %.2f, %.2f), N %d -> %d, noise %.1f mm, %s: w = (%.4f, %.4f, %.4f), "
              "RMSD %.4f mm, %s, %d iterations, KKT %d vars; forward+setup %.2f s, "
              "KKT build+solve %.2f s (Ipopt %.2f s)\n",
              w_true[0], w_true[1], w_true[2], n_data, n_identify, noise_mm,
              DistanceName(distance), out.w[0], out.w[1], out.w[2], out.rmsd_mm,
              out.status.c_str(), result.upper.iterations, result.upper.nlp.variables, setup,
              solve, result.upper.timing.total_s);
  const auto& id = out.ident;
  std::printf("  identifiability: simplex singular values (%.3g, %.3g), condition %.3g, weak "
              "direction (%.3f, %.3f, %.3f); cos hj-jj %.4f, hj-tc %.4f, jj-tc %.4f\n",
              id.simplex_singular_values[0], id.simplex_singular_values[1], id.condition_number,
              id.weak_direction[0], id.weak_direction[1], id.weak_direction[2],
              id.cosines[0][1], id.cosines[0][2], id.cosines[1][2]);
  for (const auto& w : id.warnings) std::printf("  warning: %s\n", w.c_str());
  return out;
}

/// The error ŵ − w split into its component along the report's weakest weight direction d and
/// the rest: returns |(ŵ − w)·d| and sets `rest` to ‖(ŵ − w) − ((ŵ − w)·d) d‖.
double AlongWeakDirection(const Outcome& o, const std::vector<double>& w, double* rest) {
  double along = 0.0;
  for (int i = 0; i < 3; ++i) along += (o.w[i] - w[i]) * o.ident.weak_direction[i];
  double r2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = o.w[i] - w[i] - along * o.ident.weak_direction[i];
    r2 += e * e;
  }
  *rest = std::sqrt(r2);
  return std::abs(along);
}

// Exact data from N = 30, identified on N = 20 at equal arc length. The discretisations differ
// (order 2: the N = 20 optimum of the true weights misses the N = 30 path by ~0.01 mm), so the
// weights that fit best differ from the true ones — along the direction the hand path
// determines worst. The identifiability report finds that direction to be hand jerk against
// torque change (d ≈ (−0.63, −0.14, 0.77) at the interior point; condition number ≈ 7 on the
// simplex), and that is where the error goes: measured ŵ = (0.5435, 0.2030, 0.2535) for
// w = (0.5, 0.2, 0.3), 0.063 along d and 0.007 across it. At the vertex w = e_jointjerk the
// recovery is exact to 1e-4 (joint jerk alone is stationary there: moving weight towards the
// other terms changes the hand path to first order). Tolerances: 0.01 at the vertex; at the
// interior 0.02 across d and 0.1 along it (1.5× the measured figures); RMSD ≤ 0.05 mm.
TEST(IdentifyHumanTest, RecoversWeightsFromTheHandPathOnAnotherGrid) {
  const std::vector<double> vertex = {0.0, 1.0, 0.0}, interior = {0.5, 0.2, 0.3};
  const Outcome v = Identify(vertex, 30, 20, 0.0, Distance::kPath);
  ASSERT_EQ(v.status, "solved");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(v.w[i], vertex[i], 0.01) << kTerms[i];
  EXPECT_LT(v.rmsd_mm, 0.05);

  const Outcome p = Identify(interior, 30, 20, 0.0, Distance::kPath);
  ASSERT_EQ(p.status, "solved");
  ASSERT_EQ(p.ident.weak_direction.size(), 3u);
  // The weak direction is hand jerk against torque change, joint jerk hardly involved.
  EXPECT_LT(p.ident.weak_direction[0] * p.ident.weak_direction[2], 0.0);
  EXPECT_LT(std::abs(p.ident.weak_direction[1]), 0.3);
  double rest = 0.0;
  const double along = AlongWeakDirection(p, interior, &rest);
  EXPECT_LT(rest, 0.02);
  EXPECT_LT(along, 0.1);
  EXPECT_NEAR(p.w[1], interior[1], 0.02);  // joint jerk is well determined
  EXPECT_LT(p.rmsd_mm, 0.05);
}

// 1 mm Gaussian noise on every coordinate of the 31 recorded hand positions (seed fixed),
// identified on N = 20 at equal normalised times. The RMSD cannot fall below the noise: the
// expected RMS distance of 3-D noise of σ = 1 mm per axis is √3 mm = 1.73 mm; measured 1.71 and
// 1.73 mm, i.e. the motion fits the noise-free reach and leaves the noise. The weights move by
// what 1 mm of noise can buy against the hand path's sensitivity to them: measured
// (0.026, 0.969, 0.005) for e_jointjerk and (0.447, 0.179, 0.374) for (0.5, 0.2, 0.3) — again
// mostly along the weak direction at the interior point. Tolerance 0.1 per weight (≈1.5× the
// largest measured error, 0.074), RMSD within 15 % of √3 mm.
// (The path distance is not used here: arc length of noisy samples is inflated by the zigzag
// of the noise and the equal-arc-length matching is biased — measured RMSD 4.3–4.5 mm. Noisy
// recordings want smoothing before a path comparison.)
TEST(IdentifyHumanTest, RecoversWeightsFromANoisyHandPath) {
  for (const std::vector<double>& w :
       {std::vector<double>{0.0, 1.0, 0.0}, std::vector<double>{0.5, 0.2, 0.3}}) {
    const Outcome o = Identify(w, 30, 20, 1.0, Distance::kTime);
    ASSERT_EQ(o.status, "solved");
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.w[i], w[i], 0.1) << kTerms[i];
    EXPECT_NEAR(o.rmsd_mm, std::sqrt(3.0), 0.15 * std::sqrt(3.0));
  }
}

}  // namespace
}  // namespace invoc::formulation
