// The parametric bootstrap (pipeline/weight_bootstrap.h) against the linearised region
// (pipeline/weight_uncertainty.h) it checks: B1's recording (data/planar-reach.csv, exact, on the
// identification's grid) identified with two terms by kkt under the time distance, tracker noise
// 1 mm given in the file; 30 replicas of the identified motion with fresh noise identified again.
#include "pipeline/weight_bootstrap.h"

#include "dsl/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <unistd.h>

namespace invoc::pipeline {
namespace {

namespace fs = std::filesystem;

// B1's recording identified with two terms by kkt under the time distance, 1 mm of noise given.
fs::path WriteTwoTermFile(const fs::path& dir, int intervals, const std::string& extra) {
  fs::create_directories(dir);
  const fs::path file = dir / "identify.yaml";
  std::ofstream(file) << "model: planar-2link\n"
                         "discretization: { intervals: " << intervals << ", scheme: trapezoidal }\n"
                         "source:\n  tracking: { file: " INVOC_SOURCE_DIR "/data/planar-reach.csv }\n"
                         "costs:\n  joint_jerk: {}\n  torque_change: {}\n"
                         "identify:\n  method: kkt\n  distance: time\n  initial_weights: equal\n"
                         "  smoothing: 0\n  noise: { hand_mm: 1.0 }\n"
                      << extra;
  return file;
}

BootstrapOptions Replicas(int replicas, std::uint64_t seed, int threads = 1) {
  BootstrapOptions o;
  o.replicas = replicas;
  o.seed = seed;
  o.jobs = threads;
  return o;
}

// identify.noise's bad values are refused at their key (FILE:LINE:COL).
TEST(WeightBootstrap, NoiseKeyErrorsAreLocated) {
  const fs::path dir = fs::temp_directory_path() / ("invoc_noise_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "identify.yaml";
  auto refused = [&](const std::string& noise, int line, int column, const std::string& words) {
    std::ofstream(file) << "model: planar-2link\n"
                           "source:\n  tracking: { file: " INVOC_SOURCE_DIR "/data/planar-reach.csv }\n"
                           "costs:\n  joint_jerk: {}\n  torque_change: {}\n"
                           "identify:\n  noise: " << noise << "\n";
    try {
      LoadIdentifyInput(file.string());
      ADD_FAILURE() << noise << " was accepted";
    } catch (const dsl::InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("{ hand_mm: -1 }", 8, 21, "identify.noise.hand_mm: must be > 0 and <= 1000 (mm)");
  refused("{ hand_mm: 1, elbow_mm: 0 }", 8, 34, "identify.noise.elbow_mm: must be > 0");
  refused("{ elbow_mm: 1 }", 8, 10, "identify.noise: needs hand_mm");
  refused("{ hand_mm: 1, foot_mm: 1 }", 8, 24, "foot_mm");
  fs::remove_all(dir);
}

TEST(WeightBootstrap, CloudAgreesWithTheLinearisedRegionOnTwoTerms) {
  const fs::path dir = fs::temp_directory_path() / ("invoc_bootstrap_" + std::to_string(::getpid()));
  const fs::path file = WriteTwoTermFile(dir, 50, "solver:\n  ipopt: { tol: 1.0e-10 }\n");
  const IdentifyInput in = LoadIdentifyInput(file.string());
  IdentifyOptions options;
  options.file = file.string();
  const IdentifyResult r = Identify(in, options);
  ASSERT_TRUE(r.converged) << r.report.message;
  ASSERT_TRUE(r.weight_uncertainty.ok) << r.weight_uncertainty.error;
  EXPECT_EQ(r.weight_uncertainty.noise_source, "file");
  const WeightBootstrap b = BootstrapWeights(in, r, Replicas(30, 7));
  fs::remove_all(dir);
  ASSERT_EQ(b.converged, 30);
  ASSERT_EQ(b.sd_ratio.size(), 1u);
  std::printf("weights %.4f %.4f; linearised sd %.4g, bootstrap sd %.4g (ratio %.3f), mean %.4f "
              "%.4f, %.2f s\n",
              r.weights[0], r.weights[1], r.weight_uncertainty.directions[0].sd,
              b.direction_sd[0], b.sd_ratio[0], b.mean[0], b.mean[1], b.total_s);
  // The sd of 30 Gaussian draws is within ±26 % (2 standard errors, 1/√(2·29)) of the true one;
  // the coverage test measured the linearisation's own error on two terms at 1.19 ×: together
  // 0.7 … 1.6.
  EXPECT_GT(b.sd_ratio[0], 0.7);
  EXPECT_LT(b.sd_ratio[0], 1.6);
  // The cloud is centred on the identified weights (its mean within 2 standard errors).
  EXPECT_NEAR(b.mean[0], r.weights[0], 2 * b.direction_sd[0] / std::sqrt(30.0) + 1e-6);
}

// The bootstrap through Identify (IdentifyOptions::bootstrap) on two worker processes: the same
// cloud as in one process (replica r draws from seed + r whatever worker runs it), one OnRun
// event per replica on the calling thread, and the cloud in the result; then resumed from its
// journal, it runs nothing again and gives the same cloud.
TEST(WeightBootstrap, TwoWorkersGiveTheCloudOfOne) {
  const fs::path dir =
      fs::temp_directory_path() / ("invoc_bootstrap_threads_" + std::to_string(::getpid()));
  const fs::path file = WriteTwoTermFile(dir, 30, "");
  const IdentifyInput in = LoadIdentifyInput(file.string());
  fs::remove_all(dir);
  struct Counter : Observer {
    std::thread::id caller = std::this_thread::get_id();
    int runs = 0;
    bool other_thread = false;
    void OnRun(const RunEvent& ev) override {
      ++runs;
      other_thread |= std::this_thread::get_id() != caller;
      EXPECT_NE(ev.detail.find("bootstrap replica"), std::string::npos) << ev.detail;
    }
  };
  std::vector<std::vector<std::vector<double>>> clouds;
  for (int threads : {1, 2}) {
    IdentifyOptions options;
    options.file = file.string();
    options.bootstrap = Replicas(6, 11, threads);
    Counter counter;
    const IdentifyResult r = Identify(in, options, counter);
    ASSERT_TRUE(r.converged) << r.report.message;
    ASSERT_TRUE(r.bootstrap.has_value()) << r.bootstrap_error;
    EXPECT_EQ(r.bootstrap->jobs, threads);
    EXPECT_EQ(r.bootstrap->converged, 6);
    EXPECT_FALSE(r.bootstrap->interrupted);
    EXPECT_EQ(counter.runs, 6);
    EXPECT_FALSE(counter.other_thread);
    clouds.push_back(r.bootstrap->weights);
  }
  // Each replica is the same deterministic computation on either worker: equal to round-off.
  ASSERT_EQ(clouds[0].size(), clouds[1].size());
  for (std::size_t r = 0; r < clouds[0].size(); ++r)
    for (std::size_t i = 0; i < clouds[0][r].size(); ++i)
      EXPECT_NEAR(clouds[0][r][i], clouds[1][r][i], 1e-12) << "replica " << r;
  EXPECT_THROW(BootstrapWeights(in, IdentifyResult{}, Replicas(6, 1)), std::invalid_argument);
  // A journal, then a resume of it: every replica read back.
  const fs::path journal = fs::temp_directory_path() /
                           ("invoc_bootstrap_journal_" + std::to_string(::getpid()) + ".jsonl");
  IdentifyOptions options;
  options.file = file.string();
  const IdentifyResult r = Identify(in, options);
  ASSERT_TRUE(r.converged);
  BootstrapOptions bo = Replicas(6, 11, 2);
  bo.journal = journal.string();
  const WeightBootstrap first = BootstrapWeights(in, r, bo);
  bo.resume = true;
  Counter counter;
  const WeightBootstrap again = BootstrapWeights(in, r, bo, counter);
  fs::remove(journal);
  EXPECT_EQ(first.resumed, 0);
  EXPECT_EQ(again.resumed, 6);
  EXPECT_EQ(counter.runs, 0);
  ASSERT_EQ(again.weights.size(), clouds[0].size());
  for (std::size_t q = 0; q < again.weights.size(); ++q)
    for (std::size_t i = 0; i < again.weights[q].size(); ++i)
      EXPECT_NEAR(again.weights[q][i], clouds[0][q][i], 1e-12) << "replica " << q;
}

}  // namespace
}  // namespace invoc::pipeline
