#include "formulation/cost_of_time.h"

#include "costs/cost_registry.h"

namespace invoc::formulation {

void AddCostOfTime(ReachingSpec* spec, double weight) {
  spec->terms.push_back(
      {"duration", costs::CostRegistry::Builtin().Defaults("duration"), weight, {}});
}

}  // namespace invoc::formulation
