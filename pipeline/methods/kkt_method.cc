// kkt: the paper's single-level reformulation (docs/method.md, "The upper level"). The lower
// level is solved once at the start; its solution and multipliers start one NLP whose
// constraints are the lower level's KKT conditions and whose objective is the distance to the
// recording. The KKT NLP is built at the first solve (or by nlp()); later solves re-start the
// same NLP, its initial point set by the function BuildKkt uses (IdentifyProblem::SetKktStart),
// so a solve is a function of its start alone (a sweep re-uses one NLP per worker).
//
// With limits in the lower level the KKT NLP is an MPCC (core/kkt.h), solved by Scholtes'
// relaxation homotopy (solvers/bilevel_kkt.h); the result reports the final relaxation, the
// active and biactive complementarity pairs and the stationarity that can be told from them.
// After any KKT solve the lower level is solved again at the identified weights, from the KKT
// point: the KKT conditions are only necessary, and the re-solve confirms a minimum (or finds
// a better one, which is a warning).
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
    // Free end postures (identify.free_ends): each solve starts at the resolved postures.
    problem_.ResetEndPostures();
    solvers::IpoptSolverOptions upper = options_;
    upper.progress = [&observer](const solvers::IterationInfo& it) {
      return observer.OnIteration(it);
    };
    double kkt_setup_s = 0.0;
    // With complementarity pairs the relaxation homotopy runs (solvers/bilevel_kkt.h).
    const solvers::BilevelKktResult result = solvers::SolveBilevelMpcc(
        Llp(),
        [&](const solvers::SolveReport& lower) {
          if (kkt_) {
            Restart(start, lower);
          } else {
            const Clock::time_point t0 = Clock::now();
            kkt_ = problem_.BuildKkt(lower.x, lower.lambda, lower.z_lower, lower.z_upper);
            kkt_setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
            char line[160];
            std::snprintf(line, sizeof line,
                          "KKT NLP: %d variables, %d constraints, built in %.4f s\n"
                          "  iter       objective      inf_pr      inf_du",
                          kkt_->num_variables(), kkt_->num_constraints(), kkt_setup_s);
            observer.OnStage("kkt", line);
          }
          return kkt_;
        },
        problem_.layout(), options_, upper);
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
      // Free end postures: the re-solve and the reports see the lower level whose KKT
      // conditions the point meets, at the identified postures.
      problem_.SetEndPostures(report.x);
      ReportFreeEnds(report.x, &out);
      out.lambda.assign(report.x.begin() + layout.lambda_offset(),
                        report.x.begin() + layout.lambda_offset() + layout.num_llp_constraints);
      // max |∇ₓL| over the stationarity rows of the KKT NLP at the solution.
      std::vector<double> g(kkt_->num_constraints());
      kkt_->Constraints(report.x.data(), g.data());
      double residual = 0.0;
      for (int r = 0; r < layout.num_llp_variables; ++r)
        residual = std::max(residual, std::abs(g[layout.stationarity_row() + r]));
      out.figures.Number("stationarity_residual", residual);
      ReportComplementarity(result, report.x, &out);
      if (out.converged) VerifyByResolve(&out);
    } else {
      out.x_last = result.lower.x;
      out.figures.Null("stationarity_residual");
    }
    return out;
  }

 private:
  core::BlockNlp& Llp() { return problem_.reaching().transcription().nlp(); }

  /// The MPCC's figures: relaxation, pairs, and the stationarity that can be told. At the last
  /// τ a pair is active when its gap is ≤ 1e-6 and biactive when also its multiplier is
  /// ≤ 1e-8 (both far below the pairs' scales: gaps of rad or rad/s, multipliers of the
  /// normalised cost's gradient, ~1e-3). Without biactive pairs the complementarity is strict,
  /// the MPCC is locally the NLP of its active set, and a KKT point of that NLP is strongly
  /// (S-) stationary; with biactive pairs Scholtes' limit is in general only C-stationary, and
  /// the signs of the biactive pairs' MPCC multipliers tell S, M, C or weak
  /// (solvers::MpccStationarityAt; docs/method.md).
  void ReportComplementarity(const solvers::BilevelKktResult& result, const std::vector<double>& x,
                             MethodResult* out) {
    const core::KktLayout& layout = problem_.layout();
    out->figures.Integer("mpcc.pairs", layout.num_complementarity());
    if (layout.num_complementarity() == 0) return;
    const core::ComplementarityState s =
        core::InspectComplementarity(*kkt_, layout, x.data(), 1e-6, 1e-8);
    const solvers::MpccStationarity st =
        solvers::MpccStationarityAt(*kkt_, layout, result.upper, s);
    out->figures.Number("mpcc.final_relaxation", result.final_tau);
    out->figures.Integer("mpcc.homotopy_steps", static_cast<long long>(result.steps.size()));
    std::string steps;
    for (const solvers::HomotopyStep& st : result.steps) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%.0e:%d", steps.empty() ? "" : " ", st.tau,
                    st.iterations);
      steps += buf;
    }
    out->figures.Text("mpcc.iterations_per_step", steps);
    out->figures.Number("mpcc.max_product", s.max_product);
    out->figures.Integer("mpcc.active_pairs", s.active);
    out->figures.Integer("mpcc.biactive_pairs", s.biactive);
    out->figures.Text("mpcc.stationarity", st.Describe());
    out->figures.Text("mpcc.stationarity_type", st.type);
    out->figures.Integer("mpcc.biactive_negative_multipliers", st.biactive_negative);
    if (s.biactive > 0)
      out->figures.Number("mpcc.biactive_min_multiplier", st.min_multiplier);
    else
      out->figures.Null("mpcc.biactive_min_multiplier");
    if (s.biactive > 0) {
      std::string names;
      for (std::size_t i = 0; i < s.biactive_pairs.size() && i < 5; ++i)
        names += (i ? ", " : "") + kkt_->ConstraintName(layout.pairs[s.biactive_pairs[i]].row);
      out->warnings.push_back(
          std::to_string(s.biactive) +
          " biactive complementarity pair(s) at the KKT point (limit reached with a zero "
          "multiplier: " + names + (s.biactive > 5 ? ", ..." : "") + "); " +
          (st.type == "S" ? "their MPCC multipliers are >= 0, so the point is S-stationary"
                          : "the point is " +
                                (st.type == "weak" ? std::string("weakly ") : st.type + "-") +
                                "stationary, not S-stationary: a descent direction may "
                                "leave the limit"));
    }
  }

  /// identify.free_ends: the largest offset |δ| of the identified end postures from the stated
  /// ones, and a warning when one sits at the tolerance (the bound, not the data, set it).
  void ReportFreeEnds(const std::vector<double>& x, MethodResult* out) {
    const std::vector<double> ends = problem_.EndOffsets(x);
    if (ends.empty()) return;
    double largest = 0.0;
    for (double d : ends) largest = std::max(largest, std::abs(d));
    out->figures.Number("free_ends.max_offset_rad", largest);
    const double tol = problem_.spec().free_ends_tolerance;
    if (largest >= (1.0 - 1e-6) * tol)
      out->warnings.push_back("an identified end posture is at identify.free_ends.tolerance (" +
                              std::to_string(tol) + " rad): the recording's ends lie further "
                              "from the stated postures; widen the tolerance or check them");
  }

  /// Solves the lower level again at the identified weights, warm-started from the KKT point,
  /// and records how far the two motions are apart (joint angles, hand path) and whether the
  /// re-solve found a lower lower-level objective.
  void VerifyByResolve(MethodResult* out) {
    core::BlockNlp& llp = Llp();
    const std::vector<double> saved = llp.weights();
    llp.SetWeights(out->weights);
    solvers::IpoptSolverOptions opts = options_;
    opts.progress = nullptr;
    const double f_kkt = llp.Objective(out->x.data());
    const solvers::SolveReport re = solvers::IpoptSolver(opts).Solve(llp, {out->x, {}, {}, {}});
    llp.SetWeights(saved);
    out->figures.Text("verification.status", re.status);
    if (re.x.empty() || !re.converged()) {
      out->warnings.push_back("the forward re-solve at the identified weights did not converge (" +
                              re.status + "): the KKT point is not confirmed as a minimum of "
                              "the lower level");
      return;
    }
    const formulation::Motion a = problem_.reaching().Extract(out->x.data());
    const formulation::Motion b = problem_.reaching().Extract(re.x.data());
    double dq = 0.0, dh2 = 0.0;
    const auto& ha = a.points.at("hand");
    const auto& hb = b.points.at("hand");
    for (std::size_t k = 0; k < a.q.size(); ++k) {
      for (std::size_t i = 0; i < a.q[k].size(); ++i)
        dq = std::max(dq, std::abs(a.q[k][i] - b.q[k][i]));
      for (int c = 0; c < 3; ++c) dh2 += std::pow(ha[k][c] - hb[k][c], 2);
    }
    const double hand_mm = 1e3 * std::sqrt(dh2 / static_cast<double>(ha.size()));
    out->figures.Number("verification.max_joint_difference_rad", dq);
    out->figures.Number("verification.hand_rmsd_mm", hand_mm);
    out->figures.Number("verification.lower_objective_kkt", f_kkt);
    out->figures.Number("verification.lower_objective_resolve", re.objective);
    // 0.1 mm of hand motion or a relative objective decrease of 1e-6 (Ipopt's tol is 1e-8 on
    // the scaled problem) separate a confirmation from a different minimum.
    if (hand_mm > 0.1 || re.objective < f_kkt - 1e-6 * std::max(1.0, std::abs(f_kkt)))
      out->warnings.push_back(
          "the forward re-solve at the identified weights moved the motion (hand " +
          std::to_string(hand_mm) + " mm RMSD, lower-level objective " + std::to_string(f_kkt) +
          " -> " + std::to_string(re.objective) +
          "): the KKT point is not the lower level's minimum there");
  }

  /// The KKT NLP's initial point for a start: BuildKkt's own, without rebuilding.
  void Restart(const std::vector<double>& w, const solvers::SolveReport& lower) {
    problem_.SetKktStart(kkt_.get(), w, lower.x, lower.lambda, lower.z_lower, lower.z_upper);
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
