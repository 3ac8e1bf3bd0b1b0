// Which limits a motion touches and which it breaks: joint ranges, velocity, acceleration and
// torque limits, and planes a point must stay on one side of — the model's declared limits and
// those of the problem's `bounds` block, whether or not the lower level kept them as
// constraints. Every identification result states the active limits of its motion and warns of
// each violated one (docs/method.md, "Limits in the lower level").
#ifndef INVOC_FORMULATION_MOTION_LIMITS_H_
#define INVOC_FORMULATION_MOTION_LIMITS_H_

#include <string>
#include <vector>

#include "formulation/reaching_problem.h"

namespace invoc::formulation {

/// One limit over a motion's nodes.
struct LimitUse {
  std::string kind;   ///< "range", "velocity", "acceleration", "torque", "plane", "expression"
  std::string name;   ///< joint name, or the point of a plane
  double limit = 0.0; ///< |·| bound (range: the nearer end reached; plane: the offset)
  std::string unit;   ///< rad, rad/s, rad/s^2, N m, m
  /// The largest use: max |value| / limit for symmetric limits, the smallest margin (m or rad)
  /// to the boundary for ranges and planes, as `peak`; `ratio` = peak / limit where that reads.
  double peak = 0.0;
  double ratio = 0.0;
  int active_nodes = 0;    ///< nodes within the tolerance of the limit (inside)
  int violated_nodes = 0;  ///< nodes beyond it by more than the tolerance
  int first_violated = -1, last_violated = -1;
  double worst_violation = 0.0;  ///< by how much (in `unit`)
  bool in_lower_level = false;   ///< the lower level had it as a constraint
};

struct LimitCheck {
  std::vector<LimitUse> limits;  ///< every finite limit, in a fixed order
  /// Texts of the violations (joint ranges first, in the words of earlier versions).
  std::vector<std::string> warnings;
  int num_active() const;
  int num_violated() const;
};

/// Checks the motion of lower-level point x of `problem` against the limits of `limits` (the
/// model's and the file's; `problem`'s own spec may have dropped some) and says which the lower
/// level had (`in_lower_level`: whether `problem` kept them). A node is active when its value is
/// within `tolerance` (relative to the limit; absolute 1e-6 m or rad for ranges and planes) of
/// the limit, violated when beyond it by more than that.
LimitCheck CheckMotionLimits(const ReachingProblem& problem, const double* x,
                             const ReachingSpec& limits, double tolerance = 1e-4);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_MOTION_LIMITS_H_
