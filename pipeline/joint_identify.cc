// The joint identification of several recordings (see joint_identify.h).
#include "pipeline/joint_identify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "formulation/joint_identify_problem.h"
#include "pipeline/identify.h"
#include "solvers/bilevel_kkt.h"

namespace invoc::pipeline {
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

JointIdentifyResult JointIdentify(const std::vector<IdentifyInput>& inputs,
                                  const JointIdentifyOptions& options, Observer& observer) {
  if (inputs.empty()) throw std::invalid_argument("JointIdentify: no members");
  if (options.names.size() != inputs.size())
    throw std::invalid_argument("JointIdentify: one name per member is needed");
  JointIdentifyResult r;
  r.file = options.file;
  r.names = options.names;
  r.representative = options.representative;
  const IdentifyInput& first = inputs[0];
  const dsl::ProblemSpec& spec = first.spec;
  for (const IdentifyInput& in : inputs)
    if (!in.problem.prior.kind.empty())
      throw in.spec.ErrorAt(in.identify.prior_where,
                            "identify.prior: joint identification does not take a prior (a MAP "
                            "estimate is identify's, method kkt)");
  const Clock::time_point t_setup = Clock::now();
  std::vector<formulation::IdentifySpec> specs;
  for (const IdentifyInput& in : inputs) specs.push_back(in.problem);
  std::unique_ptr<formulation::JointIdentifyProblem> problem;
  try {
    problem = std::make_unique<formulation::JointIdentifyProblem>(specs);
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(spec.root_where, e.what());
  }
  r.setup_s = Seconds(t_setup, Clock::now());
  core::BlockNlp& llp = problem->llp();
  r.terms = problem->member(0).reaching().term_names();
  const int m = problem->size();

  // --- solve: the stacked lower level at the initial weights, then the joint KKT NLP --------
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  solvers::IpoptSolverOptions upper = solver_options;
  upper.progress = [&observer](const solvers::IterationInfo& it) {
    return observer.OnIteration(it);
  };
  std::shared_ptr<core::BlockNlp> kkt;
  const auto result = solvers::SolveBilevelKkt(
      llp,
      [&](const std::vector<double>& lx, const std::vector<double>& ll) {
        const Clock::time_point t0 = Clock::now();
        kkt = problem->BuildKkt(lx, ll);
        r.kkt_setup_s = Seconds(t0, Clock::now());
        return std::static_pointer_cast<core::Nlp>(kkt);
      },
      solver_options, upper);
  r.setup_s += r.kkt_setup_s;
  r.report = result.upper;
  r.lower_status = result.lower.status;
  r.lower_iterations = result.lower.iterations;
  r.lower_total_s = result.lower.timing.total_s;
  r.initial_weights = first.initial_weights;
  r.weights = first.initial_weights;
  std::vector<double> x = result.lower.x;
  r.stationarity_residual = std::nan("");
  if (!r.report.x.empty() && kkt) {
    r.weights = problem->Weights(r.report.x);
    x = problem->LlpSolution(r.report.x);
    const core::KktLayout& layout = problem->layout();
    std::vector<double> g(kkt->num_constraints());
    kkt->Constraints(r.report.x.data(), g.data());
    r.stationarity_residual = 0.0;
    for (int row = 0; row < layout.num_llp_variables; ++row)
      r.stationarity_residual =
          std::max(r.stationarity_residual, std::abs(g[layout.stationarity_row() + row]));
  }
  if (x.empty()) {
    x.resize(llp.num_variables());
    llp.InitialGuess(x.data());
  }
  r.converged = r.report.solved();

  // --- what the solution means ---------------------------------------------------------------
  std::vector<double> rmsd;
  for (int j = 0; j < m; ++j) {
    const std::vector<double> xj = problem->MemberSolution(j, x);
    JointMember member;
    member.name = options.names[j];
    member.motion = problem->member(j).reaching().Extract(xj.data());
    member.rmsd_mm = problem->member(j).RmsdMm(member.motion);
    member.rmsd_arclength_mm = problem->member(j).RmsdArcLengthMm(member.motion);
    member.start_q = problem->member(j).reaching().start_q();
    member.goal_q = problem->member(j).reaching().goal_q();
    rmsd.push_back(member.rmsd_mm);
    r.members.push_back(std::move(member));
  }
  r.rmsd_mm = RootMeanSquare(rmsd);
  llp.SetWeights(r.weights);
  r.identifiability =
      IdentifiabilityOrWarning(llp, x, r.weights, r.terms, &r.identifiability_ok);
  // Each term alone: the stacked lower level's optimum at w = eᵢ and its RMSD over the members.
  r.single_term_rmsd_mm.assign(r.terms.size(), 0.0);
  {
    solvers::IpoptSolverOptions o = solver_options;
    o.progress = nullptr;
    const solvers::IpoptSolver solver(o);
    for (std::size_t i = 0; i < r.terms.size(); ++i) {
      std::vector<double> e(r.terms.size(), 0.0);
      e[i] = 1.0;
      llp.SetWeights(e);
      const solvers::SolveReport s = solver.Solve(llp);
      std::vector<double> v;
      for (int j = 0; j < m && !s.x.empty(); ++j) {
        const std::vector<double> xj = problem->MemberSolution(j, s.x);
        v.push_back(problem->member(j).RmsdMm(problem->member(j).reaching().Extract(xj.data())));
      }
      r.single_term_rmsd_mm[i] = s.x.empty() ? std::nan("") : RootMeanSquare(v);
    }
    llp.SetWeights(r.weights);
  }
  // The weights' confidence region: the joint one (J stacked over the members) and each
  // member's own at the joint weights (pipeline/weight_uncertainty.h).
  const Clock::time_point t_unc = Clock::now();
  if (r.converged) {
    std::vector<WeightUncertaintyMember> parts;
    for (int j = 0; j < m; ++j) {
      const IdentifyInput& in = inputs[j];
      WeightUncertaintyMember part;
      part.problem = &problem->member(j);
      part.recording = &in.recording;
      part.x = problem->MemberSolution(j, x);
      part.options.hand_noise_mm = in.identify.noise_hand_mm;
      part.options.elbow_noise_mm = in.identify.noise_elbow_mm;
      part.options.smoothing_degree = in.smoothing.degree;
      part.options.smoothing_rest_ends = in.identify.smoothing_rest_ends;
      part.options.solver = solver_options;
      parts.push_back(std::move(part));
    }
    JointWeightUncertainty ju =
        AnalyzeJointWeightUncertainty(parts, r.weights, r.identifiability.weak_direction);
    r.weight_uncertainty = std::move(ju.joint);
    for (int j = 0; j < m; ++j) r.members[j].weight_uncertainty = std::move(ju.members[j]);
    llp.SetWeights(r.weights);
  } else {
    r.weight_uncertainty.error = "the identification did not converge";
  }
  r.weight_uncertainty_s = Seconds(t_unc, Clock::now());
  r.warnings = r.identifiability.warnings;
  r.warnings.insert(r.warnings.end(), r.weight_uncertainty.warnings.begin(),
                    r.weight_uncertainty.warnings.end());
  for (const std::string& w : r.warnings) observer.OnWarning(w);
  r.solver_s = result.lower.timing.solver_s + r.report.timing.solver_s;
  r.function_evaluations_s =
      result.lower.timing.function_evaluations_s + r.report.timing.function_evaluations_s;
  r.total_s = Seconds(options.started, Clock::now());
  return r;
}

}  // namespace invoc::pipeline
