// Which solver setting (pipeline/sparsity.h): the growth fit, and the solver settings measured in
// real Ipopt solves of B1-inverse at N = 20 (tests/data/sweep/planar-sweep.yaml, ~0.05 s a solve).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "pipeline/sparsity.h"
#include "solvers/solve_status.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

const std::string kFile = testing::SourcePath("tests/data/sweep/planar-sweep.yaml");

TEST(GrowthFit, RecoversAKnownExponent) {
  // y = 3·N^1.5 exactly: the least-squares line through (log N, log y) is that line.
  const std::vector<double> n = {25, 50, 100, 200};
  std::vector<double> y;
  for (double v : n) y.push_back(3.0 * std::pow(v, 1.5));
  const GrowthFit exact = FitGrowth(n, y);
  EXPECT_NEAR(exact.exponent, 1.5, 1e-12);
  EXPECT_NEAR(exact.coefficient, 3.0, 1e-10);
  EXPECT_NEAR(exact.r2, 1.0, 1e-12);
  // ±2 % alternating noise on log y (±0.0198): the slope moves by at most
  // Σ|uᵢ − ū|·0.0198 / Σ(uᵢ − ū)² = 0.0198·(2.079/1.201) ≈ 0.034 for these N.
  std::vector<double> noisy = y;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i] *= i % 2 ? 1.02 : 0.98;
  const GrowthFit g = FitGrowth(n, noisy);
  EXPECT_NEAR(g.exponent, 1.5, 0.035);
  EXPECT_LT(g.r2, 1.0);
  EXPECT_GT(g.r2, 0.99);
  EXPECT_THROW(FitGrowth({50, 50}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(FitGrowth({25, 50}, {1, 0}), std::invalid_argument);
}

/// The identified weights of `input` with `extra` over its solver.ipopt (an independent
/// identification, as `invoc identify` runs it).
std::vector<double> IdentifiedWeights(IdentifyInput input,
                                      const std::map<std::string, std::string>& extra) {
  for (const auto& [k, v] : extra) input.spec.solver.ipopt[k] = v;
  Observer silent;
  const IdentifyResult r = Identify(input, IdentifyOptions{}, silent);
  EXPECT_TRUE(r.converged) << r.report.status;
  return r.weights;
}

TEST(SparsitySolverSettings, MeasuredSplitAndTheRecommendationReproducesTheSolution) {
  const SparsityInput input = LoadSparsityInput(kFile);
  ASSERT_TRUE(input.identify_file);
  SparsityOptions options;
  options.orderings = false;
  options.repeats = 1;
  options.settings = {{}, {{"mumps_pivot_order", "0"}}, {{"mumps_pivot_order", "4"}}};
  const SparsityResult r = Sparsity(input, options);
  ASSERT_EQ(r.cases.size(), 1u);
  const SparsityCaseResult& c = r.cases[0];
  ASSERT_EQ(c.settings.size(), 3u);
  for (const SolverSettingResult& s : c.settings) {
    EXPECT_TRUE(solvers::Converged(s.status)) << s.label;
    // kkt: the lower level at the initial weights, the KKT NLP (no limits: one step), and the
    // verifying re-solve of the lower level at the identified weights.
    EXPECT_EQ(s.solves, 3) << s.label;
    const solvers::IpoptSolveStatistics& t = s.ipopt_stats;
    // One MUMPS analysis per Ipopt solve (the structure never changes), at least one numeric
    // factorisation per iteration, and the phases inside the whole algorithm's time.
    EXPECT_EQ(t.symbolic_count, 3) << s.label;
    EXPECT_GE(t.numeric_count, t.iterations) << s.label;
    EXPECT_GT(t.factor_doubles, 0) << s.label;
    EXPECT_GT(t.numeric_wall_s, 0.0) << s.label;
    EXPECT_LE(t.symbolic_wall_s + t.numeric_wall_s + t.backsolve_wall_s, t.overall_wall_s + 1e-6);
    EXPECT_EQ(s.weights.size(), 3u);
  }
  // The orderings asked for are the ones MUMPS used (AMD and PORD are always built in), and
  // the file's setting is invoc's default, SCOTCH (3).
  EXPECT_EQ(c.settings[0].ipopt_stats.pivot_order_used, 3);
  EXPECT_EQ(c.settings[1].ipopt_stats.pivot_order_used, 0);
  EXPECT_EQ(c.settings[2].ipopt_stats.pivot_order_used, 4);
  ASSERT_GE(c.recommended, 0);
  EXPECT_TRUE(c.settings[c.recommended].eligible);
  // The recommended block, in an independent identification, gives the file setting's weights.
  const std::vector<double> file_w = IdentifiedWeights(input.input, {});
  const std::vector<double> rec_w = IdentifiedWeights(input.input, r.recommended);
  ASSERT_EQ(file_w.size(), rec_w.size());
  for (std::size_t i = 0; i < file_w.size(); ++i) EXPECT_NEAR(rec_w[i], file_w[i], 1e-6);
  // And so does every other ordering measured (not only the recommended one, which may be the
  // file's own): the ordering changes round-off, not the solution.
  const std::vector<double> amd_w = IdentifiedWeights(input.input, c.settings[1].ipopt);
  for (std::size_t i = 0; i < file_w.size(); ++i) EXPECT_NEAR(amd_w[i], file_w[i], 1e-6);
}

}  // namespace
}  // namespace invoc::pipeline
