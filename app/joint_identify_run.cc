// The joint identification of several recordings (see joint_identify_run.h).
#include "app/joint_identify_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "report/result_files.h"
#include "formulation/joint_identify_problem.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// √(mean of squares): the RMSD over all members' nodes (every member has N + 1 nodes).
double RootMeanSquare(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / v.size());
}

}  // namespace

IdentifyRunSummary RunJointIdentification(const std::vector<pipeline::IdentifyInput>& inputs,
                                          const std::vector<std::string>& names,
                                          int representative, const IdentifyRunOptions& ro) {
  if (inputs.empty()) throw std::invalid_argument("RunJointIdentification: no members");
  const pipeline::IdentifyInput& first = inputs[0];
  const dsl::ProblemSpec& spec = first.spec;
  const Clock::time_point t_setup = Clock::now();
  std::vector<formulation::IdentifySpec> specs;
  for (const pipeline::IdentifyInput& in : inputs) specs.push_back(in.problem);
  std::unique_ptr<formulation::JointIdentifyProblem> problem;
  try {
    problem = std::make_unique<formulation::JointIdentifyProblem>(specs);
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(spec.root_where, e.what());
  }
  double setup_s = Seconds(t_setup, Clock::now());
  core::BlockNlp& llp = problem->llp();
  const std::vector<std::string> terms = problem->member(0).reaching().term_names();
  const int m = problem->size();

  // --- solve: the stacked lower level at the initial weights, then the joint KKT NLP --------
  const solvers::IpoptSolverOptions options = dsl::MakeSolverOptions(spec);
  double kkt_setup_s = 0.0;
  std::shared_ptr<core::BlockNlp> kkt;
  const auto result = solvers::SolveBilevelKkt(
      llp,
      [&](const std::vector<double>& lx, const std::vector<double>& ll) {
        const Clock::time_point t0 = Clock::now();
        kkt = problem->BuildKkt(lx, ll);
        kkt_setup_s = Seconds(t0, Clock::now());
        return std::static_pointer_cast<core::Nlp>(kkt);
      },
      options, options);
  setup_s += kkt_setup_s;
  const solvers::SolveReport& report = result.upper;
  std::vector<double> w = first.initial_weights, x = result.lower.x;
  double stationarity = std::nan("");
  if (!report.x.empty() && kkt) {
    w = problem->Weights(report.x);
    x = problem->LlpSolution(report.x);
    const core::KktLayout& layout = problem->layout();
    std::vector<double> g(kkt->num_constraints());
    kkt->Constraints(report.x.data(), g.data());
    stationarity = 0.0;
    for (int r = 0; r < layout.num_llp_variables; ++r)
      stationarity = std::max(stationarity, std::abs(g[layout.stationarity_row() + r]));
  }
  if (x.empty()) {
    x.resize(llp.num_variables());
    llp.InitialGuess(x.data());
  }
  const bool converged = report.solved();

  // --- what the solution means ---------------------------------------------------------------
  std::vector<formulation::Motion> motions;
  std::vector<double> rmsd;
  for (int j = 0; j < m; ++j) {
    const std::vector<double> xj = problem->MemberSolution(j, x);
    motions.push_back(problem->member(j).reaching().Extract(xj.data()));
    rmsd.push_back(problem->member(j).RmsdMm(motions.back()));
  }
  const double rmsd_mm = RootMeanSquare(rmsd);
  llp.SetWeights(w);
  bool ident_ok = true;
  const formulation::IdentifiabilityReport ident = IdentifiabilityOrWarning(llp, x, w, terms, &ident_ok);
  // Each term alone: the stacked lower level's optimum at w = eᵢ and its RMSD over the members.
  std::vector<double> single(terms.size());
  {
    solvers::IpoptSolverOptions o = options;
    o.progress = nullptr;
    const solvers::IpoptSolver solver(o);
    for (std::size_t i = 0; i < terms.size(); ++i) {
      std::vector<double> e(terms.size(), 0.0);
      e[i] = 1.0;
      llp.SetWeights(e);
      const solvers::SolveReport s = solver.Solve(llp);
      std::vector<double> r;
      for (int j = 0; j < m && !s.x.empty(); ++j) {
        const std::vector<double> xj = problem->MemberSolution(j, s.x);
        r.push_back(problem->member(j).RmsdMm(problem->member(j).reaching().Extract(xj.data())));
      }
      single[i] = s.x.empty() ? std::nan("") : RootMeanSquare(r);
    }
    llp.SetWeights(w);
  }

  report::ResultTiming timing;
  timing.setup_s = setup_s;
  timing.solver_s = result.lower.timing.solver_s + report.timing.solver_s;
  timing.function_evaluations_s =
      result.lower.timing.function_evaluations_s + report.timing.function_evaluations_s;
  timing.total_s = Seconds(ro.started, Clock::now());
  nlohmann::json j = report::ResultJson(report, terms, w, timing);
  j["command"] = "identify";
  j["file"] = ro.file;
  j["method"] = "kkt";
  j["joint"] = true;
  j["distance"] = first.identify.distance;
  j["match_elbow"] = first.identify.match_elbow;
  j["rmsd_mm"] = rmsd_mm;
  j["initial_weights"] = TermMap(terms, first.initial_weights);
  j["single_term_rmsd_mm"] = TermMap(terms, single);
  j["stationarity_residual"] =
      std::isfinite(stationarity) ? nlohmann::json(stationarity) : nlohmann::json(nullptr);
  j["lower_level"] = {{"status", result.lower.status},
                      {"iterations", result.lower.iterations},
                      {"total_s", result.lower.timing.total_s}};
  j["kkt_setup_s"] = kkt_setup_s;
  j["identifiability"] = IdentifiabilityJson(ident);
  if (!ident_ok) j["identifiability"]["status"] = "failed";
  j["warnings"] = ident.warnings;
  j["model"] = first.model.name;
  j["intervals"] = first.problem.llp.intervals;
  j["representative"] = names.at(representative);
  nlohmann::json members = nlohmann::json::array();
  for (int k = 0; k < m; ++k) {
    const pipeline::IdentifyInput& in = inputs[k];
    members.push_back({{"name", names[k]},
                       {"samples", in.recording.t.size()},
                       {"duration", in.problem.llp.duration},
                       {"rmsd_mm", rmsd[k]},
                       {"start_q", problem->member(k).reaching().start_q()},
                       {"goal_q", problem->member(k).reaching().goal_q()},
                       {"endpoints_from", in.endpoints.from},
                       {"ik_error_mm", in.endpoints.ik_error_mm},
                       {"smoothing",
                        {{"degree", in.smoothing.degree},
                         {"residual_mm", in.smoothing.residual_mm}}}});
  }
  j["members"] = members;

  const pipeline::IdentifyInput& rep = inputs[representative];
  const formulation::Motion& motion = motions[representative];
  char title[200];
  std::snprintf(title, sizeof title,
                "%s: %s, recorded and identified paths (joint over %d, RMSD %.3g mm, %s)",
                ro.file.c_str(), names[representative].c_str(), m, rmsd[representative],
                report.status.c_str());
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", report::TrajectoryCsv(motion, rep.model.ActiveJointNames())},
      {"paths.svg", report::PathsFigureSvg(rep.recording, motion, title)},
      {"single_terms.svg", report::SingleTermsSvg(terms, single, rmsd_mm, ro.file)}};
  report::WriteResultSet(ro.out, std::move(files), j);

  IdentifyRunSummary summary;
  summary.status = report.status;
  summary.converged = converged;
  summary.terms = terms;
  summary.weights = w;
  summary.rmsd_mm = rmsd_mm;
  summary.iterations = report.iterations;
  summary.total_s = Seconds(ro.started, Clock::now());
  summary.result = j;
  return summary;
}

}  // namespace invoc::app
