// The benchmark tasks of docs/benchmarks.md shared by the bench programs: B1 (planar arm) and
// B2 (human arm) with the three candidate terms, at N intervals and weights w.
#ifndef INVOC_BENCH_BENCH_SPECS_H_
#define INVOC_BENCH_BENCH_SPECS_H_

#include <string>
#include <vector>

#include "costs/cost_registry.h"
#include "dsl/model_loader.h"
#include "formulation/reaching_problem.h"

namespace invoc::bench {

inline const std::vector<std::string>& Terms() {
  static const std::vector<std::string> terms = {"hand_jerk", "joint_jerk", "torque_change"};
  return terms;
}

/// B1: planar-2link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s, fixed scales S, no
/// regularisation.
inline formulation::ReachingSpec B1Spec(int n, const std::vector<double>& w) {
  formulation::ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& reg = costs::CostRegistry::Builtin();
  const double ref[] = {1 / 4.0e-2, 1 / 1.5e-3, 1 / 8.4e-2};
  for (std::size_t i = 0; i < Terms().size(); ++i)
    s.terms.push_back({Terms()[i], reg.Defaults(Terms()[i]), w[i], ref[i]});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.duration = 1.0;
  s.intervals = n;
  s.regularization = 0.0;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

/// B2: human-arm, start q (0.1, 0.1, 0.3, 1.6, 0), goal hand (0.42, −0.05, −0.08), T = 1.1 s.
inline formulation::ReachingSpec B2Spec(int n, const std::vector<double>& w) {
  formulation::ReachingSpec s;
  s.model = dsl::LoadModel("human-arm");
  const auto& reg = costs::CostRegistry::Builtin();
  for (std::size_t i = 0; i < Terms().size(); ++i)
    s.terms.push_back({Terms()[i], reg.Defaults(Terms()[i]), w[i], {}});
  s.start.q = {0.1, 0.1, 0.3, 1.6, 0.0};
  s.goal.position = {0.42, -0.05, -0.08};
  s.duration = 1.1;
  s.intervals = n;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

}  // namespace invoc::bench

#endif  // INVOC_BENCH_BENCH_SPECS_H_
