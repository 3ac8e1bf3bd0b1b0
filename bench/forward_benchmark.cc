// B1-forward of docs/benchmarks.md: the planar 2-link reach of examples/planar-reach.yaml
// (fixed term scales, no regularisation) at N = 25, 50, 100, 200, with the columns of the anchor
// table: NLP size, non-zeros, Ipopt iterations, objective (against the reference objectives),
// derivative set-up, solve, function evaluations, whole process, and peak memory. Also
// B2-minjerk and B2-forward on the human arm (examples/reach-minjerk.yaml,
// examples/reach-mixed.yaml).
//
//   ./build/bench/forward_benchmark [--repeat 3]
//
// Each row is the median of the repeats; peak RSS is the process's high-water mark after the row
// (it only grows, so later rows include earlier ones' peaks).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "solvers/ipopt_solver.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  double setup_s, solve_s, eval_s, total_s, objective;
  int iterations, n, m;
  long jnnz, hnnz;
  std::string status;
};

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

Row RunOnce(const std::string& file, int intervals) {
  const auto t0 = Clock::now();
  const invoc::dsl::ProblemSpec spec = invoc::dsl::LoadProblemFile(file);
  invoc::formulation::ReachingSpec rs =
      invoc::dsl::MakeReachingSpec(spec, invoc::dsl::LoadProblemModel(spec));
  if (intervals > 0) rs.intervals = intervals;
  invoc::formulation::ReachingProblem problem(rs);
  const double setup = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto report = invoc::solvers::IpoptSolver(invoc::dsl::MakeSolverOptions(spec))
                          .Solve(problem.transcription().nlp());
  Row r;
  r.setup_s = setup;
  r.solve_s = report.timing.total_s;
  r.eval_s = report.timing.function_evaluations_s;
  r.total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.objective = report.objective;
  r.iterations = report.iterations;
  r.n = report.nlp.variables;
  r.m = report.nlp.constraints;
  r.jnnz = report.nlp.jacobian_nnz;
  r.hnnz = report.nlp.hessian_nnz;
  r.status = report.status;
  return r;
}

Row Median(std::vector<Row> rows) {
  auto mid = [&](auto key) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(key(r));
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  Row r = rows.front();
  r.setup_s = mid([](const Row& x) { return x.setup_s; });
  r.solve_s = mid([](const Row& x) { return x.solve_s; });
  r.eval_s = mid([](const Row& x) { return x.eval_s; });
  r.total_s = mid([](const Row& x) { return x.total_s; });
  return r;
}

void Print(const char* name, int n_intervals, const Row& r, double reference) {
  std::printf("| %-11s | %3d | %5d / %5d | %6ld / %6ld | %3d | %.6f | %s | %7.4f | %7.4f | %7.4f "
              "| %7.4f | %6.1f |\n",
              name, n_intervals, r.n, r.m, r.jnnz, r.hnnz, r.iterations, r.objective,
              reference > 0 ? (std::abs(r.objective - reference) < 5e-6 ? "match " : "DIFFER")
                            : "  -   ",
              r.setup_s, r.solve_s, r.eval_s, r.total_s, PeakRssMb());
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::max(1, std::atoi(argv[i + 1]));
  const std::string root = INVOC_SOURCE_DIR;
  std::printf("| problem | N | variables / constraints | Jacobian / Hessian nnz | iterations | "
              "objective | vs reference | set-up (s) | solve (s) | in evaluations (s) | whole "
              "process (s) | peak RSS (MB) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const struct {
    int n;
    double reference;
  } b1[] = {{25, 1.013419}, {50, 0.991258}, {100, 0.985564}, {200, 0.984112}};
  for (const auto& c : b1) {
    std::vector<Row> rows;
    for (int k = 0; k < repeat; ++k) rows.push_back(RunOnce(root + "/examples/planar-reach.yaml", c.n));
    Print("B1-forward", c.n, Median(rows), c.reference);
  }
  for (const auto& [name, file, n] :
       {std::make_tuple("B2-minjerk", "/examples/reach-minjerk.yaml", 50),
        std::make_tuple("B2-minjerk", "/examples/reach-minjerk.yaml", 100),
        std::make_tuple("B2-forward", "/examples/reach-mixed.yaml", 40),
        std::make_tuple("B2-forward", "/examples/reach-mixed.yaml", 100)}) {
    std::vector<Row> rows;
    for (int k = 0; k < repeat; ++k) rows.push_back(RunOnce(root + file, n));
    Print(name, n, Median(rows), -1.0);
  }
  return 0;
}
