// B1-inverse of docs/benchmarks.md (planar arm, KKT single level) at N = 25, 50, 100, and
// B2-inverse (human arm with the benchmark's task, N = 40): derivative set-up, one evaluation of
// the KKT problem's Lagrangian Hessian, the whole identification, and a sweep run with the
// set-up shared. Counters carry iterations and the recovered weights, to be read beside the
// anchors (bench/README.md), and Ipopt's own timing split of the identification's solves
// (solvers/ipopt_statistics.h, wall seconds summed over the lower level and the KKT NLP):
// ipopt_init_s (InitializeIterates: the least-squares multipliers and the first factorisation),
// symbolic_s (MUMPS's analyses), numeric_s (numeric factorisations), backsolve_s.
//
// Levers (issue 22), each a variant of the whole identification with other KKT-NLP options:
// *Amd: mumps_pivot_order 0 (AMD) instead of invoc's default 3 (SCOTCH), whose analysis costs
// 10-40x AMD's on these matrices; *NoLsq: constr_mult_init_max 0 (the KKT NLP's constraint
// multipliers start at 0 instead of Ipopt's least-squares estimate), in both solves; *NoLsqKkt:
// the same in the KKT NLP's solve alone.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <string>
#include <cmath>
#include <memory>
#include <vector>

#include "bench/bench_specs.h"
#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "dsl/model_loader.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"
#include "solvers/ipopt_statistics.h"

namespace {

using namespace invoc;

using bench::B1Spec;
using bench::B2Spec;

solvers::IpoptSolverOptions Tol() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-8";
  o.max_iter = 500;
  return o;
}

/// The recording: the forward optimum's hand path (B1: N = 50, w = (0.5, 0.3, 0.2); B2: N = 40,
/// w = (0.25, 0.45, 0.30)), computed once.
const models::Recording& Data(bool b2) {
  static std::unique_ptr<models::Recording> cache[2];
  auto& c = cache[b2];
  if (!c) {
    formulation::ReachingProblem fwd(b2 ? B2Spec(40, {0.25, 0.45, 0.30}) : B1Spec(50, {0.5, 0.3, 0.2}));
    const auto r = solvers::IpoptSolver(Tol()).Solve(fwd.transcription().nlp());
    const formulation::Motion m = fwd.Extract(r.x.data());
    c = std::make_unique<models::Recording>();
    c->t = m.t;
    for (const auto& v : m.points.at("hand")) c->hand.push_back({v[0], v[1], v[2]});
  }
  return *c;
}

formulation::IdentifySpec Spec(bool b2, int n) {
  formulation::IdentifySpec spec;
  spec.llp = b2 ? B2Spec(n, {1.0 / 3, 1.0 / 3, 1.0 / 3}) : B1Spec(n, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  spec.data = Data(b2);
  spec.distance = formulation::Distance::kTime;
  return spec;
}

/// Set-up as a user pays it: the lower level (symbols, transcription, compiled node kinds) and
/// the KKT NLP (its kinds derived and compiled) from the lower level's initial guess.
struct Built {
  std::unique_ptr<formulation::IdentifyProblem> problem;
  std::shared_ptr<core::BlockNlp> kkt;
};

Built Build(bool b2, int n) {
  Built b;
  b.problem = std::make_unique<formulation::IdentifyProblem>(Spec(b2, n));
  core::BlockNlp& llp = b.problem->reaching().transcription().nlp();
  std::vector<double> x0(llp.num_variables());
  llp.InitialGuess(x0.data());
  b.kkt = b.problem->BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
  return b;
}

void Setup(benchmark::State& state, bool b2) {
  const int n = static_cast<int>(state.range(0));
  Data(b2);
  for (auto _ : state) {
    Built b = Build(b2, n);
    benchmark::DoNotOptimize(b.kkt.get());
    state.counters["variables"] = b.kkt->num_variables();
    state.counters["jacobian_nnz"] = static_cast<double>(b.kkt->JacobianPattern().nnz());
    state.counters["hessian_nnz"] = static_cast<double>(b.kkt->HessianPattern().nnz());
  }
}

void Hessian(benchmark::State& state, bool b2) {
  Built b = Build(b2, static_cast<int>(state.range(0)));
  core::BlockNlp& k = *b.kkt;
  std::vector<double> x(k.num_variables()), lambda(k.num_constraints(), 0.5),
      h(k.HessianPattern().nnz());
  k.InitialGuess(x.data());
  for (auto _ : state) {
    k.HessianValues(x.data(), 1.0, lambda.data(), h.data());
    benchmark::DoNotOptimize(h.data());
  }
  state.counters["hessian_nnz"] = static_cast<double>(h.size());
}

/// One identification: lower level at w₀, then the KKT solve, through `kkt` (built by `build`);
/// `extra` Ipopt options for both solves.
void Identify(benchmark::State& state, formulation::IdentifyProblem& p,
              const solvers::KktBuilder& build, bool report,
              const std::map<std::string, std::string>& extra = {}, bool upper_only = false) {
  solvers::IpoptSolverOptions o = Tol();
  for (const auto& [k, v] : extra) o.ipopt[k] = v;
  solvers::IpoptStatisticsRecorder recorder;
  const auto r = solvers::SolveBilevelKkt(p.reaching().transcription().nlp(), build,
                                          upper_only ? Tol() : o, o);
  if (report) {
    const solvers::IpoptSolveStatistics t = recorder.Total();
    state.counters["ipopt_init_s"] = t.initialize_wall_s;
    state.counters["symbolic_s"] = t.symbolic_wall_s;
    state.counters["numeric_s"] = t.numeric_wall_s;
    state.counters["backsolve_s"] = t.backsolve_wall_s;
    state.counters["ipopt_overall_s"] = t.overall_wall_s;
    state.counters["iterations"] = r.upper.iterations;
    state.counters["lower_iterations"] = r.lower.iterations;
    state.counters["solved"] = r.upper.solved();
    state.counters["ipopt_s"] = r.lower.timing.solver_s + r.upper.timing.solver_s;
    state.counters["functions_s"] =
        r.lower.timing.function_evaluations_s + r.upper.timing.function_evaluations_s;
    if (!r.upper.x.empty()) {
      const auto w = p.Weights(r.upper.x);
      for (int i = 0; i < 3; ++i) state.counters["w" + std::to_string(i + 1)] = w[i];
    }
  }
}

/// The whole process: set-up and identification.
void Whole(benchmark::State& state, bool b2, const std::map<std::string, std::string>& extra = {},
           bool upper_only = false) {
  const int n = static_cast<int>(state.range(0));
  Data(b2);
  for (auto _ : state) {
    auto problem = std::make_unique<formulation::IdentifyProblem>(Spec(b2, n));
    Identify(state, *problem,
             [&](const std::vector<double>& x, const std::vector<double>& l) {
               return std::static_pointer_cast<core::Nlp>(problem->BuildKkt(x, l));
             },
             true, extra, upper_only);
  }
}

/// A sweep run: the set-up shared, the KKT NLP re-started from the lower level's new solution;
/// with `shared_analysis` also MUMPS's symbolic analyses (solvers::IpoptSession, as the sweep's
/// workers do): the first iteration analyses, the later ones reuse.
void SweepRun(benchmark::State& state, bool b2, bool shared_analysis = false) {
  Built b = Build(b2, static_cast<int>(state.range(0)));
  const core::KktLayout& l = b.problem->layout();
  solvers::IpoptSession session;
  std::unique_ptr<solvers::IpoptSession::Scope> scope;
  if (shared_analysis) scope = std::make_unique<solvers::IpoptSession::Scope>(session);
  for (auto _ : state) {
    Identify(state, *b.problem,
             [&](const std::vector<double>& x, const std::vector<double>& lam) {
               auto& x0 = b.kkt->x0();
               const auto& w = b.problem->reaching().transcription().weights();
               std::copy(w.begin(), w.end(), x0.begin() + l.weight_offset());
               std::copy(x.begin(), x.end(), x0.begin() + l.x_offset());
               std::copy(lam.begin(), lam.end(), x0.begin() + l.lambda_offset());
               return std::static_pointer_cast<core::Nlp>(b.kkt);
             },
             true);
  }
  state.counters["analyses"] = static_cast<double>(session.analyses());
  state.counters["analyses_shared"] = static_cast<double>(session.shared());
}

void BM_B1InverseSetup(benchmark::State& s) { Setup(s, false); }
void BM_B1InverseHessian(benchmark::State& s) { Hessian(s, false); }
void BM_B1InverseWhole(benchmark::State& s) { Whole(s, false); }
void BM_B1InverseSweepRun(benchmark::State& s) { SweepRun(s, false); }
void BM_B1InverseSweepRunShared(benchmark::State& s) { SweepRun(s, false, true); }
void BM_B1InverseWholeAmd(benchmark::State& s) { Whole(s, false, {{"mumps_pivot_order", "0"}}); }
void BM_B1InverseWholeNoLsq(benchmark::State& s) {
  Whole(s, false, {{"constr_mult_init_max", "0"}});
}
void BM_B1InverseWholeNoLsqKkt(benchmark::State& s) {
  Whole(s, false, {{"constr_mult_init_max", "0"}}, true);
}
void BM_B2InverseWholeNoLsqKkt(benchmark::State& s) {
  Whole(s, true, {{"constr_mult_init_max", "0"}}, true);
}
void BM_B2InverseWholeAmd(benchmark::State& s) { Whole(s, true, {{"mumps_pivot_order", "0"}}); }
void BM_B2InverseWholeNoLsq(benchmark::State& s) { Whole(s, true, {{"constr_mult_init_max", "0"}}); }
void BM_B2InverseSetup(benchmark::State& s) { Setup(s, true); }
void BM_B2InverseHessian(benchmark::State& s) { Hessian(s, true); }
void BM_B2InverseWhole(benchmark::State& s) { Whole(s, true); }
void BM_B2InverseSweepRun(benchmark::State& s) { SweepRun(s, true); }
void BM_B2InverseSweepRunShared(benchmark::State& s) { SweepRun(s, true, true); }

// The goal's figures (issue 22): set-up from N = 25 to 400, the Hessian at N = 100, the whole
// identification at B1 N = 100, 400 and B2 N = 40, 100, a sweep run at B1 N = 100.
BENCHMARK(BM_B1InverseSetup)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseHessian)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_B1InverseWhole)->Arg(25)->Arg(50)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseWholeAmd)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseWholeNoLsq)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseWholeNoLsqKkt)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseSweepRun)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B1InverseSweepRunShared)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B2InverseSetup)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_B2InverseHessian)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_B2InverseWhole)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_B2InverseWholeAmd)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_B2InverseWholeNoLsq)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_B2InverseWholeNoLsqKkt)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_B2InverseSweepRun)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_B2InverseSweepRunShared)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
