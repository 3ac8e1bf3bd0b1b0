// invoc sweep and invoc sparsity end to end on the planar arm (tests/data/sweep/planar-sweep.yaml,
// ~0.1 s per identification): 16 starts on 2 threads give the serial sweep's final weights; a
// sweep stopped part-way and resumed gives the full result with no run lost or repeated; under
// `mpirun -np 2` the results equal the threaded ones (skipped when MPI is not built). Runs the
// built executable (INVOC_EXE).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "process_list.h"

namespace {

using invoc::testing::ChildrenOf;
using invoc::testing::CliRun;
using invoc::testing::InvocCommand;
using invoc::testing::Shell;
using invoc::testing::Slurp;
using invoc::testing::SpawnInvoc;
using invoc::testing::WaitInvoc;

namespace fs = std::filesystem;

const std::string kFile = std::string(INVOC_SOURCE_DIR) + "/tests/data/sweep/planar-sweep.yaml";

/// results.jsonl: run index → its JSON line; fails the test on a duplicate or torn line. The
/// first line is the journal's header (the sweep it belongs to), not a run.
std::map<int, nlohmann::json> Lines(const fs::path& path) {
  std::map<int, nlohmann::json> runs;
  std::ifstream in(path);
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    EXPECT_TRUE(j.is_object()) << "torn line: " << line;
    if (!j.is_object()) continue;
    if (first) {
      first = false;
      EXPECT_TRUE(j.contains("journal")) << "no header: " << line;
      continue;
    }
    const int i = j["run"].get<int>();
    EXPECT_EQ(runs.count(i), 0u) << "run " << i << " repeated";
    runs[i] = j;
  }
  return runs;
}

/// The final weights of two sweeps agree run by run. Each run is a function of its start alone;
/// what is left is rounding — BLAS kernels inside MUMPS round differently with the alignment of
/// their buffers, which depends on the heap's history (measured: at most ~1e-13 apart).
void ExpectSameRuns(const std::map<int, nlohmann::json>& a, const std::map<int, nlohmann::json>& b,
                    int count) {
  ASSERT_EQ(a.size(), static_cast<std::size_t>(count));
  ASSERT_EQ(b.size(), static_cast<std::size_t>(count));
  double worst = 0.0;
  for (int i = 0; i < count; ++i) {
    ASSERT_TRUE(a.count(i) && b.count(i)) << "run " << i << " missing";
    EXPECT_EQ(a.at(i)["initial_weights"], b.at(i)["initial_weights"]) << "run " << i;
    EXPECT_EQ(a.at(i)["status"], b.at(i)["status"]) << "run " << i;
    const auto wa = a.at(i)["final_weights"].get<std::vector<double>>();
    const auto wb = b.at(i)["final_weights"].get<std::vector<double>>();
    ASSERT_EQ(wa.size(), wb.size()) << "run " << i;
    for (std::size_t j = 0; j < wa.size(); ++j) {
      EXPECT_NEAR(wa[j], wb[j], 1e-9) << "run " << i << " weight " << j;
      worst = std::max(worst, std::abs(wa[j] - wb[j]));
    }
  }
  std::printf("largest difference of a final weight: %.3g\n", worst);
}

class SweepCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() /
                         ("invoc_sweep_cli_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    // The reference: 16 runs one after the other.
    serial_status_ = Shell(InvocCommand("sweep \"" + kFile + "\" --inits 16 --seed 5 --jobs 1 --out \"" +
                               (*root_ / "serial").string() + "\""),
                         *root_)
                         .status;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static std::map<int, nlohmann::json> Serial() { return Lines(*root_ / "serial/results.jsonl"); }
  static fs::path* root_;
  static int serial_status_;
};
fs::path* SweepCli::root_ = nullptr;
int SweepCli::serial_status_ = -1;

TEST_F(SweepCli, TwoJobsGiveTheSerialFinalWeights) {
  ASSERT_LE(serial_status_, 1);
  const fs::path out = *root_ / "threads";
  const CliRun r = Shell(InvocCommand("sweep \"" + kFile + "\" --inits 16 --seed 5 --jobs 2 --out \"" +
                             out.string() + "\""),
                       *root_);
  ASSERT_LE(r.status, 1) << r.err;
  ExpectSameRuns(Serial(), Lines(out / "results.jsonl"), 16);
  // The summary: every run accounted for, and the solutions cover the solved runs.
  const auto j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["runs"], 16);
  EXPECT_EQ(j["runs_done"], 16);
  EXPECT_EQ(j["succeeded"].get<int>() + j["failed"].get<int>(), 16);
  ASSERT_GE(j["solutions"].size(), 1u);
  int members = 0;
  for (const auto& s : j["solutions"]) members += s["count"].get<int>();
  EXPECT_EQ(members, j["succeeded"].get<int>());
  for (const char* key : {"status", "objective", "weights", "iterations", "timing", "nlp"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(fs::exists(out / "weights.svg"));
  // This problem has one solution (N = 50 data on an N = 20 grid: w ≈ (0.583, 0.259, 0.158)),
  // which every start finds.
  EXPECT_EQ(j["solutions"].size(), 1u);
  EXPECT_NEAR(j["weights"]["joint_jerk"].get<double>(), 0.2586, 1e-3);
  EXPECT_NE(r.err.find("16/16 done"), std::string::npos) << r.err;
}

TEST_F(SweepCli, StoppedHalfWayAndResumedLosesAndRepeatsNothing) {
  ASSERT_LE(serial_status_, 1);
  const fs::path out = *root_ / "resumed";
  const std::string args =
      "sweep \"" + kFile + "\" --inits 16 --seed 5 --jobs 2 --out \"" + out.string() + "\"";
  const CliRun first = Shell(InvocCommand(args + " --stop-after 7"), *root_);
  ASSERT_LE(first.status, 1) << first.err;
  EXPECT_EQ(Lines(out / "results.jsonl").size(), 7u);
  const auto partial = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(partial["complete"], false);
  // As if the process had been killed in the middle of writing a line.
  {
    std::ofstream f(out / "results.jsonl", std::ios::app);
    f << "{\"run\": 12, \"status\": \"solv";
  }
  const CliRun second = Shell(InvocCommand(args + " --resume"), *root_);
  ASSERT_LE(second.status, 1) << second.err;
  EXPECT_NE(second.err.find("(7 resumed)"), std::string::npos) << second.err;
  ExpectSameRuns(Serial(), Lines(out / "results.jsonl"), 16);
  const auto j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["resumed"], 7);
}

// A worker killed in the middle of a real sweep (issue 9): its run is recorded as worker_crashed
// with the signal, a new worker takes its place, every other run completes with the serial
// sweep's result, and the exit status is 1 (not every run solved).
TEST_F(SweepCli, AKilledWorkerIsRecordedAndTheOthersGoOn) {
  ASSERT_LE(serial_status_, 1);
  const fs::path out = *root_ / "killed";
  fs::create_directories(out);
  const pid_t pid = SpawnInvoc("sweep \"" + kFile + "\" --inits 16 --seed 5 --jobs 2 --out \"" +
                                   out.string() + "\"",
                               out);
  ASSERT_GT(pid, 0);
  // Wait for the workers (forked once the problem is built), let them start a run, kill one.
  pid_t victim = -1;
  for (int tries = 0; tries < 2000 && victim < 0; ++tries) {
    const std::vector<pid_t> workers = ChildrenOf(pid);
    if (!workers.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      victim = workers.front();
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  ASSERT_GT(victim, 0) << "no worker process appeared";
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const CliRun r = WaitInvoc(pid, out);
  EXPECT_EQ(r.signal, 0) << "the sweep itself died";
  EXPECT_EQ(r.status, 1) << r.err;
  const std::map<int, nlohmann::json> runs = Lines(out / "results.jsonl");
  const std::map<int, nlohmann::json> serial = Serial();
  ASSERT_EQ(runs.size(), 16u) << r.err;
  int crashed = 0;
  for (const auto& [i, run] : runs) {
    if (run["status"] == "worker_crashed") {
      ++crashed;
      EXPECT_NE(run["message"].get<std::string>().find("signal 9"), std::string::npos)
          << run.dump();
      continue;
    }
    ASSERT_TRUE(serial.count(i));
    EXPECT_EQ(run["status"], serial.at(i)["status"]) << "run " << i;
    const auto w = run["final_weights"].get<std::vector<double>>();
    const auto ws = serial.at(i)["final_weights"].get<std::vector<double>>();
    ASSERT_EQ(w.size(), ws.size());
    for (std::size_t k = 0; k < w.size(); ++k) EXPECT_NEAR(w[k], ws[k], 1e-9) << "run " << i;
  }
  EXPECT_EQ(crashed, 1);
  const auto j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["complete"], true);
}

TEST_F(SweepCli, MpiRanksGiveTheThreadedResults) {
#ifndef INVOC_TEST_MPIEXEC
  GTEST_SKIP() << "MPI is not built (INVOC_WITH_MPI, libopenmpi-dev): the MPI sweep is skipped";
#else
  ASSERT_LE(serial_status_, 1);
  const fs::path out = *root_ / "mpi";
  const CliRun r =
      Shell(std::string(INVOC_TEST_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " +
              InvocCommand("sweep \"" + kFile + "\" --inits 16 --seed 5 --out \"" + out.string() + "\""),
          *root_);
  ASSERT_LE(r.status, 1) << r.err << r.out;
  ExpectSameRuns(Serial(), Lines(out / "results.jsonl"), 16);
  const auto j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["parallel"]["mode"], "mpi");
  EXPECT_EQ(j["parallel"]["workers"], 1);
  // The sizes in every mode: the KKT NLP of the planar arm at N = 20 (as the local sweep's).
  const auto local = nlohmann::json::parse(Slurp(*root_ / "serial/result.json"));
  EXPECT_FALSE(j["nlp"].is_null());
  EXPECT_EQ(j["nlp"], local["nlp"]);
  EXPECT_GT(j["nlp"]["variables"].get<int>(), 0);
#endif
}

TEST_F(SweepCli, MpiRanksAllEndWithRankZerosRefusalSaidOnce) {
#ifndef INVOC_TEST_MPIEXEC
  GTEST_SKIP() << "MPI is not built (INVOC_WITH_MPI, libopenmpi-dev): the MPI sweep is skipped";
#else
  // A folder with finished runs (2 runs, 1 worker), then mpirun without --resume/--overwrite:
  // rank 0 refuses the journal. Every rank passes MPI_Init and MPI_Finalize (solvers::
  // RefuseSweepMpi) and exits with status 2 by itself; the reason is said once, by rank 0.
  // Open MPI is told not to abort the job at rank 0's non-zero exit (as a launcher that does not
  // would): before the fix rank 1 then waited for rank 0 for ever (timeout's 124 here). Each
  // rank's own status is written by a wrapper beside the journal.
  const fs::path out = *root_ / "mpi-refused";
  const CliRun first = Shell(
      InvocCommand("sweep \"" + kFile + "\" --inits 2 -j 1 -q --out \"" + out.string() + "\""),
      *root_);
  ASSERT_LE(first.status, 1) << first.err;
  const std::string journal = Slurp(out / "results.jsonl");
  const fs::path wrapper = *root_ / "rank-status.sh";
  std::ofstream(wrapper) << "#!/bin/sh\n\"$@\"; s=$?; echo $s > \"" << out.string()
                         << "/rank_${OMPI_COMM_WORLD_RANK}.status\"; exit $s\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  const CliRun r = Shell(
      "timeout 120 " + std::string(INVOC_TEST_MPIEXEC) +
          " --allow-run-as-root --oversubscribe --mca orte_abort_on_non_zero_status 0 -np 2 " +
          wrapper.string() + " " +
          InvocCommand("sweep \"" + kFile + "\" --inits 2 --out \"" + out.string() + "\""),
      *root_);
  // (mpirun's own status is 0 with orte_abort_on_non_zero_status off: the ranks' are the ones.)
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  for (const char* rank : {"0", "1"})
    EXPECT_EQ(Slurp(out / (std::string("rank_") + rank + ".status")), "2\n") << "rank " << rank;
  const std::string said = "holds 2 runs of an earlier sweep";
  const auto at = r.err.find(said);
  EXPECT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(said, at + 1), std::string::npos) << "said twice: " << r.err;
  EXPECT_EQ(Slurp(out / "results.jsonl"), journal);  // nothing was changed
#endif
}

/// kFile with its identify.method replaced, in `dir` beside a copy of its recording.
fs::path WithMethod(const fs::path& dir, const std::string& method) {
  const std::string data = std::string(INVOC_SOURCE_DIR) + "/tests/data/sweep/";
  if (!fs::exists(dir / "planar-recording.csv"))
    fs::copy_file(data + "planar-recording.csv", dir / "planar-recording.csv");
  std::string text = Slurp(kFile);
  const auto at = text.find("method: kkt");
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) text.replace(at, 11, "method: " + method);
  const fs::path file = dir / (method + ".yaml");
  std::ofstream(file) << text;
  return file;
}

// The nested methods inside a sweep (forked workers). With hypergradients (SLSQP) every run
// reaches the single-level KKT method's solution — an independent method for the same bilevel
// problem: the KKT sweep's runs agree to 1e-8, SLSQP stops at ftol_abs with a measured spread of
// 1e-7, hence 1e-5.
TEST_F(SweepCli, NestedGradientRunsReachTheKktSolution) {
  ASSERT_LE(serial_status_, 1);
  const fs::path dir = *root_ / "nested-gradient";
  fs::create_directories(dir);
  const fs::path file = WithMethod(dir, "nested-gradient");
  const CliRun r = Shell(InvocCommand("sweep \"" + file.string() + "\" --inits 4 --seed 5 --jobs 2 "
                                      "--out \"" + (dir / "out").string() + "\""),
                         dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::map<int, nlohmann::json> runs = Lines(dir / "out/results.jsonl");
  ASSERT_EQ(runs.size(), 4u) << r.err;
  const auto kkt = Serial().at(0)["final_weights"].get<std::vector<double>>();
  for (const auto& [i, run] : runs) {
    EXPECT_EQ(run["status"], "solved") << run.dump();
    const auto w = run["final_weights"].get<std::vector<double>>();
    ASSERT_EQ(w.size(), kkt.size());
    for (std::size_t k = 0; k < w.size(); ++k) EXPECT_NEAR(w[k], kkt[k], 1e-5) << "run " << i;
  }
}

// Without gradients (the default, AUGLAG around BOBYQA) and stopped by --max-evaluations 20,
// every run's weights are still a convex combination (when the search ran over all n weights
// with Σw = 1 as an equality, COBYLA's trial points left the simplex and one run returned
// weights summing to 1.075), and the status is the evaluation limit (exit 1).
TEST_F(SweepCli, NestedRunsStoppedAtTheLimitReturnWeightsOnTheSimplex) {
  const fs::path dir = *root_ / "nested";
  fs::create_directories(dir);
  const fs::path file = WithMethod(dir, "nested");
  const CliRun r = Shell(InvocCommand("sweep \"" + file.string() + "\" --inits 2 --seed 5 --jobs 2 "
                                      "--max-evaluations 20 --out \"" + (dir / "out").string() + "\""),
                         dir);
  EXPECT_EQ(r.status, 1) << r.err;
  const std::map<int, nlohmann::json> runs = Lines(dir / "out/results.jsonl");
  ASSERT_EQ(runs.size(), 2u) << r.err;
  for (const auto& [i, run] : runs) {
    EXPECT_EQ(run["status"], "maximum_evaluations") << run.dump();
    const auto w = run["final_weights"].get<std::vector<double>>();
    double sum = 0.0;
    for (double v : w) {
      EXPECT_GE(v, -1e-8) << "run " << i;
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-8) << "run " << i << ": " << run.dump();
  }
}

TEST(SweepCliInput, BadInitIsBadInput) {
  const fs::path dir = fs::temp_directory_path();
  EXPECT_EQ(Shell(InvocCommand("sweep \"" + kFile + "\" --inits 4 --init corners"), dir).status, 2);
  EXPECT_EQ(Shell(InvocCommand("sweep \"" + kFile + "\" --inits 0"), dir).status, 2);
}

TEST(SparsityCli, TableCsvJsonAndSpyPlots) {
  const fs::path out = fs::temp_directory_path() /
                       ("invoc_sparsity_cli_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const CliRun r = Shell(InvocCommand("sparsity \"" + kFile + "\" --vary intervals=10,20 --vary "
                             "scheme=trapezoidal,hermite-simpson --no-solves --out \"" + out.string() + "\""),
                       out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(Slurp(out / "result.json"));
  ASSERT_EQ(j["cases"].size(), 4u);
  // Trapezoidal B1 at N intervals: 8(N+1) variables, 6N defects + 12 boundary rows.
  const auto& c = j["cases"][0];
  EXPECT_EQ(c["intervals"], 10);
  EXPECT_EQ(c["forward"]["variables"], 88);
  EXPECT_EQ(c["forward"]["constraints"], 72);
  // The augmented system: n + m for equality constraints only, nothing fixed.
  EXPECT_EQ(c["forward"]["kkt_matrix"]["dimension"], 160);
  for (const auto& o : c["kkt"]["kkt_matrix"]["orderings"])
    EXPECT_GE(o["nnz_l"].get<long>(), c["kkt"]["kkt_matrix"]["nnz_lower"].get<long>());
  // CSV: a header and a row per case and problem.
  std::ifstream csv(out / "sparsity.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1 + 8);
  EXPECT_TRUE(fs::exists(out / "spy_kkt_N20_hermite-simpson.svg"));
  EXPECT_EQ(Shell(InvocCommand("sparsity \"" + kFile + "\" --vary nodes=3"), out).status, 2);
  fs::remove_all(out);
}

}  // namespace
