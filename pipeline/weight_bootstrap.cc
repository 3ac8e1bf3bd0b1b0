// The parametric bootstrap of identified weights (see weight_bootstrap.h).
#include "pipeline/weight_bootstrap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>

#include "formulation/recording_smoothing.h"
#include "solvers/sweep.h"

namespace invoc::pipeline {
namespace {

// A point of the identified motion at the recording's time t: the motion spans [0, T] over the
// recording's [t₀, t₁] (the time distance's map), linear between nodes.
std::array<double, 3> MotionAt(const formulation::Motion& m, const std::string& point,
                               double s /* normalised time 0..1 */) {
  const auto& p = m.points.at(point);
  const double tq = s * m.t.back();
  if (tq <= m.t.front()) return {p.front()[0], p.front()[1], p.front()[2]};
  if (tq >= m.t.back()) return {p.back()[0], p.back()[1], p.back()[2]};
  const std::size_t j = std::upper_bound(m.t.begin(), m.t.end(), tq) - m.t.begin() - 1;
  const double a = (tq - m.t[j]) / (m.t[j + 1] - m.t[j]);
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = (1 - a) * p[j][c] + a * p[j + 1][c];
  return out;
}

// One replica: the identified motion at the recording's times with fresh noise, identified again;
// its record as a sweep's run (success: converged with a weight per term; final_weights only then).
solvers::SweepRun RunReplica(const IdentifyInput& in, const IdentifyResult& r, int index,
                             std::uint64_t seed, const solvers::IpoptSolverOptions& solver_options,
                             const MethodOptions& method_options) {
  const auto started = std::chrono::steady_clock::now();
  const WeightUncertainty& u = r.weight_uncertainty;
  const auto& t = in.recording.t;
  const double t0 = t.front(), span = t.back() - t.front();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> hand(0.0, 1e-3 * u.hand_noise_mm);
  std::normal_distribution<double> elbow(0.0, 1e-3 * u.elbow_noise_mm);
  IdentifyInput replica = in;
  models::Recording& rec = replica.recording;
  rec.hand_before.clear();
  rec.hand_after.clear();
  rec.elbow_before.clear();
  rec.elbow_after.clear();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = (t[i] - t0) / span;
    rec.hand[i] = MotionAt(r.motion, "hand", s);
    for (double& v : rec.hand[i]) v += hand(rng);
    if (in.problem.use_elbow) {
      rec.elbow[i] = MotionAt(r.motion, "elbow", s);
      for (double& v : rec.elbow[i]) v += elbow(rng);
    }
  }
  replica.smoothed = formulation::SmoothRecording(
      rec, {in.identify.smoothing, in.identify.smoothing_rest_ends});
  replica.problem.data = replica.smoothed;
  std::unique_ptr<formulation::IdentifyProblem> problem = MakeIdentifyProblem(replica);
  std::unique_ptr<MethodSession> session =
      MakeMethodSession(r.method, *problem, solver_options, method_options);
  const MethodResult m = session->Solve(in.initial_weights, SilentObserver());
  solvers::SweepRun run;
  run.index = index;
  run.success = m.converged && m.weights.size() == r.weights.size();
  run.status = m.report.status;
  run.objective = m.report.objective;
  if (run.success) run.final_weights = m.weights;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return run;
}

}  // namespace

WeightBootstrap BootstrapWeights(const IdentifyInput& in, const IdentifyResult& r,
                                 const BootstrapOptions& options, Observer& observer) {
  const WeightUncertainty& u = r.weight_uncertainty;
  if (!u.ok) throw std::invalid_argument("bootstrap: the linearised region is not available (" +
                                         u.error + ")");
  if (options.replicas < 2)
    throw std::invalid_argument("bootstrap: needs at least 2 replicas, not " +
                                std::to_string(options.replicas));
  if (options.jobs < 1)
    throw std::invalid_argument("bootstrap: needs at least 1 worker, not " +
                                std::to_string(options.jobs));
  const auto started = std::chrono::steady_clock::now();
  const int k = static_cast<int>(r.weights.size());
  WeightBootstrap b;
  b.replicas = options.replicas;
  b.seed = options.seed;
  b.jobs = std::min(options.jobs, options.replicas);
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(in.spec);
  const MethodOptions method_options = MethodOptionsFromSpec(r.method, in.identify);

  // The replicas as the runs of a sweep (solvers/sweep.h): every run starts from the input's
  // initial weights, run i identifies replica i. Forked worker processes, not threads: Debian's
  // sequential MUMPS cannot factorise in two threads at once.
  class Worker : public solvers::SweepWorker {
   public:
    Worker(const IdentifyInput& in, const IdentifyResult& r, std::uint64_t seed,
           const solvers::IpoptSolverOptions& so, const MethodOptions& mo)
        : in_(in), r_(r), seed_(seed), so_(so), mo_(mo) {}
    solvers::SweepRun Run(int index, const std::vector<double>&) override {
      return RunReplica(in_, r_, index, seed_ + static_cast<std::uint64_t>(index), so_, mo_);
    }

   private:
    const IdentifyInput& in_;
    const IdentifyResult& r_;
    std::uint64_t seed_;
    solvers::IpoptSolverOptions so_;
    MethodOptions mo_;
  };
  const std::vector<std::vector<double>> starts(options.replicas, in.initial_weights);
  solvers::SweepOptions sweep;
  sweep.jobs = b.jobs;
  sweep.parallelism = solvers::SweepParallelism::kProcesses;
  sweep.results_path = options.journal;
  sweep.resume = options.resume && !options.journal.empty();
  sweep.overwrite = !sweep.resume;
  // The journal belongs to this bootstrap: the identified weights (the replicas are of their
  // motion), the noise, the seed and the method.
  char identity[512];
  std::snprintf(identity, sizeof identity,
                "{\"bootstrap_seed\": %llu, \"hand_noise_mm\": %.17g, \"elbow_noise_mm\": %.17g, "
                "\"method\": \"%s\", \"weights\": [",
                static_cast<unsigned long long>(options.seed), u.hand_noise_mm, u.elbow_noise_mm,
                r.method.c_str());
  sweep.identity = identity;
  for (int i = 0; i < k; ++i) {
    char w[32];
    std::snprintf(w, sizeof w, "%s%.17g", i ? ", " : "", r.weights[i]);
    sweep.identity += w;
  }
  sweep.identity += "]}";
  sweep.on_finished = [&](const solvers::SweepRun& run) {
    RunEvent ev;
    ev.index = run.index;
    ev.total = options.replicas;
    ev.status = run.status;
    ev.objective = run.objective;
    ev.seconds = run.seconds;
    char buf[96];
    std::snprintf(buf, sizeof buf, "bootstrap replica %d/%d: %s", run.index + 1,
                  options.replicas, run.status.c_str());
    ev.detail = buf;
    if (run.success) {
      ev.detail += ", w =";
      for (double w : run.final_weights)
        std::snprintf(buf, sizeof buf, " %.4f", w), ev.detail += buf;
    }
    std::snprintf(buf, sizeof buf, " (%.2f s)", run.seconds);
    ev.detail += buf;
    observer.OnRun(ev);
  };
  const solvers::SweepWorkerFactory factory = [&](int) -> std::unique_ptr<solvers::SweepWorker> {
    return std::make_unique<Worker>(in, r, options.seed, solver_options, method_options);
  };
  // Under mpirun, the ranks of the sweep's MPI path (solvers/sweep_mpi.cc): rank 0 hands out
  // replica indices and keeps the journal, ranks 1…K−1 identify them.
  b.mode = options.mpi ? "mpi" : "processes";
  const solvers::SweepOutcome outcome = options.mpi ? solvers::RunSweepMpi(starts, factory, sweep)
                                                    : solvers::RunSweep(starts, factory, sweep);
  if (!outcome.root) {
    b.root = false;
    return b;
  }
  if (options.mpi) b.jobs = outcome.workers;
  b.interrupted = outcome.interrupt_signal != 0;
  b.resumed = outcome.resumed;
  // The cloud in replica order (the same for any number of workers).
  for (const solvers::SweepRun& run : outcome.runs) {
    if (!run.success || static_cast<int>(run.final_weights.size()) != k) continue;
    ++b.converged;
    b.weights.push_back(run.final_weights);
  }
  b.mean.assign(k, 0.0);
  b.covariance.assign(k, std::vector<double>(k, 0.0));
  const int n = b.converged;
  for (const auto& w : b.weights)
    for (int i = 0; i < k; ++i) b.mean[i] += w[i] / n;
  for (const auto& w : b.weights)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        b.covariance[i][j] += (w[i] - b.mean[i]) * (w[j] - b.mean[j]) / std::max(1, n - 1);
  for (const WeightDirection& d : u.directions) {
    double var = 0.0;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) var += d.direction[i] * b.covariance[i][j] * d.direction[j];
    b.direction_sd.push_back(std::sqrt(std::max(0.0, var)));
    b.sd_ratio.push_back(d.sd > 0 ? b.direction_sd.back() / d.sd : std::nan(""));
  }
  b.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return b;
}

std::vector<std::string> BootstrapWarnings(const WeightBootstrap& b, const WeightUncertainty& u) {
  std::vector<std::string> out;
  char line[320];
  if (b.converged < 0.9 * b.replicas) {
    std::snprintf(line, sizeof line,
                  "bootstrap: only %d of %d replicas converged%s; the cloud is of those",
                  b.converged, b.replicas, b.interrupted ? " (interrupted)" : "");
    out.push_back(line);
  }
  for (std::size_t d = 0; d < b.sd_ratio.size() && d < u.directions.size(); ++d) {
    const double ratio = b.sd_ratio[d];
    if (!std::isfinite(ratio) || (ratio >= 0.5 && ratio <= 2.0)) continue;
    std::snprintf(line, sizeof line,
                  "bootstrap: along direction %zu (%s) the replicas spread %.3g (sd), %.2f x the "
                  "linearised %.3g: the linearisation does not describe this identification; "
                  "read the bootstrap's interval",
                  d + 1, u.directions[d].text.c_str(), b.direction_sd[d], ratio,
                  u.directions[d].sd);
    out.push_back(line);
  }
  return out;
}

}  // namespace invoc::pipeline
