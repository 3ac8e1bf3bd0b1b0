// DTW against an independent full-matrix dynamic programme, the band, start normalisation,
// LB_Keogh as a lower bound, early abandoning, and the parallel pairwise matrix.
#include "problems/dtw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace invoc::problems {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Path3 RandomWalk(std::mt19937& rng, int n) {
  std::normal_distribution<double> step(0.0, 0.01);
  Path3 p(n);
  Point3 x{0.1 * step(rng), 0.1 * step(rng), 0.1 * step(rng)};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) x[k] += step(rng);
    p[i] = x;
  }
  return p;
}

/// The textbook recurrence on a full (n+1) × (m+1) matrix, written independently of the
/// library: a cell outside the band |i − j| ≤ w is +∞.
double ReferenceDtw(const Path3& a, const Path3& b, int w) {
  const int n = a.size(), m = b.size();
  std::vector<std::vector<double>> g(n + 1, std::vector<double>(m + 1, kInf));
  g[0][0] = 0.0;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      if (w >= 0 && std::abs(i - j) > w) continue;
      const double d = std::sqrt(std::pow(a[i - 1][0] - b[j - 1][0], 2) +
                                 std::pow(a[i - 1][1] - b[j - 1][1], 2) +
                                 std::pow(a[i - 1][2] - b[j - 1][2], 2));
      g[i][j] = d + std::min({g[i - 1][j], g[i][j - 1], g[i - 1][j - 1]});
    }
  return g[n][m];
}

// Sums of up to ~n + m positive terms in a different order: the two agree to a few ulps of the
// total, 1e-12 relative is ample.
constexpr double kRel = 1e-12;

TEST(DtwTest, MatchesFullMatrixDpWithoutBand) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + rng() % 70, m = 1 + rng() % 70;  // different lengths, including 1
    const Path3 a = RandomWalk(rng, n), b = RandomWalk(rng, m);
    const double ref = ReferenceDtw(a, b, -1);
    EXPECT_NEAR(Dtw(a, b), ref, kRel * ref) << n << " x " << m;
  }
}

TEST(DtwTest, MatchesFullMatrixDpWithBandWidenedByLengthDifference) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 80; ++trial) {
    const int n = 2 + rng() % 60, m = 2 + rng() % 60, w = rng() % 12;
    const Path3 a = RandomWalk(rng, n), b = RandomWalk(rng, m);
    const int w_eff = std::max(w, std::abs(n - m));
    EXPECT_EQ(EffectiveWindow(w, n, m), w_eff);
    const double ref = ReferenceDtw(a, b, w_eff);
    ASSERT_TRUE(std::isfinite(ref));
    DtwOptions o;
    o.window = w;
    EXPECT_NEAR(Dtw(a, b, o), ref, kRel * ref) << n << " x " << m << " w " << w;
    // A band only removes paths: never below the unconstrained distance.
    EXPECT_GE(Dtw(a, b, o), Dtw(a, b) * (1 - kRel));
  }
}

TEST(DtwTest, BasicProperties) {
  std::mt19937 rng(3);
  const Path3 a = RandomWalk(rng, 40), b = RandomWalk(rng, 55);
  EXPECT_EQ(Dtw(a, a), 0.0);
  EXPECT_NEAR(Dtw(a, b), Dtw(b, a), kRel * Dtw(a, b));  // symmetric cost, symmetric steps
  EXPECT_EQ(Dtw({}, {}), 0.0);
  EXPECT_EQ(Dtw(a, {}), kInf);
  // A path repeated sample by sample warps onto itself at no cost.
  Path3 slow;
  for (const Point3& p : a) slow.insert(slow.end(), 2, p);
  EXPECT_EQ(Dtw(a, slow), 0.0);
  // Single points: the distance is the sum of distances of b's points to a's one point.
  const Path3 one = {a[0]};
  double sum = 0.0;
  for (const Point3& p : b)
    sum += std::sqrt(std::pow(p[0] - a[0][0], 2) + std::pow(p[1] - a[0][1], 2) +
                     std::pow(p[2] - a[0][2], 2));
  EXPECT_NEAR(Dtw(one, b), sum, kRel * sum);
}

TEST(DtwTest, StartNormalisationRemovesATranslation) {
  std::mt19937 rng(4);
  const Path3 a = RandomWalk(rng, 30);
  Path3 b = a;
  for (Point3& p : b) p = {p[0] + 0.3, p[1] - 0.2, p[2] + 0.1};
  DtwOptions o;
  o.normalize_start = true;
  EXPECT_NEAR(Dtw(a, b, o), 0.0, 1e-12);
  EXPECT_GT(Dtw(a, b), 1.0);
  const Path3 c = RandomWalk(rng, 35);
  EXPECT_NEAR(Dtw(a, c, o), ReferenceDtw(StartNormalized(a), StartNormalized(c), -1),
              kRel * Dtw(a, c, o));
}

TEST(DtwTest, LbKeoghNeverExceedsTheDistance) {
  std::mt19937 rng(5);
  int tight = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + rng() % 50, m = 2 + rng() % 50;
    DtwOptions o;
    o.window = static_cast<int>(rng() % 3) == 0 ? -1 : static_cast<int>(rng() % 10);
    o.normalize_start = trial % 2 == 1;
    const Path3 a = RandomWalk(rng, n), b = RandomWalk(rng, m);
    const double lb = LbKeogh(a, MakeEnvelope(b, a.size(), o), o);
    const double d = Dtw(a, b, o);
    EXPECT_LE(lb, d * (1 + kRel)) << n << " x " << m << " w " << o.window;
    EXPECT_GE(lb, 0.0);
    if (lb > 0.1 * d) ++tight;
  }
  // It is a useful bound, not just 0: on random walks with narrow bands it is often a sizeable
  // fraction of the distance.
  EXPECT_GT(tight, 20);
}

TEST(DtwTest, BoundedRunIsExactBelowTheCutoffAndAbandonsAbove) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 50; ++trial) {
    const Path3 a = RandomWalk(rng, 20 + rng() % 40), b = RandomWalk(rng, 20 + rng() % 40);
    DtwOptions o;
    o.window = trial % 2 ? 8 : -1;
    const double d = Dtw(a, b, o);
    EXPECT_EQ(DtwBounded(a, b, o, d * 1.01), d);
    EXPECT_EQ(DtwBounded(a, b, o, kInf), d);
    const double below = DtwBounded(a, b, o, d * 0.5);
    EXPECT_TRUE(below == kInf || below == d);  // abandoned, or finished (never a wrong value)
  }
}

TEST(DtwTest, NearestNeighbourWithPruningEqualsBruteForce) {
  std::mt19937 rng(7);
  std::vector<Path3> pool;
  for (int i = 0; i < 40; ++i) pool.push_back(RandomWalk(rng, 30 + rng() % 10));
  DtwOptions o;
  o.window = 5;
  for (int q = 0; q < 10; ++q) {
    const Path3 query = RandomWalk(rng, 35);
    double best = kInf;
    for (const Path3& c : pool) best = std::min(best, Dtw(query, c, o));
    double d = 0.0;
    int pruned = 0;
    const int idx = NearestByDtw(query, pool, o, &d, &pruned);
    ASSERT_GE(idx, 0);
    EXPECT_EQ(d, best);
    EXPECT_EQ(Dtw(query, pool[idx], o), best);
  }
}

TEST(DtwTest, PairwiseMatrixIsSymmetricAndEqualsSerialRuns) {
  std::mt19937 rng(8);
  std::vector<Path3> paths;
  for (int i = 0; i < 17; ++i) paths.push_back(RandomWalk(rng, 20 + rng() % 30));
  DtwOptions o;
  o.window = 10;
  const DistanceMatrix par = PairwiseDtw(paths, o, 3);
  const DistanceMatrix one = PairwiseDtw(paths, o, 1);
  ASSERT_EQ(par.n, paths.size());
  for (std::size_t i = 0; i < par.n; ++i) {
    EXPECT_EQ(par(i, i), 0.0);
    for (std::size_t j = 0; j < par.n; ++j) {
      EXPECT_EQ(par(i, j), par(j, i));
      EXPECT_EQ(par(i, j), one(i, j));
      if (i != j) {
        EXPECT_EQ(par(i, j), Dtw(paths[i], paths[j], o));
      }
    }
  }
}

}  // namespace
}  // namespace invoc::problems
