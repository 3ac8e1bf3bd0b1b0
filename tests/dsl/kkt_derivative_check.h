// The derivative check of an identification's KKT NLP shared by the expression tests: the
// lower level `llp` is solved, its motion (hand, by time) becomes the recording, the lower level
// keeps its limits, and the checker compares the lower level's and the KKT NLP's exact
// derivatives (the KKT Hessian holds the third derivatives of every block) with differences, the
// latter at the KKT's initial point jittered by ±0.05 (so that no multiplier is zero).
#ifndef INVOC_TESTS_DSL_KKT_DERIVATIVE_CHECK_H_
#define INVOC_TESTS_DSL_KKT_DERIVATIVE_CHECK_H_

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <vector>

#include "core/derivative_check.h"
#include "formulation/identify_problem.h"
#include "solvers/ipopt_solver.h"

namespace invoc::dsl {

/// `layout` may check the lower level's transcription (its numbers of constraints, say).
inline void ExpectKktDerivativesPass(
    const formulation::ReachingSpec& llp, const solvers::IpoptSolverOptions& options,
    unsigned seed, const std::function<void(const core::Transcription&)>& layout = {}) {
  formulation::IdentifySpec spec;
  spec.llp = llp;
  formulation::ReachingProblem forward(spec.llp);
  const auto r = solvers::IpoptSolver(options).Solve(forward.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const formulation::Motion m = forward.Extract(r.x.data());
  spec.data.t = m.t;
  for (const auto& p : m.points.at("hand")) spec.data.hand.push_back({p[0], p[1], p[2]});
  spec.distance = formulation::Distance::kTime;
  spec.lower_level_limits = true;
  formulation::IdentifyProblem problem(spec);
  core::BlockNlp& lower_nlp = problem.reaching().transcription().nlp();
  if (layout) layout(problem.reaching().transcription());
  const auto lower = core::CheckDerivatives(lower_nlp, r.x.data());
  EXPECT_TRUE(lower.ok()) << lower.Summary();
  auto kkt = problem.BuildKkt(r.x, std::vector<double>(lower_nlp.num_constraints(), 0.1),
                              std::vector<double>(lower_nlp.num_variables(), 0.2),
                              std::vector<double>(lower_nlp.num_variables(), 0.3));
  std::vector<double> x(kkt->num_variables());
  kkt->InitialGuess(x.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (double& v : x) v += jitter(rng);
  const core::DerivativeCheckReport report = core::CheckDerivatives(*kkt, x.data());
  EXPECT_TRUE(report.ok()) << report.Summary();
}

}  // namespace invoc::dsl

#endif  // INVOC_TESTS_DSL_KKT_DERIVATIVE_CHECK_H_
