// kkt: the paper's single-level reformulation (docs/method.md, "The upper level"). The lower
// level is solved once at the start; its solution and multipliers start one NLP whose
// constraints are the lower level's KKT conditions and whose objective is the distance to the
// recording. The KKT NLP is built at the first solve (or by nlp()); later solves re-start the
// same NLP, setting its initial point exactly as IdentifyProblem::BuildKkt would, so a solve is
// a function of its start alone (a sweep re-uses one NLP per worker).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "pipeline/methods/builtin_methods.h"
#include "solvers/bilevel_kkt.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

class KktSession : public MethodSession {
 public:
  explicit KktSession(const MethodContext& c) : problem_(*c.problem), options_(c.solver_options) {
    options_.progress = nullptr;
  }

  const core::Nlp& nlp() override {
    if (!kkt_) {
      core::BlockNlp& llp = Llp();
      std::vector<double> x0(llp.num_variables());
      llp.InitialGuess(x0.data());
      kkt_ = problem_.BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
    }
    return *kkt_;
  }

  MethodResult Solve(const std::vector<double>& start, Observer& observer) override {
    MethodResult out;
    problem_.reaching().SetWeights(start);
    solvers::IpoptSolverOptions upper = options_;
    upper.progress = [&observer](const solvers::IterationInfo& it) {
      return observer.OnIteration(it);
    };
    double kkt_setup_s = 0.0;
    const solvers::BilevelKktResult result = solvers::SolveBilevelKkt(
        Llp(),
        [&](const std::vector<double>& lx, const std::vector<double>& ll) {
          if (kkt_) {
            Restart(start, lx, ll);
          } else {
            const Clock::time_point t0 = Clock::now();
            kkt_ = problem_.BuildKkt(lx, ll);
            kkt_setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
            char line[160];
            std::snprintf(line, sizeof line,
                          "KKT NLP: %d variables, %d constraints, built in %.4f s\n"
                          "  iter       objective      inf_pr      inf_du",
                          kkt_->num_variables(), kkt_->num_constraints(), kkt_setup_s);
            observer.OnStage("kkt", line);
          }
          return std::static_pointer_cast<core::Nlp>(kkt_);
        },
        options_, upper);
    out.report = result.upper;
    out.converged = result.upper.solved();
    out.setup_s = kkt_setup_s;
    out.solver_s = result.lower.timing.solver_s + result.upper.timing.solver_s;
    out.function_evaluations_s =
        result.lower.timing.function_evaluations_s + result.upper.timing.function_evaluations_s;
    out.figures.Text("lower_level.status", result.lower.status);
    out.figures.Integer("lower_level.iterations", result.lower.iterations);
    out.figures.Number("lower_level.objective", result.lower.objective);
    out.figures.Number("lower_level.total_s", result.lower.timing.total_s);
    out.figures.Number("kkt_setup_s", kkt_setup_s);
    const solvers::SolveReport& report = result.upper;
    if (!report.x.empty() && kkt_) {
      const core::KktLayout& layout = problem_.layout();
      out.weights = problem_.Weights(report.x);
      out.x = problem_.LlpSolution(report.x);
      out.lambda.assign(report.x.begin() + layout.lambda_offset(),
                        report.x.begin() + layout.lambda_offset() + layout.num_llp_constraints);
      // max |∇ₓL| over the stationarity rows of the KKT NLP at the solution.
      std::vector<double> g(kkt_->num_constraints());
      kkt_->Constraints(report.x.data(), g.data());
      double residual = 0.0;
      for (int r = 0; r < layout.num_llp_variables; ++r)
        residual = std::max(residual, std::abs(g[layout.stationarity_row() + r]));
      out.figures.Number("stationarity_residual", residual);
    } else {
      out.x_last = result.lower.x;
      out.figures.Null("stationarity_residual");
    }
    return out;
  }

 private:
  core::BlockNlp& Llp() { return problem_.reaching().transcription().nlp(); }

  /// The KKT NLP's initial point for a start (IdentifyProblem::BuildKkt's, without rebuilding).
  void Restart(const std::vector<double>& w, const std::vector<double>& x,
               const std::vector<double>& lambda) {
    const core::KktLayout& l = problem_.layout();
    auto& x0 = kkt_->x0();
    std::copy(w.begin(), w.end(), x0.begin() + l.weight_offset());
    std::copy(x.begin(), x.end(), x0.begin() + l.x_offset());
    std::copy(lambda.begin(), lambda.end(), x0.begin() + l.lambda_offset());
    if (problem_.spec().distance != formulation::Distance::kPath) return;
    constexpr double kChordSmoothing = 1e-6;  // m, formulation/identify_problem.h
    const formulation::Motion m = problem_.reaching().Extract(x.data());
    const int n = problem_.reaching().transcription().intervals();
    const std::vector<std::string> names = {"hand", "elbow"};
    const int points = problem_.spec().use_elbow ? 2 : 1;
    for (int p = 0; p < points; ++p) {
      const auto& path = m.points.at(names[p]);
      double s = 0.0;
      for (int k = 0; k <= n; ++k) {
        if (k > 0) {
          double d2 = 0.0;
          for (int a = 0; a < 3; ++a) d2 += std::pow(path[k][a] - path[k - 1][a], 2);
          s += std::sqrt(d2 + kChordSmoothing * kChordSmoothing);
        }
        x0[l.extra_offset() + p * (n + 1) + k] = s;
      }
    }
  }

  formulation::IdentifyProblem& problem_;
  solvers::IpoptSolverOptions options_;
  std::shared_ptr<core::BlockNlp> kkt_;
};

}  // namespace

MethodInfo KktMethod() {
  MethodInfo m;
  m.name = "kkt";
  m.doc = "the single-level reformulation: the lower level's KKT conditions as constraints of one "
          "NLP over weights, motion and multipliers (Ipopt)";
  m.count_word = "iterations";
  m.solves_lower_level = false;
  m.make = [](const MethodContext& c) { return std::make_unique<KktSession>(c); };
  return m;
}

}  // namespace invoc::pipeline
