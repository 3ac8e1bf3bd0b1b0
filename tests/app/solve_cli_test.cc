// The command line as a user runs it (docs/cli.md, "Contracts"): `invoc solve` on
// examples/planar-reach.yaml (BENCHMARKS B1-forward at N = 50) into a temporary folder, and
// `invoc validate` on a bad file. Runs the built executable (INVOC_EXE).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::Slurp;

namespace fs = std::filesystem;

const std::string kSource = INVOC_SOURCE_DIR;

class SolveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("invoc_solve_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SolveCli, PlanarReachWritesTheContractFiles) {
  const fs::path out = dir_ / "out";
  const CliRun r = Invoc("solve \"" + kSource + "/examples/planar-reach.yaml\" --out \"" +
                          out.string() + "\"",
                      dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("status: solved"), std::string::npos) << r.out;

  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  for (const char* key : {"status", "objective", "weights", "iterations", "timing", "nlp",
                          "term_values", "references", "model", "scheme", "intervals",
                          "duration", "start_q", "goal_q"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"total_s", "setup_s", "solver_s", "function_evaluations_s"}) {
    ASSERT_TRUE(j["timing"].contains(key)) << key;
    EXPECT_GE(j["timing"][key].get<double>(), 0.0) << key;
  }
  for (const char* key : {"variables", "constraints", "jacobian_nnz", "hessian_nnz"})
    EXPECT_TRUE(j["nlp"].contains(key)) << key;
  EXPECT_EQ(j["status"], "solved");
  // B1-forward at N = 50: 51 nodes of (q, q̇, q̈, q⃛) ∈ R⁸ = 408 variables, 50 · 6 defects + 2 · 6
  // boundary rows = 312 constraints; non-zeros as in the anchor's table (docs/benchmarks.md).
  EXPECT_EQ(j["nlp"]["variables"], 408);
  EXPECT_EQ(j["nlp"]["constraints"], 312);
  EXPECT_EQ(j["nlp"]["jacobian_nnz"], 1212);
  EXPECT_EQ(j["nlp"]["hessian_nnz"], 1836);
  // The benchmark's reference objective is given to 6 decimals (0.991258); Ipopt's tol 1e-8.
  EXPECT_NEAR(j["objective"].get<double>(), 0.991258, 1e-6);
  EXPECT_EQ(j["weights"]["hand_jerk"], 0.5);
  EXPECT_EQ(j["weights"]["joint_jerk"], 0.3);
  EXPECT_EQ(j["weights"]["torque_change"], 0.2);
  EXPECT_EQ(j["intervals"], 50);
  // With no regularisation the objective is exactly Σ wᵢ · (normalised term value).
  const double sum = 0.5 * j["term_values"]["hand_jerk"].get<double>() +
                     0.3 * j["term_values"]["joint_jerk"].get<double>() +
                     0.2 * j["term_values"]["torque_change"].get<double>();
  EXPECT_NEAR(sum, j["objective"].get<double>(), 1e-12);

  // trajectory.csv: the contract header, then the further quantities with their units (issue
  // 18), N + 1 = 51 rows, start and goal postures at the ends.
  std::ifstream csv(out / "trajectory.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "t,q_shoulder,q_elbow,hand_x,hand_y,hand_z,elbow_x,elbow_y,elbow_z,"
            "qd_shoulder[rad/s],qd_elbow[rad/s],qdd_shoulder[rad/s^2],qdd_elbow[rad/s^2],"
            "qddd_shoulder[rad/s^3],qddd_elbow[rad/s^3],tau_shoulder[Nm],tau_elbow[Nm],"
            "hand_vx[m/s],hand_vy[m/s],hand_vz[m/s],hand_speed[m/s],"
            "elbow_vx[m/s],elbow_vy[m/s],elbow_vz[m/s],elbow_speed[m/s]");
  int rows = 0;
  std::string first;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    if (rows == 0) first = line;
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 51);
  EXPECT_EQ(first.rfind("0,0.29999999999999999,1.8999999999999999,", 0), 0u) << first;
  EXPECT_EQ(last.rfind("1,", 0), 0u) << last;

  // hand.svg: an SVG document with two panels: the planar arm's x–y plane (the other two
  // projections of a motion in z = const are lines, issue 18) and the speed.
  const std::string svg = Slurp(out / "hand.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t panels = 0;
  for (std::size_t p = svg.find("class=\"panel\""); p != std::string::npos;
       p = svg.find("class=\"panel\"", p + 1))
    ++panels;
  EXPECT_EQ(panels, 2u);
  // No temporary files are left behind by the atomic writes.
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST_F(SolveCli, ValidateBadFileExits2WithLocation) {
  const std::string file = kSource + "/tests/data/problems/bad-key.yaml";
  const CliRun r = Invoc("validate \"" + file + "\"", dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind(file + ":7:16: unknown key 'wieght' in costs.hand_jerk; did you mean "
                               "'weight'?",
                        0),
            0u)
      << r.err;
  // solve refuses the same file with the same message and writes nothing.
  const CliRun s = Invoc("solve \"" + file + "\" --out \"" + (dir_ / "out").string() + "\"", dir_);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find(":7:16: "), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(SolveCli, ValidateGoodFilesExit0) {
  for (const char* f : {"planar-reach", "reach-minjerk", "reach-mixed"}) {
    const std::string file = kSource + "/examples/" + f + ".yaml";
    const CliRun r = Invoc("validate \"" + file + "\"", dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, file + ": ok\n");
  }
}

TEST_F(SolveCli, ListPrintsTheRegistries) {
  const CliRun r = Invoc("list all", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"hand_jerk", "planar_hand_jerk", "torque_change", "axes", "human-arm",
                        "planar-2link", "icub-arm", "hermite-simpson", "nested-gradient"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
