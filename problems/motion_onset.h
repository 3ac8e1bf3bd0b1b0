// Onset and offset of a recorded reach from the hand speed (docs/method.md, "Onset and offset"),
// so that a recording with rest (or drift) at its ends is identified over the motion alone: the
// lower level starts and ends at rest (q̇ = q̈ = 0) and its duration is the recording's span, so
// rest samples at the ends would make the computed motion slower than the recorded one.
//
// Speed. v_k = ‖ĉ_k‖, ĉ_k the least-squares slope (per axis) of the hand positions over the
// samples within ±smoothing_s/2 of t_k (at least k ± 1; cut at the ends): the optimal linear
// estimate of the velocity on the window, whose noise is σ / √Σ(t_j − t̄)² per axis for white
// tracker noise σ (≈ 9.5 mm/s at 100 Hz, σ = 1 mm, 0.1 s) — a plain central difference would
// give σ / (√2 Δt) ≈ 70 mm/s, above the threshold of a slow reach. With ±1 sample and uniform
// times it is the central difference (p_{k+1} − p_{k−1}) / (2Δt).
//
// Rule. v* = max(fraction · max_k v_k, floor_m_s). The crossing c_on is the first sample from
// which v stays > v* for at least min_duration_s; then (back_to_minimum) the scan walks back
// from c_on while the speed keeps falling, v_{m−1} < v_m, to the speed's last minimum m before
// the crossing — where the motion rises out of the rest's noise, not where it happens to pass v*
// (a minimum-jerk reach passes 5 % of its peak speed at 5.9 % of its duration); under noise the
// walk goes on through dips while the speed is above ν, the median speed of the samples before
// the crossing (the rest's noise level where there is rest). The onset is m itself — a speed
// indistinguishable from rest — or, when v_m = 0 exactly (a hand exactly still), the end hi_m of
// m's window [lo_m, hi_m], which is then wholly at rest: the smoothing spreads the rise by half
// a window and this takes it back, so that the onset of an exactly still rest followed by a
// motion is the motion's first sample whatever the window. A minimum at the recording's first
// sample means no rest before the motion: nothing is dropped. The offset is the same rule run
// from the end. Samples outside [onset, offset] are dropped; times keep the recording's clock.
#ifndef INVOC_PROBLEMS_MOTION_ONSET_H_
#define INVOC_PROBLEMS_MOTION_ONSET_H_

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "models/recording.h"

namespace invoc::problems {

struct MotionOnsetOptions {
  double fraction = 0.05;        ///< of the peak speed, in (0, 1)
  double floor_m_s = 0.05;       ///< m/s, ≥ 0: v* is never below it (above a still hand's noise)
  double min_duration_s = 0.05;  ///< s, ≥ 0: v stays above v* this long from the crossing
  double smoothing_s = 0.1;      ///< s, ≥ 0: width of the slope window (0: ±1 sample)
  bool back_to_minimum = true;   ///< walk back from the crossing to the speed's last minimum
};

/// "fraction: must be in (0, 1)" etc. for options out of range; "" when they are valid.
std::string MotionOnsetOptionsError(const MotionOnsetOptions& o);

/// The motion's window in a recording (sample indices inclusive, times of the recording's clock).
struct MotionWindow {
  std::size_t first = 0, last = 0;  ///< onset and offset samples
  double onset_t = 0.0, offset_t = 0.0;
  std::size_t crossing_first = 0, crossing_last = 0;  ///< where v first and last passes v*
  double peak_speed = 0.0;  ///< m/s, max of the smoothed speed
  double threshold = 0.0;   ///< v* (m/s)
  std::size_t samples = 0;  ///< of the whole recording
  std::size_t dropped_before() const { return first; }
  std::size_t dropped_after() const { return samples - 1 - last; }
};

/// The smoothed hand speed v_k (m/s) of the file comment. Needs ≥ 2 samples, increasing times.
std::vector<double> SmoothedHandSpeed(const std::vector<double>& t,
                                      const std::vector<std::array<double, 3>>& hand,
                                      double smoothing_s);

/// The window of the rule above. Throws std::invalid_argument with a sentence for options out
/// of range, fewer than 4 samples, non-increasing times, a hand that never moves faster than
/// v* (“the hand never moves: peak speed … m/s …”), or no run above v* lasting min_duration_s.
MotionWindow DetectMotion(const std::vector<double>& t,
                          const std::vector<std::array<double, 3>>& hand,
                          const MotionOnsetOptions& options = {});

/// The recording's samples first..last (hand, elbow, times); rest samples carried over.
models::Recording TrimRecording(const models::Recording& r, const MotionWindow& w);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_MOTION_ONSET_H_
