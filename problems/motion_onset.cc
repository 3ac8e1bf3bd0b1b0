#include "problems/motion_onset.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace invoc::problems {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// The first sample c from which v stays > v* for min_duration_s (scanning forward); npos: none.
std::size_t Crossing(const std::vector<double>& t, const std::vector<double>& v, double vstar,
                     double min_duration) {
  const std::size_t n = v.size();
  std::size_t k = 0;
  while (k < n) {
    if (!(v[k] > vstar)) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e + 1 < n && v[e + 1] > vstar) ++e;
    if (t[e] - t[k] >= min_duration - 1e-12) return k;
    k = e + 1;
  }
  return std::string::npos;
}

// The median of v[a, b) (0 when empty).
double MedianOf(const std::vector<double>& v, std::size_t a, std::size_t b) {
  if (b <= a) return 0.0;
  std::vector<double> w(v.begin() + static_cast<std::ptrdiff_t>(a),
                        v.begin() + static_cast<std::ptrdiff_t>(b));
  std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
  return w[w.size() / 2];
}

}  // namespace

std::string MotionOnsetOptionsError(const MotionOnsetOptions& o) {
  if (!(o.fraction > 0.0 && o.fraction < 1.0))
    return "fraction: must be in (0, 1) (of the peak hand speed), not " + Num(o.fraction);
  if (!(o.floor_m_s >= 0.0 && o.floor_m_s <= 10.0))
    return "floor_m_s: must be in 0..10 (m/s), not " + Num(o.floor_m_s);
  if (!(o.min_duration_s >= 0.0 && o.min_duration_s <= 60.0))
    return "min_duration_s: must be in 0..60 (s), not " + Num(o.min_duration_s);
  if (!(o.smoothing_s >= 0.0 && o.smoothing_s <= 10.0))
    return "smoothing_s: must be in 0..10 (s), not " + Num(o.smoothing_s);
  return "";
}

namespace {

// v_k with each sample's window [lo_k, hi_k].
struct Speed {
  std::vector<double> v;
  std::vector<std::size_t> lo, hi;
};

Speed SpeedWithWindows(const std::vector<double>& t,
                       const std::vector<std::array<double, 3>>& hand, double smoothing_s) {
  const std::size_t n = t.size();
  if (n < 2 || hand.size() != n)
    throw std::invalid_argument("the hand speed needs at least 2 samples with times");
  for (std::size_t k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1]))
      throw std::invalid_argument("times must increase (sample " + std::to_string(k) + ")");
  const double half = 0.5 * smoothing_s + 1e-9;
  Speed out;
  out.v.resize(n);
  out.lo.resize(n);
  out.hi.resize(n);
  std::size_t a = 0, b = 0;  // window [a, b] around k
  for (std::size_t k = 0; k < n; ++k) {
    while (t[k] - t[a] > half && a + 1 < k) ++a;
    if (b < k) b = k;
    while (b + 1 < n && t[b + 1] - t[k] <= half) ++b;
    const std::size_t lo = std::min(a, k > 0 ? k - 1 : 0);
    const std::size_t hi = std::max(b, std::min(k + 1, n - 1));
    out.lo[k] = lo;
    out.hi[k] = hi;
    // Least-squares slope per axis: Σ (t_j − t̄)(p_j − p_lo) / Σ (t_j − t̄)² (p_lo for p̄: the
    // same since Σ (t_j − t̄) = 0, and exactly 0 for a hand exactly still, where a rounded mean
    // would leave rounding noise whose dips the walk back would stop at).
    double tm = 0.0;
    for (std::size_t j = lo; j <= hi; ++j) tm += t[j];
    tm /= static_cast<double>(hi - lo + 1);
    double stt = 0.0;
    std::array<double, 3> stp{0.0, 0.0, 0.0};
    for (std::size_t j = lo; j <= hi; ++j) {
      const double d = t[j] - tm;
      stt += d * d;
      for (int i = 0; i < 3; ++i) stp[i] += d * (hand[j][i] - hand[lo][i]);
    }
    out.v[k] = std::sqrt(stp[0] * stp[0] + stp[1] * stp[1] + stp[2] * stp[2]) / stt;
  }
  return out;
}

}  // namespace

std::vector<double> SmoothedHandSpeed(const std::vector<double>& t,
                                      const std::vector<std::array<double, 3>>& hand,
                                      double smoothing_s) {
  return SpeedWithWindows(t, hand, smoothing_s).v;
}

MotionWindow DetectMotion(const std::vector<double>& t,
                          const std::vector<std::array<double, 3>>& hand,
                          const MotionOnsetOptions& o) {
  if (const std::string e = MotionOnsetOptionsError(o); !e.empty())
    throw std::invalid_argument(e);
  const std::size_t n = t.size();
  if (n < 4 || hand.size() != n)
    throw std::invalid_argument("onset detection needs at least 4 samples of the hand, not " +
                                std::to_string(std::min(n, hand.size())));
  const Speed speed = SpeedWithWindows(t, hand, o.smoothing_s);
  const std::vector<double>& v = speed.v;
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("the hand speed is not finite");
  MotionWindow w;
  w.samples = n;
  w.peak_speed = *std::max_element(v.begin(), v.end());
  w.threshold = std::max(o.fraction * w.peak_speed, o.floor_m_s);
  if (!(w.peak_speed > w.threshold))
    throw std::invalid_argument("the hand never moves: peak speed " + Num(w.peak_speed) +
                                " m/s is not above the onset threshold " + Num(w.threshold) +
                                " m/s (floor_m_s)");
  const std::size_t c_on = Crossing(t, v, w.threshold, o.min_duration_s);
  // The offset: the same scan on the reversed recording.
  std::vector<double> tr(n), vr(v.rbegin(), v.rend());
  for (std::size_t k = 0; k < n; ++k) tr[k] = -t[n - 1 - k];
  const std::size_t c_off_r = Crossing(tr, vr, w.threshold, o.min_duration_s);
  if (c_on == std::string::npos || c_off_r == std::string::npos)
    throw std::invalid_argument("the hand speed never stays above " + Num(w.threshold) +
                                " m/s for min_duration_s = " + Num(o.min_duration_s) + " s");
  const std::size_t c_off = n - 1 - c_off_r;
  w.crossing_first = c_on;
  w.crossing_last = c_off;
  std::size_t first = c_on, last = c_off;
  if (o.back_to_minimum) {
    // The speed's last minimum m before the crossing: its window [lo_m, hi_m] is the last one
    // at rest, so the motion starts at hi_m (the smoothing spreads the rise by half a window;
    // for exact rest and ±1 sample, hi_m is the first sample of the motion).
    // Under noise the speed has dips while the motion is still rising out of it: the walk goes
    // on through every sample faster than the rest's median speed ν (of the samples beyond the
    // crossing: mostly rest where there is rest; where there is none, the slow start itself,
    // and the walk reaches the recording's end).
    std::size_t m = c_on;
    const double nu_on = MedianOf(v, 0, c_on);
    while (m > 0 && (v[m - 1] < v[m] || v[m] > nu_on)) --m;
    // m = 0: the recording begins within the rise (no rest before it), nothing is dropped.
    // A minimum of exactly zero says its whole window is still: the motion starts at hi_m. One at
    // the noise's level says only that the speed there is indistinguishable from rest: m.
    first = m == 0 ? 0 : std::min(v[m] == 0.0 ? speed.hi[m] : m, c_on);
    m = c_off;
    const double nu_off = MedianOf(v, c_off + 1, n);
    while (m + 1 < n && (v[m + 1] < v[m] || v[m] > nu_off)) ++m;
    last = m == n - 1 ? n - 1 : std::max(v[m] == 0.0 ? speed.lo[m] : m, c_off);
  }
  if (last < first + 3)
    throw std::invalid_argument("the motion found from the hand speed spans fewer than 4 samples");
  w.first = first;
  w.last = last;
  w.onset_t = t[first];
  w.offset_t = t[last];
  return w;
}

models::Recording TrimRecording(const models::Recording& r, const MotionWindow& w) {
  models::Recording out;
  const auto b = static_cast<std::ptrdiff_t>(w.first), e = static_cast<std::ptrdiff_t>(w.last) + 1;
  out.t.assign(r.t.begin() + b, r.t.begin() + e);
  out.hand.assign(r.hand.begin() + b, r.hand.begin() + e);
  if (!r.elbow.empty()) out.elbow.assign(r.elbow.begin() + b, r.elbow.begin() + e);
  out.hand_before = r.hand_before;
  out.hand_after = r.hand_after;
  out.elbow_before = r.elbow_before;
  out.elbow_after = r.elbow_after;
  return out;
}

}  // namespace invoc::problems
