// The identification use case (see identify.h).
#include "pipeline/identify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "formulation/motion_limits.h"
#include "pipeline/weight_bootstrap.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The header lines of the terminal, as stage events.
void AnnounceStart(const IdentifyInput& in, const IdentifyResult& r, Observer& observer) {
  const formulation::IdentifySpec& ispec = in.problem;
  const dsl::IdentifySpec& id = in.identify;
  char line[1024];
  std::snprintf(line, sizeof line,
                "invoc identify %s: model %s, %d intervals (%s), T = %g s, method %s, distance %s%s",
                r.file.c_str(), in.model.name.c_str(), ispec.llp.intervals,
                core::SchemeName(ispec.llp.scheme), ispec.llp.duration, r.method.c_str(),
                id.distance.c_str(), id.match_elbow ? " (hand and elbow)" : "");
  observer.OnStage("identify", line);
  std::string text = "recording: " + r.recording_name + ", " +
                     std::to_string(in.recording.t.size()) + " samples; start and goal from " +
                     in.endpoints.from;
  if (in.endpoints.from == "inverse kinematics") {
    std::snprintf(line, sizeof line, " (error %.3g mm)", in.endpoints.ik_error_mm);
    text += line;
  }
  observer.OnStage("recording", text);
  if (in.trimmed) {  // identify.trim: one line, the window and what was dropped
    const problems::MotionWindow& w = in.window;
    std::snprintf(line, sizeof line,
                  "trim: motion from %.3f s to %.3f s (hand speed above %.3g m/s, %.0f %% of "
                  "its peak %.3g m/s); %zu samples dropped before, %zu after",
                  w.onset_t, w.offset_t, w.threshold, 100.0 * w.threshold / w.peak_speed,
                  w.peak_speed, w.dropped_before(), w.dropped_after());
    observer.OnStage("trim", line);
  }
  text = "initial weights:";
  for (std::size_t i = 0; i < r.terms.size(); ++i) {
    std::snprintf(line, sizeof line, " %s %.4g", r.terms[i].c_str(), r.initial_weights[i]);
    text += line;
  }
  observer.OnStage("initial weights", text);
}

/// Each term alone (w = eᵢ): its own forward optimum and that optimum's RMSD (Fig. 7). Serially,
/// after the rest: a helper process that solved them beside the identifiability and uncertainty
/// work (a thread cannot: Debian's sequential MUMPS is not thread-safe, solvers/sweep.h) was
/// measured and not kept — with the shared analyses the three solves take 17–56 ms of a
/// 0.2–0.5 s B1 identify, 130–145 ms of 0.7–0.9 s on the human arm, and the fork, the
/// copy-on-write faults and the wait cost as much as the overlap saved (docs/benchmarks.md).
void SingleTerms(formulation::IdentifyProblem& problem, const solvers::IpoptSolverOptions& options,
                 IdentifyResult* r) {
  formulation::ReachingProblem& reaching = problem.reaching();
  core::BlockNlp& llp = reaching.transcription().nlp();
  const std::size_t n = r->terms.size();
  r->single_term_rmsd_mm.assign(n, 0.0);
  r->single_term_status.assign(n, "");
  solvers::IpoptSolverOptions single_options = options;
  single_options.progress = nullptr;
  const solvers::IpoptSolver solver(single_options);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> e(n, 0.0);
    e[i] = 1.0;
    llp.SetWeights(e);
    const solvers::SolveReport s = solver.Solve(llp);
    r->single_term_rmsd_mm[i] =
        s.x.empty() ? std::nan("") : problem.RmsdMm(reaching.Extract(s.x.data()));
    r->single_term_status[i] = s.status;
  }
  llp.SetWeights(r->weights);
}

}  // namespace

formulation::IdentifiabilityReport IdentifiabilityOrWarning(core::BlockNlp& llp,
                                                            const std::vector<double>& x,
                                                            const std::vector<double>& weights,
                                                            const std::vector<std::string>& terms,
                                                            bool* ok) {
  *ok = true;
  try {
    return formulation::AnalyzeIdentifiability(llp, x, weights, terms);
  } catch (const std::exception& e) {
    *ok = false;
    formulation::IdentifiabilityReport failed;
    failed.warnings.push_back(std::string("identifiability report failed: ") + e.what());
    return failed;
  }
}

IdentifyResult Identify(const IdentifyInput& in, const IdentifyOptions& options,
                        Observer& observer) {
  IdentifyResult r;
  r.file = options.file;
  r.recording_name = !options.recording_name.empty() ? options.recording_name
                     : !in.recording_name.empty()    ? in.recording_name
                     : in.spec.source                ? in.spec.source->file
                                                     : std::string();
  r.method = options.method.empty() ? in.identify.method : options.method;
  const MethodInfo* info = FindMethod(r.method);
  if (!info) ResolveMethodOptions(r.method, {});  // throws: unknown method, with the known ones
  r.count_word = info->count_word;
  r.solves_lower_level = info->solves_lower_level;
  MethodOptions method_options = MethodOptionsFromSpec(r.method, in.identify);
  for (const auto& [name, value] : options.method_options) method_options[name] = value;

  // --- set-up: the lower level and the distance functions -----------------------------------
  const Clock::time_point t_setup = Clock::now();
  std::unique_ptr<formulation::IdentifyProblem> problem = MakeIdentifyProblem(in);
  r.timing.setup_s = Seconds(t_setup, Clock::now());
  formulation::ReachingProblem& reaching = problem->reaching();
  core::BlockNlp& llp = reaching.transcription().nlp();
  r.terms = reaching.term_names();
  r.initial_weights = in.initial_weights;
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(in.spec);
  AnnounceStart(in, r, observer);

  // --- solve ---------------------------------------------------------------------------------
  // Every Ipopt solve of identify shares MUMPS's analysis of its pattern (solvers::IpoptSession):
  // the lower level's start, the kkt method's verifying re-solve, the weights' uncertainty
  // re-solve and the single terms are one pattern, analysed once.
  solvers::IpoptSession ipopt_session;
  const solvers::IpoptSession::Scope ipopt_scope(ipopt_session);
  std::unique_ptr<MethodSession> session =
      MakeMethodSession(r.method, *problem, solver_options, method_options);
  MethodResult m = session->Solve(in.initial_weights, observer);
  if (!m.option_error.empty()) throw in.spec.ErrorAt(in.identify.where, m.option_error);
  r.report = std::move(m.report);
  r.converged = m.converged;
  r.weights = m.weights.empty() ? in.initial_weights : m.weights;
  r.x = !m.x.empty() ? m.x : m.x_last;
  r.method_figures = std::move(m.figures);
  r.timing.setup_s += m.setup_s;
  r.timing.solver_s = m.solver_s;
  r.timing.function_evaluations_s = m.function_evaluations_s;
  if (r.x.empty()) {  // nothing converged: report the initial guess
    r.x.resize(llp.num_variables());
    llp.InitialGuess(r.x.data());
  }
  // Ctrl-C or SIGTERM stopped a solve (the lower level, the KKT NLP or an inner solve): say so,
  // whatever word the method made of the stopped solve; the last iterate is reported.
  solvers::SolveReport& report = r.report;
  if (solvers::Interrupted() && !r.converged && report.status != solvers::status::kInterrupted) {
    report.message = "interrupted by " + solvers::InterruptName(solvers::InterruptSignal()) +
                     " (" + report.status + ": " + report.message + ")";
    report.status = solvers::status::kInterrupted;
  }

  // --- what the solution means ---------------------------------------------------------------
  r.motion = reaching.Extract(r.x.data());
  r.rmsd_mm = problem->RmsdMm(r.motion);
  r.rmsd_time_mm = r.rmsd_mm;
  r.rmsd_arclength_mm = problem->RmsdArcLengthMm(r.motion);
  r.fit_residual_mm = problem->fit_residual_mm();
  // Every limit of the model and the file, kept by the lower level or not (a lower level
  // without limits is the paper's problem: its motion may break them).
  r.limits = formulation::CheckMotionLimits(reaching, r.x.data(), in.problem.llp);
  r.range_warnings = r.limits.warnings;
  r.method_warnings = std::move(m.warnings);

  const Clock::time_point t_ident = Clock::now();
  llp.SetWeights(r.weights);
  r.identifiability =
      IdentifiabilityOrWarning(llp, r.x, r.weights, r.terms, &r.identifiability_ok);
  r.timing.identifiability_s = Seconds(t_ident, Clock::now());

  // The weights' confidence region at the solution (pipeline/weight_uncertainty.h): one
  // lower-level re-solve and one factorisation.
  const Clock::time_point t_unc = Clock::now();
  if (r.converged) {
    WeightUncertaintyOptions unc;
    unc.hand_noise_mm = in.identify.noise_hand_mm;
    unc.elbow_noise_mm = in.identify.noise_elbow_mm;
    unc.smoothing_degree = in.smoothing.degree;
    unc.smoothing_rest_ends = in.identify.smoothing_rest_ends;
    unc.solver = solver_options;
    unc.prior_hessian = formulation::NegLogPriorHessian(in.problem.prior, r.weights);
    r.weight_uncertainty = AnalyzeWeightUncertainty(*problem, in.recording, r.weights, r.x, unc,
                                                    r.identifiability.weak_direction);
    llp.SetWeights(r.weights);
  } else {
    r.weight_uncertainty.error = "the identification did not converge";
  }
  r.timing.weight_uncertainty_s = Seconds(t_unc, Clock::now());

  const Clock::time_point t_single = Clock::now();
  if (in.identify.single_terms) {
    SingleTerms(*problem, solver_options, &r);
  } else {
    r.single_term_rmsd_mm.assign(r.terms.size(), std::nan(""));
    r.single_term_status.assign(r.terms.size(), "skipped");
  }
  r.timing.single_terms_s = Seconds(t_single, Clock::now());

  // The parametric bootstrap, when asked for: the check of the linearised region.
  std::vector<std::string> bootstrap_warnings;
  if (options.bootstrap) {
    const Clock::time_point t_boot = Clock::now();
    if (r.weight_uncertainty.ok) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "%d replicas of the identified motion with fresh noise (hand %.3g mm), "
                    "%d worker%s",
                    options.bootstrap->replicas, r.weight_uncertainty.hand_noise_mm,
                    options.bootstrap->jobs, options.bootstrap->jobs == 1 ? "" : "s");
      if (options.bootstrap->mpi)
        std::snprintf(line, sizeof line,
                      "%d replicas of the identified motion with fresh noise (hand %.3g mm), "
                      "on the MPI ranks",
                      options.bootstrap->replicas, r.weight_uncertainty.hand_noise_mm);
      observer.OnStage("bootstrap", line);
      r.bootstrap = BootstrapWeights(in, r, *options.bootstrap, observer);
      if (r.bootstrap->root)  // MPI ranks ≠ 0 hold no cloud
        bootstrap_warnings = BootstrapWarnings(*r.bootstrap, r.weight_uncertainty);
    } else {
      r.bootstrap_error = "the linearised region is not available (" +
                          r.weight_uncertainty.error + ")";
      bootstrap_warnings.push_back("bootstrap not run: " + r.bootstrap_error);
    }
    r.timing.bootstrap_s = Seconds(t_boot, Clock::now());
  }

  r.term_values = reaching.NormalizedTermValues(r.x.data());
  r.references = reaching.references();
  r.start_q = reaching.start_q();
  r.goal_q = reaching.goal_q();
  r.lower_nlp.variables = llp.num_variables();
  r.lower_nlp.constraints = llp.num_constraints();
  r.lower_nlp.jacobian_nnz = static_cast<long>(llp.JacobianPattern().nnz());
  r.lower_nlp.hessian_nnz = static_cast<long>(llp.HessianPattern().nnz());
  r.warnings = r.range_warnings;
  r.warnings.insert(r.warnings.end(), r.method_warnings.begin(), r.method_warnings.end());
  r.warnings.insert(r.warnings.end(), r.identifiability.warnings.begin(),
                    r.identifiability.warnings.end());
  r.warnings.insert(r.warnings.end(), r.weight_uncertainty.warnings.begin(),
                    r.weight_uncertainty.warnings.end());
  r.warnings.insert(r.warnings.end(), bootstrap_warnings.begin(), bootstrap_warnings.end());
  for (const std::string& w : r.warnings) observer.OnWarning(w);
  r.timing.total_s = Seconds(options.started, Clock::now());
  return r;
}

}  // namespace invoc::pipeline
