// invoc check: the derivative checker (placeholder until solvers/ lands).
#include "app/command.h"

namespace invoc::app {

void RegisterCheckCommand(CommandRegistry& registry) {
  registry.AddNotYetAvailable("check", "compare exact derivatives with finite differences");
}

}  // namespace invoc::app
