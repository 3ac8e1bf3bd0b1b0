#include "pipeline/sparsity.h"

#include <memory>
#include <stdexcept>

#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"

namespace invoc::pipeline {

void SparsityObserver::OnSparsityCase(const SparsityCaseResult&) {}

SparsityInput LoadSparsityInput(const std::string& file) {
  SparsityInput s;
  dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
  s.identify_file = spec.source.has_value();
  if (s.identify_file) {
    s.input = LoadIdentifyInput(file);
    return s;
  }
  IdentifyInput& input = s.input;
  input.spec = spec;
  input.model = dsl::LoadProblemModel(spec);
  dsl::CheckAgainstModel(spec, input.model);
  input.identify = spec.identify ? *spec.identify : dsl::IdentifySpec{};
  input.problem.llp = dsl::MakeReachingSpec(spec, input.model);
  input.problem.distance = formulation::ParseDistance(input.identify.distance);
  input.problem.fit_degree = input.identify.path_fit_degree;
  return s;
}

namespace {

/// The identify problem of one case: the input's, or for a solve file the KKT problem of
/// identifying its own reference motion. Throws dsl::InputError at the file's root.
std::unique_ptr<formulation::IdentifyProblem> CaseProblem(const SparsityInput& s,
                                                          const SparsityCase& c) {
  const IdentifyInput& input = s.input;
  formulation::IdentifySpec ispec = input.problem;
  ispec.llp.intervals = c.intervals;
  ispec.llp.scheme = c.scheme;
  try {
    if (!s.identify_file) {
      formulation::ReachingProblem reference(ispec.llp);
      core::BlockNlp& nlp = reference.transcription().nlp();
      std::vector<double> x0(nlp.num_variables());
      nlp.InitialGuess(x0.data());
      const formulation::Motion m = reference.Extract(x0.data());
      ispec.data = {};
      ispec.data.t = m.t;
      for (const auto& v : m.points.at("hand")) ispec.data.hand.push_back({v[0], v[1], v[2]});
      ispec.use_elbow = false;
    }
    return std::make_unique<formulation::IdentifyProblem>(ispec);
  } catch (const std::invalid_argument& e) {
    throw input.spec.ErrorAt(input.spec.root_where, e.what());
  }
}

}  // namespace

SparsityResult Sparsity(const SparsityInput& s, const SparsityOptions& options,
                        SparsityObserver& observer) {
  SparsityResult result;
  result.model = s.input.model.name;
  result.identify_file = s.identify_file;
  result.distance = s.input.problem.distance;
  std::vector<SparsityCase> cases = options.cases;
  if (cases.empty()) cases.push_back({s.input.problem.llp.intervals, s.input.problem.llp.scheme});
  solvers::SparsityOptions sopts;
  sopts.orderings = options.orderings;
  for (const SparsityCase& c : cases) {
    const std::unique_ptr<formulation::IdentifyProblem> problem = CaseProblem(s, c);
    core::BlockNlp& llp = problem->reaching().transcription().nlp();
    std::vector<double> x0(llp.num_variables(), 0.0);
    llp.InitialGuess(x0.data());
    const auto kkt = problem->BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
    SparsityCaseResult r;
    r.c = c;
    r.forward = solvers::AnalyzeSparsity(llp, "forward", nullptr, sopts);
    r.kkt = solvers::AnalyzeSparsity(*kkt, "kkt", &problem->layout(), sopts);
    observer.OnSparsityCase(r);
    result.cases.push_back(std::move(r));
  }
  result.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - options.started).count();
  return result;
}

SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options) {
  SparsityObserver silent;
  return Sparsity(input, options, silent);
}

}  // namespace invoc::pipeline
