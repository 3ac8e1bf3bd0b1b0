#include "formulation/reaching_ik.h"

#include <cstdio>
#include <stdexcept>

#include "core/key_error.h"
#include "models/inverse_kinematics.h"

namespace invoc::formulation {

std::vector<double> ReachPosture(const models::ArmModel& model, const std::string& point,
                                 const std::vector<double>& position,
                                 const std::vector<double>& seed, const std::string& what) {
  if (position.size() != 3)
    throw core::KeyError(what, what + ": a position needs 3 coordinates");
  const models::InverseKinematics ik(model, {point});
  models::IkOptions options;
  options.initial_guess = seed;
  const models::IkResult r = ik.Solve({Eigen::Vector3d(position[0], position[1], position[2])},
                                      options);
  // 0.1 mm: far above the solver's own accuracy, far below any tracking error.
  if (r.rms_error > 1e-4) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: %s position (%.4f, %.4f, %.4f) m is out of reach of model %s within its "
                  "joint limits (closest %.1f mm away)",
                  what.c_str(), point.c_str(), position[0], position[1], position[2],
                  model.name.c_str(), 1e3 * r.rms_error);
    throw core::KeyError(what, buf);
  }
  return r.q;
}

}  // namespace invoc::formulation
