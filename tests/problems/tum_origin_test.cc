// The TUM Kitchen loader's shoulder origin and rest samples (problems/tum_kitchen.h) on synthetic
// reaches whose truth is known (the initial guess stands in for a solver: no Ipopt needed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dsl/model_loader.h"
#include "problems/synthetic.h"
#include "problems/tum_kitchen.h"

namespace invoc::problems {
namespace {

namespace fs = std::filesystem;

SyntheticSet Generate(double noise_mm) {
  SyntheticSpec s;
  s.model = dsl::LoadModel("human-arm");
  s.types = {{"up", {{"hand_jerk", 1.0}}, {0.30, -0.10, 0.30}, 1.0},
             {"down", {{"joint_jerk", 1.0}}, {0.30, -0.20, -0.35}, 0.8}};
  s.start_q = {0.3, 0.2, 0.0, 1.4, 0.0};
  s.subjects = 3;
  s.intervals = 12;
  s.noise_mm = noise_mm;
  s.seed = 5;
  const ForwardSolve guess = [](core::Nlp& nlp, std::string* status) {
    std::vector<double> x(nlp.num_variables());
    nlp.InitialGuess(x.data());
    *status = "initial_guess";
    return x;
  };
  return GenerateSynthetic(s, guess);
}

std::vector<TrackedSegment> Load(const SyntheticSet& set, const std::string& name,
                                 ShoulderOrigin origin) {
  const fs::path dir = fs::path(testing::TempDir()) / ("invoc_origin_" + name);
  fs::remove_all(dir);
  WriteTumKitchen(set, dir.string());
  TumKitchenOptions o;
  o.rate = 0;  // the tracker's frames
  o.heading_deg = 0.0;
  o.shoulder_origin = origin;
  auto segs = LoadTumKitchen(dir.string(), o);
  fs::remove_all(dir);
  return segs;
}

/// RMS per coordinate (mm) of the hand samples of `a` − `b` over all segments.
double RmsMm(const std::vector<TrackedSegment>& a, const std::vector<TrackedSegment>& b) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].recording.hand.size(); ++k)
      for (int x = 0; x < 3; ++x, ++n)
        s += std::pow(a[i].recording.hand[k][x] - b[i].recording.hand[k][x], 2);
  return 1e3 * std::sqrt(s / n);
}

// σ = 2 mm on every marker. Per-frame origin: hand − shoulder has σ√2 = 2.83 mm per axis. Median
// origin: σ on the hand plus a constant offset of ≈ 1.25σ/√n (n ≈ 20–26 frames: ≈ 0.5 mm),
// together ≈ √(4 + 0.25) = 2.06 mm. Tolerances: 12 % on the per-frame figure (≈ 900 samples:
// the χ² spread of the RMS is ≈ 2.5 %, the segments' offsets are shared), median below 2.4 mm
// (1.2σ) and below the per-frame figure by at least 0.5 mm.
TEST(TumKitchenOrigin, MedianOriginKeepsTheShoulderNoiseOut) {
  const SyntheticSet clean = Generate(0.0), noisy = Generate(2.0);
  const auto truth = Load(clean, "clean", ShoulderOrigin::kFrame);
  const auto frame = Load(noisy, "frame", ShoulderOrigin::kFrame);
  const auto median = Load(noisy, "median", ShoulderOrigin::kMedian);
  const auto mean = Load(noisy, "mean", ShoulderOrigin::kMean);
  ASSERT_EQ(truth.size(), 6u);
  ASSERT_EQ(frame.size(), truth.size());
  const double e_frame = RmsMm(frame, truth), e_median = RmsMm(median, truth),
               e_mean = RmsMm(mean, truth);
  std::printf("hand error per axis: frame %.2f mm, median %.2f mm, mean %.2f mm\n", e_frame,
              e_median, e_mean);
  EXPECT_NEAR(e_frame, 2.0 * std::sqrt(2.0), 0.12 * 2.83);
  EXPECT_LT(e_median, 2.4);
  EXPECT_LT(e_mean, 2.4);
  EXPECT_LT(e_median, e_frame - 0.5);
}

// The generator stands still for 0.4 s (10 frames) before and after every reach: with the
// default 0.2 s window the loader finds 5 rest samples on each side, and on exact data they are
// the segment's first and last hand positions.
TEST(TumKitchenOrigin, RestSamplesAroundEachReach) {
  const SyntheticSet clean = Generate(0.0);
  const auto segs = Load(clean, "rest", ShoulderOrigin::kMedian);
  ASSERT_FALSE(segs.empty());
  for (const TrackedSegment& s : segs) {
    const models::Recording& r = s.recording;
    ASSERT_EQ(r.hand_before.size(), 5u) << s.name;
    ASSERT_EQ(r.hand_after.size(), 5u) << s.name;
    ASSERT_EQ(r.elbow_before.size(), 5u) << s.name;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(r.hand_before[0][a], r.hand.front()[a], 2e-5) << s.name;  // 0.01 mm rounding
      EXPECT_NEAR(r.hand_after[4][a], r.hand.back()[a], 1e-3) << s.name;   // last frame < T
    }
  }
}

}  // namespace
}  // namespace invoc::problems
