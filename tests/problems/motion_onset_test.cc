// Onset and offset from the hand speed (problems/motion_onset.h) on a closed-form profile: a
// minimum-jerk reach of A = 0.3 m in T = 1 s along a fixed direction, s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,
// padded with 0.3 s of rest at both ends and sampled at 1 kHz. Its speed is
// v(τ) = (A/T)·30τ²(1 − τ)², peak 1.875 A/T at τ = ½, and it passes a fraction f of the peak where
// τ(1 − τ) = √f / 4, i.e. at τ* = (1 − √(1 − √f)) / 2 (and at 1 − τ*): the crossing the rule finds
// must be the first sample after 0.3 s + τ*T. With the walk back to the speed's last minimum the
// onset is the motion's first sample, 0.3 s, whatever the smoothing window (the file comment of
// motion_onset.h); with 1 mm of tracker noise within the time the reach spends below the noise.
#include "problems/motion_onset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace invoc::problems {
namespace {

constexpr double kA = 0.3, kT = 1.0, kRest = 0.3, kDt = 1e-3;
constexpr int kRestSamples = 300, kMotionSamples = 1000;  // kRest / kDt, kT / kDt

models::Recording MinimumJerkWithRest(double noise_mm = 0.0, double dt = kDt) {
  const int rest = static_cast<int>(std::lround(kRest / dt));
  const int motion = static_cast<int>(std::lround(kT / dt));
  const std::array<double, 3> start{0.1, -0.2, 0.05}, dir{1.0 / 3, 2.0 / 3, 2.0 / 3};
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3 * noise_mm);
  models::Recording r;
  for (int k = 0; k <= 2 * rest + motion; ++k) {
    const double t = k * dt;
    const double tau = std::clamp((t - kRest) / kT, 0.0, 1.0);
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    std::array<double, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = start[i] + kA * s * dir[i] + (noise_mm > 0 ? noise(rng) : 0.0);
    r.t.push_back(t);
    r.hand.push_back(p);
    r.elbow.push_back({p[0], p[1], p[2] - 0.3});
  }
  return r;
}

double TauStar(double f) { return 0.5 * (1.0 - std::sqrt(1.0 - std::sqrt(f))); }

TEST(MotionOnset, CrossingOfTheMinimumJerkProfileIsTheAnalyticOne) {
  const models::Recording r = MinimumJerkWithRest();
  for (double f : {0.05, 0.2}) {
    MotionOnsetOptions o;
    o.fraction = f;
    o.floor_m_s = 0.0;
    o.min_duration_s = 0.0;
    o.smoothing_s = 0.0;  // the central difference: error ~ A s‴ Δt² / 6 ≈ 3e-6 m/s, ≪ v′ Δt
    o.back_to_minimum = false;
    const MotionWindow w = DetectMotion(r.t, r.hand, o);
    EXPECT_NEAR(w.peak_speed, 1.875 * kA / kT, 1e-5);
    EXPECT_NEAR(w.threshold, f * 1.875 * kA / kT, 1e-5);
    const double on = kRest + TauStar(f) * kT, off = kRest + (1.0 - TauStar(f)) * kT;
    // The first sample above v*: in (on, on + Δt]; the last one in [off − Δt, off).
    EXPECT_GT(w.onset_t, on) << "f = " << f;
    EXPECT_LE(w.onset_t, on + kDt + 1e-9) << "f = " << f;
    EXPECT_LT(w.offset_t, off) << "f = " << f;
    EXPECT_GE(w.offset_t, off - kDt - 1e-9) << "f = " << f;
    EXPECT_EQ(w.first, w.crossing_first);
    EXPECT_EQ(w.dropped_before() + w.dropped_after() + (w.last - w.first + 1), r.t.size());
  }
}

TEST(MotionOnset, WalkBackFindsTheMotionsFirstAndLastSample) {
  const models::Recording r = MinimumJerkWithRest();
  for (double smoothing : {0.0, 0.02, 0.1, 0.2}) {
    MotionOnsetOptions o;  // defaults: 5 %, floor 0.05 m/s, 0.05 s
    o.smoothing_s = smoothing;
    const MotionWindow w = DetectMotion(r.t, r.hand, o);
    EXPECT_EQ(w.first, static_cast<std::size_t>(kRestSamples)) << "smoothing " << smoothing;
    EXPECT_EQ(w.last, static_cast<std::size_t>(kRestSamples + kMotionSamples))
        << "smoothing " << smoothing;
    EXPECT_NEAR(w.onset_t, kRest, 1e-9);
    EXPECT_NEAR(w.offset_t, kRest + kT, 1e-9);
    const models::Recording trimmed = TrimRecording(r, w);
    ASSERT_EQ(trimmed.t.size(), static_cast<std::size_t>(kMotionSamples + 1));
    EXPECT_EQ(trimmed.elbow.size(), trimmed.t.size());
    EXPECT_DOUBLE_EQ(trimmed.hand.front()[1], r.hand[kRestSamples][1]);
  }
}

TEST(MotionOnset, RecordingWithoutRestKeepsEverySample) {
  // The motion alone (its ends at rest, no still samples around it): nothing to drop.
  models::Recording r = MinimumJerkWithRest();
  MotionOnsetOptions o;
  const MotionWindow w0 = DetectMotion(r.t, r.hand, o);
  r = TrimRecording(r, w0);
  const MotionWindow w = DetectMotion(r.t, r.hand, o);
  EXPECT_EQ(w.first, 0u);
  EXPECT_EQ(w.last, r.t.size() - 1);
}

TEST(MotionOnset, NoisyRecordingOnsetWithinTheTimeBelowTheNoise) {
  // σ = 1 mm at 100 Hz, smoothing window 0.1 s (11 samples): the slope's noise per axis is
  // σ / √(Δt² Σ j²) = 1 mm / (0.01 s · √110) ≈ 9.5 mm/s, its 3-D norm ≈ 15 mm/s on average,
  // dips below the signal possible while the signal is under ~2× that. The reach's speed
  // 30 (A/T) τ² is under 30 mm/s until τ ≈ 0.058, and the window (±0.05 s) sees the motion
  // 0.05 s before it starts: the minimum, the onset, falls within 0.058 s after the start or
  // 0.05 s before it.
  const models::Recording r = MinimumJerkWithRest(1.0, 0.01);
  const MotionWindow w = DetectMotion(r.t, r.hand, {});
  EXPECT_NEAR(w.onset_t, kRest, 0.058);
  EXPECT_NEAR(w.offset_t, kRest + kT, 0.058);
  std::printf("noisy: onset %.3f s, offset %.3f s (truth %.3f, %.3f), threshold %.4f m/s\n",
              w.onset_t, w.offset_t, kRest, kRest + kT, w.threshold);
}

TEST(MotionOnset, MalformedCasesGiveClearErrors) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A hand that never moves: exactly still, and still with 1 mm noise at 100 Hz (its speed's
  // noise, ≈ 15 mm/s on average, stays below the 0.05 m/s floor).
  models::Recording still = MinimumJerkWithRest(0.0, 0.01);
  for (auto& p : still.hand) p = still.hand.front();
  EXPECT_NE(message([&] { DetectMotion(still.t, still.hand); }).find("the hand never moves"),
            std::string::npos);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (auto& p : still.hand)
    for (double& x : p) x += noise(rng);
  EXPECT_NE(message([&] { DetectMotion(still.t, still.hand); }).find("the hand never moves"),
            std::string::npos);
  const models::Recording r = MinimumJerkWithRest(0.0, 0.01);
  for (double f : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
    MotionOnsetOptions o;
    o.fraction = f;
    EXPECT_NE(message([&] { DetectMotion(r.t, r.hand, o); }).find("fraction: must be in (0, 1)"),
              std::string::npos)
        << f;
  }
  MotionOnsetOptions o;
  o.min_duration_s = -1.0;
  EXPECT_NE(message([&] { DetectMotion(r.t, r.hand, o); }).find("min_duration_s"),
            std::string::npos);
  o = {};
  o.min_duration_s = 5.0;  // longer than the whole reach
  EXPECT_NE(message([&] { DetectMotion(r.t, r.hand, o); }).find("never stays above"),
            std::string::npos);
  std::vector<double> t3(r.t.begin(), r.t.begin() + 3);
  std::vector<std::array<double, 3>> h3(r.hand.begin(), r.hand.begin() + 3);
  EXPECT_NE(message([&] { DetectMotion(t3, h3); }).find("at least 4 samples"), std::string::npos);
  std::vector<double> bad_t = r.t;
  bad_t[5] = bad_t[4];
  EXPECT_NE(message([&] { DetectMotion(bad_t, r.hand); }).find("times must increase"),
            std::string::npos);
}

}  // namespace
}  // namespace invoc::problems
