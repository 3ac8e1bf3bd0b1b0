// Sizes computed from user numbers (docs/robustness.md, "Sizes and work"): every key or flag
// that sets a size has a range, and the memory and work it implies are estimated and checked
// before anything is allocated (core/work_budget.h). Each case runs `invoc` under the
// hostile-input bounds (10 s CPU, 2 GiB address space; tests/app/cli_runner.h) and requires
// exit 2, the place of the key in the user's file (FILE:LINE:COL) or the flag's name, and —
// where a limit can be raised — the way beyond it (--max-memory, --max-work, a window).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.h"  // tests/app

namespace {

namespace fs = std::filesystem;

using invoc::testing::BoundedRun;
using invoc::testing::kSourceDir;
using invoc::testing::TestFolder;
using invoc::testing::WriteFile;

/// The text of a shipped file with `from` replaced by `to` (once; the test fails without it).
std::string Edited(const std::string& shipped, const std::string& from, const std::string& to) {
  std::string s = invoc::testing::Slurp(fs::path(kSourceDir) / shipped);
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << shipped;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// A trajectory CSV of `rows` samples at 100 Hz, moving slowly along x.
std::string SlowCsv(int rows, double y) {
  std::string s = "t,hand_x,hand_y,hand_z\n";
  char buf[96];
  for (int i = 0; i < rows; ++i) {
    std::snprintf(buf, sizeof buf, "%.2f,%.6f,%.3f,0\n", i * 0.01, 0.3 + 1e-5 * i, y);
    s += buf;
  }
  return s;
}

/// Exit 2 (no signal) with `pattern` (a regex; FILE stands for the file's path) in stderr.
void ExpectRefused(const BoundedRun& r, const fs::path& file, const std::string& pattern) {
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.status, 2) << r.err << r.out;
  std::string p = pattern;
  const std::string f = std::regex_replace(file.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"),
                                           R"(\$&)");
  for (std::size_t at; (at = p.find("FILE")) != std::string::npos;) p.replace(at, 4, f);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(p))) << "stderr:\n" << r.err << "\nwanted: " << p;
}

// --- transfer --------------------------------------------------------------------------------

TEST(SizeHostile, TransferSettleOutOfRange) {
  TestFolder dir;
  // The issue's example: settle 3e7 s overflowed an int sample count and crashed.
  const fs::path f = WriteFile(dir / "t.yaml",
                           Edited("examples/transfer-icub.yaml",
                                  "  time_weight: 5                # the cost of time w_T T / T0 with the free duration (default)\n",
                                  "  time_weight: 5                # the cost of time w_T T / T0 with the free duration (default)\n  settle: 3e7\n"));
  for (const char* cmd : {"validate", "transfer"})
    ExpectRefused(invoc::testing::InvocBounded({cmd, f.string()}, dir.path()), f,
                  "FILE:27:11: transfer.settle: at most 3600 s");
}

TEST(SizeHostile, TransferSamplesBeyondTheMemoryBudget) {
  TestFolder dir;
  // In range, but (30 + 3000) s × 10 kHz = 3·10^7 controller samples: ~13 GiB.
  const fs::path f =
      WriteFile(dir / "t.yaml",
            Edited("examples/transfer-icub.yaml", "  rate: 100 ",
                   "  settle: 3000\n  rate: 10000 "));
  for (const char* cmd : {"validate", "transfer"})
    ExpectRefused(invoc::testing::InvocBounded({cmd, f.string()}, dir.path()), f,
                  "FILE:25:9: the transfer's execution .*needs about .* GiB of memory.*lower "
                  "transfer.rate.*--max-memory [0-9]+G");
  ExpectRefused(invoc::testing::InvocBounded({"transfer", f.string(), "--max-memory", "4G"},
                                             dir.path()),
                f, "FILE:25:9: .*limit 4.0 GiB");
}

TEST(SizeHostile, TransferRateOutOfRange) {
  TestFolder dir;
  const fs::path f = WriteFile(dir / "t.yaml",
                           Edited("examples/transfer-icub.yaml", "  rate: 100 ", "  rate: 1e9 "));
  ExpectRefused(invoc::testing::InvocBounded({"validate", f.string()}, dir.path()), f,
                "FILE:24:9: transfer.rate: at most 10000 Hz");
}

TEST(SizeHostile, HumanDurationOutOfRange) {
  TestFolder dir;
  // The human duration starts the duration search (no discretization.duration here): once
  // unbounded, 1e308 s reached the run's own sample check only after a solve, without a place.
  const fs::path f = WriteFile(dir / "t.yaml",
                               Edited("examples/kitchen-transfer/table.yaml", "duration: 0.9",
                                      "duration: 1e308"));
  for (const char* cmd : {"validate", "transfer"})
    ExpectRefused(invoc::testing::InvocBounded({cmd, f.string()}, dir.path()), f,
                  "FILE:19:17: source.icub.human.duration: at most 3600 s, got 1e308");
}

TEST(SizeHostile, HumanDurationBeyondTheWorkBudget) {
  TestFolder dir;
  // In range, but 3000 s at 100 Hz is ~9e10 steps of the transfer's execution (the reference
  // is interpolated for every executed sample): beyond --max-work 1e9, at the key.
  const fs::path f = WriteFile(dir / "t.yaml",
                               Edited("examples/kitchen-transfer/table.yaml", "duration: 0.9",
                                      "duration: 3000"));
  for (const char* cmd : {"validate", "transfer"})
    ExpectRefused(
        invoc::testing::InvocBounded({cmd, f.string(), "--max-work", "1e9"}, dir.path()), f,
        "FILE:19:17: source.icub.human.duration: the transfer's execution .*needs about .* "
        "steps.*set discretization.duration.*--max-work [0-9.e+]+");
}

TEST(SizeHostile, HumanRecordingSpanningAMillionSeconds) {
  TestFolder dir;
  // 10^6 s of samples 2 s apart (the most a tracking file allows): the recording's time span
  // is the initial duration, 10^8 controller samples at 100 Hz. Refused at the file's key
  // before anything is solved.
  std::string csv = "t,hand_x,hand_y,hand_z\n";
  char row[96];
  for (int i = 0; i <= 500000; ++i) {
    const double u = i / 500000.0;  // from the table reach's start to its goal
    std::snprintf(row, sizeof row, "%d,%.6f,%.6f,%.6f\n", 2 * i, 0.3482 + u * (0.45 - 0.3482),
                  -0.0651 + u * (-0.10 + 0.0651), -0.2285 + u * (-0.10 + 0.2285));
    csv += row;
  }
  WriteFile(dir / "human.csv", csv);
  const fs::path f = WriteFile(
      dir / "t.yaml",
      Edited("examples/kitchen-transfer/table.yaml",
             "    human:\n      start: [0.3482, -0.0651, -0.2285]   # m, hand at start_q (0.3, 0.2, "
             "0, 1.4, 0)\n      goal: [0.45, -0.10, -0.10]\n      duration: 0.9\n",
             "    human:\n      file: human.csv\n"));
  for (const char* cmd : {"validate", "transfer"})
    ExpectRefused(invoc::testing::InvocBounded({cmd, f.string()}, dir.path()), f,
                  "FILE:17:13: source.icub.human.file \\(the recording's time span\\): the "
                  "transfer's execution \\(1e\\+08 controller samples: 1e\\+06 s.*needs about");
}

// --- problem files ---------------------------------------------------------------------------

TEST(SizeHostile, IntervalsTimesModelStateBeyondTheBudget) {
  TestFolder dir;
  const fs::path f = WriteFile(dir / "p.yaml",
                           Edited("examples/reach-mixed.yaml", "intervals: 40", "intervals: 9000"));
  // 9000 intervals of the human arm (34 variables a node): ~1.7 GiB estimated; within the
  // default, refused under 500M at the key, with the flag that raises it.
  EXPECT_EQ(invoc::testing::InvocBounded({"validate", f.string()}, dir.path()).status, 0);
  ExpectRefused(
      invoc::testing::InvocBounded({"validate", f.string(), "--max-memory", "500M"}, dir.path()),
      f,
      "FILE:8:14: discretization.intervals: the NLP of 9000 intervals of model human-arm needs "
      "about .* --max-memory 2G");
}

TEST(SizeHostile, SolverAndIdentifyCountsOutOfRange) {
  TestFolder dir;
  const fs::path a = WriteFile(dir / "a.yaml",
                           Edited("examples/reach-mixed.yaml", "  ipopt: { tol: 1.0e-8 }",
                                  "  max_iter: 2000000000"));
  ExpectRefused(invoc::testing::InvocBounded({"validate", a.string()}, dir.path()), a,
                "FILE:19:13: solver.max_iter: .*");
  const fs::path b =
      WriteFile(dir / "b.yaml",
            Edited("examples/reach-mixed.yaml", "  duration: 1.1", "  duration: 1e6"));
  ExpectRefused(invoc::testing::InvocBounded({"validate", b.string()}, dir.path()), b,
                "FILE:10:13: discretization.duration: at most 3600 s");
}

// --- clustering and DTW ------------------------------------------------------------------------

TEST(SizeHostile, ClusterWithoutAWindowBeyondTheBudget) {
  TestFolder dir;
  WriteFile(dir / "a.csv", SlowCsv(20000, 0.1));
  WriteFile(dir / "b.csv", SlowCsv(20000, 0.11));
  const std::string head = "source:\n  tracking:\n    files: [a.csv, b.csv]\ncluster:\n  k: 2\n";
  // DBA's warping path of 20000 × 20000 samples: 400 MB of direction bytes without a window.
  const fs::path f = WriteFile(dir / "c.yaml", head);
  ExpectRefused(
      invoc::testing::InvocBounded({"cluster", f.string(), "--out", (dir / "o").string(),
                                    "--max-memory", "100M"},
                                   dir.path()),
      f, "FILE:5:3: clustering 2 motions of up to 20000 samples .*window none.*set a DTW window"
         ".*--max-memory [0-9]+M");
  // The window is the way out: n·(2W + 1) bytes.
  const fs::path g = WriteFile(dir / "w.yaml", head + "  window: 10\n");
  const BoundedRun ok = invoc::testing::InvocBounded(
      {"cluster", g.string(), "--out", (dir / "o").string(), "--max-memory", "100M"},
      dir.path());
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(SizeHostile, ClusterWorkBeyondMaxWorkAtTheWindowKey) {
  TestFolder dir;
  WriteFile(dir / "a.csv", SlowCsv(3000, 0.1));
  WriteFile(dir / "b.csv", SlowCsv(3000, 0.11));
  const fs::path f = WriteFile(dir / "c.yaml",
      "source:\n  tracking:\n    files: [a.csv, b.csv]\ncluster:\n  k: 2\n  window: 1000\n");
  ExpectRefused(invoc::testing::InvocBounded({"cluster", f.string(), "--max-work", "1e8"},
                                             dir.path()),
                f, "FILE:6:11: clustering .*steps .*--max-work [0-9.e+]+");
}

TEST(SizeHostile, ClusterKeysOutOfRange) {
  TestFolder dir;
  WriteFile(dir / "a.csv", SlowCsv(10, 0.1));
  const std::string head = "source:\n  tracking:\n    files: [a.csv, a.csv]\ncluster:\n";
  const struct {
    std::string line, message;
  } cases[] = {
      {"  k: 5000\n", "FILE:5:6: cluster.k: must be in 1..1000"},
      {"  max_iterations: 1e9\n", "FILE:5:19: cluster.max_iterations: must be in 1..10000"},
      {"  threads: 1000000000\n", "FILE:5:12: cluster.threads: must be in 0..256"},
      {"  window: 1e8\n", "FILE:5:11: cluster.window: must be in -1..1000000"},
  };
  for (const auto& c : cases) {
    const fs::path f = WriteFile(dir / "c.yaml", head + c.line);
    ExpectRefused(invoc::testing::InvocBounded({"cluster", f.string()}, dir.path()), f,
                  c.message);
  }
}

TEST(SizeHostile, DtwCellsBeyondMaxWorkNameTheWindow) {
  TestFolder dir;
  const fs::path a = WriteFile(dir / "a.csv", SlowCsv(2000, 0.1));
  const fs::path b = WriteFile(dir / "b.csv", SlowCsv(2000, 0.11));
  const BoundedRun r = invoc::testing::InvocBounded(
      {"dtw", a.string(), b.string(), "--max-work", "1e6"}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-work"), std::string::npos) << r.err;
  const BoundedRun ok = invoc::testing::InvocBounded(
      {"dtw", a.string(), b.string(), "--max-work", "1e6", "--window", "10"}, dir.path());
  EXPECT_EQ(ok.status, 0) << ok.err;
  const BoundedRun bad = invoc::testing::InvocBounded(
      {"dtw", a.string(), b.string(), "--window", "2000000000"}, dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--window"), std::string::npos) << bad.err;
}

// --- synthetic sets ----------------------------------------------------------------------------

TEST(SizeHostile, SyntheticCountsAndFrames) {
  TestFolder dir;
  const std::string synth = "data/synthetic-kitchen/synth.yaml";
  const fs::path a =
      WriteFile(dir / "a.yaml", Edited(synth, "  count: 4\n", "  count: 20000\n"));
  ExpectRefused(invoc::testing::InvocBounded({"validate", a.string()}, dir.path()), a,
                "FILE:[0-9]+:10: subjects.count: must be in 1..10000");
  // 5000 subjects × 3 motion types: 15000 forward solves, refused before the first.
  const fs::path b = WriteFile(dir / "b.yaml", Edited(synth, "  count: 4\n", "  count: 5000\n"));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"validate", b.string()},
        std::vector<std::string>{"synth", b.string(), "--out", (dir / "o").string()}})
    ExpectRefused(invoc::testing::InvocBounded(args, dir.path()), b,
                  "FILE:[0-9]+:10: subjects: 15000 demonstrations .*at most 10000");
  // 1000 subjects at 1 kHz with 60 s rests: ~2.7·10^8 frames.
  std::string c = Edited(synth, "  count: 4\n", "  count: 1000\n");
  c = std::regex_replace(c, std::regex("rate: 25 "), "rate: 1000 ");
  c = std::regex_replace(c, std::regex("rest: 0.4 "), "rest: 60 ");
  const fs::path cf = WriteFile(dir / "c.yaml", c);
  ExpectRefused(invoc::testing::InvocBounded({"validate", cf.string()}, dir.path()), cf,
                "FILE:[0-9]+:10: subjects: the set's [0-9]+ frames needs about .*lower "
                "tracker.rate or subjects.count.*--max-memory");
}

// --- sweep and global flags ----------------------------------------------------------------------

TEST(SizeHostile, SweepInitsAndJobs) {
  TestFolder dir;
  const std::string problem = (fs::path(kSourceDir) / "examples/identify-planar.yaml").string();
  // The issue's example: --inits 2000000000 allocated gigabytes before the first run.
  BoundedRun r = invoc::testing::InvocBounded(
      {"sweep", problem, "--inits", "2000000000", "--out", (dir / "s").string()}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("--inits 2000000000 .*TiB.*--max-memory")))
      << r.err;
  r = invoc::testing::InvocBounded(
      {"sweep", problem, "--inits", "4", "--jobs", "1000000000", "--out", (dir / "s").string()},
      dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s" / "results.jsonl"));
}

TEST(SizeHostile, MaxMemoryFlagItself) {
  TestFolder dir;
  for (const char* bad : {"12Q", "-1G", "0", "lots"}) {
    const BoundedRun r =
        invoc::testing::InvocBounded({"--max-memory", bad, "list", "models"}, dir.path());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
  }
  // Before or after the subcommand.
  EXPECT_EQ(invoc::testing::InvocBounded({"--max-memory", "8G", "list", "models"}, dir.path())
                .status,
            0);
  EXPECT_EQ(invoc::testing::InvocBounded({"list", "models", "--max-memory", "8G"}, dir.path())
                .status,
            0);
}

}  // namespace
