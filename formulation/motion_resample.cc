#include "formulation/motion_resample.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace invoc::formulation {
namespace {

using Rows = std::vector<std::vector<double>>;

// Where a sample falls: interval k and s ∈ [0, 1] within it.
struct Place {
  std::size_t k;
  double s, h;
};

// Rows [k][i] at the places; `rate` (same shape, the time derivative) or null for linear.
Rows Interpolate(const Rows& values, const Rows* rate, const std::vector<Place>& places) {
  Rows out;
  out.reserve(places.size());
  const bool hermite = rate && rate->size() == values.size();
  for (const Place& p : places) {
    const std::vector<double>& a = values[p.k];
    const std::vector<double>& b = values[p.k + 1];
    std::vector<double> row(a.size());
    const double s = p.s, s2 = s * s, s3 = s2 * s;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double bi = i < b.size() ? b[i] : a[i];
      if (hermite) {
        const double da = i < (*rate)[p.k].size() ? (*rate)[p.k][i] : 0.0;
        const double db = i < (*rate)[p.k + 1].size() ? (*rate)[p.k + 1][i] : 0.0;
        row[i] = (2 * s3 - 3 * s2 + 1) * a[i] + (s3 - 2 * s2 + s) * p.h * da +
                 (-2 * s3 + 3 * s2) * bi + (s3 - s2) * p.h * db;
      } else {
        row[i] = (1 - s) * a[i] + s * bi;
      }
    }
    out.push_back(std::move(row));
  }
  return out;
}

void CheckTimes(const std::vector<double>& t) {
  if (t.size() < 2) throw std::invalid_argument("a motion of fewer than two nodes cannot be resampled");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw std::invalid_argument("the motion's times do not increase at node " +
                                  std::to_string(k));
}

}  // namespace

Motion ResampleMotion(const Motion& motion, double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("the resampling step must be a positive number of seconds, not " +
                                std::to_string(dt));
  const std::vector<double>& t = motion.t;
  CheckTimes(t);
  const double span = t.back() - t.front();
  const double steps = std::floor(span / dt + 1e-9);
  if (steps + 1 > 1e7)
    throw std::invalid_argument("a step of " + std::to_string(dt) + " s over " +
                                std::to_string(span) + " s gives more than 10^7 samples");
  std::vector<double> times;
  for (int j = 0; j <= static_cast<int>(steps); ++j)
    times.push_back(std::min(t.front() + j * dt, t.back()));
  return MotionAt(motion, times);
}

std::string GridOutsideMotion(const Motion& motion, double duration) {
  const double tol = 1e-9 * duration;
  if (!motion.t.empty() && motion.t.front() <= tol && motion.t.back() >= duration - tol) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "its times cover [%.6g, %.6g] s but the problem's grid runs over [0, %.6g] s",
                motion.t.empty() ? 0.0 : motion.t.front(), motion.t.empty() ? 0.0 : motion.t.back(),
                duration);
  return buf;
}

Motion MotionAt(const Motion& motion, const std::vector<double>& times) {
  const std::vector<double>& t = motion.t;
  CheckTimes(t);
  Motion out;
  std::vector<Place> places;
  std::size_t k = 0;
  for (std::size_t j = 0; j < times.size(); ++j) {
    const double tj = times[j];
    if (!(tj >= t.front() && tj <= t.back()) || (j > 0 && !(tj >= times[j - 1])))
      throw std::invalid_argument("the time " + std::to_string(tj) + " s lies outside the "
                                  "motion's [" + std::to_string(t.front()) + ", " +
                                  std::to_string(t.back()) + "] s or the times decrease");
    while (k + 2 < t.size() && tj > t[k + 1]) ++k;
    const double h = t[k + 1] - t[k];
    // Within 1e-9 h of a node is the node: its row exactly (times computed as T k/N and as
    // (T/N) k differ in the last bits).
    double s = std::clamp((tj - t[k]) / h, 0.0, 1.0);
    if (s < 1e-9) s = 0.0;
    if (s > 1.0 - 1e-9) s = 1.0;
    places.push_back({k, s, h});
    out.t.push_back(tj);
  }
  auto column = [&](const Rows& values, const Rows* rate) {
    return values.size() == t.size() ? Interpolate(values, rate, places) : Rows{};
  };
  out.q = column(motion.q, &motion.qd);
  out.qd = column(motion.qd, &motion.qdd);
  out.qdd = column(motion.qdd, &motion.qddd);
  out.qddd = column(motion.qddd, nullptr);
  out.tau = column(motion.tau, nullptr);
  out.forces = column(motion.forces, nullptr);
  out.force_rates = column(motion.force_rates, nullptr);
  out.muscle_names = motion.muscle_names;
  for (const auto& [name, positions] : motion.points) {
    const auto v = motion.point_velocities.find(name);
    out.points[name] =
        column(positions, v != motion.point_velocities.end() ? &v->second : nullptr);
  }
  for (const auto& [name, velocities] : motion.point_velocities)
    out.point_velocities[name] = column(velocities, nullptr);
  return out;
}

}  // namespace invoc::formulation
