// Clustering: recovery of motion types (adjusted Rand index), silhouette, PAM and DBA on cases
// with known answers.
#include "problems/clustering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace invoc::problems {
namespace {

/// Adjusted Rand index (Hubert & Arabie 1985): (Σ_ij C(n_ij, 2) − E) / (½(A + B) − E) with
/// A = Σ_i C(a_i, 2), B = Σ_j C(b_j, 2), E = A B / C(n, 2); 1 for identical partitions (up to
/// renaming), ≈ 0 for independent ones.
double AdjustedRandIndex(const std::vector<int>& x, const std::vector<int>& y) {
  auto c2 = [](double v) { return v * (v - 1) / 2; };
  std::map<std::pair<int, int>, int> nij;
  std::map<int, int> a, b;
  for (std::size_t i = 0; i < x.size(); ++i) ++nij[{x[i], y[i]}], ++a[x[i]], ++b[y[i]];
  double sum = 0, sa = 0, sb = 0;
  for (const auto& [k, v] : nij) sum += c2(v);
  for (const auto& [k, v] : a) sa += c2(v);
  for (const auto& [k, v] : b) sb += c2(v);
  const double expected = sa * sb / c2(x.size());
  const double max = 0.5 * (sa + sb);
  return max == expected ? 1.0 : (sum - expected) / (max - expected);
}

TEST(ClusteringTest, AdjustedRandIndexOfTheTest) {
  EXPECT_DOUBLE_EQ(AdjustedRandIndex({0, 0, 1, 1, 2, 2}, {2, 2, 0, 0, 1, 1}), 1.0);
  // One of 6 moved: C(n,2) = 15, Σn_ij C2 = 2, A = 3, B = 4, E = 0.8 → (2 − 0.8)/(3.5 − 0.8).
  EXPECT_NEAR(AdjustedRandIndex({0, 0, 1, 1, 2, 2}, {0, 0, 1, 1, 1, 2}), 1.2 / 2.7, 1e-12);
}

/// Kitchen-like hand paths in frame B: three motion types (up into a cupboard, forward to a
/// table, down into a drawer), each a minimum-jerk reach from a varying rest position to a
/// goal scattered around its type's region, slightly curved, time-warped (u ↦ u^γ), at
/// varying lengths, with 3 mm Gaussian tracker noise.
struct Demo {
  std::vector<Path3> paths;
  std::vector<int> type;
};

Demo KitchenDemo(int per_type, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.003), jitter(0.0, 0.03);
  std::uniform_real_distribution<double> warp(0.75, 1.35);
  const Point3 goals[3] = {{0.30, -0.05, 0.35}, {0.45, -0.10, -0.05}, {0.35, -0.15, -0.40}};
  Demo demo;
  for (int type = 0; type < 3; ++type)
    for (int s = 0; s < per_type; ++s) {
      const Point3 from{0.05 + jitter(rng), -0.15 + jitter(rng), -0.45 + jitter(rng)};
      const Point3 to{goals[type][0] + jitter(rng), goals[type][1] + jitter(rng),
                      goals[type][2] + jitter(rng)};
      const int n = 40 + rng() % 30;
      const double gamma = warp(rng), bow = 0.05 + 0.02 * jitter(rng);
      Path3 p;
      for (int k = 0; k < n; ++k) {
        const double u = std::pow(k / double(n - 1), gamma);
        const double sig = u * u * u * (10 - 15 * u + 6 * u * u);
        Point3 x;
        for (int a = 0; a < 3; ++a) x[a] = from[a] + sig * (to[a] - from[a]) + noise(rng);
        x[1] -= bow * std::sin(M_PI * sig);  // paths bow outwards
        p.push_back(x);
      }
      demo.paths.push_back(p);
      demo.type.push_back(type);
    }
  return demo;
}

TEST(ClusteringTest, RecoversMotionTypesWithBothMethodsAndChoosesK) {
  const Demo demo = KitchenDemo(8, 11);
  for (ClusterMethod m : {ClusterMethod::kKMeans, ClusterMethod::kKMedoids}) {
    ClusterOptions o;
    o.method = m;
    o.dtw.window = 20;
    o.k_min = 2;
    o.k_max = 5;
    const ClusterResult r = Cluster(demo.paths, o);
    EXPECT_EQ(r.k, 3) << ClusterMethodName(m);
    EXPECT_EQ(r.silhouette_by_k.size(), 4u);
    const double ari = AdjustedRandIndex(r.labels, demo.type);
    std::printf("%s: k = %d, silhouette %.3f, ARI %.3f\n", ClusterMethodName(m), r.k,
                r.silhouette, ari);
    EXPECT_GE(ari, 0.9) << ClusterMethodName(m);
    int total = 0;
    for (int s : r.sizes) total += s;
    EXPECT_EQ(total, static_cast<int>(demo.paths.size()));
    // Each medoid belongs to its own cluster.
    for (int c = 0; c < r.k; ++c) EXPECT_EQ(r.labels[r.medoids[c]], c);
  }
}

TEST(ClusteringTest, DeterministicForASeed) {
  const Demo demo = KitchenDemo(5, 12);
  ClusterOptions o;
  o.k = 3;
  o.seed = 42;
  const ClusterResult a = Cluster(demo.paths, o), b = Cluster(demo.paths, o);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.inertia, b.inertia);
}

TEST(ClusteringTest, SilhouetteAndPamOnAHandMadeMatrix) {
  // Two tight pairs far apart: a = 1, b = 10 for every point → s = 0.9.
  DistanceMatrix d;
  d.n = 4;
  d.values = {0, 1, 10, 10, 1, 0, 10, 10, 10, 10, 0, 1, 10, 10, 1, 0};
  EXPECT_NEAR(Silhouette(d, {0, 0, 1, 1}), 0.9, 1e-12);
  // The crossed labelling: a = 10, b = mean(1, 10) = 5.5 → s = −0.45.
  EXPECT_NEAR(Silhouette(d, {0, 1, 0, 1}), -0.45, 1e-12);
  EXPECT_EQ(Silhouette(d, {0, 0, 0, 0}), 0.0);
  std::vector<Path3> dummy(4, Path3{{0, 0, 0}});
  ClusterOptions o;
  o.method = ClusterMethod::kKMedoids;
  o.k = 2;
  const ClusterResult r = ClusterWithMatrix(dummy, d, o);
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, 1, 1}));
  EXPECT_DOUBLE_EQ(r.inertia, 2.0);  // each non-medoid 1 from its medoid
  ClusterOptions too_many;
  too_many.k = 5;
  EXPECT_THROW(ClusterWithMatrix(dummy, d, too_many), std::invalid_argument);
}

TEST(ClusteringTest, DbaOfTimeWarpedCopiesIsCloseToTheUnderlyingPath) {
  // Copies of one curve sampled at warped times: their DBA barycentre, started from the most
  // warped copy, lies on the curve up to the sampling (the chord between samples, < 1 mm here)
  // and has a smaller DTW sum to the copies than its start.
  auto curve = [](double u) { return Point3{0.4 * u, 0.1 * std::sin(M_PI * u), -0.2 * u * u}; };
  std::vector<Path3> copies;
  for (double g : {0.7, 0.85, 1.0, 1.2, 1.4}) {
    Path3 p;
    for (int k = 0; k < 60; ++k) p.push_back(curve(std::pow(k / 59.0, g)));
    copies.push_back(p);
  }
  std::vector<const Path3*> members;
  for (const Path3& p : copies) members.push_back(&p);
  const Path3 c = DbaBarycentre(members, copies[4], 5, {});
  double before = 0, after = 0;
  for (const Path3* m : members) before += Dtw(*m, copies[4]), after += Dtw(*m, c);
  EXPECT_LT(after, before);
  for (const Point3& x : c) {
    double best = 1e9;  // distance to the curve, by dense sampling
    for (int k = 0; k <= 2000; ++k) {
      const Point3 y = curve(k / 2000.0);
      best = std::min(best, std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]));
    }
    EXPECT_LT(best, 1e-3);
  }
}

TEST(ClusteringTest, RepresentativesAreRecordingsOfTheRightDuration) {
  const Demo demo = KitchenDemo(4, 13);
  std::vector<models::Recording> recs;
  for (const Path3& p : demo.paths) {
    models::Recording r;
    for (std::size_t k = 0; k < p.size(); ++k) r.t.push_back(k * 0.02);
    r.hand = p;
    r.elbow.assign(p.size(), Point3{0, 0, -0.28});
    recs.push_back(r);
  }
  for (ClusterMethod m : {ClusterMethod::kKMeans, ClusterMethod::kKMedoids}) {
    ClusterOptions o;
    o.method = m;
    o.k = 3;
    const ClusterResult r = Cluster(demo.paths, o);
    const auto reps = Representatives(r, recs, o, 50.0);
    ASSERT_EQ(reps.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      double mean = 0;
      for (std::size_t i = 0; i < recs.size(); ++i)
        if (r.labels[i] == c) mean += recs[i].t.back() / r.sizes[c];
      if (m == ClusterMethod::kKMeans) {
        // Resampling at 50 Hz ends within one sample of the mean duration.
        EXPECT_NEAR(reps[c].t.back(), mean, 0.02);
        ASSERT_EQ(reps[c].elbow.size(), reps[c].hand.size());
        EXPECT_NEAR(reps[c].elbow[3][2], -0.28, 1e-12);  // the average of equal elbows
      } else {
        EXPECT_EQ(reps[c].hand, recs[r.medoids[c]].hand);
      }
    }
  }
}

}  // namespace
}  // namespace invoc::problems
