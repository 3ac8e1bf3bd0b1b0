// invoc transfer end to end on the iCub arm (issue 7): the sampled 100 Hz reference respects the
// joint and velocity limits everywhere, the hand reaches the goal, a hand-jerk transfer is
// straighter than a joint-jerk one, a human reach is mapped as documented, and an unreachable
// target is rejected before the solve with FILE:LINE:COL. Runs the built executable.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"
#include "problems/robot_execution.h"

#include "cli_runner.h"

namespace {

using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::Slurp;

namespace fs = std::filesystem;
const std::string kSource = INVOC_SOURCE_DIR;

/// A CSV with a header: column name → values.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Csv ReadCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> row;
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

std::vector<Eigen::Vector3d> HandColumns(const Csv& c) {
  std::vector<Eigen::Vector3d> p;
  const int x = c.Col("hand_x");
  for (const auto& r : c.rows) p.emplace_back(r[x], r[x + 1], r[x + 2]);
  return p;
}

class TransferCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("invoc_transfer_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A transfer file on the iCub with the given costs block and source lines.
  fs::path Write(const std::string& name, const std::string& costs, const std::string& source,
                 const std::string& duration = ", duration: 0.8") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "model: icub-arm\n"
                        "discretization: { intervals: 30" << duration << " }\n"
                        "costs:\n" << costs <<
                        "regularization: 1.0e-4\n"
                        "source:\n  icub:\n" << source <<
                        "solver: { ipopt: { tol: 1.0e-8 } }\n";
    return p;
  }
  fs::path dir_;
};

// Every sample of the 100 Hz reference (not only the nodes) within the model's joint ranges and
// velocity limits; the final hand within 1 mm of the goal. The checks use the model's own
// limits (dsl::LoadModel), the CSV's own q and q̇ columns, and finite differences of q (the
// reference's q̇ must be the derivative of its q: a finite difference over 10 ms of a curve
// whose |q̇| ≤ v_max is ≤ v_max as well).
void CheckLimitsAndGoal(const fs::path& out, const nlohmann::json& j) {
  const invoc::models::ArmModel icub = invoc::dsl::LoadModel("icub-arm");
  const auto lo = icub.LowerLimits(), hi = icub.UpperLimits();
  const auto names = icub.ActiveJointNames();
  const Csv ref = ReadCsv(out / "reference_100hz.csv");
  ASSERT_GT(ref.rows.size(), 2u);
  const double T = j["duration"].get<double>();
  EXPECT_NEAR(ref.rows.back()[0], std::ceil(T * 100 - 1e-9) / 100, 1e-9);
  EXPECT_NEAR(ref.rows[1][0] - ref.rows[0][0], 0.01, 1e-12);
  for (int i = 0; i < icub.dof(); ++i) {
    const int cq = ref.Col("q_" + names[i]), cv = ref.Col("qd_" + names[i]);
    ASSERT_GE(cq, 0);
    ASSERT_GE(cv, 0);
    const double vmax = icub.joints[icub.ActiveJoints()[i]].velocity_limit;
    for (std::size_t k = 0; k < ref.rows.size(); ++k) {
      EXPECT_GE(ref.rows[k][cq], lo[i]) << names[i] << " t = " << ref.rows[k][0];
      EXPECT_LE(ref.rows[k][cq], hi[i]) << names[i] << " t = " << ref.rows[k][0];
      EXPECT_LE(std::abs(ref.rows[k][cv]), vmax) << names[i] << " t = " << ref.rows[k][0];
      if (k > 0) {
        EXPECT_LE(std::abs(ref.rows[k][cq] - ref.rows[k - 1][cq]) / 0.01, vmax * (1 + 1e-9))
            << names[i] << " t = " << ref.rows[k][0];
      }
    }
  }
  // The hand: forward kinematics of the last row's q, independently of the CSV's hand columns.
  const invoc::models::ArmFunctions arm(icub);
  std::vector<double> q_end;
  for (int i = 0; i < icub.dof(); ++i) q_end.push_back(ref.rows.back()[ref.Col("q_" + names[i])]);
  const auto p = arm.PointPosition("hand", q_end);
  const auto goal = j["task"]["goal_hand"].get<std::vector<double>>();
  double d2 = 0;
  for (int a = 0; a < 3; ++a) d2 += (p[a] - goal[a]) * (p[a] - goal[a]);
  EXPECT_LT(std::sqrt(d2), 1e-3);
  EXPECT_LT(j["deviation"]["executed_goal_error_mm"].get<double>(), 1.0);
}

TEST_F(TransferCli, ExampleRespectsTheLimitsOnTheSampledOutputAndReachesTheGoal) {
  const fs::path out = dir_ / "out";
  const CliRun r = Invoc("transfer \"" + kSource + "/examples/transfer-icub.yaml\" --out \"" +
                             out.string() + "\"",
                         dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  for (const char* key : {"status", "objective", "weights", "iterations", "timing", "nlp",
                          "duration", "initial_duration", "duration_rounds", "deviation",
                          "limit_margins", "lag", "task", "controller", "within_limits"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "solved");
  EXPECT_TRUE(j["within_limits"].get<bool>());
  // At the human 1.0 s the elbow needs more than 50 deg/s: the free T must be longer, and the
  // elbow's velocity limit binds (node bounds at 0.995 of it: the samples within 1 %).
  EXPECT_GT(j["duration"].get<double>(), j["initial_duration"].get<double>());
  EXPECT_EQ(j["duration_rounds"].size(), 1u);  // one solve
  EXPECT_EQ(j["duration_mode"], "free");
  EXPECT_EQ(j["binding_limit"]["kind"], "velocity");
  EXPECT_EQ(j["binding_limit"]["joint"], "elbow");
  EXPECT_GE(j["binding_limit"]["ratio"].get<double>(), 0.99);
  EXPECT_LE(j["binding_limit"]["ratio"].get<double>(), 1.0);
  for (const char* f : {"trajectory.csv", "reference_100hz.csv", "execution.csv", "transfer.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  CheckLimitsAndGoal(out, j);
  // The P controller's lag: 1/kp = 0.05 s for a ramp, within two 10 ms samples here.
  EXPECT_NEAR(j["lag"]["delay_s"].get<double>(), 0.05, 0.02);
}

TEST_F(TransferCli, HandJerkTransferIsStraighterThanJointJerk) {
  const std::string source = "    goal: [-0.33, 0.06, 0.16]\n";
  double line_dev[2];
  const char* costs[2] = {"  hand_jerk: { weight: 1.0 }\n", "  joint_jerk: { weight: 1.0 }\n"};
  for (int c = 0; c < 2; ++c) {
    const fs::path out = dir_ / ("out" + std::to_string(c));
    const fs::path file = Write("t" + std::to_string(c) + ".yaml", costs[c], source);
    // A fixed 2 s, at which no limit binds (checked below): the shapes are the costs' own.
    const CliRun r = Invoc("transfer \"" + file.string() + "\" --duration 2 --out \"" +
                               out.string() + "\"",
                           dir_);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
    CheckLimitsAndGoal(out, j);
    EXPECT_EQ(j["binding_limit"]["kind"], "none") << j["binding_limit"].dump();
    line_dev[c] = invoc::problems::RelativeLineDeviation(
        HandColumns(ReadCsv(out / "reference_100hz.csv")));
    std::printf("%s: T = %.3f s, max deviation from the start-goal line %.2f %% of its length\n",
                c ? "joint_jerk" : "hand_jerk", j["duration"].get<double>(), 100 * line_dev[c]);
  }
  // Minimum hand jerk is a straight line (Flash–Hogan) where the limits let the arm follow it;
  // the regularisation and the discretisation bend it by far less than 1 %. Minimum joint jerk
  // moves the joints on straight lines, which bends the hand path.
  EXPECT_LT(line_dev[0], 0.01);
  EXPECT_LT(line_dev[0], 0.5 * line_dev[1]);
}

TEST_F(TransferCli, HumanReachIsMappedOntoTheStartPosture) {
  const fs::path human = dir_ / "human.csv";
  std::ofstream(human) << "t,hand_x,hand_y,hand_z\n0,0.20,-0.25,-0.30\n0.5,0.21,-0.17,-0.22\n"
                          "1.0,0.22,-0.10,-0.15\n";
  const fs::path file = Write("mapped.yaml", "  hand_jerk: { weight: 0.8 }\n  joint_jerk: { weight: 0.2 }\n",
                              "    human: { file: human.csv }\n", "");
  const fs::path out = dir_ / "out";
  const CliRun r = Invoc("transfer \"" + file.string() + "\" --out \"" + out.string() + "\"", dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  const auto& t = j["task"];
  EXPECT_TRUE(t["mapped"].get<bool>());
  // Default scale: robot reach / human-arm reach (0.282 + 0.269 m).
  EXPECT_NEAR(t["human_reach_m"].get<double>(), 0.551, 1e-12);
  EXPECT_NEAR(t["scale"].get<double>(), t["robot_reach_m"].get<double>() / 0.551, 1e-12);
  // icub: R = diag(−1, −1, 1); goal − start = s R (human goal − human start).
  const auto s = t["start_hand"].get<std::vector<double>>(),
             g = t["goal_hand"].get<std::vector<double>>();
  const double scale = t["scale"].get<double>();
  const double dh[3] = {-(0.22 - 0.20), -(-0.10 + 0.25), -0.15 + 0.30};
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(g[a] - s[a], scale * dh[a], 1e-12);
  EXPECT_NEAR(j["initial_duration"].get<double>(), 1.0, 1e-12);  // from the file's t column
  CheckLimitsAndGoal(out, j);
}

TEST_F(TransferCli, UnreachableTargetIsRejectedWithItsPlace) {
  const fs::path file = Write("far.yaml", "  hand_jerk: { weight: 1.0 }\n",
                              "    goal: [-0.80, 0.10, 0.10]\n");
  const CliRun r = Invoc("transfer \"" + file.string() + "\" --out \"" + (dir_ / "o").string() +
                             "\"",
                         dir_);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  // The goal is on line 8 of the file, its value at column 11.
  EXPECT_NE(r.err.find(file.string() + ":8:11: source.icub.goal:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the workspace"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "result.json"));
}

}  // namespace
