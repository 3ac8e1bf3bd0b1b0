// nested / nested-gradient: NLopt searches the weights (n − 1 free, wₙ = 1 − Σ the others), each
// evaluation solving the lower level with Ipopt and measuring the distance to the recording;
// nested-gradient adds the hypergradient from the lower level's KKT system
// (solvers/bilevel_nested.h).
#include <cstdio>
#include <memory>
#include <string>

#include "dsl/problem_schema.h"
#include "pipeline/methods/builtin_methods.h"
#include "solvers/bilevel_nested.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

class NestedSession : public MethodSession {
 public:
  NestedSession(const MethodContext& c, bool use_gradient)
      : problem_(*c.problem), use_gradient_(use_gradient) {
    options_.use_gradient = use_gradient;
    options_.algorithm = OptionText(c.options, "nlopt_algorithm");
    options_.max_evaluations = OptionInteger(c.options, "max_evaluations");
    options_.max_time_s = OptionNumber(c.options, "max_time");
    options_.inner = c.solver_options;
    options_.inner.progress = nullptr;
  }

  const core::Nlp& nlp() override { return Llp(); }

  MethodResult Solve(const std::vector<double>& start, Observer& observer) override {
    problem_.reaching().SetWeights(start);
    solvers::NestedOptions nopts = options_;
    observer.OnStage("nested", "  eval        D (mm²)  weights");
    // An evaluation's line carries its weights, which solvers::IterationInfo has no room for:
    // it goes to the observer as a stage event with the line as detail.
    nopts.progress = [&observer](int k, const std::vector<double>& wk, double d) {
      char head[64];
      std::snprintf(head, sizeof head, "%6d %14.6e ", k, d);
      std::string line = head;
      for (double v : wk) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.5f", v);
        line += buf;
      }
      observer.OnStage("evaluation", line);
    };
    const solvers::NestedResult res = solvers::SolveNested(
        Llp(),
        [this](const std::vector<double>& xv, std::vector<double>* g) {
          return problem_.Distance(xv, g);
        },
        start, nopts);
    MethodResult out;
    if (res.status == solvers::status::kInvalidOption && res.evaluations == 0)
      out.option_error = "identify.nlopt_algorithm: " + res.message;
    out.report = res.inner;
    out.report.status = res.status;
    out.report.message = res.message;
    out.report.iterations = res.evaluations;
    out.report.objective = res.objective;
    out.converged = res.status == "solved" && res.inner_failures == 0;
    out.weights = res.weights;
    out.x = res.inner.x;
    out.lambda = res.inner.lambda;
    out.solver_s = res.inner_s + res.hypergradient_s;
    out.function_evaluations_s = res.inner.timing.function_evaluations_s;
    out.figures.Text("algorithm", nopts.algorithm.empty()
                                      ? solvers::DefaultNloptAlgorithm(use_gradient_)
                                      : nopts.algorithm);
    out.figures.Integer("evaluations", res.evaluations);
    out.figures.Integer("inner_failures", res.inner_failures);
    out.figures.Number("inner_s", res.inner_s);
    out.figures.Number("hypergradient_s", res.hypergradient_s);
    if (use_gradient_) ReportHypergradient(res, &out);
    if (use_gradient_ && !res.gradient_at_result.empty())
      observer.OnStage("hypergradient",
                       "hypergradient at the result: " + res.gradient_at_result +
                           (res.gradient_at_result == "two-sided"
                                ? " (strict complementarity holds on the active set)"
                                : "; fallback check: " + res.fallback_check));
    return out;
  }

 private:
  core::BlockNlp& Llp() { return problem_.reaching().transcription().nlp(); }

  /// The strict-complementarity check of the hypergradient at the result and its fallback
  /// (solvers::NestedResult): result.json keys, and a warning when the gradient there is not
  /// the derivative of the implicit function.
  static void ReportHypergradient(const solvers::NestedResult& res, MethodResult* out) {
    out->figures.Integer("hypergradient.one_sided_evaluations", res.one_sided_gradients);
    out->figures.Integer("hypergradient.failed_evaluations", res.hypergradient_failures);
    if (res.gradient_at_result.empty()) {
      out->figures.Null("hypergradient.at_result");
      return;
    }
    out->figures.Text("hypergradient.at_result", res.gradient_at_result);
    std::string names;
    for (const std::string& n : res.weakly_active_at_result)
      names += (names.empty() ? "" : ", ") + n;
    out->figures.Text("hypergradient.weakly_active_at_result", names);
    if (res.fallback_check.empty()) {
      out->figures.Null("hypergradient.fallback");
    } else {
      out->figures.Text("hypergradient.fallback",
                        "finite steps along the simplex edges (" +
                            std::to_string(res.fallback_solves) + " lower-level solves): " +
                            res.fallback_check);
    }
    if (res.hypergradient_failures > 0)
      out->warnings.push_back("the hypergradient's KKT matrix was singular at " +
                              std::to_string(res.hypergradient_failures) +
                              " evaluation(s); NLopt saw a zero gradient there");
    if (res.gradient_at_result == "two-sided") return;
    std::string why = res.gradient_at_result == "failed"
                          ? "could not be computed (singular reduced KKT matrix)"
                          : "is one-sided (strict complementarity fails: " + names + ")";
    out->warnings.push_back(
        "nested-gradient: the hypergradient at the identified weights " + why +
        "; checked instead by finite steps along the simplex edges: " + res.fallback_check +
        (res.fallback_check == "no descent" ? "" : " — the weights are not a minimum; "
                                                   "try nested (derivative-free)"));
  }

  formulation::IdentifyProblem& problem_;
  bool use_gradient_;
  solvers::NestedOptions options_;
};

}  // namespace

MethodInfo NestedMethod(bool use_gradient) {
  MethodInfo m;
  m.name = use_gradient ? "nested-gradient" : "nested";
  m.doc = use_gradient
              ? "NLopt over the weights around a lower-level solve per evaluation, with the "
                "hypergradient from the lower level's KKT system"
              : "NLopt over the weights around a lower-level solve per evaluation, "
                "derivative-free";
  m.count_word = "evaluations";
  m.solves_lower_level = true;
  MethodOption algorithm;
  algorithm.name = "nlopt_algorithm";
  algorithm.type = OptionType::kText;
  algorithm.default_value = "";
  algorithm.choices = solvers::NloptAlgorithmNames();
  algorithm.doc = std::string("the NLopt algorithm; empty: ") +
                  solvers::DefaultNloptAlgorithm(use_gradient);
  MethodOption evaluations;
  evaluations.name = "max_evaluations";
  evaluations.type = OptionType::kInteger;
  // The problem file's identify.max_evaluations: its default and range are the schema's.
  evaluations.default_value = dsl::DefaultInteger("identify.max_evaluations");
  evaluations.min = dsl::RangeOf("identify.max_evaluations").lo;
  evaluations.max = dsl::RangeOf("identify.max_evaluations").hi;
  evaluations.doc = "the limit of outer objective evaluations";
  MethodOption time;
  time.name = "max_time";
  time.type = OptionType::kNumber;
  time.default_value = 0.0;
  time.min = 0.0;
  time.doc = "wall-clock limit of the whole outer loop in seconds (NLopt's maxtime); 0: none";
  m.options = {algorithm, evaluations, time};
  m.make = [use_gradient](const MethodContext& c) {
    return std::make_unique<NestedSession>(c, use_gradient);
  };
  return m;
}

}  // namespace invoc::pipeline
