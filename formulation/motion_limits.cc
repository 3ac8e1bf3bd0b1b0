#include "formulation/motion_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/function.h"

namespace invoc::formulation {
namespace {

// Accumulates one limit over the nodes: `margin(k)` is the distance inside the limit at node k
// (negative beyond it) and `use(k)` the value that `peak` reports.
template <typename Margin, typename Use>
LimitUse Scan(LimitUse u, int nodes, double active_tol, double violation_tol, Margin margin,
              Use use, bool peak_is_max) {
  u.peak = peak_is_max ? 0.0 : HUGE_VAL;
  for (int k = 0; k < nodes; ++k) {
    const double d = margin(k), v = use(k);
    u.peak = peak_is_max ? std::max(u.peak, v) : std::min(u.peak, v);
    if (d < -violation_tol) {
      ++u.violated_nodes;
      if (u.first_violated < 0) u.first_violated = k;
      u.last_violated = k;
      u.worst_violation = std::max(u.worst_violation, -d);
    } else if (d <= active_tol) {
      ++u.active_nodes;
    }
  }
  return u;
}

}  // namespace

int LimitCheck::num_active() const {
  int n = 0;
  for (const LimitUse& u : limits) n += u.active_nodes > 0;
  return n;
}

int LimitCheck::num_violated() const {
  int n = 0;
  for (const LimitUse& u : limits) n += u.violated_nodes > 0;
  return n;
}

LimitCheck CheckMotionLimits(const ReachingProblem& problem, const double* x,
                             const ReachingSpec& spec, double tolerance) {
  LimitCheck check;
  const models::ArmModel& model = spec.model;
  const ReachingSpec& kept = problem.spec();
  const int n = model.dof();
  const auto nodes = problem.transcription().Nodes(x);
  const int count = static_cast<int>(nodes.size());
  const auto names = model.ActiveJointNames();
  const auto lo = model.LowerLimits(), hi = model.UpperLimits();
  const auto at = [&](int k, int i) { return nodes[k][i]; };
  // Active within 1e-6 (m or rad; relative `tolerance` for |·| limits), violated beyond 1e-7:
  // above Ipopt's bound relaxation (1e-8 relative), so that a kept bound never reads as broken.
  constexpr double kActive = 1e-6, kViolation = 1e-7;

  // Joint ranges: the margin is the distance to the nearer end.
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(lo[i]) && !std::isfinite(hi[i])) continue;
    LimitUse u;
    u.kind = "range";
    u.name = names[i];
    u.unit = "rad";
    u.in_lower_level = kept.joint_bounds;
    const auto margin = [&](int k) { return std::min(at(k, i) - lo[i], hi[i] - at(k, i)); };
    u = Scan(u, count, kActive, kViolation, margin, margin, false);
    // The end the motion comes nearest to.
    double near_lo = HUGE_VAL, near_hi = HUGE_VAL;
    for (int k = 0; k < count; ++k) {
      near_lo = std::min(near_lo, at(k, i) - lo[i]);
      near_hi = std::min(near_hi, hi[i] - at(k, i));
    }
    u.limit = near_lo < near_hi ? lo[i] : hi[i];
    u.ratio = std::nan("");
    check.limits.push_back(u);
    if (u.violated_nodes > 0) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "joint %s leaves its range [%.4g, %.4g] rad at nodes %d-%d (by up to %.3g rad)",
                    names[i].c_str(), lo[i], hi[i], u.first_violated, u.last_violated,
                    u.worst_violation);
      check.warnings.push_back(buf);
    }
  }
  // Symmetric limits |value| ≤ limit of velocity (state offset n), acceleration (2n), torque.
  std::vector<std::vector<double>> torque;
  const auto symmetric = [&](const char* kind, const char* unit, int i, double limit,
                             bool in_llp, auto value) {
    if (!std::isfinite(limit)) return;
    LimitUse u;
    u.kind = kind;
    u.name = names[i];
    u.unit = unit;
    u.limit = limit;
    u.in_lower_level = in_llp;
    u = Scan(u, count, tolerance * limit, std::max(kViolation, 1e-6 * limit),
             [&](int k) { return limit - std::abs(value(k)); },
             [&](int k) { return std::abs(value(k)); }, true);
    u.ratio = u.peak / limit;
    check.limits.push_back(u);
    if (u.violated_nodes > 0) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "joint %s exceeds its %s limit %.4g %s at nodes %d-%d (peak %.4g %s, %.0f %% "
                    "of the limit)",
                    names[i].c_str(), kind, limit, unit, u.first_violated, u.last_violated,
                    u.peak, unit, 100.0 * u.ratio);
      check.warnings.push_back(buf);
    }
  };
  for (int i = 0; i < n; ++i)
    symmetric("velocity", "rad/s", i, spec.limits.VelocityLimit(model, i),
              kept.velocity_bounds && std::isfinite(kept.limits.VelocityLimit(model, i)),
              [&](int k) { return at(k, n + i); });
  for (int i = 0; i < n && !spec.limits.acceleration.empty(); ++i)
    symmetric("acceleration", "rad/s^2", i, spec.limits.acceleration[i],
              !kept.limits.acceleration.empty(), [&](int k) { return at(k, 2 * n + i); });
  bool any_torque = false;
  for (int i = 0; i < n; ++i) any_torque |= std::isfinite(spec.limits.TorqueLimit(model, i));
  if (any_torque) {
    for (int k = 0; k < count; ++k) {
      const std::vector<double> q(nodes[k].begin(), nodes[k].begin() + n);
      const std::vector<double> qd(nodes[k].begin() + n, nodes[k].begin() + 2 * n);
      const std::vector<double> qdd(nodes[k].begin() + 2 * n, nodes[k].begin() + 3 * n);
      torque.push_back(problem.arm().InverseDynamics(q, qd, qdd));
    }
    for (int i = 0; i < n; ++i)
      symmetric("torque", "N m", i, spec.limits.TorqueLimit(model, i), kept.limits.torques,
                [&](int k) { return torque[k][i]; });
  }
  // Planes: normal · p ≥ offset.
  for (const PlaneLimit& plane : spec.limits.planes) {
    std::vector<double> side(count);
    for (int k = 0; k < count; ++k) {
      const std::vector<double> q(nodes[k].begin(), nodes[k].begin() + n);
      const auto p = problem.arm().PointPosition(plane.point, q);
      side[k] = plane.normal[0] * p[0] + plane.normal[1] * p[1] + plane.normal[2] * p[2];
    }
    LimitUse u;
    u.kind = "plane";
    u.name = plane.point;
    u.unit = "m";
    u.limit = plane.offset;
    u.in_lower_level = !kept.limits.planes.empty();
    const auto margin = [&](int k) { return side[k] - plane.offset; };
    u = Scan(u, count, kActive, kViolation, margin, margin, false);
    u.ratio = std::nan("");
    check.limits.push_back(u);
    if (u.violated_nodes > 0) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "point %s crosses the plane normal . p >= %.4g m at nodes %d-%d (by up to "
                    "%.3g m)",
                    plane.point.c_str(), plane.offset, u.first_violated, u.last_violated,
                    u.worst_violation);
      check.warnings.push_back(buf);
    }
  }
  // Expressions (bounds.expressions): lower <= g(s, u) <= upper, each finite side one limit, its
  // margin in the expression's own units.
  if (!spec.limits.expressions.empty()) {
    costs::ArmSymbols symbols(model);
    core::ExprVector z = symbols.State();
    const core::ExprVector controls = symbols.Control();
    z.insert(z.end(), controls.begin(), controls.end());
    const std::vector<double> times = problem.transcription().Times(x);
    for (const ExpressionLimit& c : spec.limits.expressions) {
      const core::Function g("expression_limit", {z, {NodeTime()}},
                             {core::ExprVector{c.expression(symbols)}});
      // Only the limit's own nodes (a via-point's, a window's); the others are far inside it.
      std::vector<double> value(count, std::nan(""));
      for (int k : ExpressionLimitNodes(c, count - 1)) value[k] = g({nodes[k], {times[k]}})[0][0];
      bool in_lower_level = false;
      for (const ExpressionLimit& e : kept.limits.expressions) in_lower_level |= e.name == c.name;
      for (int side = 0; side < 2; ++side) {
        const double bound = side == 0 ? c.lower : c.upper;
        if (!std::isfinite(bound)) continue;
        LimitUse u;
        u.kind = "expression";
        u.name = c.name + (side == 0 ? " >= lower" : " <= upper");
        u.limit = bound;
        u.in_lower_level = in_lower_level;
        const auto margin = [&](int k) {
          if (std::isnan(value[k])) return HUGE_VAL;
          return side == 0 ? value[k] - bound : bound - value[k];
        };
        u = Scan(u, count, kActive, kViolation, margin, margin, false);
        u.ratio = std::nan("");
        check.limits.push_back(u);
        if (u.violated_nodes > 0) {
          char buf[320];
          std::snprintf(buf, sizeof buf, "%s: %s %.4g at nodes %d-%d (by up to %.3g)",
                        c.name.c_str(), side == 0 ? "below its lower bound" : "above its upper",
                        bound, u.first_violated, u.last_violated, u.worst_violation);
          check.warnings.push_back(buf);
        }
      }
    }
  }
  return check;
}

}  // namespace invoc::formulation
