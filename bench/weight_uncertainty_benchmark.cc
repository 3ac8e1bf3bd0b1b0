// The cost of the weights' linearised confidence region (pipeline/weight_uncertainty.h) against
// the identification it follows (issue 16: target < 10 %): B1 (examples/planar-reach.yaml, the
// planar arm) and B2-forward (examples/reach-mixed.yaml, the human arm), each solved forward with
// its own weights, recorded at its nodes with seeded 1 mm noise on the hand, smoothed (degree
// 10, rest ends) and identified by nested-gradient (time distance) from equal weights.
//
//   ./build/bench/weight_uncertainty_benchmark [N ...]      (default: 25 50)
//
// Columns: identification (set-up of the identify problem excluded, s), the region (one
// lower-level re-solve warm-started at the solution, one KKT factorisation with k solves, the
// residual Jacobian and the noise propagation over 3 × samples raw coordinates), its share.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "formulation/recording_smoothing.h"
#include "pipeline/weight_uncertainty.h"
#include "solvers/bilevel_nested.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace invoc;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void Row(const std::string& name, const std::string& file, int intervals) {
  const dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
  formulation::ReachingSpec rs = dsl::MakeReachingSpec(spec, dsl::LoadProblemModel(spec));
  rs.intervals = intervals;
  solvers::IpoptSolverOptions tight = dsl::MakeSolverOptions(spec);
  tight.ipopt["tol"] = "1e-10";
  formulation::ReachingProblem truth(rs);
  const auto fwd = solvers::IpoptSolver(tight).Solve(truth.transcription().nlp());
  const formulation::Motion m = truth.Extract(fwd.x.data());
  models::Recording raw;
  raw.t = m.t;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (const auto& v : m.points.at("hand"))
    raw.hand.push_back({v[0] + noise(rng), v[1] + noise(rng), v[2] + noise(rng)});
  formulation::IdentifySpec ispec;
  ispec.llp = rs;
  for (auto& t : ispec.llp.terms) t.weight = 1.0 / ispec.llp.terms.size();
  ispec.data = formulation::SmoothRecording(raw, {10, true});
  ispec.distance = formulation::Distance::kTime;
  formulation::IdentifyProblem problem(ispec);
  const std::vector<double> equal(rs.terms.size(), 1.0 / rs.terms.size());
  solvers::NestedOptions nested;
  nested.use_gradient = true;
  nested.inner = tight;
  auto t0 = Clock::now();
  const auto id = solvers::SolveNested(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, std::vector<double>* g) { return problem.Distance(x, g); },
      equal, nested);
  const double identify_s = Since(t0);
  pipeline::WeightUncertaintyOptions options;
  options.hand_noise_mm = 1.0;
  options.smoothing_degree = 10;
  options.solver = tight;
  t0 = Clock::now();
  const auto u = pipeline::AnalyzeWeightUncertainty(problem, raw, id.weights, id.inner.x, options);
  const double region_s = Since(t0);
  std::printf("%-6s N = %3d: identification %7.3f s (%d evaluations, %s), region %6.3f s "
              "(%.1f %%), %d residuals, %d noise coordinates, %s\n",
              name.c_str(), intervals, identify_s, id.evaluations, id.status.c_str(), region_s,
              100 * region_s / identify_s, u.residuals, u.noise_samples,
              u.ok ? u.directions.back().text.c_str() : u.error.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ns;
  for (int i = 1; i < argc; ++i) ns.push_back(std::atoi(argv[i]));
  if (ns.empty()) ns = {25, 50};
  const std::string root = INVOC_SOURCE_DIR;
  for (int n : ns) {
    Row("planar", root + "/examples/planar-reach.yaml", n);
    Row("human", root + "/examples/reach-mixed.yaml", n);
  }
  return 0;
}
