// The synthetic generator's round trip through the TUM Kitchen loader (with the initial guess
// standing in for a solver, so no Ipopt is needed here), and clustering of the shipped
// synthetic set (data/synthetic-kitchen, made by `invoc synth` with Ipopt) against its ground
// truth.
#include "problems/synthetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "dsl/model_loader.h"
#include "problems/clustering.h"
#include "problems/tum_kitchen.h"

namespace invoc::problems {
namespace {

namespace fs = std::filesystem;

double Ari(const std::vector<int>& x, const std::vector<int>& y) {
  // Adjusted Rand index (Hubert & Arabie 1985), as in clustering_test.cc.
  auto c2 = [](double v) { return v * (v - 1) / 2; };
  std::map<std::pair<int, int>, int> nij;
  std::map<int, int> a, b;
  for (std::size_t i = 0; i < x.size(); ++i) ++nij[{x[i], y[i]}], ++a[x[i]], ++b[y[i]];
  double sum = 0, sa = 0, sb = 0;
  for (const auto& kv : nij) sum += c2(kv.second);
  for (const auto& kv : a) sa += c2(kv.second);
  for (const auto& kv : b) sb += c2(kv.second);
  const double e = sa * sb / c2(x.size()), m = 0.5 * (sa + sb);
  return m == e ? 1.0 : (sum - e) / (m - e);
}

double Distance(const Point3& a, const Point3& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

TEST(SyntheticTest, RoundTripThroughTheTumKitchenLoader) {
  SyntheticSpec s;
  s.model = dsl::LoadModel("human-arm");
  s.types = {{"up", {{"hand_jerk", 1.0}}, {0.30, -0.10, 0.30}, 1.0},
             {"down", {{"joint_jerk", 1.0}}, {0.30, -0.20, -0.35}, 0.8}};
  s.start_q = {0.3, 0.2, 0.0, 1.4, 0.0};
  s.subjects = 2;
  s.intervals = 12;
  s.noise_mm = 0.0;  // exact data: the loader must undo the placement to round-off
  // The reference motion (inverse-kinematics posture at the goal, minimum-jerk in joint space)
  // is the initial guess; it ends exactly at the goal, like a solve would.
  const ForwardSolve guess = [](core::Nlp& nlp, std::string* status) {
    std::vector<double> x(nlp.num_variables());
    nlp.InitialGuess(x.data());
    *status = "initial_guess";
    return x;
  };
  const SyntheticSet set = GenerateSynthetic(s, guess);
  ASSERT_EQ(set.segments.size(), 4u);
  const fs::path dir = fs::path(testing::TempDir()) / "invoc_synth_roundtrip";
  fs::remove_all(dir);
  WriteTumKitchen(set, dir.string());
  TumKitchenOptions o;
  o.rate = 0;  // the tracker's own frames
  const auto segs = LoadTumKitchen(dir.string(), o);
  ASSERT_EQ(segs.size(), set.segments.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const SyntheticSegment& g = set.segments[i];
    EXPECT_EQ(segs[i].first_instance, g.first_instance);
    EXPECT_EQ(segs[i].last_instance, g.last_instance);
    // The heading from the (noise-free) shoulders is the subject's.
    EXPECT_NEAR(std::remainder(segs[i].heading_deg - g.heading_deg, 360.0), 0.0, 0.01);
    // The written values are rounded to 0.01 mm. The last frame lies up to one frame (40 ms)
    // before T; a minimum-jerk profile is then short of its end by 10δ³ of the distance
    // (δ = 0.04/0.8 s: 1.25e-3 × ≤ 0.7 m < 1 mm), hence 2 mm; the duration to one frame.
    EXPECT_LT(Distance(segs[i].recording.hand.back(), g.goal), 2e-3) << i;
    EXPECT_NEAR(segs[i].recording.t.back(), g.duration, 1.0 / s.rate + 1e-9);
  }
  s.start_q.pop_back();
  EXPECT_THROW(GenerateSynthetic(s, guess), std::invalid_argument);
}

TEST(SyntheticTest, ClusteringRecoversTheMotionTypesOfTheShippedSet) {
  const fs::path dir = fs::path(INVOC_SOURCE_DIR) / "data" / "synthetic-kitchen";
  std::ifstream in(dir / "ground_truth.json");
  ASSERT_TRUE(in) << dir;
  const nlohmann::json truth = nlohmann::json::parse(in);
  const auto segs = LoadTumKitchen(dir.string());
  ASSERT_EQ(segs.size(), truth["segments"].size());
  std::vector<int> type;
  std::vector<Path3> paths;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const nlohmann::json& g = truth["segments"][i];
    EXPECT_EQ(segs[i].name, g["name"].get<std::string>());
    type.push_back(g["type_index"].get<int>());
    paths.push_back(segs[i].recording.hand);
    // Frame B recovered: the reach ends at its goal up to tracker noise. Hand and shoulder
    // each carry σ = 2 mm per axis, so their difference has σ = 2.8 mm per axis and norm
    // ≈ 4.9 mm typically; the frame at ⌊T·rate⌋/rate may stop short of T by < 40 ms, where the
    // hand is nearly at rest. 15 mm is about 3σ of the norm.
    const auto goal = g["goal"].get<std::vector<double>>();
    EXPECT_LT(Distance(segs[i].recording.hand.back(), {goal[0], goal[1], goal[2]}), 0.015)
        << segs[i].name;
  }
  for (ClusterMethod m : {ClusterMethod::kKMeans, ClusterMethod::kKMedoids}) {
    ClusterOptions o;
    o.method = m;
    o.dtw.window = 20;
    const ClusterResult r = Cluster(paths, o);  // k by silhouette over 2 … 8
    const double ari = Ari(r.labels, type);
    std::printf("shipped set, %s: k = %d, silhouette %.3f, ARI %.3f\n", ClusterMethodName(m),
                r.k, r.silhouette, ari);
    EXPECT_EQ(r.k, static_cast<int>(truth["types"].size()));
    EXPECT_GE(ari, 0.9);
  }
}

}  // namespace
}  // namespace invoc::problems
