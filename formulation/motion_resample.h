// A motion resampled on a uniform time grid (trajectory_uniform.csv, `--resample DT`): the nodes
// of a transcription are uniform in time too, but at the problem's grid, not at a recording's or a
// controller's rate.
//
// Each quantity is interpolated between neighbouring nodes by the cubic Hermite polynomial of its
// values and of its time derivative where the motion holds that derivative — q with q̇, q̇ with q̈,
// q̈ with q⃛, a point's position with its velocity — and linearly otherwise (q⃛, torques, muscle
// forces, point velocities, and every quantity of a motion that lacks the derivative). With
// s = (t − t_k)/h on [t_k, t_k+1], h = t_k+1 − t_k:
//   p(t) = (2s³ − 3s² + 1) p_k + (s³ − 2s² + s) h ṗ_k + (−2s³ + 3s²) p_k+1 + (s³ − s²) h ṗ_k+1,
// exact for cubics, error O(h⁴) for smooth quantities. The interpolant is not the transcription's
// own (which for the trapezoidal and Euler schemes is only defined at the nodes): torques are the
// nodes' ID(q, q̇, q̈) interpolated, not the inverse dynamics of the interpolated state.
#ifndef INVOC_FORMULATION_MOTION_RESAMPLE_H_
#define INVOC_FORMULATION_MOTION_RESAMPLE_H_

#include "formulation/reaching_problem.h"

namespace invoc::formulation {

/// The motion at t₀ + j·dt for j = 0, 1, … while t₀ + j·dt ≤ t_N (the last node is a sample when
/// the duration is a multiple of dt to within 1e-9 dt). Throws std::invalid_argument when dt is
/// not a positive finite number, when the motion has fewer than two nodes or times that do not
/// increase, or when the grid would exceed 10⁷ samples.
Motion ResampleMotion(const Motion& motion, double dt);

/// The motion at the given times (ascending, within [t₀, t_N]), interpolated as above; a time
/// within 1e-9 h of a node's gives that node's values exactly. Throws std::invalid_argument for times
/// that do not increase in the motion or lie outside it, or fewer than two nodes.
Motion MotionAt(const Motion& motion, const std::vector<double>& times);

/// "" when the grid [0, duration] lies within the motion's times (to 1e-9 duration: a solution's
/// own times), else "its times cover [a, b] s but the problem's grid runs over [0, T] s" — an
/// initial guess is interpolated, never extrapolated (ReachingSpec::initial_guess).
std::string GridOutsideMotion(const Motion& motion, double duration);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_MOTION_RESAMPLE_H_
