// The sweep engine with a deterministic stand-in worker: starts, result lines, threads against
// serial, stop and resume (a torn last line included), clustering. The real identification is
// exercised end to end in tests/app/sweep_cli_test.cc.
#include "solvers/sweep.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#include "solvers/solve_status.h"

namespace invoc::solvers {
namespace {

/// "Identification" with two basins: starts with w₀ ≥ 0.5 go to (0.8, 0.2, 0), others to
/// (0.1, 0.3, 0.6); runs whose index is 5 mod 7 fail.
class FakeWorker : public SweepWorker {
 public:
  SweepRun Run(int index, const std::vector<double>& w) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    SweepRun r;
    r.success = index % 7 != 5;
    r.status = r.success ? "solved" : "maximum_iterations";
    r.final_weights = w[0] >= 0.5 ? std::vector<double>{0.8, 0.2, 0.0}
                                  : std::vector<double>{0.1 + 1e-6 * w[1], 0.3, 0.6 - 1e-6 * w[1]};
    r.objective = w[0] >= 0.5 ? 1.0 : 2.0;
    r.iterations = 3;
    return r;
  }
};

SweepWorkerFactory Factory() {
  return [](int) { return std::make_unique<FakeWorker>(); };
}

// Unique per process: CTest runs the parametrised cases of one test at the same time (-j2),
// and they must not share result files.
std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("invoc_sweep_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(SweepStarts, OnTheSimplexAndIndependentOfCount) {
  const auto a = SweepStarts(SweepInit::kRandom, 4, 10, 7);
  const auto b = SweepStarts(SweepInit::kRandom, 4, 30, 7);
  const auto c = SweepStarts(SweepInit::kRandom, 4, 10, 8);
  for (int i = 0; i < 10; ++i) {
    double sum = 0.0;
    for (double v : a[i]) {
      EXPECT_GE(v, 0.0);
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    EXPECT_EQ(a[i], b[i]);  // run i's start depends on (seed, i) only
    EXPECT_NE(a[i], c[i]);
  }
  // Dirichlet(1): each marginal has mean 1/n.
  const auto many = SweepStarts(SweepInit::kRandom, 3, 20000, 1);
  double mean = 0.0;
  for (const auto& w : many) mean += w[0] / many.size();
  EXPECT_NEAR(mean, 1.0 / 3.0, 0.01);

  const auto v = SweepStarts(SweepInit::kVertices, 3, 4, 0);
  EXPECT_EQ(v[0], (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(v[3], (std::vector<double>{1, 0, 0}));
  // Grid: 3 weights, at most 10 points → r = 3, C(5, 2) = 10 points.
  const auto g = SweepStarts(SweepInit::kGrid, 3, 12, 0);
  EXPECT_EQ(g.size(), 10u);
  std::set<std::vector<double>> unique(g.begin(), g.end());
  EXPECT_EQ(unique.size(), 10u);
  EXPECT_THROW(ParseSweepInit("corners"), std::invalid_argument);
}

TEST(SweepRunJson, RoundTripsExactly) {
  SweepRun r;
  r.index = 12;
  r.initial_weights = {0.1, 0.7, 0.2};
  r.final_weights = {1.0 / 3.0, 0.123456789012345678, 0.5};
  r.status = "solved";
  r.success = true;
  r.objective = 1e-9 / 3.0;
  r.rmsd_mm = std::nan("");
  r.message = "a \"quoted\" message";
  SweepRun back;
  ASSERT_TRUE(ParseSweepRunJson(SweepRunJson(r), &back));
  EXPECT_EQ(back.index, 12);
  EXPECT_EQ(back.final_weights, r.final_weights);  // bit for bit
  EXPECT_EQ(back.objective, r.objective);
  EXPECT_TRUE(std::isnan(back.rmsd_mm));
  EXPECT_EQ(back.message, r.message);
  const std::string line = SweepRunJson(r);
  EXPECT_FALSE(ParseSweepRunJson(line.substr(0, line.size() / 2), &back));
}

class Parallel : public ::testing::TestWithParam<SweepParallelism> {};

TEST_P(Parallel, GivesTheSerialResults) {
  const auto starts = SweepStarts(SweepInit::kRandom, 3, 40, 3);
  SweepOptions serial;
  serial.results_path = TempPath("serial.jsonl");
  serial.overwrite = true;  // both parameters write these files: the second replaces the first's
  SweepOptions parallel = serial;
  parallel.results_path = TempPath("parallel.jsonl");
  parallel.jobs = 4;
  parallel.parallelism = GetParam();
  const SweepOutcome a = RunSweep(starts, Factory(), serial);
  const SweepOutcome b = RunSweep(starts, Factory(), parallel);
  ASSERT_EQ(a.runs.size(), 40u);
  ASSERT_EQ(b.runs.size(), 40u);
  std::set<int> workers;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(a.runs[i].index, i);
    EXPECT_EQ(b.runs[i].index, i);
    EXPECT_EQ(a.runs[i].final_weights, b.runs[i].final_weights);
    EXPECT_EQ(a.runs[i].success, b.runs[i].success);
    workers.insert(b.runs[i].worker);
  }
  EXPECT_GT(workers.size(), 1u);
  EXPECT_EQ(ReadSweepResults(parallel.results_path).size(), 40u);
}

INSTANTIATE_TEST_SUITE_P(Modes, Parallel,
                         ::testing::Values(SweepParallelism::kProcesses,
                                           SweepParallelism::kThreads),
                         [](const auto& info) {
                           return info.param == SweepParallelism::kThreads ? "threads"
                                                                           : "processes";
                         });

TEST(RunSweep, StoppedAndResumedLosesAndRepeatsNothing) {
  const auto starts = SweepStarts(SweepInit::kRandom, 3, 25, 11);
  SweepOptions o;
  o.results_path = TempPath("resume.jsonl");
  o.jobs = 3;
  o.stop_after = 9;
  const SweepOutcome first = RunSweep(starts, Factory(), o);
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.runs.size(), 9u);
  // A process killed inside a write leaves a torn last line.
  {
    std::ofstream f(o.results_path, std::ios::app);
    f << "{\"run\": 20, \"status\": \"sol";
  }
  o.stop_after = -1;
  o.resume = true;
  int calls = 0;
  o.progress = [&calls](const SweepProgress& p) {
    ++calls;
    EXPECT_EQ(p.resumed, 9);
  };
  const SweepOutcome second = RunSweep(starts, Factory(), o);
  EXPECT_EQ(second.resumed, 9);
  EXPECT_EQ(second.completed, 16);
  EXPECT_GT(calls, 16);
  const auto lines = ReadSweepResults(o.results_path);
  ASSERT_EQ(lines.size(), 25u);
  std::ifstream in(o.results_path);
  int count = 0;
  for (std::string s; std::getline(in, s);) ++count;
  EXPECT_EQ(count, 1 + 25);  // the header; no duplicate, no torn line left
  for (int i = 0; i < 25; ++i) EXPECT_EQ(lines[i].index, i);

  // Resuming with another seed's starts is refused.
  const auto other = SweepStarts(SweepInit::kRandom, 3, 25, 12);
  EXPECT_THROW(RunSweep(other, Factory(), o), std::runtime_error);
}

/// A worker whose process dies in some runs: SIGKILL in run 3 (as the OOM killer or a user would),
/// _exit(3) in run 6, an exception in run 8. The others behave like FakeWorker.
class CrashingWorker : public FakeWorker {
 public:
  SweepRun Run(int index, const std::vector<double>& w) override {
    if (index == 3) ::raise(SIGKILL);
    if (index == 6) ::_exit(3);
    if (index == 8) throw std::runtime_error("no memory for the KKT matrix");
    return FakeWorker::Run(index, w);
  }
};

TEST(RunSweep, ACrashedWorkerIsRecordedAndTheOtherRunsGoOn) {
  const auto starts = SweepStarts(SweepInit::kRandom, 3, 14, 7);
  SweepOptions o;
  o.results_path = TempPath("crash.jsonl");
  o.jobs = 2;  // runs 3 and 6 kill their processes: replacements must take the runs left
  const SweepOutcome out =
      RunSweep(starts, [](int) { return std::make_unique<CrashingWorker>(); }, o);
  ASSERT_EQ(out.runs.size(), 14u);
  for (const SweepRun& r : out.runs) {
    SCOPED_TRACE("run " + std::to_string(r.index));
    if (r.index == 3) {
      EXPECT_EQ(r.status, status::kWorkerCrashed);
      EXPECT_NE(r.message.find("signal 9"), std::string::npos) << r.message;
      EXPECT_FALSE(r.success);
    } else if (r.index == 6) {
      EXPECT_EQ(r.status, status::kWorkerCrashed);
      EXPECT_NE(r.message.find("exited (status 3)"), std::string::npos) << r.message;
    } else if (r.index == 8) {
      EXPECT_EQ(r.status, status::kInternalError);
      EXPECT_NE(r.message.find("KKT matrix"), std::string::npos);
    } else {
      EXPECT_EQ(r.status, r.index % 7 == 5 ? "maximum_iterations" : "solved");
      EXPECT_EQ(r.initial_weights, starts[r.index]);
    }
  }
  // The results file (the sweep's table) holds the same 14 runs, the crashed ones included.
  const auto lines = ReadSweepResults(o.results_path);
  ASSERT_EQ(lines.size(), 14u);
  EXPECT_EQ(lines[3].status, status::kWorkerCrashed);
  std::remove(o.results_path.c_str());
}

TEST(ClusterSweepSolutions, TwoBasinsAndTheFailures) {
  const auto starts = SweepStarts(SweepInit::kRandom, 3, 30, 5);
  const SweepOutcome out = RunSweep(starts, Factory(), SweepOptions{});
  const auto sol = ClusterSweepSolutions(out.runs, 1e-3);
  ASSERT_EQ(sol.size(), 2u);
  EXPECT_EQ(sol[0].objective, 1.0);  // best first
  EXPECT_NEAR(sol[1].weights[2], 0.6, 1e-5);
  EXPECT_LT(sol[1].spread[0], 1e-6);
  std::size_t members = sol[0].runs.size() + sol[1].runs.size();
  int solved = 0;
  for (const auto& r : out.runs) solved += r.success;
  EXPECT_EQ(members, static_cast<std::size_t>(solved));
}

}  // namespace
}  // namespace invoc::solvers
