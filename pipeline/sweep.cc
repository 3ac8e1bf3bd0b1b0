#include "pipeline/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <utility>

#include "pipeline/method_registry.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {

void SweepObserver::OnSweepRecord(const solvers::SweepRun&) {}
void SweepObserver::OnSweepProgress(const solvers::SweepProgress&) {}

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

/// One worker: its own IdentifyProblem and method session, built once and solved from every
/// start it is given. The session's NLP is built here (kkt: the KKT NLP at the lower level's
/// initial guess, re-started for every run), so that a run is a function of its start alone,
/// as the sweep requires (pipeline/method_registry.h). Its solves share MUMPS's symbolic
/// analyses (solvers::IpoptSession: same pattern, same factorisations, same results).
class IdentifySweepWorker : public solvers::SweepWorker {
 public:
  IdentifySweepWorker(const IdentifyInput& input, const solvers::IpoptSolverOptions& options,
                      const MethodOptions& method_options) {
    solvers::IpoptSolverOptions quiet = options;
    quiet.progress = nullptr;
    problem_ = MakeIdentifyProblem(input);
    session_ = MakeMethodSession(input.identify.method, *problem_, quiet, method_options);
    nlp_ = &session_->nlp();
  }

  const core::Nlp& nlp() const { return *nlp_; }

  solvers::SweepRun Run(int index, const std::vector<double>& start) override {
    // Workers run in forked processes (or on other ranks): their events could not reach the
    // caller's observer, and the run's record carries what they would say.
    // The runs share MUMPS's analyses of their matrices (the same patterns from every start).
    const solvers::IpoptSession::Scope scope(ipopt_session_);
    const MethodResult m = session_->Solve(start, SilentObserver());
    solvers::SweepRun run;
    run.index = index;
    run.status = m.report.status;
    run.message = m.report.message;
    run.success = m.converged;
    run.iterations = m.report.iterations;
    run.objective = m.report.objective;
    run.final_weights = m.weights;
    run.rmsd_mm = m.x.empty() ? std::nan("")
                              : problem_->RmsdMm(problem_->reaching().Extract(m.x.data()));
    return run;
  }

 private:
  std::unique_ptr<formulation::IdentifyProblem> problem_;
  std::unique_ptr<MethodSession> session_;
  const core::Nlp* nlp_ = nullptr;
  solvers::IpoptSession ipopt_session_;
};

TimeStats Stats(std::vector<double> v) {
  TimeStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  const std::size_t n = v.size();
  s.count = static_cast<int>(n);
  s.mean = sum / n;
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.min = v.front();
  s.max = v.back();
  return s;
}

/// The run's line for a terminal: status, D, RMSD, final weights.
std::string RunDetail(const solvers::SweepRun& r) {
  char head[160];
  std::snprintf(head, sizeof head, "run %d: %s, D = %.6g mm², RMSD %.4g mm, weights", r.index,
                r.status.c_str(), r.objective, r.rmsd_mm);
  std::string line = head;
  for (double w : r.final_weights) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.6f", w);
    line += buf;
  }
  return line;
}

/// Counts, status, message and times of the finished runs.
void Summarise(const solvers::SweepOutcome& outcome, double cluster_tolerance, SweepResult* r) {
  r->runs = outcome.runs;
  r->solutions = solvers::ClusterSweepSolutions(outcome.runs, cluster_tolerance);
  std::vector<double> seconds, seconds_ok;
  for (const auto& run : outcome.runs) {
    r->succeeded += run.success;
    r->iterations += run.iterations;
    // A crashed run's time is how long it ran until it died, not a time per run.
    if (run.status == solvers::status::kWorkerCrashed) {
      ++r->crashed;
      continue;
    }
    seconds.push_back(run.seconds);
    r->timing.solver_s += run.seconds;
    if (run.success) seconds_ok.push_back(run.seconds);
  }
  r->timing.per_run = Stats(seconds);
  r->timing.per_solved_run = Stats(seconds_ok);
  r->timing.wall_s = outcome.wall_s;
  r->done = static_cast<int>(outcome.runs.size());
  r->resumed = outcome.resumed;
  r->completed = outcome.completed;
  r->retried = outcome.retried;
  r->stopped = outcome.stopped;
  r->workers = outcome.workers;
  r->interrupt_signal = outcome.interrupt_signal;
  r->status = r->complete() && r->succeeded == r->done ? "solved"
              : r->succeeded > 0                       ? "partially_solved"
                                                       : "failed";
  const std::size_t k = r->solutions.size();
  r->message = std::to_string(r->succeeded) + " of " + std::to_string(r->done) +
               " runs solved, " + std::to_string(k) + " distinct solution" +
               (k == 1 ? "" : "s") +
               (r->interrupted() ? "; interrupted by " + solvers::InterruptName(r->interrupt_signal)
                                 : "") +
               (r->complete() ? "" : "; the sweep is incomplete (--resume continues it)");
}

}  // namespace

SweepResult Sweep(const IdentifyInput& input, const std::vector<std::vector<double>>& starts,
                  const SweepOptions& options, SweepObserver& observer) {
  const Clock::time_point t_begin = Clock::now();
  SweepResult result;
  result.total = static_cast<int>(starts.size());
  result.mode = options.mpi ? "mpi" : "processes";
  for (const auto& c : input.spec.costs) result.terms.push_back(c.name);
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(input.spec);
  MethodOptions method_options = MethodOptionsFromSpec(input.identify.method, input.identify);
  for (const auto& [name, value] : options.method_options) method_options[name] = value;
  method_options = ResolveMethodOptions(input.identify.method, method_options);  // throws

  // Workers; the first one's set-up time and NLP size go into the result.
  std::mutex info_mutex;
  double setup_s = -1.0;
  auto factory = [&](int w) -> std::unique_ptr<solvers::SweepWorker> {
    const Clock::time_point t0 = Clock::now();
    auto worker = std::make_unique<IdentifySweepWorker>(input, solver_options, method_options);
    std::lock_guard<std::mutex> lock(info_mutex);
    if (setup_s < 0.0 || w == 0) {
      setup_s = Seconds(t0);
      const core::Nlp& nlp = worker->nlp();
      result.has_nlp = true;
      result.nlp.variables = nlp.num_variables();
      result.nlp.constraints = nlp.num_constraints();
      result.nlp.jacobian_nnz = static_cast<long>(nlp.JacobianPattern().nnz());
      result.nlp.hessian_nnz = static_cast<long>(nlp.HessianPattern().nnz());
    }
    return worker;
  };
  auto warn = [&](const std::string& text) {
    result.warnings.push_back(text);
    observer.OnWarning(text);
  };

  solvers::SweepOptions sopts;
  sopts.jobs = std::max(1, options.workers);
  sopts.finished = options.finished;
  sopts.max_attempts = options.max_attempts;
  sopts.stop_after = options.stop_after;
  sopts.note = warn;
  sopts.progress = [&observer](const solvers::SweepProgress& p) { observer.OnSweepProgress(p); };
  const int total = result.total;
  sopts.on_finished = [&observer, total](const solvers::SweepRun& run) {
    observer.OnSweepRecord(run);
    RunEvent event;
    event.index = run.index;
    event.total = total;
    event.status = run.status;
    event.objective = run.objective;
    event.seconds = run.seconds;
    event.detail = RunDetail(run);
    observer.OnRun(event);
  };
  const solvers::SweepOutcome outcome = options.mpi ? solvers::RunSweepMpi(starts, factory, sopts)
                                                    : solvers::RunSweep(starts, factory, sopts);
  if (!outcome.root) {  // MPI ranks ≠ 0: the coordinator has the results
    result.root = false;
    result.refused_status = outcome.refused_status;
    return result;
  }
  // Under MPI, rank 0 only hands out runs and builds no problem: build one worker here (set-up
  // only, no solve) so that the NLP's sizes and a set-up time are known in every mode.
  if (!result.has_nlp) {
    try {
      factory(0);
    } catch (const std::exception& e) {
      warn(std::string("the NLP's sizes are not in result.json: ") + e.what());
    }
  }
  Summarise(outcome, options.cluster_tolerance, &result);
  result.timing.setup_s = std::max(0.0, setup_s);
  result.timing.total_s = Seconds(t_begin);
  return result;
}

}  // namespace invoc::pipeline
