#include "dsl/plausibility.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace invoc::dsl {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Num(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

/// "FILE:LINE:COL: " where the file says where, else "FILE: ".
std::string At(const ProblemSpec& spec, const Location& where) {
  std::string s = spec.file;
  if (where.line > 0) s += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  return s + ": ";
}

/// The power of ten nearest to `ratio` (≥ 1), as "10", "100", "1000".
double NearestPowerOfTen(double ratio) { return std::pow(10.0, std::round(std::log10(ratio))); }

/// The unit mix-up that scales lengths by `factor` (a power of ten; > 1: too large).
std::string LengthUnitHint(double factor) {
  if (factor >= 500) return "about 1000× too large: positions in mm read as m?";
  if (factor >= 50) return "about 100× too large: positions in cm read as m?";
  if (factor >= 5) return "about 10× too large: positions in mm declared as cm?";
  if (factor <= 1.0 / 500) return "about 1000× too small: positions in m declared as mm?";
  if (factor <= 1.0 / 50) return "about 100× too small: positions in m declared as cm?";
  return "about 10× too small: positions in cm declared as mm?";
}

void CheckJointAngles(const ProblemSpec& spec, const models::ArmModel& model,
                      const EndpointSpec& e, const std::string& which,
                      std::vector<std::string>* out) {
  if (e.is_position()) return;
  const std::vector<std::string> names = model.ActiveJointNames();
  const std::vector<double> lo = model.LowerLimits(), hi = model.UpperLimits();
  std::vector<std::string> bad;  // joints whose value looks like degrees
  bool all_fit_as_degrees = true;
  for (std::size_t i = 0; i < e.q.size() && i < names.size(); ++i) {
    const double q = e.q[i];
    const bool has_range = std::isfinite(lo[i]) && std::isfinite(hi[i]);
    const double a = has_range ? lo[i] : -2 * kPi, b = has_range ? hi[i] : 2 * kPi;
    if (q >= a - 1e-9 && q <= b + 1e-9) continue;
    bad.push_back(names[i] + " = " + Num(q, 4) + " (range " + Num(a, 3) + " .. " + Num(b, 3) +
                  " rad)");
    const double rad = q * kPi / 180.0;
    if (!(rad >= a - 1e-9 && rad <= b + 1e-9)) all_fit_as_degrees = false;
  }
  if (bad.empty()) return;
  std::string text = At(spec, e.values) + which + " joint angles outside the joints' ranges:";
  for (std::size_t i = 0; i < bad.size(); ++i) text += (i ? ", " : " ") + bad[i];
  text += all_fit_as_degrees
              ? "; read as degrees they are inside: joint angles are in radians (deg × π/180)"
              : "; joint angles are in radians";
  out->push_back(text);
}

}  // namespace

double ReachBound(const models::ArmModel& model, const std::string& point) {
  const int k = model.PointIndex(point);
  if (k < 0) return 0.0;
  const models::Point& p = model.points[static_cast<std::size_t>(k)];
  double r = model.base.translation.norm() + p.position.norm();
  for (int i = 0; i <= p.joint && i < static_cast<int>(model.joints.size()); ++i)
    r += model.joints[i].pre.translation.norm() + model.joints[i].post.translation.norm();
  return r;
}

std::array<double, 3> PointAt(const models::ArmModel& model, const std::string& point,
                              const std::vector<double>& q) {
  // F_i = F_{i-1} · T_pre · Rot(u, θ) · T_post, θ = q + offset (models/frames.cc).
  const int k = model.PointIndex(point);
  if (k < 0) return {0.0, 0.0, 0.0};
  const models::Point& pt = model.points[static_cast<std::size_t>(k)];
  Eigen::Matrix3d r = model.base.rotation;
  Eigen::Vector3d p = model.base.translation;
  std::size_t active = 0;
  Eigen::Vector3d at = pt.position;  // a base-frame point (joint −1)
  for (int i = 0; i <= pt.joint && i < static_cast<int>(model.joints.size()); ++i) {
    const models::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const double qi = j.active ? (active < q.size() ? q[active] : 0.0) : j.fixed_value;
    if (j.active) ++active;
    p += r * j.pre.translation;
    r = r * j.pre.rotation;
    r = r * Eigen::AngleAxisd(qi + j.offset, j.axis.normalized()).toRotationMatrix();
    p += r * j.post.translation;
    r = r * j.post.rotation;
  }
  if (pt.joint >= 0) at = r * pt.position + p;  // pt.position is in F_joint
  return {at(0), at(1), at(2)};
}

std::vector<std::string> ProblemWarnings(const ProblemSpec& spec, const models::ArmModel& model) {
  std::vector<std::string> out;
  if (spec.duration) {
    const double t = *spec.duration;
    if (t > kMaxReachDuration) {
      std::string text = At(spec, spec.discretization_where) + "duration " + Num(t, 4) +
                         " s is longer than a human reach (" + Num(kMinReachDuration) + "–" +
                         Num(kMaxReachDuration) + " s)";
      if (t / 1000 >= kMinReachDuration && t / 1000 <= kMaxReachDuration)
        text += "; probably milliseconds: durations are in seconds (" + Num(t, 4) + " ms = " +
                Num(t / 1000, 4) + " s)";
      out.push_back(text);
    } else if (t < kMinReachDuration) {
      out.push_back(At(spec, spec.discretization_where) + "duration " + Num(t, 4) +
                    " s is shorter than a human reach (" + Num(kMinReachDuration) + "–" +
                    Num(kMaxReachDuration) + " s); durations are in seconds");
    }
  }
  if (spec.start) CheckJointAngles(spec, model, *spec.start, "start", &out);
  if (spec.goal) CheckJointAngles(spec, model, *spec.goal, "goal", &out);

  // Positions against the reach bound, and the reference's peak hand speed.
  std::array<double, 3> ends[2];
  bool known[2] = {false, false};
  const EndpointSpec* endpoints[2] = {spec.start ? &*spec.start : nullptr,
                                      spec.goal ? &*spec.goal : nullptr};
  const char* names[2] = {"start", "goal"};
  for (int e = 0; e < 2; ++e) {
    const EndpointSpec* ep = endpoints[e];
    if (!ep) continue;
    const double reach = ReachBound(model, ep->point);
    if (reach <= 0) continue;
    if (ep->is_position() && ep->position.size() == 3) {
      const double d = std::hypot(ep->position[0], ep->position[1], ep->position[2]);
      if (d > reach) {
        out.push_back(At(spec, ep->values) + names[e] + " " + ep->point + " position is " +
                      Num(d, 4) + " m from the base; model " + model.name + "'s " + ep->point +
                      " reaches at most " + Num(reach, 3) + " m; " +
                      LengthUnitHint(NearestPowerOfTen(std::max(1.0, d / (0.7 * reach)))) +
                      " (positions are in m)");
        continue;
      }
      ends[e] = {ep->position[0], ep->position[1], ep->position[2]};
      known[e] = ep->point == "hand";
    } else if (!ep->is_position() && static_cast<int>(ep->q.size()) == model.dof()) {
      ends[e] = PointAt(model, "hand", ep->q);
      known[e] = model.PointIndex("hand") >= 0;
    }
  }
  if (known[0] && known[1] && spec.duration && *spec.duration > 0) {
    const double d = std::hypot(ends[1][0] - ends[0][0], ends[1][1] - ends[0][1],
                                ends[1][2] - ends[0][2]);
    const double peak = 15.0 / 8.0 * d / *spec.duration;
    if (peak > kMaxHandSpeed)
      out.push_back(At(spec, spec.discretization_where) + "the hand would peak at " +
                    Num(peak, 3) + " m/s (" + Num(d, 3) + " m in " + Num(*spec.duration, 4) +
                    " s, minimum-jerk profile); human hands peak near 1–2 m/s and hardly beyond " +
                    Num(kMaxHandSpeed) + " m/s: is the duration in seconds?");
  }
  return out;
}

std::vector<std::string> RecordingWarnings(const models::Recording& rec,
                                           const models::ArmModel& model, const std::string& name,
                                           bool model_frame) {
  std::vector<std::string> out;
  if (rec.hand.size() < 2) return out;
  const double reach = ReachBound(model, "hand");
  std::array<double, 3> lo = rec.hand.front(), hi = rec.hand.front();
  double farthest = 0.0;
  for (const auto& p : rec.hand) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    farthest = std::max(farthest, std::hypot(p[0], p[1], p[2]));
  }
  const double extent = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const double moved = std::hypot(rec.hand.back()[0] - rec.hand.front()[0],
                                  rec.hand.back()[1] - rec.hand.front()[1],
                                  rec.hand.back()[2] - rec.hand.front()[2]);
  if (reach > 0) {
    // A reach covers a fair part of the arm's span: ~0.7 R is typical of the hand's extent.
    if (extent > 2 * reach) {
      out.push_back(name + ": the hand's path spans " + Num(extent, 4) +
                    " m, but model " + model.name + "'s hand reaches at most " + Num(reach, 3) +
                    " m from its base (" + Num(2 * reach, 3) + " m across); " +
                    LengthUnitHint(NearestPowerOfTen(extent / (0.7 * reach))));
    } else if (model_frame && farthest > reach) {
      out.push_back(name + ": the hand is " + Num(farthest, 4) + " m from the model's base, but " +
                    model.name + "'s hand reaches at most " + Num(reach, 3) +
                    " m; is the recording in the model's base frame, and in m?");
    } else if (extent < reach / 100 && moved < reach / 100) {
      out.push_back(name + ": the hand moves only " + Num(1000 * moved, 3) +
                    " mm (its path spans " + Num(1000 * extent, 3) + " mm) with an arm of " +
                    Num(reach, 3) + " m reach; " +
                    LengthUnitHint(NearestPowerOfTen(std::max(extent, 1e-9) / (0.3 * reach))));
    }
  }
  if (rec.t.size() == rec.hand.size() && rec.t.size() >= 2) {
    const double t = rec.t.back() - rec.t.front();
    if (t > kMaxReachDuration || t < kMinReachDuration) {
      std::string text = name + ": the recording lasts " + Num(t, 4) + " s, outside a human " +
                         "reach's " + Num(kMinReachDuration) + "–" + Num(kMaxReachDuration) + " s";
      if (t / 1000 >= kMinReachDuration && t / 1000 <= kMaxReachDuration)
        text += "; probably a time column in ms read as s (time_unit: ms)";
      out.push_back(text);
    }
    double peak = 0.0;
    for (std::size_t k = 1; k < rec.t.size(); ++k) {
      const double dt = rec.t[k] - rec.t[k - 1];
      if (!(dt > 0)) continue;
      const auto& a = rec.hand[k - 1];
      const auto& b = rec.hand[k];
      peak = std::max(peak, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) / dt);
    }
    if (peak > kMaxHandSpeed)
      out.push_back(name + ": the hand peaks at " + Num(peak, 3) + " m/s between samples; " +
                    "human hands peak near 1–2 m/s and hardly beyond " + Num(kMaxHandSpeed) +
                    " m/s: are the positions in m and the times in s (length_unit, time_unit)?");
  }
  return out;
}

std::string RmsdWarning(double rmsd_mm, const models::Recording& rec, const std::string& name) {
  if (rec.hand.size() < 2 || !std::isfinite(rmsd_mm)) return "";
  std::array<double, 3> lo = rec.hand.front(), hi = rec.hand.front();
  for (const auto& p : rec.hand)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double extent_mm = 1000 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  if (!(rmsd_mm > 0.5 * extent_mm)) return "";
  return name + ": the RMSD (" + Num(rmsd_mm, 4) + " mm) is more than half the recording's " +
         "extent (" + Num(extent_mm, 4) + " mm): the computed motion does not follow the " +
         "recording; check its units and frame";
}

}  // namespace invoc::dsl
