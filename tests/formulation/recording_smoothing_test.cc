// The polynomial smoothing of recordings (formulation/recording_smoothing.h).
#include "formulation/recording_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace invoc::formulation {
namespace {

/// A straight minimum-jerk reach of 0.4 m in 1 s, n samples: p(s) = p0 + d (10s³ − 15s⁴ + 6s⁵),
/// a quintic with zero velocity and acceleration at both ends.
Recording MinimumJerk(int n, double noise_mm, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1e-3 * noise_mm);
  Recording r;
  for (int k = 0; k < n; ++k) {
    const double s = k / double(n - 1), sg = s * s * s * (10 - 15 * s + 6 * s * s);
    r.t.push_back(s);
    r.hand.push_back({0.1 + 0.3 * sg + noise(rng), -0.1 + 0.2 * sg + noise(rng),
                      -0.2 + 0.2 * sg + noise(rng)});
  }
  return r;
}

// A quintic with rest ends lies in the constrained space for every d ≥ 5: reproduced to
// round-off, residual 0.
TEST(RecordingSmoothing, ReproducesARestToRestQuintic) {
  const Recording r = MinimumJerk(30, 0.0, 1);
  for (int d : {5, 10, 14}) {
    SmoothingReport rep;
    const Recording s = SmoothRecording(r, {d, true}, &rep);
    EXPECT_EQ(rep.degree, d);
    EXPECT_LT(rep.residual_mm, 1e-9);
    for (std::size_t k = 0; k < r.t.size(); ++k)
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.hand[k][a], r.hand[k][a], 1e-12);
  }
}

// White noise σ = 2 mm on n = 60 samples, degree 10 with rest ends: p = 11 − 4 = 7 free
// coefficients per axis. A linear least-squares fit keeps σ²·p/n of the noise variance and leaves
// σ²·(n − p)/n in the residual: expected fit error RMS 2·√(7/60) = 0.68 mm, residual RMS
// 2·√(53/60) = 1.88 mm. Tolerances: residual within 15 % (the χ² spread of 159 values is ≈ 6 %),
// fit error below 1.5× its expectation. The endpoints come out better than one noisy sample, whose
// 3-D error is 2·√3 = 3.5 mm RMS (measured: 1.6 mm at the last sample, where the fit's leverage is
// largest).
TEST(RecordingSmoothing, KeepsOnlyThePolynomialShareOfTheNoise) {
  const Recording clean = MinimumJerk(60, 0.0, 1), noisy = MinimumJerk(60, 2.0, 7);
  SmoothingReport rep;
  const Recording s = SmoothRecording(noisy, {10, true}, &rep);
  EXPECT_NEAR(rep.residual_mm, 2.0 * std::sqrt(53.0 / 60), 0.15 * 1.88);
  double e2 = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k)
    for (int a = 0; a < 3; ++a) e2 += std::pow(s.hand[k][a] - clean.hand[k][a], 2);
  EXPECT_LT(1e3 * std::sqrt(e2 / (3.0 * s.t.size())), 1.5 * 2.0 * std::sqrt(7.0 / 60));
  for (std::size_t k : {std::size_t{0}, s.t.size() - 1}) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) d2 += std::pow(s.hand[k][a] - clean.hand[k][a], 2);
    EXPECT_LT(1e3 * std::sqrt(d2), 2.0 * std::sqrt(3.0)) << "sample " << k;
  }
}

// Rest samples are further observations of the end values: with 10 still samples on each side
// the ends are estimated from 10 more values, and a fit of the noise-free reach with exact rest
// samples is still exact.
TEST(RecordingSmoothing, RestSamplesPinTheEnds) {
  Recording r = MinimumJerk(30, 0.0, 1);
  r.hand_before.assign(10, r.hand.front());
  r.hand_after.assign(10, r.hand.back());
  const Recording s = SmoothRecording(r, {10, true});
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(s.hand.front()[a], r.hand.front()[a], 1e-12);
    EXPECT_NEAR(s.hand.back()[a], r.hand.back()[a], 1e-12);
  }
  // A rest sample 1 cm off moves the start by about 1 cm / (1 + the fit's own weight there).
  r.hand_before.assign(10, {r.hand.front()[0] + 0.01, r.hand.front()[1], r.hand.front()[2]});
  const Recording moved = SmoothRecording(r, {10, true});
  EXPECT_GT(moved.hand.front()[0] - r.hand.front()[0], 0.005);
  EXPECT_LT(moved.hand.front()[0] - r.hand.front()[0], 0.01);
}

TEST(RecordingSmoothing, DegreeZeroIsTheIdentityAndTooFewSamplesAreRejected) {
  const Recording r = MinimumJerk(8, 1.0, 3);
  const Recording s = SmoothRecording(r, {0, true});
  EXPECT_EQ(s.hand, r.hand);
  Recording tiny = MinimumJerk(5, 0.0, 1);  // rest ends need ≥ 6 samples
  EXPECT_THROW(SmoothRecording(tiny, {10, true}), std::invalid_argument);
  tiny.t[2] = tiny.t[1];
  EXPECT_THROW(SmoothRecording(tiny, {10, false}), std::invalid_argument);
}

}  // namespace
}  // namespace invoc::formulation
