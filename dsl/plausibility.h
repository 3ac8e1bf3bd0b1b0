// Plausibility of a problem's numbers against the model's own scales: the mistakes that pass
// every schema check and still make no sense for an arm — a unit mix-up, mostly. Each check
// gives a warning that says what looks wrong and which unit was probably meant; none refuses
// the file (a robot may move faster than a human, an experiment may be unusual). `invoc
// validate`, `invoc solve` and `invoc identify` share them, so that what validate says is what
// the result's `warnings` list says.
//
// The scales:
// - reach: an upper bound on how far a model point gets from the base origin,
//     R_point = |t_base| + Σ_{joints up to the point's} (|t_pre| + |t_post|) + |p_point|,
//   by the triangle inequality (rotations keep lengths). Any two positions of the hand are at
//   most 2·R apart, and in the base frame each is at most R from the origin.
// - joint angles: radians; a value outside the joint's range (or beyond ±2π without one) whose
//   value read as degrees lies inside is "degrees written as radians".
// - duration: human reaching lasts 0.2–5 s (fast pointing to slow careful placing); a duration
//   outside whose value / 1000 is inside is "milliseconds written as seconds".
// - hand speed: human hands peak near 1–2 m/s in reaching; beyond 5 m/s is not a reach. The
//   task's minimum-jerk reference from start to goal peaks at 15/8 · D / T (the maximum of
//   30 s²(1 − s)² at s = 1/2, times D / T).
#ifndef INVOC_DSL_PLAUSIBILITY_H_
#define INVOC_DSL_PLAUSIBILITY_H_

#include <string>
#include <vector>

#include "dsl/problem_spec.h"
#include "models/arm_model.h"
#include "models/recording.h"

namespace invoc::dsl {

/// The scales of the checks (see the file comment).
inline constexpr double kMinReachDuration = 0.2;  ///< s
inline constexpr double kMaxReachDuration = 5.0;  ///< s
inline constexpr double kMaxHandSpeed = 5.0;      ///< m/s

/// The reach bound R of model point `point` (m; see the file comment); 0 when there is no such
/// point.
double ReachBound(const models::ArmModel& model, const std::string& point = "hand");

/// Position of model point `point` at active-joint angles `q` (rad), in the base frame (m).
std::array<double, 3> PointAt(const models::ArmModel& model, const std::string& point,
                              const std::vector<double>& q);

/// The warnings of a problem file's own numbers: the duration, start and goal joint angles, a
/// position goal or start beyond the reach bound, and the peak speed of the minimum-jerk
/// reference from start to goal (when both are given and the duration is). FILE:LINE: prefixed
/// where the file says where the value is.
std::vector<std::string> ProblemWarnings(const ProblemSpec& spec, const models::ArmModel& model);

/// The warnings of a recording compared with the model: its extent (the diagonal of its hand
/// positions' bounding box) beyond 2·R or below R/100, its hand farther than R from the base
/// (`model_frame`: the positions are in the model's base frame, as trajectory.csv is), its
/// duration outside 0.2–5 s, its peak hand speed beyond 5 m/s. `name` names it in the text.
std::vector<std::string> RecordingWarnings(const models::Recording& recording,
                                           const models::ArmModel& model, const std::string& name,
                                           bool model_frame);

/// The warning when an identification's RMSD (mm) is more than half the recording's extent:
/// the computed motion does not follow the recording at all ("" otherwise).
std::string RmsdWarning(double rmsd_mm, const models::Recording& recording,
                        const std::string& name);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PLAUSIBILITY_H_
