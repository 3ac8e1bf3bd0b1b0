#include "pipeline/derivative_check.h"

#include <algorithm>
#include <random>
#include <utility>

#include "core/kkt.h"
#include "dsl/problem_loader.h"
#include "pipeline/identify_input.h"

namespace invoc::pipeline {

std::vector<double> CheckPoint(const core::Nlp& nlp) {
  std::vector<double> x(nlp.num_variables());
  nlp.InitialGuess(x.data());
  std::mt19937 rng(2011);
  std::uniform_real_distribution<double> shift(0.05, 0.3);
  for (double& v : x) v += shift(rng);
  return x;
}

std::unique_ptr<formulation::ReachingProblem> MakeCheckedProblem(const std::string& file,
                                                                 bool kkt) {
  const dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
  formulation::ReachingSpec reaching;
  bool keeps_limits = false;  // the KKT NLP is an MPCC (core/kkt.h)
  if (spec.identify || (spec.source && !spec.source->robot)) {
    const formulation::IdentifySpec ispec = LoadIdentifyInput(file).problem;
    reaching = ispec.llp;
    keeps_limits = ispec.lower_level_limits;
  } else {
    models::ArmModel model = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, model);
    reaching = dsl::MakeReachingSpec(spec, std::move(model));
  }
  if (kkt && !keeps_limits) {
    reaching.joint_bounds = reaching.velocity_bounds = false;
    reaching.limits = formulation::MotionLimits{};
  }
  return std::make_unique<formulation::ReachingProblem>(reaching);
}

NlpDerivativeCheck CheckForwardDerivatives(formulation::ReachingProblem& problem,
                                           const core::DerivativeCheckOptions& options) {
  core::BlockNlp& nlp = problem.transcription().nlp();
  const std::vector<double> x = CheckPoint(nlp);
  NlpDerivativeCheck out;
  out.variables = nlp.num_variables();
  out.constraints = nlp.num_constraints();
  out.report = core::CheckDerivatives(nlp, x.data(), options);
  return out;
}

NlpDerivativeCheck CheckKktDerivatives(formulation::ReachingProblem& problem,
                                       const core::DerivativeCheckOptions& options) {
  core::BlockNlp& nlp = problem.transcription().nlp();
  const std::vector<double> x = CheckPoint(nlp);
  core::KktLayout layout;
  auto kkt = core::BuildKktNlp(nlp, &layout);
  kkt->Finalize();
  std::vector<double> y(layout.num_variables(), 0.1);
  const auto& w = nlp.weights();
  std::copy(w.begin(), w.end(), y.begin() + layout.weight_offset());
  std::copy(x.begin(), x.end(), y.begin() + layout.x_offset());
  NlpDerivativeCheck out;
  out.variables = kkt->num_variables();
  out.constraints = kkt->num_constraints();
  out.complementarity_pairs = layout.num_complementarity();
  out.report = core::CheckDerivatives(*kkt, y.data(), options);
  return out;
}

}  // namespace invoc::pipeline
