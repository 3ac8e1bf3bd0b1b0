// Synthetic recovery: forward solves with known weights, identified back from their hand paths
// by the KKT reformulation.
#include "formulation/identify_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dsl/model_loader.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/bilevel_nested.h"

namespace invoc::formulation {
namespace {

ReachingSpec PlanarSpec(int n, const std::vector<double>& w) {
  // B1 (docs/benchmarks.md): planar-2link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s.
  ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& reg = costs::CostRegistry::Builtin();
  const std::vector<std::string> names = {"hand_jerk", "joint_jerk", "torque_change"};
  for (std::size_t i = 0; i < names.size(); ++i)
    s.terms.push_back({names[i], reg.Defaults(names[i]), w[i], {}});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.duration = 1.0;
  s.intervals = n;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return o;
}

Recording Record(ReachingProblem& p, const std::vector<double>& x) {
  const Motion m = p.Extract(x.data());
  Recording r;
  r.t = m.t;
  for (const auto& v : m.points.at("hand")) r.hand.push_back({v[0], v[1], v[2]});
  return r;
}

struct Identified {
  std::vector<double> w;
  double rmsd_mm;
  std::string status;
};

Identified Identify(const ReachingSpec& llp, const Recording& data, Distance d) {
  IdentifySpec spec;
  spec.llp = llp;
  for (auto& t : spec.llp.terms) t.weight = 1.0 / spec.llp.terms.size();
  spec.data = data;
  spec.distance = d;
  IdentifyProblem problem(spec);
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& l) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, l));
      },
      Tight(), Tight());
  Identified out;
  out.status = result.upper.status;
  if (result.upper.x.empty()) return out;
  out.w = problem.Weights(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  out.rmsd_mm = problem.RmsdMm(problem.reaching().Extract(x.data()));
  std::printf("%s: w = (%.5f, %.5f, %.5f), RMSD %.4f mm, %d iterations, %.3f s\n",
              DistanceName(d), out.w[0], out.w[1], out.w[2], out.rmsd_mm,
              result.upper.iterations, result.upper.timing.total_s);
  return out;
}

TEST(IdentifyProblemTest, RecoversKnownWeightsOnTheDataGrid) {
  for (const std::vector<double>& w : {std::vector<double>{0.5, 0.3, 0.2},
                                       std::vector<double>{0.0, 1.0, 0.0}}) {
    ReachingProblem fwd(PlanarSpec(30, w));
    const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
    ASSERT_TRUE(r.solved()) << r.Summary();
    const Identified id = Identify(PlanarSpec(30, w), Record(fwd, r.x), Distance::kTime);
    ASSERT_EQ(id.status, "solved");
    // Same grid, same model, exact data: the weights are reproducible to the solver tolerance
    // (forward 1e-10) amplified by the conditioning of the cost gradients; 1e-3 is generous.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(id.w[i], w[i], 1e-3) << "weight " << i;
    EXPECT_LT(id.rmsd_mm, 1e-3);
  }
}

TEST(IdentifyProblemTest, PathDistanceReproducesTheRecordingOnAnotherGrid) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  ReachingProblem fwd(PlanarSpec(50, w));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const Identified id = Identify(PlanarSpec(40, w), Record(fwd, r.x), Distance::kPath);
  ASSERT_EQ(id.status, "solved");
  // Off the data's grid the joint-jerk weight is well identified (B1-inverse of docs/benchmarks.md:
  // 0.29997 at N = 50 from N = 50 data) while hand jerk and torque change trade off along
  // w₁ + w₃ ≈ 0.7 on this arm and motion.
  EXPECT_NEAR(id.w[1], w[1], 0.03);
  EXPECT_NEAR(id.w[0] + id.w[2], w[0] + w[2], 0.03);
  // The computed motion reproduces the recording to well below a millimetre.
  EXPECT_LT(id.rmsd_mm, 0.1);
}

IdentifySpec SpecFor(const ReachingSpec& llp, const Recording& data, Distance d) {
  IdentifySpec spec;
  spec.llp = llp;
  for (auto& t : spec.llp.terms) t.weight = 1.0 / spec.llp.terms.size();
  spec.data = data;
  spec.distance = d;
  return spec;
}

TEST(IdentifyProblemTest, RmsdDefinitionsOnAnErrorGrowingAlongThePath) {
  // docs/method.md, "RMSD": the computed hand path is the recording's own node path (planar,
  // z = 0) lifted out of the plane by z = 1 mm × σ, σ the node's normalised arc length. The
  // lift changes the arc length by a factor √(1 + (1e-3 / L)²) − 1 < 1e-5 (L ≈ 0.3 m), so a
  // point at σ is σ mm from the recording at σ. Uniformly in arc length the RMSD is then
  // √(mean over σⱼ = (j + ½)/200 of σⱼ²) = √(1/3 − 1/(12·200²)) mm; over the nodes (uniform
  // in time, dense at the slow ends where σ is near 0 or 1) it is √(mean_k σ_k²) mm. Both up to
  // the recording's fit residual and the nodes' interpolation between them (in the plane, so in
  // quadrature with the 0.6 mm: below 0.002 mm at N = 40 between exact paths, measured on
  // examples/identify-reach.yaml), far inside the 1 % tolerance.
  ReachingProblem fwd(PlanarSpec(50, {0.5, 0.3, 0.2}));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved());
  const Recording data = Record(fwd, r.x);
  IdentifyProblem problem(SpecFor(PlanarSpec(20, {0.5, 0.3, 0.2}), data, Distance::kPath));
  Motion m = fwd.Extract(r.x.data());
  auto& hand = m.points.at("hand");
  std::vector<double> s(hand.size(), 0.0);
  for (std::size_t k = 1; k < hand.size(); ++k)
    s[k] = s[k - 1] + std::hypot(hand[k][0] - hand[k - 1][0], hand[k][1] - hand[k - 1][1]);
  double nodes = 0.0;
  for (std::size_t k = 0; k < hand.size(); ++k) {
    ASSERT_NEAR(hand[k][2], 0.0, 1e-12);
    hand[k][2] = 1e-3 * s[k] / s.back();
    nodes += std::pow(s[k] / s.back(), 2);
  }
  const double expected_nodes = std::sqrt(nodes / hand.size());
  const double expected_arclength = std::sqrt(1.0 / 3 - 1.0 / (12.0 * 200 * 200));
  EXPECT_NEAR(problem.RmsdMm(m), expected_nodes, 0.01 * expected_nodes);
  EXPECT_NEAR(problem.RmsdArcLengthMm(m), expected_arclength, 0.01 * expected_arclength);
  // The two differ here by more than the tolerances: the definitions are not interchangeable.
  EXPECT_GT(std::abs(expected_nodes - expected_arclength), 0.03 * expected_arclength);
  std::printf("RMSD over the nodes %.4f mm, uniform in arc length %.4f mm\n", problem.RmsdMm(m),
              problem.RmsdArcLengthMm(m));
}

class UpperLevelTest : public ::testing::TestWithParam<Distance> {};

TEST_P(UpperLevelTest, DistanceMatchesRmsdAndFiniteDifferences) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  ReachingProblem fwd(PlanarSpec(30, w));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved());
  IdentifyProblem problem(SpecFor(PlanarSpec(20, w), Record(fwd, r.x), GetParam()));
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  std::vector<double> x(llp.num_variables());
  llp.InitialGuess(x.data());
  std::vector<double> grad;
  const double d = problem.Distance(x, &grad);
  // The symbolic blocks and the plain numeric RMSD agree: RMSD² = mean squared distance (mm²).
  const double rmsd = problem.RmsdMm(problem.reaching().Extract(x.data()));
  EXPECT_NEAR(d, rmsd * rmsd, 1e-9 * d);
  // Central differences with step 1e-7 rad: the degree-12 Chebyshev fit has large third
  // derivatives near σ = 1 (T₁₂''' ~ 12⁶), so truncation h²f'''/6 needs the small step;
  // round-off ~1e-16·D/1e-7 stays below 1e-6 for D ~ 100 mm²; relative 1e-5 is safe.
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += 1e-7;
    xm[i] -= 1e-7;
    const double fd = (problem.Distance(xp, nullptr) - problem.Distance(xm, nullptr)) / 2e-7;
    EXPECT_NEAR(grad[i], fd, 1e-5 * (1.0 + std::abs(fd))) << llp.VariableName(i);
  }
}

TEST_P(UpperLevelTest, HypergradientMatchesFiniteDifferencesOfTheOuterObjective) {
  ReachingProblem fwd(PlanarSpec(30, {0.5, 0.3, 0.2}));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved());
  IdentifyProblem problem(SpecFor(PlanarSpec(20, {0.4, 0.4, 0.2}), Record(fwd, r.x), GetParam()));
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  const std::vector<double> w = {0.4, 0.4, 0.2};
  auto outer = [&](const std::vector<double>& wv, std::vector<double>* x, std::vector<double>* l) {
    llp.SetWeights(wv);
    const auto s = solvers::IpoptSolver(Tight()).Solve(llp);
    EXPECT_TRUE(s.solved());
    if (x) *x = s.x;
    if (l) *l = s.lambda;
    return problem.Distance(s.x, nullptr);
  };
  std::vector<double> x, lambda, dD_dx, dD_dw;
  outer(w, &x, &lambda);
  problem.Distance(x, &dD_dx);
  std::string error;
  ASSERT_TRUE(solvers::Hypergradient(llp, x, lambda, dD_dx, &dD_dw, &error)) << error;
  for (int i = 0; i < 3; ++i) {
    // Central differences in wᵢ (off the simplex is fine: the llp is defined for any w > 0).
    // Step 1e-4 with inner solves to 1e-10: truncation ~1e-8·D''', noise ~1e-10/1e-4.
    std::vector<double> wp = w, wm = w;
    wp[i] += 1e-4;
    wm[i] -= 1e-4;
    const double fd = (outer(wp, nullptr, nullptr) - outer(wm, nullptr, nullptr)) / 2e-4;
    EXPECT_NEAR(dD_dw[i], fd, 1e-4 * (1.0 + std::abs(fd))) << "weight " << i;
  }
}

TEST_P(UpperLevelTest, NestedMethodsAgreeWithKkt) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  ReachingProblem fwd(PlanarSpec(30, w));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved());
  const Recording data = Record(fwd, r.x);
  for (bool gradient : {false, true}) {
    IdentifyProblem problem(SpecFor(PlanarSpec(30, w), data, GetParam()));
    solvers::NestedOptions opts;
    opts.use_gradient = gradient;
    opts.inner = Tight();
    opts.max_evaluations = gradient ? 100 : 400;
    const auto res = solvers::SolveNested(
        problem.reaching().transcription().nlp(),
        [&](const std::vector<double>& x, std::vector<double>* g) { return problem.Distance(x, g); },
        {1.0 / 3, 1.0 / 3, 1.0 / 3}, opts);
    std::printf("%s %s: w = (%.5f, %.5f, %.5f), D = %.3g mm², %d evaluations, %.2f s\n",
                gradient ? "nested-gradient" : "nested", DistanceName(GetParam()), res.weights[0],
                res.weights[1], res.weights[2], res.objective, res.evaluations, res.total_s);
    EXPECT_EQ(res.inner_failures, 0);
    // On the data's own grid the optimum is w itself with D = 0. SLSQP with the exact
    // hypergradient and the derivative-free default (AUGLAG around BOBYQA) both get there to 1e-3
    // (measured: to 1e-5 in 12–13 and 50–51 evaluations).
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(res.weights[i], w[i], 1e-3) << "weight " << i;
  }
}

// Every NLopt algorithm the nested methods accept (solvers::NloptAlgorithmNames) on B1 at the
// data's own grid, where the optimum is w itself with D = 0: all but COBYLA reach w to 1e-3.
// COBYLA crawls along the flat valley in which hand jerk and torque change trade off
// (B1 of docs/benchmarks.md) — why it is no longer the default: within 400 evaluations it gets the motion
// to D < 1e-3 mm² (RMSD 0.03 mm), the well-identified joint-jerk weight to 0.02 and hand jerk +
// torque change to 0.02, not each of them. Every result is a convex combination (the search runs
// over n − 1 free weights).
TEST(NestedAlgorithms, EveryAcceptedAlgorithmRecoversTheWeights) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  ReachingProblem fwd(PlanarSpec(30, w));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved());
  const Recording data = Record(fwd, r.x);
  for (const std::string& name : solvers::NloptAlgorithmNames()) {
    const bool gradient = name.rfind("LD_", 0) == 0;
    IdentifyProblem problem(SpecFor(PlanarSpec(30, w), data, Distance::kTime));
    solvers::NestedOptions opts;
    opts.use_gradient = gradient;
    opts.algorithm = name;
    opts.inner = Tight();
    opts.max_evaluations = gradient ? 200 : 400;
    const auto res = solvers::SolveNested(
        problem.reaching().transcription().nlp(),
        [&](const std::vector<double>& x, std::vector<double>* g) { return problem.Distance(x, g); },
        {1.0 / 3, 1.0 / 3, 1.0 / 3}, opts);
    std::printf("%s: %s, w = (%.5f, %.5f, %.5f), D = %.3g mm², %d evaluations, %.2f s\n",
                name.c_str(), res.status.c_str(), res.weights[0], res.weights[1], res.weights[2],
                res.objective, res.evaluations, res.total_s);
    ASSERT_EQ(res.weights.size(), 3u) << name;
    double sum = 0.0;
    for (double v : res.weights) {
      EXPECT_GE(v, 0.0) << name;
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << name;
    EXPECT_EQ(res.inner_failures, 0) << name;
    if (name != "LN_COBYLA") {
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(res.weights[i], w[i], 1e-3) << name << " weight " << i;
    } else {
      EXPECT_LT(res.objective, 1e-3) << name;
      EXPECT_NEAR(res.weights[1], w[1], 2e-2) << name;
      EXPECT_NEAR(res.weights[0] + res.weights[2], w[0] + w[2], 2e-2) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Distances, UpperLevelTest,
                         ::testing::Values(Distance::kTime, Distance::kPath),
                         [](const auto& info) { return std::string(DistanceName(info.param)); });

}  // namespace
}  // namespace invoc::formulation
