// Test helper: the lower level of B1 (docs/benchmarks.md) — planar-2link, q(0) = (0.3, 1.9),
// q(T) = (0.9, 1.2), T = 1 s — with the given terms (registry defaults) and weights, without
// joint or velocity bounds.
#ifndef INVOC_TESTS_FORMULATION_PLANAR_B1_H_
#define INVOC_TESTS_FORMULATION_PLANAR_B1_H_

#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "formulation/reaching_problem.h"

namespace invoc::testing {

inline formulation::ReachingSpec PlanarB1Spec(const std::vector<std::string>& terms,
                                              const std::vector<double>& weights, int intervals) {
  formulation::ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& registry = costs::CostRegistry::Builtin();
  for (std::size_t i = 0; i < terms.size(); ++i)
    s.terms.push_back({terms[i], registry.Defaults(terms[i]), weights[i], {}});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.duration = 1.0;
  s.intervals = intervals;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

}  // namespace invoc::testing

#endif  // INVOC_TESTS_FORMULATION_PLANAR_B1_H_
