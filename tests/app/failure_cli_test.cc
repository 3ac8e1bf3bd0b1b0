// Solver failures end cleanly on the command line (issue 9, docs/cli.md "Exit statuses"): an
// iteration, CPU-time or wall-clock limit, contradictory bounds, a NaN at the starting point —
// each gives exit status 1, a status word in result.json, and the files written from the last
// iterate; an output folder that cannot be created gives exit status 2 and a message, never a
// crash. Runs the built executable on real problem files (tests/data/failures, examples/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::kSourceDir;
using invoc::testing::Quote;
using invoc::testing::Slurp;
using invoc::testing::TestFolder;
namespace fs = std::filesystem;

const std::string kPlanar = kSourceDir + "/examples/planar-reach.yaml";
const std::string kFailures = kSourceDir + "/tests/data/failures/";

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(Slurp(p)); }

/// The numeric rows of a CSV (header skipped).
std::vector<std::vector<double>> CsvRows(const fs::path& p) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(Slurp(p));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

double MaxAbsDifference(const std::vector<std::vector<double>>& a,
                        const std::vector<std::vector<double>>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t j = 0; j < a[k].size() && j < b[k].size(); ++j)
      d = std::max(d, std::abs(a[k][j] - b[k][j]));
  return d;
}

/// The common contract of a failed solve: exit 1, no signal, the status, the files.
void ExpectFailedSolve(const CliRun& r, const fs::path& out, const std::string& status) {
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_TRUE(fs::exists(out / "result.json")) << r.err;
  const nlohmann::json j = ReadJson(out / "result.json");
  EXPECT_EQ(j["status"], status) << j["message"];
  EXPECT_FALSE(j["message"].get<std::string>().empty());
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(out / "hand.svg"));
}

TEST(FailureCli, IterationLimitWritesTheLastIterate) {
  TestFolder dir;
  // --max-iter 0: Ipopt returns its starting point (no bounds here, so not even pushed inwards).
  const CliRun start = Invoc("solve " + Quote(kPlanar) + " --quiet --max-iter 0 --out " +
                                 Quote(dir / "start"),
                             dir.path());
  ExpectFailedSolve(start, dir / "start", "maximum_iterations");
  const CliRun two = Invoc("solve " + Quote(kPlanar) + " --quiet --max-iter 2 --out " +
                               Quote(dir / "two"),
                           dir.path());
  ExpectFailedSolve(two, dir / "two", "maximum_iterations");
  const nlohmann::json j = ReadJson(dir / "two" / "result.json");
  EXPECT_EQ(j["iterations"], 2);
  EXPECT_EQ(j["point"], "last_iterate");
  // Two Ipopt iterations move the interior nodes by far more than 1e-6 rad (the joints travel
  // 0.6 and 0.7 rad); identical files would mean the initial guess was written.
  const auto rows0 = CsvRows(dir / "start" / "trajectory.csv");
  const auto rows2 = CsvRows(dir / "two" / "trajectory.csv");
  ASSERT_EQ(rows0.size(), 51u);  // N = 50 intervals
  EXPECT_GT(MaxAbsDifference(rows0, rows2), 1e-6);
}

TEST(FailureCli, TimeLimitsAreStatuses) {
  TestFolder dir;
  // The file's solver.max_cpu_time, and the command line's wall-clock --max-time: both far below
  // one iteration.
  const fs::path file = dir / "cpu.yaml";
  {
    std::string text = Slurp(kPlanar);
    text.replace(text.find("solver:"), std::string("solver:").size(),
                 "solver:\n  max_cpu_time: 1.0e-9");
    std::ofstream(file) << text;
  }
  // The copy refers to no other file, so it may live in the test folder.
  const CliRun cpu = Invoc("solve " + Quote(file) + " --quiet --out " + Quote(dir / "cpu"),
                           dir.path());
  ExpectFailedSolve(cpu, dir / "cpu", "maximum_cpu_time");
  const CliRun wall = Invoc("solve " + Quote(kPlanar) + " --quiet --max-time 1e-9 --out " +
                                Quote(dir / "wall"),
                            dir.path());
  ExpectFailedSolve(wall, dir / "wall", "maximum_time");
}

TEST(FailureCli, ContradictoryBoundsAreInfeasible) {
  TestFolder dir;
  const CliRun r = Invoc("solve " + Quote(kFailures + "infeasible-reach.yaml") + " --quiet --out " +
                             Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  const std::string status = j["status"];
  EXPECT_TRUE(status == "infeasible" || status == "restoration_failed") << status;
  EXPECT_EQ(j["point"], "last_iterate");
  // |Δq| ≤ 0.1 rad/s · 1 s against 0.6 and 0.7 rad to go: some bound or defect stays violated by
  // well over 0.01 wherever Ipopt stops.
  EXPECT_GT(j["constraint_violation"].get<double>(), 1e-2);
  EXPECT_EQ(CsvRows(dir / "o" / "trajectory.csv").size(), 21u);
}

TEST(FailureCli, NanAtTheStartingPointIsInvalidNumber) {
  TestFolder dir;
  const CliRun r = Invoc("solve " + Quote(kFailures + "geodesic-no-smoothing.yaml") +
                             " --quiet --out " + Quote(dir / "o"),
                         dir.path());
  ExpectFailedSolve(r, dir / "o", "invalid_number");
  // Nothing better than the start exists: the files show the initial guess, and say so.
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  EXPECT_TRUE(j["objective"].is_null() || j["objective"].is_number());
}

TEST(FailureCli, AnOutputFolderThatCannotBeMadeIsBadInputNotACrash) {
  TestFolder dir;
  std::ofstream(dir / "file.txt") << "a regular file\n";
  // A folder under a regular file cannot be created, whoever runs the test (root included).
  const fs::path out = dir / "file.txt" / "sub";
  for (const std::string& command :
       {"solve " + Quote(kPlanar) + " --quiet --max-iter 1 --out " + Quote(out),
        "identify " + Quote(kSourceDir + "/examples/identify-planar.yaml") +
            " --quiet --max-iter 1 --out " + Quote(out)}) {
    SCOPED_TRACE(command);
    const CliRun r = Invoc(command, dir.path());
    EXPECT_EQ(r.signal, 0);
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("cannot create folder"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("file.txt"), std::string::npos) << r.err;
  }
}

TEST(FailureCli, NestedEvaluationLimitKeepsTheBestWeightsSoFar) {
  TestFolder dir;
  const CliRun r = Invoc("identify " + Quote(kSourceDir + "/examples/identify-planar.yaml") +
                             " --method nested --max-evaluations 4 --out " + Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  EXPECT_EQ(j["status"], "maximum_evaluations") << j["message"];
  EXPECT_EQ(j["evaluations"], 4);
  // The progress lines "  k  D  w1 w2 w3": result.json's weights are those of the least D, and
  // every evaluated point is a convex combination (the search runs over n − 1 free weights;
  // printed with 5 decimals, so a sum within 3 × 5e-6 of 1).
  std::istringstream lines(r.out);
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_w;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    int k = 0;
    double d = 0;
    if (!(cells >> k >> d)) continue;
    std::vector<double> w(3);
    if (!(cells >> w[0] >> w[1] >> w[2])) continue;
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1.5e-5) << line;
    if (d < best) best = d, best_w = w;
  }
  ASSERT_EQ(best_w.size(), 3u) << r.out;
  const std::vector<std::string> terms = {"hand_jerk", "joint_jerk", "torque_change"};
  for (std::size_t i = 0; i < 3; ++i)  // printed with 5 decimals
    EXPECT_NEAR(j["weights"][terms[i]].get<double>(), best_w[i], 1e-5) << terms[i];
  EXPECT_TRUE(fs::exists(dir / "o" / "trajectory.csv"));
}

TEST(FailureCli, KktWithAFailingLowerLevelWritesItsFiles) {
  TestFolder dir;
  const CliRun r = Invoc("identify " + Quote(kSourceDir + "/examples/identify-planar.yaml") +
                             " --quiet --max-iter 1 --out " + Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  EXPECT_EQ(j["status"], "lower_level_failed") << j["message"];
  EXPECT_EQ(j["lower_level"]["status"], "maximum_iterations");
  for (const char* f : {"trajectory.csv", "paths.svg", "single_terms.svg"})
    EXPECT_TRUE(fs::exists(dir / "o" / f)) << f;
}

TEST(FailureCli, CheckSolveHonoursTheLimits) {
  TestFolder dir;
  const CliRun r =
      Invoc("check --zoo --problem rosenbrock --solve --max-iter 2", dir.path());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("maximum_iterations"), std::string::npos) << r.out;
}

}  // namespace
