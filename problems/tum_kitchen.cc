#include "problems/tum_kitchen.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "problems/csv_reader.h"
#include "problems/path_checks.h"

namespace invoc::problems {
namespace {

/// m: a rest frame's hand lies this close to the segment's edge frame (several σ of 2 mm noise;
/// a hand moving at 5 cm/s leaves it within 0.2 s).
constexpr double kRestRadius = 0.01;

struct Frame {
  long instance;
  double t;
  Point3 hand, elbow, shoulder, left;
  int line;  ///< in poses.csv, for errors found after reading
};

/// Plausibility bounds that catch a wrong length unit (docs/formats.md, "Input limits"): a
/// hand is within an arm's length (< 1 m) of its shoulder, so 2.5 m means mm read as cm or m,
/// and a hand never further than 5 cm from the shoulder means m read as mm (the default).
/// Human hand speeds peak near 1–2 m/s (100 m/s: as in problems/trajectory_csv.cc).
constexpr double kMaxArmSpan = 2.5;     // m
constexpr double kMinArmSpan = 0.05;    // m
constexpr double kMaxHandSpeed = 100.0;  // m/s
/// Samples of one resampled segment: 10^7 at 50 Hz is 55 h, no reach lasts that long.
constexpr double kMaxSamples = 1e7;

std::string Num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

std::array<int, 3> JointColumns(const CsvReader& csv, const std::string& joint) {
  return {csv.RequireColumn(joint + "X"), csv.RequireColumn(joint + "Y"),
          csv.RequireColumn(joint + "Z")};
}

Point3 ReadPoint(const CsvReader& csv, const std::array<int, 3>& c, double scale) {
  return {scale * csv.Number(c[0]), scale * csv.Number(c[1]), scale * csv.Number(c[2])};
}

long Instance(const CsvReader& csv, int column) {
  const double v = csv.Number(column);
  // |v| ≤ 2^53 first: converting a larger double to long is undefined behaviour.
  if (!(std::fabs(v) <= 9007199254740992.0) || v != std::floor(v))
    throw DataError(csv.path(), csv.line(), "column 'instance': expected an integer frame number");
  return static_cast<long>(v);
}

double Norm(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// Runs [first, last] of consecutive frames with flag set.
std::vector<std::pair<std::size_t, std::size_t>> Runs(const std::vector<char>& flag) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t k = 0; k < flag.size();) {
    if (!flag[k]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e + 1 < flag.size() && flag[e + 1]) ++e;
    runs.emplace_back(k, e);
    k = e + 1;
  }
  return runs;
}

std::vector<double> SmoothedSpeed(const std::vector<Frame>& f, int smoothing) {
  const std::size_t n = f.size();
  std::vector<double> v(n, 0.0), s(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(n - 1, k + 1);
    if (b > a && f[b].t > f[a].t) v[k] = Norm(f[b].hand, f[a].hand) / (f[b].t - f[a].t);
  }
  // Moving average over the window [k − h, k + h] ∩ [0, n − 1] by prefix sums
  // P[j] = Σ_{i<j} v[i]: O(n) whatever the window (a file may ask for smoothing: 1e9).
  const long h = std::max(0, smoothing / 2);
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + v[k];
  for (long k = 0; k < static_cast<long>(n); ++k) {
    const long lo = std::max(0L, k - h), hi = std::min<long>(n - 1, k + h);
    s[k] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return s;
}

/// Unit checks of a frame read from poses.csv; `max_span` accumulates the hand–shoulder
/// distance's maximum for the too-small check after the last frame.
void CheckFrame(const CsvReader& csv, const Frame& f, const Frame* previous, double* max_span) {
  const double span = Norm(f.hand, f.shoulder);
  *max_span = std::max(*max_span, span);
  if (span > kMaxArmSpan)
    throw DataError(csv.path(), csv.line(),
                    "the hand is " + Num(span) + " m from the shoulder: no arm is " +
                        Num(kMaxArmSpan) + " m long; a length unit too large? (length_unit)");
  if (previous && f.t > previous->t) {
    const double v = Norm(f.hand, previous->hand) / (f.t - previous->t);
    if (v > kMaxHandSpeed)
      throw DataError(csv.path(), csv.line(),
                      "the hand moves at " + Num(v) + " m/s from the previous frame (limit " +
                          Num(kMaxHandSpeed) + " m/s); is the time or length unit right?");
  }
}

}  // namespace

Segmentation ParseSegmentation(const std::string& name) {
  if (name == "auto") return Segmentation::kAuto;
  if (name == "labels") return Segmentation::kLabels;
  if (name == "speed") return Segmentation::kSpeed;
  throw std::invalid_argument("unknown segmentation '" + name + "' (allowed: auto, labels, speed)");
}

ShoulderOrigin ParseShoulderOrigin(const std::string& name) {
  if (name == "frame") return ShoulderOrigin::kFrame;
  if (name == "mean") return ShoulderOrigin::kMean;
  if (name == "median") return ShoulderOrigin::kMedian;
  throw std::invalid_argument("unknown shoulder_origin '" + name +
                              "' (allowed: frame, mean, median)");
}

models::Recording Resample(const models::Recording& r, double rate) {
  if (rate <= 0.0) throw std::invalid_argument("Resample: rate must be > 0");
  models::Recording out;
  if (r.t.empty()) return out;
  const double t0 = r.t.front(), span = r.t.back() - t0;
  if (!(span * rate <= kMaxSamples))
    throw std::length_error("resampling " + Num(span) + " s at " + Num(rate) +
                            " Hz gives more than " + Num(kMaxSamples) +
                            " samples; is the time unit right?");
  const bool elbow = !r.elbow.empty();
  std::size_t seg = 0;
  // The 1e-9 slack keeps the last sample when span is a multiple of 1/rate up to round-off.
  for (long k = 0; k / rate <= span + 1e-9; ++k) {
    const double t = std::min(t0 + k / rate, r.t.back());
    while (seg + 2 < r.t.size() && r.t[seg + 1] < t) ++seg;
    const std::size_t nxt = std::min(seg + 1, r.t.size() - 1);
    const double dt = r.t[nxt] - r.t[seg];
    const double u = dt > 0 ? std::clamp((t - r.t[seg]) / dt, 0.0, 1.0) : 0.0;
    auto lerp = [&](const std::vector<std::array<double, 3>>& p) {
      std::array<double, 3> x;
      for (int a = 0; a < 3; ++a) x[a] = (1 - u) * p[seg][a] + u * p[nxt][a];
      return x;
    };
    out.t.push_back(t - t0);
    out.hand.push_back(lerp(r.hand));
    if (elbow) out.elbow.push_back(lerp(r.elbow));
  }
  out.hand_before = r.hand_before;  // rest samples: no times, nothing to resample
  out.hand_after = r.hand_after;
  out.elbow_before = r.elbow_before;
  out.elbow_after = r.elbow_after;
  return out;
}

std::vector<TrackedSegment> LoadTumKitchen(const std::string& folder,
                                           const TumKitchenOptions& o) {
  namespace fs = std::filesystem;
  const std::string poses_path = (fs::path(folder) / o.poses_file).string();
  if (!PathExists(poses_path))
    throw DataError(poses_path, 0, "no such file (a TUM Kitchen folder holds poses.csv)");
  std::vector<Frame> frames;
  {
    CsvReader csv(poses_path);
    const int inst = csv.RequireColumn("instance"), time = csv.RequireColumn("time");
    const auto hand = JointColumns(csv, o.hand_joint);
    const auto shoulder = JointColumns(csv, o.shoulder_joint);
    const bool has_elbow = !o.elbow_joint.empty();
    const bool has_left = !o.left_shoulder_joint.empty() && !o.heading_deg;
    std::array<int, 3> elbow{}, left{};
    if (has_elbow) elbow = JointColumns(csv, o.elbow_joint);
    if (has_left) left = JointColumns(csv, o.left_shoulder_joint);
    double max_span = 0.0;
    while (csv.Next()) {
      Frame f{};
      f.instance = Instance(csv, inst);
      f.t = o.time_scale * csv.Number(time);
      if (!frames.empty() && f.t <= frames.back().t)
        throw DataError(poses_path, csv.line(), "time does not increase");
      f.hand = ReadPoint(csv, hand, o.length_scale);
      f.shoulder = ReadPoint(csv, shoulder, o.length_scale);
      f.line = csv.line();
      CheckFrame(csv, f, frames.empty() ? nullptr : &frames.back(), &max_span);
      if (has_elbow) f.elbow = ReadPoint(csv, elbow, o.length_scale);
      if (has_left) f.left = ReadPoint(csv, left, o.length_scale);
      frames.push_back(f);
    }
    if (frames.size() < 2) throw DataError(poses_path, csv.line(), "fewer than two frames");
    if (max_span < kMinArmSpan)
      throw DataError(poses_path, 0,
                      "the hand (" + o.hand_joint + ") is never more than " + Num(max_span) +
                          " m from the shoulder (" + o.shoulder_joint +
                          "): a length unit too small? (length_unit, default mm)");
  }

  // Which frames belong to a reach.
  const std::string labels_path = (fs::path(folder) / o.labels_file).string();
  Segmentation mode = o.segmentation;
  if (mode == Segmentation::kAuto)
    mode = PathExists(labels_path) ? Segmentation::kLabels : Segmentation::kSpeed;
  std::vector<char> flag(frames.size(), 0);
  if (mode == Segmentation::kLabels) {
    if (!PathExists(labels_path))
      throw DataError(labels_path, 0, "no such file (segmentation: labels)");
    CsvReader csv(labels_path);
    const int inst = csv.RequireColumn("instance"), col = csv.RequireColumn(o.label_column);
    const std::string want = ToLower(o.label);
    std::unordered_set<long> reaching;
    while (csv.Next())
      if (ToLower(csv.Text(col)) == want) reaching.insert(Instance(csv, inst));
    for (std::size_t k = 0; k < frames.size(); ++k)
      flag[k] = reaching.count(frames[k].instance) > 0;
  } else {
    const std::vector<double> v = SmoothedSpeed(frames, o.smoothing);
    for (std::size_t k = 0; k < frames.size(); ++k) flag[k] = v[k] > o.speed_low;
    for (const auto& [a, b] : Runs(flag)) {
      const double peak = *std::max_element(v.begin() + a, v.begin() + b + 1);
      if (peak < o.speed_high) std::fill(flag.begin() + a, flag.begin() + b + 1, 0);
    }
  }

  std::vector<TrackedSegment> out;
  const bool has_elbow = !o.elbow_joint.empty();
  for (const auto& [a, b] : Runs(flag)) {
    if (b == a || frames[b].t - frames[a].t < o.min_duration) continue;
    if (o.rate > 0 && !((frames[b].t - frames[a].t) * o.rate <= kMaxSamples))
      throw DataError(poses_path, frames[a].line,
                      "a segment of " + Num(frames[b].t - frames[a].t) + " s from here: at " +
                          Num(o.rate) + " Hz more than " + Num(kMaxSamples) +
                          " samples; is the time unit right? (time_unit)");
    TrackedSegment s;
    s.first_instance = frames[a].instance;
    s.last_instance = frames[b].instance;
    s.name = std::to_string(s.first_instance) + "-" + std::to_string(s.last_instance);
    s.start_time = frames[a].t;
    // Heading ψ: x_B = y_B × z with y_B the mean horizontal left-minus-right shoulder vector.
    double psi = 0.0;
    if (o.heading_deg) {
      psi = *o.heading_deg * M_PI / 180.0;
    } else if (!o.left_shoulder_joint.empty()) {
      double yx = 0.0, yy = 0.0;
      for (std::size_t k = a; k <= b; ++k) {
        yx += frames[k].left[0] - frames[k].shoulder[0];
        yy += frames[k].left[1] - frames[k].shoulder[1];
      }
      if (std::hypot(yx, yy) > 0) psi = std::atan2(-yx, yy);  // x_B = (y_y, −y_x, 0)
    }
    s.heading_deg = psi * 180.0 / M_PI;
    const double c = std::cos(psi), sn = std::sin(psi);
    auto to_base = [&](const Point3& p, const Point3& sh) {
      const double vx = p[0] - sh[0], vy = p[1] - sh[1], vz = p[2] - sh[2];
      return Point3{c * vx + sn * vy, -sn * vx + c * vy, vz};
    };
    // The origin: per frame, or one point for the segment (mean or per-axis median).
    Point3 origin = frames[a].shoulder;
    if (o.shoulder_origin != ShoulderOrigin::kFrame) {
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> v;
        for (std::size_t k = a; k <= b; ++k) v.push_back(frames[k].shoulder[axis]);
        if (o.shoulder_origin == ShoulderOrigin::kMean) {
          double sum = 0.0;
          for (double x : v) sum += x;
          origin[axis] = sum / v.size();
        } else {
          std::sort(v.begin(), v.end());
          const std::size_t m = v.size() / 2;
          origin[axis] = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
        }
      }
    }
    s.origin = origin;
    auto origin_at = [&](std::size_t k) {
      return o.shoulder_origin == ShoulderOrigin::kFrame ? frames[k].shoulder : origin;
    };
    models::Recording raw, shoulder;
    for (std::size_t k = a; k <= b; ++k) {
      raw.t.push_back(frames[k].t);
      raw.hand.push_back(to_base(frames[k].hand, origin_at(k)));
      if (has_elbow) raw.elbow.push_back(to_base(frames[k].elbow, origin_at(k)));
      shoulder.t.push_back(frames[k].t);
      shoulder.hand.push_back(frames[k].shoulder);
    }
    // Rest frames: contiguous with the segment, not part of another one, within rest_window of
    // its edge frame in time and within kRestRadius of it in space (a displacement test: the
    // frame-to-frame speed of a still hand is dominated by tracker noise, ≈ 2.3σ√2/Δt).
    auto still = [&](std::size_t k, std::size_t edge) {
      return !flag[k] && std::abs(frames[k].t - frames[edge].t) <= o.rest_window + 1e-9 &&
             Norm(frames[k].hand, frames[edge].hand) < kRestRadius;
    };
    for (std::size_t k = a; k-- > 0 && o.rest_window > 0 && still(k, a);) {
      raw.hand_before.push_back(to_base(frames[k].hand, origin_at(k)));
      if (has_elbow) raw.elbow_before.push_back(to_base(frames[k].elbow, origin_at(k)));
    }
    for (std::size_t k = b + 1; k < frames.size() && o.rest_window > 0 && still(k, b); ++k) {
      raw.hand_after.push_back(to_base(frames[k].hand, origin_at(k)));
      if (has_elbow) raw.elbow_after.push_back(to_base(frames[k].elbow, origin_at(k)));
    }
    if (o.rate > 0) {
      s.recording = Resample(raw, o.rate);
      s.shoulder = Resample(shoulder, o.rate).hand;
    } else {
      s.recording = raw;
      for (double& t : s.recording.t) t -= frames[a].t;
      s.shoulder = shoulder.hand;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace invoc::problems
