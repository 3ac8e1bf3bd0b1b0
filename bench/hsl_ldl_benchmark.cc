// The MA27-compatible LDLᵀ plug-in (solvers/hsl_ldl, docs/linear_solvers.md) against MUMPS on
// B1-inverse (docs/benchmarks.md): planar arm, recording at N = 50 (w = 0.5, 0.3, 0.2), the
// identification from equal weights at N = 25, 50, 100 with the KKT single-level method, tol 1e-8;
// and B2-inverse (human arm, recording at N = 40, w = 0.25, 0.45, 0.30) at N = 40. Both solves
// (lower level and KKT NLP) use the solver named: MUMPS with invoc's defaults (SCOTCH ordering),
// MUMPS with AMD (mumps_pivot_order 0, the plug-in's ordering), the plug-in.
//
// Prints per solver: iterations (lower level, KKT NLP), status, the median over 5 runs of Ipopt's
// own timing split summed over both solves (solvers/ipopt_statistics.h, wall ms): overall,
// InitializeIterates, symbolic analyses, numeric factorisations, back-solves, invoc's function
// evaluations; the weights, and the largest weight difference to MUMPS's.
//
// Run with the plug-in on Ipopt's loader path:
//   LD_LIBRARY_PATH=build/solvers/hsl_ldl build/bench/hsl_ldl_benchmark
// With `--log`: B2-inverse N = 40 once per solver with Ipopt's log (print_level 5), to compare
// the iterations' regularisation (lg(rg)) and step sizes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_specs.h"
#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"
#include "solvers/ipopt_statistics.h"

namespace {

using namespace invoc;

int g_print_level = 0;

/// "mumps", "mumps-amd" or "ma27".
solvers::IpoptSolverOptions Options(const std::string& linear_solver) {
  solvers::IpoptSolverOptions o;
  o.print_level = g_print_level;
  o.ipopt["tol"] = "1e-8";
  o.ipopt["linear_solver"] = linear_solver == "ma27" ? "ma27" : "mumps";
  if (linear_solver == "mumps-amd") o.ipopt["mumps_pivot_order"] = "0";
  o.max_iter = 500;
  return o;
}

models::Recording Data(bool b2) {
  formulation::ReachingProblem fwd(b2 ? bench::B2Spec(40, {0.25, 0.45, 0.30})
                                      : bench::B1Spec(50, {0.5, 0.3, 0.2}));
  const auto r = solvers::IpoptSolver(Options("mumps")).Solve(fwd.transcription().nlp());
  const formulation::Motion m = fwd.Extract(r.x.data());
  models::Recording rec;
  rec.t = m.t;
  for (const auto& v : m.points.at("hand")) rec.hand.push_back({v[0], v[1], v[2]});
  return rec;
}

struct Run {
  int lower_iterations = 0, iterations = 0;
  std::string status;
  std::vector<double> w;
  solvers::IpoptSolveStatistics t;
};

Run Identify(const models::Recording& data, bool b2, int n, const std::string& linear_solver) {
  formulation::IdentifySpec spec;
  spec.llp = b2 ? bench::B2Spec(n, {1.0 / 3, 1.0 / 3, 1.0 / 3})
                : bench::B1Spec(n, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  spec.data = data;
  spec.distance = formulation::Distance::kTime;
  formulation::IdentifyProblem problem(spec);
  solvers::IpoptStatisticsRecorder recorder;
  const auto o = Options(linear_solver);
  const auto r = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& l) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, l));
      },
      o, o);
  Run run;
  run.lower_iterations = r.lower.iterations;
  run.iterations = r.upper.iterations;
  run.status = r.upper.status;
  if (!r.upper.x.empty()) run.w = problem.Weights(r.upper.x);
  run.t = recorder.Total();
  return run;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const bool log = argc > 1 && std::string(argv[1]) == "--log";
  const std::vector<std::string> available = solvers::IpoptLinearSolvers();
  const bool plugin = std::find(available.begin(), available.end(), "ma27") != available.end();
  if (!plugin)
    std::printf("ma27 not available: Ipopt's loader did not find libhsl.so (run with "
                "LD_LIBRARY_PATH=<build>/solvers/hsl_ldl); MUMPS only.\n");
  const models::Recording data[2] = {Data(false), Data(true)};
  if (log) {
    g_print_level = 5;
    for (const char* s : {"mumps", "ma27"}) {
      std::printf("=== B2-inverse N = 40, %s ===\n", s);
      std::fflush(stdout);
      Identify(data[1], true, 40, s);
      std::fflush(stdout);
    }
    return 0;
  }
  std::vector<std::string> solvers_run = {"mumps", "mumps-amd"};
  if (plugin) solvers_run.push_back("ma27");
  constexpr int kRuns = 5;
  std::printf("B1-/B2-inverse, KKT method, both solves with the linear solver named; wall ms, "
              "median "
              "of %d runs, summed over the lower level and the KKT NLP\n",
              kRuns);
  std::printf("%-3s %4s %-14s %6s %6s %-8s %8s %8s %8s %8s %8s %8s  %s\n", "", "N", "solver",
              "it_LL",
              "it_KKT", "status", "overall", "init", "symbol", "numeric", "solve", "funcs",
              "weights (max |Δw| to MUMPS)");
  const std::pair<bool, int> cases[] = {{false, 25}, {false, 50}, {false, 100}, {true, 40}};
  for (const auto& [b2, n] : cases) {
    std::vector<double> w_mumps;
    for (const std::string& s : solvers_run) {
      std::vector<double> overall, init, symbolic, numeric, backsolve, functions;
      Run run;
      for (int k = 0; k < kRuns; ++k) {
        run = Identify(data[b2], b2, n, s);
        overall.push_back(1e3 * run.t.overall_wall_s);
        init.push_back(1e3 * run.t.initialize_wall_s);
        symbolic.push_back(1e3 * run.t.symbolic_wall_s);
        numeric.push_back(1e3 * run.t.numeric_wall_s);
        backsolve.push_back(1e3 * run.t.backsolve_wall_s);
        functions.push_back(1e3 * run.t.function_wall_s);
      }
      if (s == "mumps") w_mumps = run.w;
      double dw = 0.0;
      for (size_t i = 0; i < run.w.size() && i < w_mumps.size(); ++i)
        dw = std::max(dw, std::abs(run.w[i] - w_mumps[i]));
      std::printf("%-3s %4d %-14s %6d %6d %-8s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f  ",
                  b2 ? "B2" : "B1", n, s == "ma27" ? "ma27 (plug-in)" : s.c_str(),
                  run.lower_iterations, run.iterations,
                  run.status.c_str(), Median(overall), Median(init), Median(symbolic),
                  Median(numeric), Median(backsolve), Median(functions));
      for (double w : run.w) std::printf("%.6f ", w);
      std::printf("(%.1e)\n", dw);
    }
  }
  return 0;
}
