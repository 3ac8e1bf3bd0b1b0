// The MAP estimate (identify.prior, issue 16) on B1's planar arm: a two-term reach (hand jerk,
// torque change) from hidden weights (0.7, 0.3), on the identification's own grid (N = 20, time
// distance, no smoothing: the compared reference is the recording itself, G = I), with seeded
// 1 mm white noise on the hand. Checked:
// - a negligible prior (sd 1e6) gives the maximum likelihood weights (to 1e-6);
// - a very strong Gaussian prior (sd 1e-4) gives its mean (to 1e-3);
// - a moderate Gaussian and a Dirichlet prior (each moving w₁ by ~0.03): the KKT NLP's MAP weights against an independent
//   minimisation of the same objective D(x*(w)) + (2σ²/n)(−log p(w)) along the one-dimensional
//   simplex, each point a lower-level solve (golden section), and the Laplace posterior's
//   variance against that objective's curvature there;
// - identify.prior without identify.noise, or with a nested method: located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "pipeline/identify_input.h"
#include "pipeline/weight_uncertainty.h"
#include "solvers/bilevel_kkt.h"
#include "tests/formulation/planar_b1.h"

namespace invoc::pipeline {
namespace {

constexpr int kN = 20;
constexpr double kSigmaMm = 1.0;
const std::vector<std::string> kTerms = {"hand_jerk", "torque_change"};

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-11";
  o.max_iter = 1000;
  return o;
}

// The hidden weights' motion on the grid, the hand with seeded 1 mm noise per coordinate.
const models::Recording& Data() {
  static const models::Recording r = [] {
    formulation::ReachingProblem fwd(invoc::testing::PlanarB1Spec(kTerms, {0.7, 0.3}, kN));
    const auto res = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
    EXPECT_TRUE(res.solved()) << res.Summary();
    const formulation::Motion m = fwd.Extract(res.x.data());
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1e-3 * kSigmaMm);
    models::Recording out;
    out.t = m.t;
    for (const auto& v : m.points.at("hand"))
      out.hand.push_back({v[0] + noise(rng), v[1] + noise(rng), v[2] + noise(rng)});
    return out;
  }();
  return r;
}

formulation::IdentifySpec Spec(const formulation::WeightPrior& prior) {
  formulation::IdentifySpec spec;
  spec.llp = invoc::testing::PlanarB1Spec(kTerms, {0.5, 0.5}, kN);
  spec.data = Data();
  spec.distance = formulation::Distance::kTime;
  spec.prior = prior;
  return spec;
}

struct Kkt {
  std::vector<double> w, x;
};

Kkt IdentifyKkt(formulation::IdentifyProblem& problem) {
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& lambda) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, lambda));
      },
      Tight(), Tight());
  EXPECT_EQ(result.upper.status, "solved");
  if (result.upper.x.empty()) return {};
  return {problem.Weights(result.upper.x), problem.LlpSolution(result.upper.x)};
}

formulation::WeightPrior Gaussian(double w1, double sd) {
  formulation::WeightPrior p;
  p.kind = "gaussian";
  p.mean = {w1, 1.0 - w1};
  p.sd = sd;
  p.noise_mm = kSigmaMm;
  return p;
}

// F(w₁) = D(x*(w)) + PriorTerm(w) at w = (w₁, 1 − w₁): one lower-level solve, warm-started.
double Objective(formulation::IdentifyProblem& problem, double w1, std::vector<double>* warm) {
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  const std::vector<double> w = {w1, 1.0 - w1};
  llp.SetWeights(w);
  solvers::WarmStart start;
  start.x = *warm;
  const auto res = solvers::IpoptSolver(Tight()).Solve(llp, start);
  EXPECT_TRUE(res.solved()) << res.Summary();
  *warm = res.x;
  return problem.Distance(res.x, nullptr) + problem.PriorTerm(w, nullptr);
}

// Golden-section minimum of F on [a, b] to 1e-7 in w₁.
double GoldenMinimum(formulation::IdentifyProblem& problem, double a, double b,
                     std::vector<double> warm) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = Objective(problem, c, &warm), fd = Objective(problem, d, &warm);
  while (b - a > 1e-7) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = Objective(problem, c, &warm);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = Objective(problem, d, &warm);
    }
  }
  return 0.5 * (a + b);
}

TEST(MapPrior, NegligiblePriorGivesTheMaximumLikelihoodWeights) {
  formulation::IdentifyProblem ml(Spec({}));
  formulation::IdentifyProblem map(Spec(Gaussian(0.2, 1e6)));
  const Kkt a = IdentifyKkt(ml), b = IdentifyKkt(map);
  ASSERT_EQ(a.w.size(), 2u);
  ASSERT_EQ(b.w.size(), 2u);
  std::printf("ML w = (%.8f, %.8f), sd 1e6 prior: (%.8f, %.8f)\n", a.w[0], a.w[1], b.w[0], b.w[1]);
  // The noise moves the estimate off the hidden weights, so the comparison is not trivial.
  EXPECT_GT(std::abs(a.w[0] - 0.7), 1e-4);
  // The prior's gradient is (σ²/(n s²))·2|w − μ| ≤ 1e-13 mm² per unit weight.
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(b.w[i], a.w[i], 1e-6);
}

TEST(MapPrior, StrongGaussianPriorGivesItsMean) {
  formulation::IdentifyProblem map(Spec(Gaussian(0.3, 1e-4)));
  const Kkt b = IdentifyKkt(map);
  ASSERT_EQ(b.w.size(), 2u);
  std::printf("sd 1e-4 around (0.3, 0.7): (%.8f, %.8f)\n", b.w[0], b.w[1]);
  EXPECT_NEAR(b.w[0], 0.3, 1e-3);
  EXPECT_NEAR(b.w[1], 0.7, 1e-3);
}

// The KKT MAP weights against the golden-section minimum of the same objective, and the Laplace
// posterior's variance of w₁ against the objective's curvature: −log posterior = n F / (2σ²), so
// Var(w₁) ≈ 2σ² / (n F''(w₁)) (the region's J_TᵀJ_T is F''s Gauss–Newton part: with residuals
// of the noise's size, near the ML weights, the residual's curvature is the difference, 1.4 % for
// the Gaussian and 8 % for the Dirichlet case here; a prior that pulls the estimate far from the
// ML weights, into large residuals, breaks the comparison: 87 % for Dirichlet(1, 400)).
void CheckAgainstLineSearch(const formulation::WeightPrior& prior, const char* what) {
  formulation::IdentifyProblem ml(Spec({}));
  const Kkt a = IdentifyKkt(ml);
  formulation::IdentifyProblem map(Spec(prior));
  const Kkt b = IdentifyKkt(map);
  ASSERT_EQ(a.w.size(), 2u);
  ASSERT_EQ(b.w.size(), 2u);
  const double line = GoldenMinimum(map, 0.05, 0.95, b.x);
  std::printf("%s: ML w1 %.6f, KKT MAP w1 %.6f, line search %.6f\n", what, a.w[0], b.w[0], line);
  // The prior moves the estimate by far more than the tolerance.
  EXPECT_GT(std::abs(b.w[0] - a.w[0]), 5e-3);
  EXPECT_NEAR(b.w[0], line, 1e-4);

  std::vector<double> warm = b.x;
  const double h = 2e-3;
  const double fp = Objective(map, b.w[0] + h, &warm), f0 = Objective(map, b.w[0], &warm),
               fm = Objective(map, b.w[0] - h, &warm);
  const double n = kN + 1;  // nodes × one matched point
  const double var_curvature = 2 * kSigmaMm * kSigmaMm / (n * (fp - 2 * f0 + fm) / (h * h));

  WeightUncertaintyOptions options;
  options.hand_noise_mm = kSigmaMm;
  options.solver = Tight();
  options.prior_hessian = formulation::NegLogPriorHessian(prior, b.w);
  const WeightUncertainty post = AnalyzeWeightUncertainty(map, Data(), b.w, b.x, options);
  ASSERT_TRUE(post.ok) << post.error;
  EXPECT_EQ(post.covariance_of, "posterior (Laplace)");
  options.prior_hessian.clear();
  const WeightUncertainty lik = AnalyzeWeightUncertainty(map, Data(), b.w, b.x, options);
  ASSERT_TRUE(lik.ok) << lik.error;
  std::printf("%s: Var(w1) posterior %.4e, from the curvature %.4e, likelihood's %.4e\n", what,
              post.covariance[0][0], var_curvature, lik.covariance[0][0]);
  EXPECT_NEAR(post.covariance[0][0] / var_curvature, 1.0, 0.15);
  // Along the one tangent direction u = (1, −1)/√2 the precisions add: 1/Var_post(w₁) =
  // 1/Var_lik(w₁) + (H₁ + H₂)/4 · 2 (Var(w₁) = Var(t)/2, t the coordinate along u).
  const std::vector<double> H = formulation::NegLogPriorHessian(prior, b.w);
  EXPECT_NEAR(1.0 / post.covariance[0][0],
              1.0 / lik.covariance[0][0] + (H[0] + H[1]), 1e-6 / post.covariance[0][0]);
}

TEST(MapPrior, GaussianMatchesTheLineSearchAndTheCurvature) {
  CheckAgainstLineSearch(Gaussian(0.4, 0.05), "gaussian mean (0.4, 0.6) sd 0.05");
}

TEST(MapPrior, DirichletMatchesTheLineSearchAndTheCurvature) {
  formulation::WeightPrior p;
  p.kind = "dirichlet";
  p.alpha = {2.0, 6.0};
  p.noise_mm = kSigmaMm;
  CheckAgainstLineSearch(p, "dirichlet alpha (2, 6)");
}

TEST(MapPrior, Labels) {
  EXPECT_EQ(formulation::PriorLabel({}), "maximum likelihood");
  EXPECT_EQ(formulation::PriorLabel(Gaussian(0.25, 0.1)),
            "MAP (gaussian prior mean [0.25, 0.75], sd 0.1)");
  formulation::WeightPrior d;
  d.kind = "dirichlet";
  d.alpha = {2, 3.5};
  EXPECT_EQ(formulation::PriorLabel(d), "MAP (dirichlet prior alpha [2, 3.5])");
}

// A problem file: identify-planar.yaml's terms, with `identify_extra` in its identify block.
std::string File(const std::string& identify_extra, const std::string& method = "kkt") {
  return std::string("model: planar-2link\n") +
         "discretization: { intervals: 20 }\n"
         "source:\n"
         "  tracking: { file: " + INVOC_SOURCE_DIR + "/data/planar-reach.csv }\n"
         "costs:\n"
         "  hand_jerk: {}\n"
         "  torque_change: {}\n"
         "identify:\n"
         "  method: " + method + "\n" + identify_extra;
}

std::string ErrorOf(const std::string& text, bool load_input = false) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("map_prior_test_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  std::string what;
  try {
    if (load_input) LoadIdentifyInput(file.string());
    else dsl::LoadProblemFile(file.string());
  } catch (const std::exception& e) {
    what = e.what();
  }
  std::filesystem::remove(file);
  return what;
}

TEST(MapPrior, FileErrorsAreLocated) {
  // Line 10, column 10: the prior's map.
  std::string e = ErrorOf(File("  prior: { gaussian: { mean: [0.5, 0.5], sd: 0.1 } }\n"));
  EXPECT_NE(e.find(":10:10: identify.prior: needs identify.noise"), std::string::npos) << e;
  const std::string noise = "  noise: { hand_mm: 1 }\n";
  e = ErrorOf(File(noise + "  prior: { gaussian: { mean: [0.5, 0.6], sd: 0.1 } }\n"));
  EXPECT_NE(e.find(":11:"), std::string::npos) << e;
  EXPECT_NE(e.find("must sum to 1"), std::string::npos) << e;
  e = ErrorOf(File(noise + "  prior: { dirichlet: { alpha: [2] } }\n"));
  EXPECT_NE(e.find("expected a list of 2 numbers"), std::string::npos) << e;
  e = ErrorOf(File(noise + "  prior: { dirichlet: { alpha: [2, 0.5] } }\n"));
  EXPECT_NE(e.find("must be >= 1"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf(File(noise + "  prior: { dirichlet: { alpha: [2, 3] } }\n")), "");
  // The nested methods refuse it at the key.
  e = ErrorOf(File(noise + "  prior: { dirichlet: { alpha: [2, 3] } }\n", "nested"), true);
  EXPECT_NE(e.find(":11:10: identify.prior: needs method kkt"), std::string::npos) << e;
}

}  // namespace
}  // namespace invoc::pipeline
