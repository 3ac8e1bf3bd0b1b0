// B3 of docs/benchmarks.md: DTW of 3-D random-walk paths, Euclidean local cost, no final root.
//   BM_DtwCell/n        one n × n DTW; counter time_per_cell = time / n² (printed in s with an
//                       SI prefix: 487p = 0.487 ns).
//   BM_TwoRowLoop/n     the plain two-row loop (the 3.8 ns/cell anchor), for comparison.
//   BM_PairwiseMatrix/t the 200 × 150-frame pairwise matrix (19 900 pairs, 447.75 M cells) on
//                       t threads; counter time_per_cell.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "problems/dtw.h"

namespace {

using invoc::problems::Path3;

Path3 RandomWalk(std::mt19937& rng, int n) {
  std::normal_distribution<double> step(0.0, 0.01);
  Path3 p(n);
  double x[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) x[k] += step(rng);
    p[i] = {x[0], x[1], x[2]};
  }
  return p;
}

void BM_DtwCell(benchmark::State& state) {
  std::mt19937 rng(1);
  const int n = state.range(0);
  const Path3 a = RandomWalk(rng, n), b = RandomWalk(rng, n);
  for (auto _ : state) benchmark::DoNotOptimize(invoc::problems::Dtw(a, b));
  state.counters["time_per_cell"] = benchmark::Counter(
      static_cast<double>(n) * n * state.iterations(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DtwCell)->Arg(150)->Arg(500)->Arg(2000);

/// The anchor of B3: γ row by row in two rows, the min-add chain along j carried.
double TwoRow(const Path3& a, const Path3& b) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> prev(b.size() + 1, inf), cur(b.size() + 1, inf);
  prev[0] = 0.0;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = inf;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const double dx = a[i - 1][0] - b[j - 1][0], dy = a[i - 1][1] - b[j - 1][1],
                   dz = a[i - 1][2] - b[j - 1][2];
      cur[j] = std::sqrt(dx * dx + dy * dy + dz * dz) +
               std::min(std::min(prev[j], prev[j - 1]), cur[j - 1]);
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

void BM_TwoRowLoop(benchmark::State& state) {
  std::mt19937 rng(1);
  const int n = state.range(0);
  const Path3 a = RandomWalk(rng, n), b = RandomWalk(rng, n);
  for (auto _ : state) benchmark::DoNotOptimize(TwoRow(a, b));
  state.counters["time_per_cell"] = benchmark::Counter(
      static_cast<double>(n) * n * state.iterations(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TwoRowLoop)->Arg(150);

void BM_PairwiseMatrix(benchmark::State& state) {
  std::mt19937 rng(2);
  std::vector<Path3> paths;
  for (int i = 0; i < 200; ++i) paths.push_back(RandomWalk(rng, 150));
  const int threads = state.range(0);
  for (auto _ : state)
    benchmark::DoNotOptimize(invoc::problems::PairwiseDtw(paths, {}, threads).values.data());
  const double cells = 200.0 * 199.0 / 2.0 * 150.0 * 150.0;  // 447.75 M
  state.counters["time_per_cell"] =
      benchmark::Counter(cells * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PairwiseMatrix)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
