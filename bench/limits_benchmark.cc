// Limits in the lower level (docs/method.md, "Limits in the lower level"): the cost of the
// MPCC against the unconstrained KKT NLP on the same recording.
//
//   B1-inverse-limited, N = 50 and 100: B1 (planar-2link, weights 0.5, 0.3, 0.2, fixed scales)
//     recorded on the same grid with the elbow's velocity limited to 80 % of its unconstrained
//     peak (active over a third of the motion), identified with the limit in the lower level
//     and, for comparison, without it.
//   B2-inverse-ranges, N = 40: B2 (human-arm, weights 0.25, 0.45, 0.30) with the model's joint
//     ranges in the recording's solve and in the lower level, against the same without ranges.
//
// Prints per case: KKT set-up, the homotopy's iterations per step, the whole time (median of
// 3 runs, wall clock), the weights and the ratio to the unconstrained identification.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/kkt.h"
#include "bench/bench_specs.h"
#include "formulation/identify_problem.h"
#include "solvers/bilevel_kkt.h"

namespace {

using namespace invoc;
using Clock = std::chrono::steady_clock;

using bench::B1Spec;
using bench::B2Spec;

solvers::IpoptSolverOptions Tol() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-8";
  o.max_iter = 1000;
  return o;
}

models::Recording Record(const formulation::ReachingSpec& spec, double* peak_elbow = nullptr) {
  formulation::ReachingProblem fwd(spec);
  const auto r = solvers::IpoptSolver(Tol()).Solve(fwd.transcription().nlp());
  if (!r.converged()) std::printf("  (the recording's solve: %s)\n", r.status.c_str());
  const formulation::Motion m = fwd.Extract(r.x.data());
  models::Recording rec;
  rec.t = m.t;
  for (const auto& v : m.points.at("hand")) rec.hand.push_back({v[0], v[1], v[2]});
  if (peak_elbow) {
    *peak_elbow = 0.0;
    for (const auto& z : fwd.transcription().Nodes(r.x.data()))
      *peak_elbow = std::max(*peak_elbow, std::abs(z[3]));
  }
  return rec;
}

struct Run {
  double setup_s = 0.0, total_s = 0.0;
  std::string steps, status;
  int iterations = 0, pairs = 0, active = 0;
  std::vector<double> w;
};

Run Identify(const formulation::ReachingSpec& llp, const models::Recording& data, bool limits,
             const std::vector<double>& schedule) {
  const Clock::time_point t0 = Clock::now();
  formulation::IdentifySpec spec;
  spec.llp = llp;
  for (auto& t : spec.llp.terms) t.weight = 1.0 / 3;
  spec.data = data;
  spec.distance = formulation::Distance::kTime;
  spec.lower_level_limits = limits;
  formulation::IdentifyProblem problem(spec);
  Run run;
  const auto result = solvers::SolveBilevelMpcc(
      problem.reaching().transcription().nlp(),
      [&](const solvers::SolveReport& lower) {
        const Clock::time_point b = Clock::now();
        auto kkt = problem.BuildKkt(lower.x, lower.lambda, lower.z_lower, lower.z_upper);
        run.setup_s = std::chrono::duration<double>(Clock::now() - b).count();
        return kkt;
      },
      problem.layout(), Tol(), Tol(), schedule);
  run.total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  run.status = result.upper.status;
  run.iterations = result.upper.iterations;
  for (const auto& st : result.steps) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s%.0e:%d", run.steps.empty() ? "" : " ", st.tau,
                  st.iterations);
    run.steps += buf;
  }
  if (run.steps.empty()) run.steps = "-";
  run.pairs = problem.layout().num_complementarity();
  if (!result.upper.x.empty()) {
    run.w = problem.Weights(result.upper.x);
    run.active = core::InspectComplementarity(*result.kkt, problem.layout(), result.upper.x.data(),
                                              1e-6, 1e-8)
                     .active;
  }
  return run;
}

Run Median(const formulation::ReachingSpec& llp, const models::Recording& data, bool limits,
           const std::vector<double>& schedule = solvers::MpccHomotopy{}.schedule) {
  std::vector<Run> runs;
  for (int i = 0; i < 3; ++i) runs.push_back(Identify(llp, data, limits, schedule));
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.total_s < b.total_s; });
  return runs[1];
}

void Print(const char* name, int n, const Run& free, const Run& lim, const Run& one) {
  auto row = [&](const char* what, const Run& r) {
    std::printf("%-20s N=%-4d %-12s pairs %5d active %4d  setup %7.4f s  iterations %4d (%s)  "
                "total %7.3f s  %s  w = (%.4f, %.4f, %.4f)\n",
                name, n, what, r.pairs, r.active, r.setup_s, r.iterations, r.steps.c_str(),
                r.total_s, r.status.c_str(), r.w.size() > 0 ? r.w[0] : NAN,
                r.w.size() > 1 ? r.w[1] : NAN, r.w.size() > 2 ? r.w[2] : NAN);
  };
  row("unconstrained", free);
  row("limits", lim);
  row("limits 1 step", one);
  double dw = 0.0;
  for (std::size_t i = 0; i < lim.w.size() && i < one.w.size(); ++i)
    dw = std::max(dw, std::abs(lim.w[i] - one.w[i]));
  std::printf("%-20s N=%-4d ratio limits / unconstrained: %.2f; one step (tau 1e-8) %.2f, "
              "its weights differ by %.1e (max abs)\n",
              name, n, lim.total_s / free.total_s, one.total_s / free.total_s, dw);
}

}  // namespace

int main() {
  std::printf("limits_benchmark: median of 3 whole identifications (wall clock), Ipopt tol 1e-8\n");
  for (int n : {50, 100}) {
    double peak = 0.0;
    Record(B1Spec(n, {0.5, 0.3, 0.2}), &peak);
    formulation::ReachingSpec truth = B1Spec(n, {0.5, 0.3, 0.2});
    truth.velocity_bounds = true;
    truth.limits.velocity = {core::kInf, 0.8 * peak};
    const models::Recording data = Record(truth);
    formulation::ReachingSpec llp = truth;
    Print("B1-inverse-limited", n, Median(llp, data, false), Median(llp, data, true),
          Median(llp, data, true, {1e-8}));
  }
  {
    formulation::ReachingSpec truth = B2Spec(40, {0.25, 0.45, 0.30});
    truth.joint_bounds = true;
    const models::Recording data = Record(truth);
    Print("B2-inverse-ranges", 40, Median(truth, data, false), Median(truth, data, true),
          Median(truth, data, true, {1e-8}));
  }
  return 0;
}
