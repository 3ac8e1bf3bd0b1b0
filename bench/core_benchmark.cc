// Benchmarks of the symbolic core on a representative function: the Hessian of the kinetic energy
// of a 5-link planar chain with respect to (q, q̇) — the kind of node function the transcription
// compiles (rigid-body dynamics, trigonometric chains, products of velocities).
//
// Chain: joint angles q ∈ R⁵ (relative), absolute angles θᵢ = q₁ + … + qᵢ, link lengths lᵢ,
// masses mᵢ, centre of mass at half length, inertia Iᵢ about it. Centre of mass of link i in the
// base frame:  p_Ci = Σ_{k<i} l_k (cos θ_k, sin θ_k) + (lᵢ/2)(cos θᵢ, sin θᵢ);  its velocity
// v_Ci = ∂p_Ci/∂q · q̇ (a directional derivative);  T = Σᵢ ½ mᵢ ‖v_Ci‖² + ½ Iᵢ θ̇ᵢ².
// The benchmarked function is the lower triangle of ∇²T over z = (q, q̇) ∈ R¹⁰.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/derivative.h"
#include "core/function.h"

namespace invoc::core {
namespace {

constexpr int kLinks = 5;
constexpr int kNodes = 101;  // nodes of a 100-interval transcription

struct Chain {
  ExprVector q, qd;
  Expr kinetic_energy;
};

Chain BuildChain() {
  const double length[kLinks] = {0.31, 0.34, 0.25, 0.2, 0.15};
  const double mass[kLinks] = {1.93, 1.52, 1.1, 0.8, 0.5};
  Chain c;
  c.q = Expr::Symbols("q", kLinks);
  c.qd = Expr::Symbols("qd", kLinks);
  Expr theta = 0.0, theta_dot = 0.0, base_x = 0.0, base_y = 0.0;
  Expr t = 0.0;
  for (int i = 0; i < kLinks; ++i) {
    theta = theta + c.q[i];
    theta_dot = theta_dot + c.qd[i];
    const Expr px = base_x + 0.5 * length[i] * cos(theta);
    const Expr py = base_y + 0.5 * length[i] * sin(theta);
    const ExprVector v = Directional({px, py}, c.q, c.qd);
    const double inertia = mass[i] * length[i] * length[i] / 12.0;  // slender rod
    t = t + 0.5 * mass[i] * (square(v[0]) + square(v[1])) + 0.5 * inertia * square(theta_dot);
    base_x = base_x + length[i] * cos(theta);
    base_y = base_y + length[i] * sin(theta);
  }
  c.kinetic_energy = t;
  return c;
}

ExprVector Variables(const Chain& c) {
  ExprVector z = c.q;
  z.insert(z.end(), c.qd.begin(), c.qd.end());
  return z;
}

Function CompileHessian(const Chain& c, SparseExprMatrix* hessian) {
  *hessian = SparseHessianLower(c.kinetic_energy, Variables(c));
  return Function("hess_T", {c.q, c.qd}, {hessian->values});
}

// Building: fresh symbols each iteration, so every node is new (no hash-consing hits). The node
// pool is never freed, so iterations are fixed to bound memory.
void BM_BuildKineticEnergy(benchmark::State& state) {
  std::size_t nodes = 0;
  for (auto _ : state) {
    const Chain c = BuildChain();
    benchmark::DoNotOptimize(c.kinetic_energy.node());
    nodes = CountNodes({c.kinetic_energy});
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_BuildKineticEnergy)->Iterations(200)->Unit(benchmark::kMicrosecond);

void BM_DifferentiateHessian(benchmark::State& state) {
  std::size_t nodes = 0, nnz = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Chain c = BuildChain();
    state.ResumeTiming();
    const SparseExprMatrix h = SparseHessianLower(c.kinetic_energy, Variables(c));
    nodes = CountNodes(h.values);
    nnz = h.pattern.nnz();
  }
  state.counters["hessian_nodes"] = static_cast<double>(nodes);
  state.counters["hessian_nnz"] = static_cast<double>(nnz);
}
BENCHMARK(BM_DifferentiateHessian)->Iterations(100)->Unit(benchmark::kMicrosecond);

void BM_CompileHessian(benchmark::State& state) {
  const Chain c = BuildChain();
  const SparseExprMatrix h = SparseHessianLower(c.kinetic_energy, Variables(c));
  std::size_t tape = 0;
  for (auto _ : state) {
    const Function fn("hess_T", {c.q, c.qd}, {h.values});
    tape = fn.tape_length();
    benchmark::DoNotOptimize(tape);
  }
  state.counters["tape_length"] = static_cast<double>(tape);
}
BENCHMARK(BM_CompileHessian)->Unit(benchmark::kMicrosecond);

std::vector<double> RandomValues(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

void BM_EvalHessian(benchmark::State& state) {
  const Chain c = BuildChain();
  SparseExprMatrix h;
  const Function fn = CompileHessian(c, &h);
  Workspace ws = fn.MakeWorkspace();
  const std::vector<double> q = RandomValues(kLinks, 1), qd = RandomValues(kLinks, 2);
  std::vector<double> out(h.pattern.nnz());
  const double* in[2] = {q.data(), qd.data()};
  double* o[1] = {out.data()};
  for (auto _ : state) {
    fn.Eval(in, o, &ws);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["tape_length"] = static_cast<double>(fn.tape_length());
  state.counters["registers"] = static_cast<double>(fn.num_registers());
  state.counters["hessian_nnz"] = static_cast<double>(h.pattern.nnz());
}
BENCHMARK(BM_EvalHessian);

void BM_EvalHessianBatch101(benchmark::State& state) {
  const Chain c = BuildChain();
  SparseExprMatrix h;
  const Function fn = CompileHessian(c, &h);
  Workspace ws = fn.MakeWorkspace(kNodes);
  const std::vector<double> q = RandomValues(kLinks * kNodes, 3);
  const std::vector<double> qd = RandomValues(kLinks * kNodes, 4);
  std::vector<double> out(h.pattern.nnz() * kNodes);
  const double* in[2] = {q.data(), qd.data()};
  double* o[1] = {out.data()};
  for (auto _ : state) {
    fn.EvalBatch(kNodes, in, o, &ws);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  // One batch evaluates the Hessian at all 101 nodes; node_evals_per_s compares with
  // BM_EvalHessian's evals_per_s.
  state.counters["batches_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["node_evals_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kNodes, benchmark::Counter::kIsRate);
  state.counters["tape_length"] = static_cast<double>(fn.tape_length());
}
BENCHMARK(BM_EvalHessianBatch101);

}  // namespace
}  // namespace invoc::core

BENCHMARK_MAIN();
