// A small identification method of the tests' own, registered at run time, and the synthetic
// problem it is tested on — shared by the identify half (method_registry_test.cc) and the sweep
// half of the registry tests.
//
// "simplex-search": a projected pattern search over the weight simplex around the real
// lower-level forward solve (Ipopt on the problem's lower level, from its initial guess, at
// every trial weight vector), minimising the same distance D (mm²) as the nested methods
// (formulation::IdentifyProblem::Distance). First every point of the simplex grid with spacing
// `grid_step`, then moves ±h (e_i − e_j) from the best point (first improvement taken), h halved
// when none improves, until h < `min_step` (status "solved") or `evaluation_limit` forward
// solves (status "maximum_evaluations"). A move that leaves the simplex is not tried.
#ifndef INVOC_TESTS_PIPELINE_TEST_METHOD_H_
#define INVOC_TESTS_PIPELINE_TEST_METHOD_H_

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "pipeline/identify_input.h"
#include "pipeline/method_registry.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline::testing {

inline constexpr const char* kSimplexSearch = "simplex-search";

class SimplexSearchSession : public MethodSession {
 public:
  explicit SimplexSearchSession(const MethodContext& c)
      : problem_(*c.problem),
        solver_options_(c.solver_options),
        grid_step_(OptionNumber(c.options, "grid_step")),
        min_step_(OptionNumber(c.options, "min_step")),
        limit_(OptionInteger(c.options, "evaluation_limit")) {
    solver_options_.progress = nullptr;
  }

  const core::Nlp& nlp() override { return Llp(); }

  MethodResult Solve(const std::vector<double>& start, Observer& observer) override {
    const std::size_t n = start.size();
    evaluations_ = failures_ = 0;
    solver_s_ = evaluations_s_ = 0.0;
    best_ = Trial{start, Evaluate(start), report_};
    best_report_ = report_;
    bool stopped = false;
    auto consider = [&](const std::vector<double>& w) {
      const double d = Evaluate(w);
      solvers::IterationInfo it;
      it.iteration = evaluations_;
      it.objective = std::isfinite(best_.d) ? std::min(d, best_.d) : d;
      if (!observer.OnIteration(it)) stopped = true;
      if (d < best_.d) {
        best_ = Trial{w, d, report_};
        best_report_ = report_;
        return true;
      }
      return false;
    };
    // The grid: the compositions of m = 1 / grid_step into n parts.
    const int m = static_cast<int>(std::lround(1.0 / grid_step_));
    std::vector<int> parts(n, 0);
    std::vector<std::vector<double>> grid;
    Compositions(0, m, &parts, &grid);
    for (const auto& w : grid) {
      if (stopped || evaluations_ >= limit_) break;
      consider(w);
    }
    // The pattern search.
    double h = grid_step_ / 2;
    while (h >= min_step_ && !stopped && evaluations_ < limit_) {
      bool improved = false;
      for (std::size_t i = 0; i < n && !improved && !stopped && evaluations_ < limit_; ++i)
        for (std::size_t j = 0; j < n && !improved && !stopped && evaluations_ < limit_; ++j) {
          if (i == j || best_.w[j] < h) continue;
          std::vector<double> w = best_.w;
          w[i] += h;
          w[j] -= h;
          improved = consider(w);
        }
      if (!improved) h /= 2;
    }
    MethodResult out;
    out.report = best_report_;
    out.report.status = stopped                    ? solvers::status::kUserStop
                        : h < min_step_            ? solvers::status::kSolved
                                                   : solvers::status::kMaximumEvaluations;
    out.report.message = "projected pattern search, final step " + std::to_string(h);
    out.report.iterations = evaluations_;
    out.report.objective = best_.d;
    out.converged = out.report.status == solvers::status::kSolved && std::isfinite(best_.d);
    if (std::isfinite(best_.d)) {
      out.weights = best_.w;
      out.x = best_report_.x;
      out.lambda = best_report_.lambda;
    }
    out.solver_s = solver_s_;
    out.function_evaluations_s = evaluations_s_;
    out.figures.Integer("evaluations", evaluations_);
    out.figures.Integer("inner_failures", failures_);
    out.figures.Number("final_step", h);
    return out;
  }

 private:
  struct Trial {
    std::vector<double> w;
    double d = std::numeric_limits<double>::infinity();
    solvers::SolveReport report;
  };

  core::BlockNlp& Llp() { return problem_.reaching().transcription().nlp(); }

  /// D at `w` after a forward solve (infinity when the solve does not converge).
  double Evaluate(const std::vector<double>& w) {
    ++evaluations_;
    Llp().SetWeights(w);
    const solvers::IpoptSolver solver(solver_options_);
    report_ = solver.Solve(Llp());
    solver_s_ += report_.timing.solver_s;
    evaluations_s_ += report_.timing.function_evaluations_s;
    if (!report_.converged() || report_.x.empty()) {
      ++failures_;
      return std::numeric_limits<double>::infinity();
    }
    return problem_.Distance(report_.x, nullptr);
  }

  void Compositions(std::size_t k, int left, std::vector<int>* parts,
                    std::vector<std::vector<double>>* out) const {
    if (k + 1 == parts->size()) {
      (*parts)[k] = left;
      std::vector<double> w;
      for (int p : *parts) w.push_back(p * grid_step_);
      out->push_back(w);
      return;
    }
    for (int p = 0; p <= left; ++p) {
      (*parts)[k] = p;
      Compositions(k + 1, left - p, parts, out);
    }
  }

  formulation::IdentifyProblem& problem_;
  solvers::IpoptSolverOptions solver_options_;
  double grid_step_, min_step_;
  int limit_;
  int evaluations_ = 0, failures_ = 0;
  double solver_s_ = 0.0, evaluations_s_ = 0.0;
  solvers::SolveReport report_, best_report_;
  Trial best_;
};

/// The method's registry entry (options: grid_step, min_step, evaluation_limit).
inline MethodInfo SimplexSearchMethod() {
  MethodInfo m;
  m.name = kSimplexSearch;
  m.doc = "tests: a projected pattern search over the simplex around the forward solve";
  m.count_word = "evaluations";
  m.solves_lower_level = true;
  MethodOption grid;
  grid.name = "grid_step";
  grid.type = OptionType::kNumber;
  grid.default_value = 0.1;
  grid.min = 0.01;
  grid.max = 0.5;
  grid.doc = "spacing of the first grid over the simplex";
  MethodOption min_step;
  min_step.name = "min_step";
  min_step.type = OptionType::kNumber;
  min_step.default_value = 1e-4;
  min_step.min = 1e-8;
  min_step.max = 0.1;
  min_step.doc = "the search ends (solved) when the step falls below it";
  MethodOption limit;
  limit.name = "evaluation_limit";
  limit.type = OptionType::kInteger;
  limit.default_value = 2000;
  limit.min = 1;
  limit.max = 1000000;
  limit.doc = "forward solves at most (then maximum_evaluations)";
  m.options = {grid, min_step, limit};
  m.make = [](const MethodContext& c) { return std::make_unique<SimplexSearchSession>(c); };
  return m;
}

/// Registers "simplex-search" once per process (later calls do nothing).
inline void RegisterSimplexSearchMethod() {
  static std::once_flag once;
  std::call_once(once, [] { RegisterMethod(SimplexSearchMethod()); });
}

/// The planar 2-link reach of examples/identify-planar.yaml (50 trapezoidal intervals, 1 s,
/// hand jerk, joint jerk and torque change with the benchmark's scales, identify.distance time,
/// no smoothing, equal initial weights) with its recording replaced by the forward optimum at
/// `weights`: the exact data of a known answer. Start and goal come from the motion's joint
/// columns. `method` is set as identify.method.
inline IdentifyInput SyntheticPlanarInput(const std::vector<double>& weights,
                                          const std::string& method) {
  const IdentifyInput file =
      LoadIdentifyInput(std::string(INVOC_SOURCE_DIR) + "/examples/identify-planar.yaml");
  formulation::ReachingProblem forward(file.problem.llp);
  forward.SetWeights(weights);
  const solvers::IpoptSolver solver(dsl::MakeSolverOptions(file.spec));
  const solvers::SolveReport s = solver.Solve(forward.transcription().nlp());
  if (!s.solved()) throw std::runtime_error("SyntheticPlanarInput: forward solve " + s.status);
  const formulation::Motion motion = forward.Extract(s.x.data());
  problems::Trajectory trajectory;
  trajectory.t = motion.t;
  for (const auto& p : motion.points.at("hand")) trajectory.hand.push_back({p[0], p[1], p[2]});
  trajectory.joint_names = file.model.ActiveJointNames();
  trajectory.q = motion.q;
  models::Recording recording = trajectory.ToRecording();
  return MakeIdentifyInput(file.spec, file.model, std::move(trajectory), std::move(recording),
                           method);
}

}  // namespace invoc::pipeline::testing

#endif  // INVOC_TESTS_PIPELINE_TEST_METHOD_H_
