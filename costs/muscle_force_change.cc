// muscle_force_change: ‖Ḟ‖², squared rates of the net muscle-pair forces (N²/s²).
#include <stdexcept>

#include "costs/cost_registry.h"

namespace invoc::costs {

CostTermInfo MuscleForceChangeTerm() {
  return {"muscle_force_change",
          "squared rates of the net muscle forces |dF/dt|^2 (N^2/s^2); models with muscles only",
          {},
          [](ArmSymbols& arm, const TermOptions&) {
            if (arm.num_muscles() == 0)
              throw std::invalid_argument("muscle_force_change: model " + arm.model().name +
                                          " has no muscles");
            return SquaredNorm(arm.force_rates());
          }};
}

}  // namespace invoc::costs
