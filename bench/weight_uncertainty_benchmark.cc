// The cost of the weights' linearised confidence region (pipeline/weight_uncertainty.h) against
// the identification it follows (issue 16: target < 10 %): B1 (examples/planar-reach.yaml, the
// planar arm) and B2-forward (examples/reach-mixed.yaml, the human arm), each solved forward with
// its own weights, recorded at its nodes with seeded 1 mm noise on the hand, smoothed (degree
// 10, rest ends) and identified by nested-gradient (time distance) from equal weights.
//
//   ./build/bench/weight_uncertainty_benchmark [N ...]      (default: 25 50)
//   ./build/bench/weight_uncertainty_benchmark --bootstrap R J   (default: 100 2, after the rows)
//
// The bootstrap row: examples/identify-planar.yaml (B1-inverse, three terms, kkt, time
// distance, N = 50) with identify.noise 1 mm, identified once (pipeline::Identify, its region
// included), then R replicas re-identified on J forked workers (pipeline::BootstrapWeights, no
// journal): wall time, per replica, the identification's share, and the cloud's sd against the
// linearised one per direction.
//
// Columns: identification (set-up of the identify problem excluded, s), the region (one
// lower-level re-solve warm-started at the solution, one KKT factorisation with k solves, the
// residual Jacobian and the noise propagation over 3 × samples raw coordinates), its share.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "pipeline/identify.h"
#include "pipeline/weight_bootstrap.h"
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

// R replicas on J workers of B1-inverse at 1 mm (see the file comment).
void BootstrapRow(int replicas, int jobs) {
  namespace fs = std::filesystem;
  const std::string root = INVOC_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / "invoc_bootstrap_benchmark";
  fs::create_directories(dir);
  const fs::path file = dir / "identify-planar-noise.yaml";
  {
    std::ifstream in(root + "/examples/identify-planar.yaml");
    std::ofstream out(file);
    std::string line;
    while (std::getline(in, line)) {
      const std::size_t at = line.find("../data/planar-reach.csv");
      if (at != std::string::npos) line.replace(at, 24, root + "/data/planar-reach.csv");
      out << line << "\n";
      if (line.rfind("  smoothing:", 0) == 0) out << "  noise: { hand_mm: 1.0 }\n";
    }
  }
  const pipeline::IdentifyInput input = pipeline::LoadIdentifyInput(file.string());
  pipeline::IdentifyOptions options;
  options.file = file.string();
  const auto t0 = Clock::now();
  const pipeline::IdentifyResult r = pipeline::Identify(input, options);
  const double identify_s = Since(t0);
  if (!r.weight_uncertainty.ok) {
    std::printf("bootstrap: no region (%s)\n", r.weight_uncertainty.error.c_str());
    return;
  }
  pipeline::BootstrapOptions b;
  b.replicas = replicas;
  b.jobs = jobs;
  const pipeline::WeightBootstrap cloud = pipeline::BootstrapWeights(input, r, b);
  std::printf("bootstrap B1-inverse N = %d (1 mm): identification %.3f s (region %.3f s); %d "
              "replicas on %d workers %.2f s wall (%.3f s per replica, %.1f x the "
              "identification), %d converged; sd bootstrap / linearised:",
              input.problem.llp.intervals, identify_s, r.weight_uncertainty.seconds, replicas,
              cloud.jobs, cloud.total_s, cloud.total_s / replicas,
              cloud.total_s / identify_s, cloud.converged);
  for (std::size_t d = 0; d < cloud.sd_ratio.size(); ++d)
    std::printf(" %.4f / %.4f = %.2f", cloud.direction_sd[d],
                r.weight_uncertainty.directions[d].sd, cloud.sd_ratio[d]);
  std::printf("\n");
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ns;
  int replicas = 100, jobs = 2;
  bool rows = true;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--bootstrap" && i + 2 < argc) {
      replicas = std::atoi(argv[i + 1]);
      jobs = std::atoi(argv[i + 2]);
      i += 2;
      rows = !ns.empty();
    } else {
      ns.push_back(std::atoi(argv[i]));
      rows = true;
    }
  }
  if (ns.empty()) ns = {25, 50};
  const std::string root = INVOC_SOURCE_DIR;
  if (rows)
    for (int n : ns) {
      Row("planar", root + "/examples/planar-reach.yaml", n);
      Row("human", root + "/examples/reach-mixed.yaml", n);
    }
  BootstrapRow(replicas, jobs);
  return 0;
}
