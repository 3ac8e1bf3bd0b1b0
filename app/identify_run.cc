// The identify run shared by `invoc identify` and `invoc pipeline` (see identify_run.h).
#include "app/identify_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "report/result_files.h"
#include "formulation/identifiability.h"
#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/bilevel_nested.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Progress lines for every kEvery-th Ipopt iteration of the KKT solve (and the last one).
constexpr int kEvery = 5;

void PrintIteration(const solvers::IterationInfo& it) {
  std::printf("%6d%c %15.8e %11.3e %11.3e\n", it.iteration, it.restoration ? 'r' : ' ',
              it.objective, it.inf_pr, it.inf_du);
  std::fflush(stdout);
}

/// Joints of the identified motion outside the model's ranges: the KKT lower level has no
/// bounds (docs/method.md), so they are checked afterwards.
std::vector<std::string> RangeCheck(const formulation::Motion& m, const models::ArmModel& model) {
  std::vector<std::string> warnings;
  const auto names = model.ActiveJointNames();
  const auto lo = model.LowerLimits(), hi = model.UpperLimits();
  for (std::size_t j = 0; j < names.size(); ++j) {
    int first = -1, last = -1;
    double worst = 0.0;
    for (std::size_t k = 0; k < m.q.size(); ++k) {
      const double q = m.q[k][j];
      const double v = std::max(lo[j] - q, q - hi[j]);
      if (v > 1e-9) {
        if (first < 0) first = static_cast<int>(k);
        last = static_cast<int>(k);
        worst = std::max(worst, v);
      }
    }
    if (first < 0) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "joint %s leaves its range [%.4g, %.4g] rad at nodes %d-%d (by up to %.3g rad)",
                  names[j].c_str(), lo[j], hi[j], first, last, worst);
    warnings.push_back(buf);
  }
  return warnings;
}

}  // namespace

nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i)
    j[names[i]] = std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json(nullptr);
  return j;
}

formulation::IdentifiabilityReport IdentifiabilityOrWarning(core::BlockNlp& llp, const std::vector<double>& x,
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

nlohmann::json IdentifiabilityJson(const formulation::IdentifiabilityReport& r) {
  nlohmann::json j;
  j["terms"] = r.terms;
  j["variables"] = r.variables;
  j["constraints"] = r.constraints;
  j["constraint_rank"] = r.constraint_rank;
  j["gradient_norms"] = TermMap(r.terms, r.gradient_norms);
  j["projected_gradient_norms"] = TermMap(r.terms, r.projected_norms);
  j["singular_values"] = r.singular_values;
  j["simplex_singular_values"] = r.simplex_singular_values;
  j["condition_number"] =
      std::isfinite(r.condition_number) ? nlohmann::json(r.condition_number) : nlohmann::json(nullptr);
  j["weak_direction"] = TermMap(r.terms, r.weak_direction);
  j["cosines"] = r.cosines;
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.indistinguishable)
    pairs.push_back({{"terms", {r.terms[p.a], r.terms[p.b]}}, {"cos", p.cos}, {"reason", p.reason}});
  j["indistinguishable"] = pairs;
  j["warnings"] = r.warnings;
  return j;
}

IdentifyRunSummary RunIdentification(const pipeline::IdentifyInput& in, const IdentifyRunOptions& ro) {
  const Clock::time_point t_begin = ro.started;
  const dsl::ProblemSpec& spec = in.spec;
  const models::ArmModel& model = in.model;
  const pipeline::IdentifyEndpoints& ends = in.endpoints;
  const formulation::IdentifySpec& ispec = in.problem;
  const std::vector<double>& w0 = in.initial_weights;
  const dsl::IdentifySpec& id = in.identify;
  const models::Recording& recording = in.recording;

  // --- set-up: the lower level and the distance functions -----------------------------------
  const Clock::time_point t_setup = Clock::now();
  std::unique_ptr<formulation::IdentifyProblem> problem = pipeline::MakeIdentifyProblem(in);
  double setup_s = Seconds(t_setup, Clock::now());
  formulation::ReachingProblem& reaching = problem->reaching();
  core::BlockNlp& llp = reaching.transcription().nlp();
  const std::vector<std::string> names = reaching.term_names();

  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  if (!ro.quiet) {
    std::printf("invoc identify %s: model %s, %d intervals (%s), T = %g s, method %s, distance %s"
                "%s\n",
                ro.file.c_str(), model.name.c_str(), ispec.llp.intervals,
                core::SchemeName(ispec.llp.scheme), ispec.llp.duration, id.method.c_str(),
                id.distance.c_str(), id.match_elbow ? " (hand and elbow)" : "");
    std::printf("recording: %s, %zu samples; start and goal from %s", ro.recording_name.c_str(),
                recording.t.size(), ends.from.c_str());
    if (ends.from == "inverse kinematics") std::printf(" (error %.3g mm)", ends.ik_error_mm);
    std::printf("\ninitial weights:");
    for (std::size_t i = 0; i < names.size(); ++i) std::printf(" %s %.4g", names[i].c_str(), w0[i]);
    std::printf("\n");
  }

  // --- solve ---------------------------------------------------------------------------------
  solvers::SolveReport report;  // the upper-level report (KKT) or a synthesis (nested)
  std::vector<double> w = w0, x, lambda;
  nlohmann::json method_json;
  double solver_s = 0.0, evaluations_s = 0.0;
  bool converged = false;
  if (id.method == "kkt") {
    std::shared_ptr<core::BlockNlp> kkt;
    double kkt_setup_s = 0.0;
    solvers::IpoptSolverOptions upper_options = solver_options;
    solvers::IterationInfo last;
    bool last_printed = false;
    if (!ro.quiet) {
      upper_options.progress = [&last, &last_printed](const solvers::IterationInfo& it) {
        last = it;
        last_printed = it.iteration % kEvery == 0;
        if (last_printed) PrintIteration(it);
        return true;
      };
    }
    const auto result = solvers::SolveBilevelKkt(
        llp,
        [&](const std::vector<double>& lx, const std::vector<double>& ll) {
          const Clock::time_point t0 = Clock::now();
          kkt = problem->BuildKkt(lx, ll);
          kkt_setup_s = Seconds(t0, Clock::now());
          if (!ro.quiet)
            std::printf("KKT NLP: %d variables, %d constraints, built in %.4f s\n"
                        "  iter       objective      inf_pr      inf_du\n",
                        kkt->num_variables(), kkt->num_constraints(), kkt_setup_s);
          return std::static_pointer_cast<core::Nlp>(kkt);
        },
        solver_options, upper_options);
    if (!ro.quiet && !last_printed && result.upper.iterations > 0) PrintIteration(last);
    setup_s += kkt_setup_s;
    report = result.upper;
    solver_s = result.lower.timing.solver_s + result.upper.timing.solver_s;
    evaluations_s =
        result.lower.timing.function_evaluations_s + result.upper.timing.function_evaluations_s;
    const core::KktLayout& layout = problem->layout();
    method_json["lower_level"] = {{"status", result.lower.status},
                                  {"iterations", result.lower.iterations},
                                  {"objective", result.lower.objective},
                                  {"total_s", result.lower.timing.total_s}};
    method_json["kkt_setup_s"] = kkt_setup_s;
    if (!report.x.empty() && kkt) {
      w = problem->Weights(report.x);
      x = problem->LlpSolution(report.x);
      lambda.assign(report.x.begin() + layout.lambda_offset(),
                    report.x.begin() + layout.lambda_offset() + layout.num_llp_constraints);
      // max |∇ₓL| over the stationarity rows of the KKT NLP at the solution.
      std::vector<double> g(kkt->num_constraints());
      kkt->Constraints(report.x.data(), g.data());
      double residual = 0.0;
      for (int r = 0; r < layout.num_llp_variables; ++r)
        residual = std::max(residual, std::abs(g[layout.stationarity_row() + r]));
      method_json["stationarity_residual"] = residual;
    } else {
      x = result.lower.x;
      method_json["stationarity_residual"] = nullptr;
    }
    converged = report.solved();
  } else {
    solvers::NestedOptions nopts;
    nopts.use_gradient = id.method == "nested-gradient";
    nopts.algorithm = id.nlopt_algorithm;
    nopts.max_evaluations = id.max_evaluations;
    nopts.max_time_s = id.max_time > 0 ? id.max_time : 0.0;
    nopts.inner = solver_options;
    if (!ro.quiet) {
      std::printf("  eval        D (mm²)  weights\n");
      nopts.progress = [](int k, const std::vector<double>& wk, double d) {
        std::printf("%6d %14.6e ", k, d);
        for (double v : wk) std::printf(" %.5f", v);
        std::printf("\n");
        std::fflush(stdout);
      };
    }
    const solvers::NestedResult res = solvers::SolveNested(
        llp, [&](const std::vector<double>& xv, std::vector<double>* g) {
          return problem->Distance(xv, g);
        },
        w0, nopts);
    if (res.status == solvers::status::kInvalidOption && res.evaluations == 0)
      throw spec.ErrorAt(id.where, "identify.nlopt_algorithm: " + res.message);
    report = res.inner;
    report.status = res.status;
    report.message = res.message;
    report.iterations = res.evaluations;
    report.objective = res.objective;
    if (!res.weights.empty()) w = res.weights;
    x = res.inner.x;
    lambda = res.inner.lambda;
    solver_s = res.inner_s + res.hypergradient_s;
    evaluations_s = res.inner.timing.function_evaluations_s;
    method_json["algorithm"] = nopts.algorithm.empty()
                                   ? solvers::DefaultNloptAlgorithm(nopts.use_gradient)
                                   : nopts.algorithm;
    method_json["evaluations"] = res.evaluations;
    method_json["inner_failures"] = res.inner_failures;
    method_json["inner_s"] = res.inner_s;
    method_json["hypergradient_s"] = res.hypergradient_s;
    converged = res.status == "solved" && res.inner_failures == 0;
  }
  if (x.empty()) {  // nothing converged: report the initial guess
    x.resize(llp.num_variables());
    llp.InitialGuess(x.data());
  }
  // Ctrl-C or SIGTERM stopped a solve (the lower level, the KKT NLP or an inner solve): say so,
  // whatever word the method made of the stopped solve; the last iterate is written.
  if (solvers::Interrupted() && !converged && report.status != solvers::status::kInterrupted) {
    report.message = "interrupted by " + solvers::InterruptName(solvers::InterruptSignal()) +
                     " (" + report.status + ": " + report.message + ")";
    report.status = solvers::status::kInterrupted;
  }

  // --- what the solution means ---------------------------------------------------------------
  const formulation::Motion motion = reaching.Extract(x.data());
  const double rmsd_mm = problem->RmsdMm(motion);
  const std::vector<std::string> range_warnings = RangeCheck(motion, model);

  const Clock::time_point t_ident = Clock::now();
  llp.SetWeights(w);
  bool ident_ok = true;
  const formulation::IdentifiabilityReport ident = IdentifiabilityOrWarning(llp, x, w, names, &ident_ok);
  const double ident_s = Seconds(t_ident, Clock::now());

  // Each term alone (w = eᵢ): its own forward optimum and that optimum's RMSD (Fig. 7).
  const Clock::time_point t_single = Clock::now();
  std::vector<double> single_rmsd(names.size());
  nlohmann::json single_status = nlohmann::json::object();
  {
    solvers::IpoptSolverOptions single_options = solver_options;
    single_options.progress = nullptr;
    const solvers::IpoptSolver solver(single_options);
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::vector<double> e(names.size(), 0.0);
      e[i] = 1.0;
      llp.SetWeights(e);
      const solvers::SolveReport s = solver.Solve(llp);
      single_rmsd[i] = s.x.empty() ? std::nan("") : problem->RmsdMm(reaching.Extract(s.x.data()));
      single_status[names[i]] = s.status;
    }
    llp.SetWeights(w);
  }
  const double single_s = Seconds(t_single, Clock::now());

  report::ResultTiming timing;
  timing.setup_s = setup_s;
  timing.solver_s = solver_s;
  timing.function_evaluations_s = evaluations_s;
  timing.total_s = Seconds(t_begin, Clock::now());

  nlohmann::json result = report::ResultJson(report, names, w, timing);
  result["timing"]["identifiability_s"] = ident_s;
  result["timing"]["single_terms_s"] = single_s;
  result["command"] = "identify";
  result["file"] = ro.file;
  result["method"] = id.method;
  result["distance"] = id.distance;
  result["match_elbow"] = id.match_elbow;
  result["rmsd_mm"] = rmsd_mm;
  result["initial_weights"] = TermMap(names, w0);
  result["fit_residual_mm"] = problem->fit_residual_mm();
  result["smoothing"] = {{"degree", in.smoothing.degree},
                         {"rest_ends", id.smoothing_rest_ends},
                         {"residual_mm", in.smoothing.residual_mm}};
  result["single_term_rmsd_mm"] = TermMap(names, single_rmsd);
  result["single_term_status"] = single_status;
  result["term_values"] = TermMap(names, reaching.NormalizedTermValues(x.data()));
  result["references"] = TermMap(names, reaching.references());
  for (auto it = method_json.begin(); it != method_json.end(); ++it) result[it.key()] = *it;
  result["lower_nlp"] = {{"variables", llp.num_variables()},
                         {"constraints", llp.num_constraints()},
                         {"jacobian_nnz", static_cast<long>(llp.JacobianPattern().nnz())},
                         {"hessian_nnz", static_cast<long>(llp.HessianPattern().nnz())}};
  if (id.method != "kkt") result["nlp"] = result["lower_nlp"];
  result["range_check"] = {{"ok", range_warnings.empty()}, {"warnings", range_warnings}};
  result["identifiability"] = IdentifiabilityJson(ident);
  if (!ident_ok) result["identifiability"]["status"] = "failed";
  std::vector<std::string> warnings = range_warnings;
  warnings.insert(warnings.end(), ident.warnings.begin(), ident.warnings.end());
  result["warnings"] = warnings;
  result["model"] = model.name;
  result["scheme"] = core::SchemeName(ispec.llp.scheme);
  result["intervals"] = ispec.llp.intervals;
  result["duration"] = ispec.llp.duration;
  result["regularization"] = ispec.llp.regularization;
  result["joint_names"] = model.ActiveJointNames();
  result["start_q"] = reaching.start_q();
  result["goal_q"] = reaching.goal_q();
  result["endpoints_from"] = ends.from;
  result["recording"] = {{"file", ro.recording_name},
                         {"samples", recording.t.size()},
                         {"elbow", !recording.elbow.empty()},
                         {"duration", recording.t.back() - recording.t.front()}};

  const fs::path& out = ro.out;
  const std::string label = fs::path(ro.file).filename().string();
  char title[160];
  std::snprintf(title, sizeof title, "%s: recorded and identified paths (RMSD %.3g mm, %s)",
                label.c_str(), rmsd_mm, report.status.c_str());
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", report::TrajectoryCsv(motion, model.ActiveJointNames())},
      {"paths.svg", report::PathsFigureSvg(recording, motion, title)},
      {"single_terms.svg", report::SingleTermsSvg(names, single_rmsd, rmsd_mm, label)}};
  report::WriteResultSet(out, std::move(files), result);

  if (!ro.quiet) {
    std::printf("status: %s%s%s\n", report.status.c_str(), report.message.empty() ? "" : " — ",
                report.message.c_str());
    std::printf("weights:");
    for (std::size_t i = 0; i < names.size(); ++i) std::printf(" %s %.6f", names[i].c_str(), w[i]);
    std::printf("\nRMSD: %.4g mm (path fit residual %.3g mm)", rmsd_mm, problem->fit_residual_mm());
    if (method_json.contains("stationarity_residual") &&
        method_json["stationarity_residual"].is_number())
      std::printf("   stationarity residual: %.2e",
                  method_json["stationarity_residual"].get<double>());
    std::printf("\nsingle terms (RMSD mm):");
    for (std::size_t i = 0; i < names.size(); ++i)
      std::printf(" %s %.4g", names[i].c_str(), single_rmsd[i]);
    std::printf("\nidentifiability: condition number on the simplex %.3g, weakest direction",
                ident.condition_number);
    for (std::size_t i = 0; i < ident.weak_direction.size(); ++i)
      std::printf(" %s %+.3f", names[i].c_str(), ident.weak_direction[i]);
    std::printf("\n");
    for (const std::string& wmsg : warnings) std::printf("warning: %s\n", wmsg.c_str());
    std::printf("%s: %d   objective: %.10g\n", id.method == "kkt" ? "iterations" : "evaluations",
                report.iterations, report.objective);
    std::printf(
        "time: total %.4f s (setup %.4f s, solver %.4f s, function evaluations %.4f s)\n",
        timing.total_s, timing.setup_s, timing.solver_s, timing.function_evaluations_s);
    std::printf("nlp: %d variables, %d constraints, Jacobian nnz %ld, Hessian nnz %ld\n",
                report.nlp.variables, report.nlp.constraints, report.nlp.jacobian_nnz,
                report.nlp.hessian_nnz);
    std::printf("wrote %s/{result.json, trajectory.csv, paths.svg, single_terms.svg}\n",
                out.string().c_str());
  }
  IdentifyRunSummary summary;
  summary.status = report.status;
  summary.converged = converged;
  summary.terms = names;
  summary.weights = w;
  summary.rmsd_mm = rmsd_mm;
  summary.iterations = report.iterations;
  summary.total_s = timing.total_s;
  summary.result = result;
  return summary;
}

}  // namespace invoc::app
