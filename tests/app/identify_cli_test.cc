// `invoc identify` as a user runs it: solve examples/planar-reach.yaml (B1-forward of docs/benchmarks.md,
// N = 50) into a temporary folder, point an identify file at its trajectory.csv, identify the
// weights back (same grid, exact data) and check the files it writes. Also the exit status 2 of
// bad input (file:line:col). Runs the built executable (INVOC_EXE).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

void Write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// The candidate terms of B1 with the benchmark's fixed scales (as examples/planar-reach.yaml):
/// the weights are then comparable with the forward solve's. Equal initial weights.
std::string IdentifyFile(const std::string& method) {
  return "model: planar-2link\n"
         "discretization: { intervals: 50, scheme: trapezoidal }\n"
         "source:\n"
         "  tracking: { file: recorded/trajectory.csv }\n"
         "costs:\n"
         "  hand_jerk:     { reference: 25.0 }\n"
         "  joint_jerk:    { reference: 666.666666666666667 }\n"
         "  torque_change: { reference: 11.9047619047619048 }\n"
         "regularization: 0\n"
         "identify:\n"
         "  method: " + method + "\n"
         "  distance: time\n"
         "  initial_weights: equal\n"
         // Exact data (a forward solve on the same grid): no smoothing, so that the weights and
         // the RMSD can be held to the solver's tolerance (the degree-10 fit would cost 0.002 mm).
         "  smoothing: 0\n"
         "solver:\n"
         "  ipopt: { tol: 1.0e-10 }\n";
}

class IdentifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("invoc_identify_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CliRun solve = Invoc("solve \"" + kSource + "/examples/planar-reach.yaml\" --quiet --out \"" +
                                   (dir_ / "recorded").string() + "\"",
                               dir_);
    ASSERT_EQ(solve.status, 0) << solve.out << solve.err;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(IdentifyCli, KktRecoversThePlanarWeightsAndWritesTheFiles) {
  Write(dir_ / "identify.yaml", IdentifyFile("kkt"));
  const fs::path out = dir_ / "out";
  const CliRun r = Invoc("identify \"" + (dir_ / "identify.yaml").string() + "\" --out \"" +
                             out.string() + "\"",
                         dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("status: solved"), std::string::npos) << r.out;
  std::printf("%s", r.out.c_str());

  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  for (const char* key :
       {"status", "objective", "weights", "iterations", "timing", "nlp", "rmsd_mm",
        "initial_weights", "method", "distance", "fit_residual_mm", "single_term_rmsd_mm",
        "stationarity_residual", "range_check", "identifiability", "lower_level", "start_q",
        "goal_q", "duration", "warnings"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"total_s", "setup_s", "solver_s", "function_evaluations_s"})
    EXPECT_GE(j["timing"][key].get<double>(), 0.0) << key;
  for (const char* key : {"variables", "constraints", "jacobian_nnz", "hessian_nnz"})
    EXPECT_GT(j["nlp"][key].get<long>(), 0) << key;
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["method"], "kkt");
  EXPECT_EQ(j["distance"], "time");
  EXPECT_EQ(j["endpoints_from"], "joint columns");
  EXPECT_NEAR(j["duration"].get<double>(), 1.0, 1e-12);
  // Same grid, same term scales, exact data: the forward solve's weights come back to the
  // solver tolerances amplified by the conditioning of hand jerk against torque change.
  EXPECT_NEAR(j["weights"]["hand_jerk"].get<double>(), 0.5, 1e-3);
  EXPECT_NEAR(j["weights"]["joint_jerk"].get<double>(), 0.3, 1e-3);
  EXPECT_NEAR(j["weights"]["torque_change"].get<double>(), 0.2, 1e-3);
  for (const char* t : {"hand_jerk", "joint_jerk", "torque_change"})
    EXPECT_NEAR(j["initial_weights"][t].get<double>(), 1.0 / 3.0, 1e-12) << t;
  EXPECT_LT(j["rmsd_mm"].get<double>(), 1e-3);
  EXPECT_LT(j["stationarity_residual"].get<double>(), 1e-6);
  // Each term alone reproduces the recording worse than the identified combination.
  for (const char* t : {"hand_jerk", "joint_jerk", "torque_change"})
    EXPECT_GT(j["single_term_rmsd_mm"][t].get<double>(), j["rmsd_mm"].get<double>()) << t;
  const nlohmann::json& id = j["identifiability"];
  EXPECT_EQ(id["simplex_singular_values"].size(), 2u);
  EXPECT_TRUE(id["condition_number"].is_number());
  EXPECT_EQ(id["weak_direction"].size(), 3u);

  for (const char* f : {"trajectory.csv", "paths.svg", "single_terms.svg"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 200u) << f;
  }
  EXPECT_NE(Slurp(out / "paths.svg").find("recorded"), std::string::npos);
  EXPECT_NE(Slurp(out / "single_terms.svg").find("identified"), std::string::npos);
  // The identified motion's trajectory.csv has the solve's layout: 51 rows after the header.
  const std::string csv = Slurp(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), Slurp(dir_ / "recorded" / "trajectory.csv")
                                               .substr(0, csv.find('\n')));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 52);
}

TEST_F(IdentifyCli, NestedGradientAgreesWithKkt) {
  Write(dir_ / "identify.yaml", IdentifyFile("nested-gradient"));
  const fs::path out = dir_ / "out";
  const CliRun r = Invoc("identify \"" + (dir_ / "identify.yaml").string() + "\" --quiet --out \"" +
                             out.string() + "\"",
                         dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["method"], "nested-gradient");
  EXPECT_NEAR(j["weights"]["hand_jerk"].get<double>(), 0.5, 2e-3);
  EXPECT_NEAR(j["weights"]["joint_jerk"].get<double>(), 0.3, 2e-3);
  EXPECT_NEAR(j["weights"]["torque_change"].get<double>(), 0.2, 2e-3);
  EXPECT_LT(j["rmsd_mm"].get<double>(), 1e-2);
  EXPECT_TRUE(j.contains("evaluations"));
}

TEST_F(IdentifyCli, BadInputExitsWithStatusTwoAndFileLineCol) {
  // An unknown term in initial_weights: an error at its key.
  Write(dir_ / "bad.yaml", "model: planar-2link\n"
                           "source:\n"
                           "  tracking: { file: recorded/trajectory.csv }\n"
                           "costs: [hand_jerk, joint_jerk]\n"
                           "identify:\n"
                           "  initial_weights: { hand_jerk: 1, torque_chnge: 2 }\n");
  CliRun r = Invoc("identify \"" + (dir_ / "bad.yaml").string() + "\" --out \"" +
                       (dir_ / "o").string() + "\"",
                   dir_);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("bad.yaml:6:36:"), std::string::npos) << r.err;
  // No source: identify needs a recording.
  Write(dir_ / "nosource.yaml", "model: planar-2link\ncosts: [hand_jerk, joint_jerk]\n");
  r = Invoc("identify \"" + (dir_ / "nosource.yaml").string() + "\"", dir_);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("needs a 'source'"), std::string::npos) << r.err;
  // A malformed CSV row: the data file's line.
  Write(dir_ / "broken.csv", "t,hand_x,hand_y,hand_z\n0,0.1,0.2,0\n0.1,0.1,abc,0\n");
  Write(dir_ / "broken.yaml", "model: planar-2link\n"
                              "source: { tracking: { file: broken.csv } }\n"
                              "costs: [hand_jerk, joint_jerk]\n");
  r = Invoc("identify \"" + (dir_ / "broken.yaml").string() + "\"", dir_);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("broken.csv:3"), std::string::npos) << r.err;
}

// --bootstrap R on two worker processes with a journal, resumed; --resample DT; the convergence
// figure. The noise is given (1 mm), so that the replicas spread.
// The bootstrap on MPI ranks (mpirun -np 3: rank 0 coordinates, two ranks identify replicas)
// gives the cloud of one forked worker: replica r's noise comes from seed + r alone, whoever
// runs it; only rank 0 prints and writes.
TEST_F(IdentifyCli, BootstrapOnMpiRanksGivesTheCloudOfOneWorker) {
#ifndef INVOC_TEST_MPIEXEC
  GTEST_SKIP() << "MPI is not built (INVOC_WITH_MPI, libopenmpi-dev): the MPI bootstrap is skipped";
#else
  std::string file = IdentifyFile("kkt");
  file.replace(file.find("  smoothing: 0\n"), 14, "  smoothing: 0\n  noise: { hand_mm: 1.0 }\n");
  Write(dir_ / "identify.yaml", file);
  const std::string args = "identify \"" + (dir_ / "identify.yaml").string() + "\" --bootstrap 4";
  const CliRun one = Invoc(args + " --bootstrap-jobs 1 --out \"" + (dir_ / "one").string() + "\"",
                           dir_);
  ASSERT_EQ(one.status, 0) << one.out << one.err;
  const std::string out = " --out \"" + (dir_ / "mpi").string() + "\"";
  const CliRun mpi = invoc::testing::Shell(std::string(INVOC_TEST_MPIEXEC) +
                                               " --allow-run-as-root --oversubscribe -np 3 " +
                                               invoc::testing::InvocCommand(args + out),
                                           dir_);
  ASSERT_EQ(mpi.status, 0) << mpi.out << mpi.err;
  std::size_t summaries = 0;
  for (std::size_t at = mpi.out.find("bootstrap: 4/4"); at != std::string::npos;
       at = mpi.out.find("bootstrap: 4/4", at + 1))
    ++summaries;
  EXPECT_EQ(summaries, 1u) << mpi.out;  // rank 0's terminal only
  const nlohmann::json a = nlohmann::json::parse(Slurp(dir_ / "one" / "result.json"));
  const nlohmann::json b = nlohmann::json::parse(Slurp(dir_ / "mpi" / "result.json"));
  EXPECT_EQ(b["weight_bootstrap"]["mode"], "mpi");
  EXPECT_EQ(b["weight_bootstrap"]["jobs"], 2);
  EXPECT_EQ(b["weight_bootstrap"]["converged"], 4);
  for (const auto& [term, m] : a["weight_bootstrap"]["mean"].items())
    EXPECT_NEAR(b["weight_bootstrap"]["mean"][term].get<double>(), m.get<double>(), 1e-12)
        << term;
  const std::string journal = Slurp(dir_ / "mpi" / "bootstrap.jsonl");
  EXPECT_EQ(std::count(journal.begin(), journal.end(), '\n'), 5) << journal;
#endif
}

TEST_F(IdentifyCli, BootstrapResampleAndConvergenceFiles) {
  std::string file = IdentifyFile("kkt");
  file.replace(file.find("  smoothing: 0\n"), 14, "  smoothing: 0\n  noise: { hand_mm: 1.0 }\n");
  file.replace(file.find("intervals: 50"), 13, "intervals: 50");
  Write(dir_ / "identify.yaml", file);
  const fs::path out = dir_ / "out";
  const std::string cmd = "identify \"" + (dir_ / "identify.yaml").string() + "\" --out \"" +
                          out.string() + "\" --bootstrap 4 --bootstrap-jobs 2 --resample 0.004";
  const CliRun r = Invoc(cmd, dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (int k = 1; k <= 4; ++k)
    EXPECT_NE(r.out.find("bootstrap replica " + std::to_string(k) + "/4: solved"),
              std::string::npos)
        << r.out;
  EXPECT_NE(r.out.find("bootstrap: 4/4 replicas converged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trajectory_uniform.csv"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  const nlohmann::json& b = j["weight_bootstrap"];
  EXPECT_EQ(b["replicas"], 4);
  EXPECT_EQ(b["converged"], 4);
  EXPECT_EQ(b["jobs"], 2);
  EXPECT_EQ(b["resumed"], 0);
  ASSERT_EQ(b["directions"].size(), j["weight_uncertainty"]["directions"].size());
  // The journal: a header line and one line per replica.
  const std::string journal = Slurp(out / "bootstrap.jsonl");
  EXPECT_EQ(std::count(journal.begin(), journal.end(), '\n'), 5) << journal;
  // 1.0 s at 4 ms: 251 rows after the header, the last at t = 1.
  const std::string uniform = Slurp(out / "trajectory_uniform.csv");
  EXPECT_EQ(std::count(uniform.begin(), uniform.end(), '\n'), 252);
  EXPECT_EQ(uniform.substr(0, uniform.find('\n')),
            Slurp(out / "trajectory.csv").substr(0, uniform.find('\n')));
  EXPECT_NE(Slurp(out / "convergence.svg").find("dual infeasibility"), std::string::npos);
  EXPECT_NE(Slurp(out / "weights.svg").find("class=\"replica\""), std::string::npos);
  // Resumed: every replica read back from the journal, nothing run again, the same cloud.
  const CliRun again = Invoc(cmd + " --bootstrap-resume", dir_);
  ASSERT_EQ(again.status, 0) << again.out << again.err;
  EXPECT_EQ(again.out.find("bootstrap replica"), std::string::npos) << again.out;
  const nlohmann::json j2 = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j2["weight_bootstrap"]["resumed"], 4);
  EXPECT_EQ(j2["weight_bootstrap"]["mean"], b["mean"]);
}

// identify.single_terms: false (or --no-single-terms) skips the K single-term solves: the same
// weights to round-off (the identification does not depend on them), the RMSDs null with status
// "skipped", and the terminal says so.
TEST_F(IdentifyCli, SingleTermsCanBeSkipped) {
  Write(dir_ / "identify.yaml", IdentifyFile("kkt"));
  std::string skip = IdentifyFile("kkt");
  skip.replace(skip.find("  smoothing: 0\n"), 14, "  smoothing: 0\n  single_terms: false\n");
  Write(dir_ / "skip.yaml", skip);
  auto run = [&](const std::string& file, const std::string& extra, const std::string& out) {
    const CliRun r = Invoc("identify \"" + (dir_ / file).string() + "\" --out \"" +
                               (dir_ / out).string() + "\"" + extra,
                           dir_);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    return std::make_pair(r.out, nlohmann::json::parse(Slurp(dir_ / out / "result.json")));
  };
  const auto all = run("identify.yaml", "", "all");
  const auto flag = run("identify.yaml", " --no-single-terms", "flag");
  const auto key = run("skip.yaml", "", "key");
  for (const auto* skipped : {&flag, &key}) {
    EXPECT_NE(skipped->first.find("single terms: not solved"), std::string::npos) << skipped->first;
    for (const char* t : {"hand_jerk", "joint_jerk", "torque_change"}) {
      EXPECT_TRUE(skipped->second["single_term_rmsd_mm"][t].is_null()) << t;
      EXPECT_EQ(skipped->second["single_term_status"][t], "skipped") << t;
      EXPECT_NEAR(skipped->second["weights"][t].get<double>(),
                  all.second["weights"][t].get<double>(), 1e-12)
          << t;
    }
  }
  EXPECT_GT(all.second["single_term_rmsd_mm"]["hand_jerk"].get<double>(), 0.0);
}

}  // namespace
