// muscle_force: ‖F‖², squared net muscle-pair forces (N²). Needs a model with muscles.
#include <stdexcept>

#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo MuscleForceTerm() {
  return {"muscle_force", "squared net muscle forces |F|^2 (N^2); models with muscles only", {},
          [](ArmSymbols& arm, const TermOptions&) {
            if (arm.num_muscles() == 0)
              throw std::invalid_argument("muscle_force: model " + arm.model().name +
                                          " has no muscles");
            return SquaredNorm(arm.forces());
          }};
}

}  // namespace invoc::costs
