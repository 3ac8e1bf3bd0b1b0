// Postures for reaching tasks given as point positions.
#ifndef INVOC_FORMULATION_REACHING_IK_H_
#define INVOC_FORMULATION_REACHING_IK_H_

#include <string>
#include <vector>

#include "models/arm_model.h"

namespace invoc::formulation {

/// Joint angles (within the model's limits) that put `point` at `position` (m, base frame),
/// found by inverse kinematics from `seed` (models/inverse_kinematics.h). Deterministic for equal
/// inputs. Throws core::KeyError with key `what` (e.g. "task.goal"), naming it in the message,
/// when the position is out of reach by more than 0.1 mm.
std::vector<double> ReachPosture(const models::ArmModel& model, const std::string& point,
                                 const std::vector<double>& position,
                                 const std::vector<double>& seed, const std::string& what);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_REACHING_IK_H_
