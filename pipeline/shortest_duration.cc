#include "pipeline/shortest_duration.h"

#include <algorithm>
#include <cstdio>

#include "formulation/cost_of_time.h"
#include "formulation/motion_limits.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

/// The file's terms only choose among the motions of least T (shortest_duration.h).
constexpr double kTermScale = 1e-6;

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

}  // namespace

ShortestDuration EstimateShortestDuration(const formulation::ReachingSpec& reaching,
                                          solvers::IpoptSolverOptions solver_options) {
  const double t0 = reaching.duration;
  ShortestDuration out;
  out.searched_min = 0.1 * t0;
  out.searched_max = std::max(20.0 * t0, 10.0);

  formulation::ReachingSpec spec = reaching;
  spec.free_duration = true;
  spec.duration_min = out.searched_min;
  spec.duration_max = out.searched_max;
  for (formulation::TermChoice& term : spec.terms) term.weight *= kTermScale;
  // w T / T₀ with w = 1: the 'auto' reference of the duration term is T₀, the requested one.
  formulation::AddCostOfTime(&spec, 1.0);

  solver_options.progress = nullptr;
  formulation::ReachingProblem problem(spec);
  const solvers::SolveReport report =
      solvers::IpoptSolver(solver_options).Solve(problem.transcription().nlp());
  out.status = report.status;
  out.iterations = report.iterations;
  out.found = report.solved() || report.status == solvers::status::kAcceptable;
  if (!out.found) {
    out.finding = "no duration in [" + Seconds(out.searched_min) + ", " +
                  Seconds(out.searched_max) + "] meets the limits either (a minimum-time solve: " +
                  report.status + "): the limits themselves, not the duration, leave no motion";
    out.sentence = out.finding;
    return out;
  }
  out.seconds = problem.Duration(report.x.data());
  // The limit that holds the motion back: the active one over the most nodes.
  const formulation::LimitCheck check =
      formulation::CheckMotionLimits(problem, report.x.data(), spec, 1e-3);
  int most = 0;
  for (const formulation::LimitUse& u : check.limits)
    if (u.active_nodes > most) most = u.active_nodes, out.binding = u.kind + " of " + u.name;
  out.finding = "the shortest motion within the limits takes " + Seconds(out.seconds) +
                " (a minimum-time solve" + (out.binding.empty() ? "" : "; " + out.binding + " binds") +
                "), the problem asks for " + Seconds(t0);
  out.advice = "lengthen discretization.duration or free it (duration: {free: true})";
  out.sentence = out.finding + ": " + out.advice;
  return out;
}

}  // namespace invoc::pipeline
