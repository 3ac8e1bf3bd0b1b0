// The work budget (core/work_budget.h) and the sizes computed from user numbers:
//  - the budget's parsing, messages and checked arithmetic;
//  - DtwAlignment's banded, one-byte-per-cell warping path against a full-matrix reference
//    written here independently: the same path and a bit-identical distance;
//  - the size keys' ranges in the cluster loader, each error at its key;
//  - the property that every estimate bounds the measured peak memory of its workload (run in a
//    forked child, peak from /proc/self/status after resetting it) and is not absurdly loose.
#include "core/work_budget.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "formulation/reaching_problem.h"
#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "dsl/source_loader.h"
#include "dsl/input_error.h"
#include "problems/clustering.h"
#include "problems/dtw.h"
#include "problems/robot_execution.h"
#include "problems/synthetic.h"
#include "solvers/ipopt_solver.h"
#include "solvers/sweep.h"

namespace invoc {
namespace {

using problems::Path3;

// --- the budget ------------------------------------------------------------------------------

/// Restores the process-wide limits at the end of a test.
struct BudgetScope {
  double memory = core::MaxMemory(), work = core::MaxWork();
  ~BudgetScope() {
    core::SetMaxMemory(memory);
    core::SetMaxWork(work);
  }
};

TEST(WorkBudget, ParsesSizesWithUnits) {
  EXPECT_EQ(core::ParseMemorySize("8G"), 8.0 * (1 << 30));
  EXPECT_EQ(core::ParseMemorySize("512M"), 512.0 * (1 << 20));
  EXPECT_EQ(core::ParseMemorySize("1.5GiB"), 1.5 * (1 << 30));
  EXPECT_EQ(core::ParseMemorySize("64k"), 64.0 * 1024);
  EXPECT_EQ(core::ParseMemorySize("3000000000"), 3e9);
  for (const char* bad : {"", "G", "-1G", "0", "12Q", "nan", "inf"})
    EXPECT_THROW(core::ParseMemorySize(bad), std::invalid_argument) << bad;
}

TEST(WorkBudget, MessagesNameTheFlagAndASufficientLimit) {
  BudgetScope scope;
  core::SetMaxMemory(100.0 * (1 << 20));
  EXPECT_EQ(core::MemoryExcess(50.0 * (1 << 20), "x"), "");
  const std::string m = core::MemoryExcess(300.5 * (1 << 20), "the thing", "make it smaller");
  EXPECT_NE(m.find("the thing needs about 300 MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("limit 100 MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("make it smaller, or raise the limit with --max-memory 301M"),
            std::string::npos)
      << m;
  // The suggested limit is enough: setting it makes the same estimate pass.
  core::SetMaxMemory(core::ParseMemorySize("301M"));
  EXPECT_EQ(core::MemoryExcess(300.5 * (1 << 20), "the thing"), "");
  EXPECT_THROW(core::CheckMemory(std::nan(""), "x"), core::WorkBudgetError);
  core::SetMaxWork(1e6);
  EXPECT_NE(core::WorkExcess(2e6, "w").find("--max-work"), std::string::npos);
  EXPECT_THROW(core::CheckWork(2e6, "w"), core::WorkBudgetError);
}

TEST(WorkBudget, NonFiniteEstimatesAreOverflowsNotLimits) {
  // A NaN or infinite estimate comes from user numbers whose product overflowed: no
  // --max-memory / --max-work value would do, so none is suggested ("needs about nan B" was).
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    for (const std::string& m : {core::MemoryExcess(bad, "the thing", "make it smaller"),
                                 core::WorkExcess(bad, "the thing", "make it smaller")}) {
      EXPECT_NE(m.find("the thing needs an amount of"), std::string::npos) << m;
      EXPECT_NE(m.find("overflows the numbers given"), std::string::npos) << m;
      EXPECT_NE(m.find("; make it smaller"), std::string::npos) << m;
      EXPECT_EQ(m.find("nan"), std::string::npos) << m;
      EXPECT_EQ(m.find("raise the limit"), std::string::npos) << m;
    }
    EXPECT_THROW(core::CheckMemory(bad, "x"), core::WorkBudgetError);
    EXPECT_THROW(core::CheckWork(bad, "x"), core::WorkBudgetError);
  }
}

TEST(WorkBudget, CheckedArithmeticRefusesToWrap) {
  const std::size_t big = std::numeric_limits<std::size_t>::max() / 2 + 1;
  EXPECT_EQ(core::CheckedMul(3, 4, "x"), 12u);
  EXPECT_THROW(core::CheckedMul(big, 2, "x"), core::WorkBudgetError);
  EXPECT_THROW(core::CheckedAdd(big, big, "x"), core::WorkBudgetError);
}

// --- DTW: the banded warping path against the full matrix ------------------------------------

/// The textbook algorithm, written independently of problems/dtw.cc: the whole
/// (n + 1) × (m + 1) matrix of γ, +∞ outside the band |i − j| ≤ W' (W' = max(W, |n − m|), no
/// band for W < 0), then the backtrack from (n, m) preferring the diagonal, then up, then left
/// on ties (the order problems/dtw.h documents for DBA).
std::vector<std::pair<int, int>> ReferenceAlignment(const Path3& a, const Path3& b, int window,
                                                    double* distance) {
  const int n = a.size(), m = b.size();
  const int band = window < 0 ? std::max(n, m) : std::max(window, std::abs(n - m));
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> g(n + 1, std::vector<double>(m + 1, inf));
  g[0][0] = 0.0;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      if (std::abs(i - j) > band) continue;
      const double dx = a[i - 1][0] - b[j - 1][0], dy = a[i - 1][1] - b[j - 1][1],
                   dz = a[i - 1][2] - b[j - 1][2];
      g[i][j] = std::sqrt(dx * dx + dy * dy + dz * dz) +
                std::min(std::min(g[i - 1][j], g[i][j - 1]), g[i - 1][j - 1]);
    }
  *distance = g[n][m];
  std::vector<std::pair<int, int>> path;
  int i = n, j = m;
  while (i > 0 && j > 0) {
    path.emplace_back(i - 1, j - 1);
    const double diag = g[i - 1][j - 1], up = g[i - 1][j], left = g[i][j - 1];
    if (diag <= up && diag <= left) {
      --i, --j;
    } else if (up <= left) {
      --i;
    } else {
      --j;
    }
  }
  return {path.rbegin(), path.rend()};
}

Path3 RandomPath(std::mt19937_64& rng, int length, bool coarse) {
  // Coarse paths (points on a grid of 0.25) make ties between the three predecessors common,
  // so the tie-breaking order is exercised too.
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Path3 p(length);
  for (auto& x : p)
    for (double& c : x) c = coarse ? std::round(4 * u(rng)) / 4 : u(rng);
  return p;
}

TEST(DtwAlignmentMemory, SamePathAndBitIdenticalDistanceAsTheFullMatrix) {
  std::mt19937_64 rng(20261217);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + rng() % 40, m = 1 + rng() % 40;
    const Path3 a = RandomPath(rng, n, trial % 2), b = RandomPath(rng, m, trial % 2);
    for (int window : {-1, 1000, 0, 2, 7}) {
      problems::DtwOptions o;
      o.window = window;
      double got = 0, want = 0;
      const auto path = problems::DtwAlignment(a, b, o, &got);
      const auto ref = ReferenceAlignment(a, b, window, &want);
      ASSERT_EQ(path, ref) << "n " << n << " m " << m << " window " << window;
      ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << got << " vs " << want;
      // And the distance-only kernel (anti-diagonals) agrees to rounding: it sums the same
      // terms in the same order along each path, but compares in another order.
      EXPECT_NEAR(problems::Dtw(a, b, o), want, 1e-12 * (1 + want));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1500);
}

TEST(DtwAlignmentMemory, RefusesBeforeAllocatingAndTheWindowIsTheWayOut) {
  BudgetScope scope;
  core::SetMaxMemory(1 << 20);  // 1 MiB
  std::mt19937_64 rng(1);
  const Path3 a = RandomPath(rng, 3000, false), b = RandomPath(rng, 3000, false);
  try {
    problems::DtwAlignment(a, b);  // 9e6 direction bytes without a window
    ADD_FAILURE() << "no error";
  } catch (const core::WorkBudgetError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("DTW of 3000 x 3000 samples (no window)"), std::string::npos) << m;
    EXPECT_NE(m.find("window"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-memory"), std::string::npos) << m;
  }
  problems::DtwOptions o;
  o.window = 20;  // 3000 × 41 bytes
  EXPECT_EQ(problems::DtwAlignment(a, b, o).size() >= 3000, true);
  core::SetMaxWork(1e6);
  EXPECT_THROW(problems::Dtw(a, b), core::WorkBudgetError);  // 9e6 cells
}

// --- loader ranges -----------------------------------------------------------------------------

void ExpectClusterError(const std::string& cluster_yaml, int line, int col,
                        const std::string& part) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/wb_a.csv") << "x,y,z\n0,0,0\n0.01,0,0\n";
  const std::string text =
      "source:\n  tracking: { files: [wb_a.csv, wb_a.csv], rate: 25 }\ncluster:\n" + cluster_yaml;
  try {
    dsl::ParseClusterFile(text, "c.yaml", dir);
    ADD_FAILURE() << "no error for\n" << text;
  } catch (const dsl::InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), col) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SizeKeyRanges, ClusterKeysAreRangedAtTheirKey) {
  ExpectClusterError("  k: 1001\n", 4, 6, "cluster.k: must be in 1..1000");
  ExpectClusterError("  k_range: [2, 5000]\n", 4, 12, "<= 1000");
  ExpectClusterError("  window: 2000000\n", 4, 11, "cluster.window: must be in -1..1000000");
  ExpectClusterError("  restarts: 0\n", 4, 13, "cluster.restarts: must be in 1..1000");
  ExpectClusterError("  max_iterations: 1000000000\n", 4, 19, "must be in 1..10000");
  ExpectClusterError("  dba_iterations: 5000\n", 4, 19, "must be in 0..1000");
  ExpectClusterError("  threads: 100000\n", 4, 12, "must be in 0..256");
  ExpectClusterError("  representative_rate: 1e7\n", 4, 24, "at most 10000 Hz");
}

TEST(SizeKeyRanges, ClusterWorkIsCheckedAtTheWindowKey) {
  BudgetScope scope;
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/wb_a.csv") << "x,y,z\n0,0,0\n0.01,0,0\n";
  const dsl::ClusterFileSpec spec = dsl::ParseClusterFile(
      "source:\n  tracking: { files: [wb_a.csv, wb_a.csv], rate: 25 }\ncluster:\n  k: 2\n"
      "  window: 5\n",
      "c.yaml", dir);
  std::mt19937_64 rng(2);
  const std::vector<Path3> paths = {RandomPath(rng, 2000, false), RandomPath(rng, 2000, false)};
  EXPECT_NO_THROW(dsl::CheckClusterBudget(spec, paths));
  core::SetMaxWork(1e6);
  try {
    dsl::CheckClusterBudget(spec, paths);
    ADD_FAILURE() << "no error";
  } catch (const dsl::InputError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_EQ(e.column(), 11) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-work"), std::string::npos) << e.what();
  }
}

/// Cells (i, j) of an n × m DTW with |i − j| ≤ W' (the band widened to |n − m|; no band for
/// W < 0), counted row by row — independently of problems::DtwCells.
double BandCells(long n, long m, int window) {
  const long w = window < 0 ? std::max(n, m) : std::max<long>(window, std::labs(n - m));
  double cells = 0;
  for (long i = 1; i <= n; ++i)
    cells += std::max(0L, std::min(m, i + w) - std::max(1L, i - w) + 1);
  return cells;
}

TEST(ClusterEstimate, BoundsAPairOfUnequalLengthsInAWindow) {
  // 10000 and 5000 samples at window 10: the band widens to 5000, so a DTW of the two costs
  // ~3.75e7 cells — far more than two paths of the longest length in the window (2.1e5), which
  // the estimate once took as the largest pair.
  std::mt19937_64 rng(6);
  const std::vector<Path3> paths = {RandomPath(rng, 10000, false), RandomPath(rng, 5000, false)};
  problems::ClusterOptions o;
  o.k = 2;
  o.restarts = 1;
  o.max_iterations = 1;
  o.dba_iterations = 0;
  o.dtw.window = 10;
  // One assignment round (each path against both centres, which start as the two paths) and
  // one warping path of a member against a centre of the other length, at least.
  double round = 0, largest_alignment = 0;
  for (const Path3& p : paths)
    for (const Path3& c : paths) {
      round += BandCells(p.size(), c.size(), 10);
      largest_alignment = std::max(largest_alignment, BandCells(c.size(), p.size(), 10));
    }
  EXPECT_GT(round, 7e7);
  const problems::ClusterEstimate e = problems::EstimateCluster(paths, o, false);
  EXPECT_GE(e.cells, round);
  // A byte a band cell for the warping path's directions.
  EXPECT_GE(e.bytes, largest_alignment);
  // The former estimate (the pair at the longest length) was below both.
  const double old_pair = problems::DtwCells(10000, 10000, 10);
  EXPECT_LT(2 * old_pair * 4, round);
  EXPECT_LT(problems::DtwAlignmentBytes(10000, 10000, 10), largest_alignment);
  // With the matrix: its cells on top (all pairs once).
  EXPECT_GE(problems::EstimateCluster(paths, o).cells, e.cells + BandCells(10000, 5000, 10));
}

// --- estimates bound the measured peak ----------------------------------------------------------

// AddressSanitizer's shadow memory and quarantine (freed blocks kept back) add to the peak
// resident memory what no estimate counts: the peak bound is not checked under it.
#include "../asan_build.h"  // INVOC_TEST_ASAN
#ifdef INVOC_TEST_ASAN
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif

/// PeakGrowth's result when /proc/self/clear_refs could not be written: VmHWM would then be the
/// peak of the whole process (the set-up's included), not the work's.
constexpr double kNoPeakReset = -2;

/// kB of a line "Name:   1234 kB" of /proc/self/status, −1 when absent.
long StatusKb(const char* name) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string key = std::string(name) + ":";
  while (std::getline(f, line))
    if (line.compare(0, key.size(), key) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

/// Runs `prepare` then the work it returns in a forked child with the budget lifted, and returns
/// the growth of the child's peak resident memory during the work in bytes (VmHWM after −
/// VmRSS before, the peak reset first through /proc/self/clear_refs), or −1 when it failed.
/// The inputs `prepare` makes are not the work's. kNoPeakReset when the peak cannot be reset.
double PeakGrowth(const std::function<std::function<void()>()>& prepare) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  // Output buffered so far would be written again by a child that flushes (Ipopt's does).
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    core::SetMaxMemory(1e15);
    core::SetMaxWork(1e18);
    const std::function<void()> work = prepare();
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5" << std::flush;  // resets VmHWM to the current RSS
    long bytes = static_cast<long>(kNoPeakReset);
    if (reset) {
      const long before = StatusKb("VmRSS");
      long growth = -1;
      try {
        work();
        growth = StatusKb("VmHWM") - before;
      } catch (...) {
      }
      bytes = growth < 0 ? -1 : growth * 1024;
    }
    if (write(fd[1], &bytes, sizeof bytes) != sizeof bytes) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  long bytes = -1;
  if (read(fd[0], &bytes, sizeof bytes) != sizeof bytes) bytes = -1;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return bytes;
}

/// Slack for what no estimate counts: the allocator's arenas, page rounding, stack (8 MiB).
constexpr double kBase = 8.0 * (1 << 20);

/// For sizes s₁ < … < s_k: the measured peak growth ≤ estimate + kBase at each (not under
/// AddressSanitizer: the test is then marked skipped), and the estimate's growth from s₁ to s_k
/// within 20× of the measured growth (ASan only adds to the measured side).
void ExpectEstimateBoundsPeak(const std::string& name, const std::vector<double>& sizes,
                              const std::function<double(double)>& estimate,
                              const std::function<std::function<void()>(double)>& prepare) {
  std::vector<double> measured;
  for (double s : sizes) {
    const double peak = PeakGrowth([&] { return prepare(s); });
    if (peak == kNoPeakReset) {
      GTEST_SKIP() << name << ": /proc/self/clear_refs cannot be written here, so the peak of "
                   << "the work cannot be told from the set-up's";
    }
    ASSERT_GE(peak, 0) << name << " at " << s << ": the child failed";
    if (!kAsan) {
      EXPECT_LE(peak, estimate(s) + kBase)
          << name << " at " << s << ": measured " << peak << " B, estimate " << estimate(s);
    }
    measured.push_back(peak);
    std::printf("%s at %g: measured %.1f MiB, estimate %.1f MiB\n", name.c_str(), s,
                peak / (1 << 20), estimate(s) / (1 << 20));
  }
  const double est_growth = estimate(sizes.back()) - estimate(sizes.front());
  const double meas_growth = measured.back() - measured.front();
  EXPECT_GT(meas_growth, 0) << name;
  EXPECT_LE(est_growth, 20 * meas_growth)
      << name << ": estimate grows by " << est_growth << " B, measured by " << meas_growth;
  std::printf("%s: sizes %g..%g, measured growth %.1f MiB, estimated %.1f MiB\n", name.c_str(),
              sizes.front(), sizes.back(), meas_growth / (1 << 20), est_growth / (1 << 20));
  if (kAsan) {
    GTEST_SKIP() << name << ": peak <= estimate not checked under AddressSanitizer (its shadow "
                 << "memory and quarantine add to the peak); the estimate's growth was checked";
  }
}

TEST(EstimatesBoundPeakMemory, DtwAlignmentWithoutAWindow) {
  std::mt19937_64 rng(3);
  const Path3 a = RandomPath(rng, 8000, false), b = RandomPath(rng, 8000, false);
  ExpectEstimateBoundsPeak(
      "DtwAlignment, no window", {2000, 4000, 8000},
      [](double n) { return problems::DtwAlignmentBytes(n, n, -1); },
      [&](double n) -> std::function<void()> {
        auto x = std::make_shared<Path3>(a.begin(), a.begin() + n);
        auto y = std::make_shared<Path3>(b.begin(), b.begin() + n);
        return [x, y] { problems::DtwAlignment(*x, *y); };
      });
}

TEST(EstimatesBoundPeakMemory, DtwAlignmentInAWindowIsLinear) {
  std::mt19937_64 rng(4);
  const Path3 a = RandomPath(rng, 400000, false), b = RandomPath(rng, 400000, false);
  problems::DtwOptions o;
  o.window = 50;
  ExpectEstimateBoundsPeak(
      "DtwAlignment, window 50", {100000, 200000, 400000},
      [](double n) { return problems::DtwAlignmentBytes(n, n, 50); },
      [&](double n) -> std::function<void()> {
        auto x = std::make_shared<Path3>(a.begin(), a.begin() + n);
        auto y = std::make_shared<Path3>(b.begin(), b.begin() + n);
        return [x, y, o] { problems::DtwAlignment(*x, *y, o); };
      });
}

TEST(EstimatesBoundPeakMemory, PairwiseDtwMatrix) {
  std::mt19937_64 rng(5);
  std::vector<Path3> all;
  for (int i = 0; i < 3000; ++i) all.push_back(RandomPath(rng, 3, false));
  ExpectEstimateBoundsPeak(
      "PairwiseDtw", {1000, 2000, 3000},
      [&](double n) {
        return problems::EstimatePairwiseDtw({all.begin(), all.begin() + n}, {}).bytes;
      },
      [&](double n) -> std::function<void()> {
        auto paths = std::make_shared<std::vector<Path3>>(all.begin(), all.begin() + n);
        return [paths] { problems::PairwiseDtw(*paths, {}, 1); };
      });
}

TEST(EstimatesBoundPeakMemory, TransferSamplesFromRateAndSettle) {
  const int joints = 7;
  problems::NodeTrajectory nodes;
  nodes.t = {0.0, 10.0};
  for (auto* v : {&nodes.q, &nodes.qd, &nodes.qdd, &nodes.qddd})
    v->assign(2, std::vector<double>(joints, 0.0));
  nodes.q[1].assign(joints, 1.0);
  ExpectEstimateBoundsPeak(
      "SampleReference + SimulatePController (T 10 s, settle 10 s)", {1000, 2000, 4000},
      [&](double rate) { return problems::EstimateExecution(10.0, 10.0, rate, joints).bytes; },
      [&](double rate) -> std::function<void()> {
        return [&nodes, rate] {
          const problems::SampledTrajectory ref = problems::SampleReference(nodes, rate);
          problems::ControllerOptions c;
          c.settle = 10.0;
          problems::SimulatePController(ref, c);
        };
      });
}

TEST(EstimatesBoundPeakMemory, SweepStartsFromInits) {
  ExpectEstimateBoundsPeak(
      "SweepStarts (3 weights)", {100000, 200000, 400000},
      [](double count) { return core::NestedVectorBytes(count, 3); },
      [](double count) -> std::function<void()> {
        return [count] { solvers::SweepStarts(solvers::SweepInit::kRandom, 3, count, 1); };
      });
}


/// The problem of `text(N)` built (symbols, transcription, compiled node functions) and three
/// Ipopt iterations (the factorisation is made in the first) at each N, against the estimate
/// held at discretization.intervals.
void ExpectNlpEstimateBoundsPeak(const std::string& name, const std::vector<double>& sizes,
                                 const std::function<std::string(long)>& text) {
  const std::string dir = testing::TempDir();
  const models::ArmModel model = dsl::LoadProblemModel(dsl::ParseProblem(text(10), "p.yaml", dir));
  ExpectEstimateBoundsPeak(
      name, sizes, [&](double n) { return dsl::EstimateNlpBytes(n, model); },
      [&](double n) -> std::function<void()> {
        const dsl::ProblemSpec spec = dsl::ParseProblem(text(n), "p.yaml", dir);
        auto reaching = std::make_shared<formulation::ReachingSpec>(
            dsl::MakeReachingSpec(spec, dsl::LoadProblemModel(spec)));
        return [reaching] {
          formulation::ReachingProblem problem(*reaching);
          solvers::IpoptSolverOptions o;
          o.max_iter = 3;
          solvers::IpoptSolver(o).Solve(problem.transcription().nlp());
        };
      });
}

TEST(EstimatesBoundPeakMemory, NlpAndIpoptFromIntervalsPlanar) {
  // The reach of examples/planar-reach.yaml (s = 8 variables a node).
  ExpectNlpEstimateBoundsPeak(
      "ReachingProblem + 3 Ipopt iterations (planar 2-link)", {250, 1000, 2000}, [](long n) {
        return "model: planar-2link\ndiscretization: { intervals: " + std::to_string(n) +
               ", duration: 1.0 }\ntask:\n  start: { q: [0.3, 1.9] }\n  goal:  { q: [0.9, 1.2] }\n"
               "costs:\n  hand_jerk: { weight: 0.5 }\n  joint_jerk: { weight: 0.3 }\n"
               "  torque_change: { weight: 0.2 }\n";
      });
}

TEST(EstimatesBoundPeakMemory, NlpAndIpoptFromIntervalsHumanArm) {
  // The reach of examples/reach-minjerk.yaml (s = 34 variables a node, muscles included): the
  // estimate's s² term, the factorisation's fill, dominates here.
  ExpectNlpEstimateBoundsPeak(
      "ReachingProblem + 3 Ipopt iterations (human arm)", {100, 300, 600}, [](long n) {
        return "model: human-arm\ndiscretization: { intervals: " + std::to_string(n) +
               ", duration: 0.9 }\ntask:\n  start: { q: [0.3, 0.2, 0.0, 1.4, 0.0] }\n"
               "  goal:  { hand: [0.40, -0.16, -0.05] }\ncosts:\n  hand_jerk: { weight: 1.0 }\n";
      });
}

/// A random walk of `length` steps of 1 cm per axis at most: recorded motions are smooth, so the
/// DTW paths and the DBA barycentres are those of real data rather than of noise.
Path3 RandomWalk(std::mt19937_64& rng, int length) {
  std::uniform_real_distribution<double> step(-0.01, 0.01);
  Path3 p(length);
  for (int i = 1; i < length; ++i)
    for (int c = 0; c < 3; ++c) p[i][c] = p[i - 1][c] + step(rng);
  return p;
}

TEST(EstimatesBoundPeakMemory, ClusteringFromPathLength) {
  // Six random walks cut to length L, k-means without a window (k 2, 1 restart, 2 rounds, 1 DBA
  // iteration): the DBA warping paths grow as L², the estimate's largest term here.
  std::mt19937_64 rng(8);
  std::vector<Path3> all;
  for (int i = 0; i < 6; ++i) all.push_back(RandomWalk(rng, 4000));
  problems::ClusterOptions o;
  o.k = 2;
  o.restarts = 1;
  o.max_iterations = 2;
  o.dba_iterations = 1;
  o.threads = 1;
  auto cut = [&all](double length) {
    std::vector<Path3> paths;
    for (const Path3& p : all) paths.emplace_back(p.begin(), p.begin() + long(length));
    return paths;
  };
  ExpectEstimateBoundsPeak(
      "Cluster (6 paths, k-means, no window)", {1000, 2000, 4000},
      [&](double length) { return problems::EstimateCluster(cut(length), o).bytes; },
      [&](double length) -> std::function<void()> {
        auto paths = std::make_shared<std::vector<Path3>>(cut(length));
        return [paths, o] { problems::Cluster(*paths, o); };
      });
}

TEST(EstimatesBoundPeakMemory, SyntheticFramesFromTrackerRate) {
  // Two demonstrations of the human arm with 10 s rests, at tracker rates up to 1000 Hz (the
  // key's limit): the frames and the text of poses.csv and labels.csv. The forward solve is the
  // initial guess (the solve's memory is the intervals estimate's, not the frames').
  problems::SyntheticSpec s;
  s.model = dsl::LoadModel("human-arm");
  s.types = {{"up", {{"hand_jerk", 1.0}}, {0.30, -0.10, 0.30}, 1.0},
             {"down", {{"joint_jerk", 1.0}}, {0.30, -0.20, -0.35}, 0.8}};
  s.start_q = {0.3, 0.2, 0.0, 1.4, 0.0};
  s.subjects = 1;
  s.intervals = 12;
  s.rest = 10.0;
  const problems::ForwardSolve guess = [](core::Nlp& nlp, std::string* status) {
    std::vector<double> x(nlp.num_variables());
    nlp.InitialGuess(x.data());
    *status = "initial_guess";
    return x;
  };
  auto at = [s](double rate) {
    problems::SyntheticSpec r = s;
    r.rate = rate;
    return r;
  };
  ExpectEstimateBoundsPeak(
      "GenerateSynthetic + TumKitchenFiles (2 demonstrations, rest 10 s)", {250, 500, 1000},
      [&](double rate) { return problems::EstimateSynthetic(at(rate)).bytes; },
      [&](double rate) -> std::function<void()> {
        const problems::SyntheticSpec r = at(rate);
        return [r, guess] { problems::TumKitchenFiles(problems::GenerateSynthetic(r, guess)); };
      });
}

}  // namespace
}  // namespace invoc
