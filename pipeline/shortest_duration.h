// The shortest duration a forward problem's limits allow — asked when a solve at a fixed duration
// ends infeasible, so that the message can say how long the motion must at least be instead of
// only "the problem appears locally infeasible".
//
// It is measured, not guessed: one minimum-time solve of the same problem — same arm, start,
// goal, scheme, grid and limits — with the final time T free in [T_min, T_max] and the cost
//   J = T / T₀ + ε Σ wᵢ Jᵢ / Jᵢ,ref ,   ε = 1e-6,
// where T₀ is the requested duration and the file's own terms, scaled down by ε, only pick one
// motion among those of least T. Without limits that objective's minimum, for terms that scale
// like jerk (J ∝ T⁻⁵), lies at T = (5ε)^(1/6) T₀ ≈ 0.13 T₀ — below the T₀ that failed — so with
// them the optimum sits where a limit stops T from shrinking: the least feasible duration of the
// discretised problem, a local one (Ipopt's optimum of a problem whose least-T motions are
// nearly degenerate). Measured on the slow planar arm (tests/pipeline/shortest_duration_test.cc):
// 7.778 s from T₀ = 1 s, 7.798 s from T₀ = 7.54 s; a fixed duration 1 % above it solves, 3 %
// below it is infeasible. If the minimum-time problem has no solution within the
// bounds either, the limits — not the duration — make the problem infeasible, and it says so.
#ifndef INVOC_PIPELINE_SHORTEST_DURATION_H_
#define INVOC_PIPELINE_SHORTEST_DURATION_H_

#include <string>

#include "formulation/reaching_problem.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

struct ShortestDuration {
  bool found = false;       ///< the minimum-time solve converged
  double seconds = 0.0;     ///< its T (when found)
  double searched_min = 0.0, searched_max = 0.0;  ///< the bounds of T it searched (s)
  std::string status;       ///< the minimum-time solve's status word
  int iterations = 0;
  /// The limit active at the shortest motion that ties most nodes ("velocity of elbow"), "" if
  /// none is within tolerance (then an end posture's range or a plane binds over the path).
  std::string binding;
  /// What the minimum-time solve found: "the shortest motion within the limits takes 7.78 s (a
  /// minimum-time solve; velocity of elbow binds), the problem asks for 1 s", or, when it found
  /// none, that the limits themselves leave no motion. The transfer's message appends it alone.
  std::string finding;
  /// What to change, when found: "lengthen discretization.duration or free it (duration:
  /// {free: true})" (a forward solve's file keys); "" when not found.
  std::string advice;
  /// finding, then ": " and the advice if there is one — the solve's warning and the terminal's.
  std::string sentence;
};

/// Solves the minimum-time problem of `reaching` (a fixed-duration spec) with `solver_options`
/// (the file's Ipopt options; the progress callback is not called). T is searched in
/// [0.1 T₀, max(20 T₀, 10 s)] from T₀ = reaching.duration.
ShortestDuration EstimateShortestDuration(const formulation::ReachingSpec& reaching,
                                          solvers::IpoptSolverOptions solver_options);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SHORTEST_DURATION_H_
