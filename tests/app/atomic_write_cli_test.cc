// Results are written atomically (issue 9, report/result_files.h): `invoc solve` killed with SIGKILL
// at random moments while it overwrites an earlier run's files leaves each file either the old
// complete one or a new complete one — never a part — and a normal run afterwards leaves no
// temporary behind (it also removes those of the killed runs).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <sstream>
#include <string>
#include <thread>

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

// The human arm, N = 50: long enough (set-up and solve) for kills to land inside the run.
const std::string kProblem = kSourceDir + "/examples/reach-mixed.yaml";

bool CompleteJson(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    return j.contains("status") && j.contains("timing") && !text.empty() && text.back() == '\n';
  } catch (const std::exception&) {
    return false;
  }
}

/// Every row has the header's number of cells and the file ends with a newline.
bool CompleteCsv(const std::string& text, std::size_t rows) {
  if (text.empty() || text.back() != '\n') return false;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto cells = std::count(line.begin(), line.end(), ',');
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (std::count(line.begin(), line.end(), ',') != cells) return false;
    ++n;
  }
  return n == rows;
}

bool CompleteSvg(const std::string& text) {
  return text.rfind("</svg>") != std::string::npos &&
         text.find_last_not_of(" \n") + 1 == text.rfind("</svg>") + 6;
}

TEST(AtomicWrites, AKilledSolveLeavesTheOldOrANewCompleteFile) {
  TestFolder dir;
  const fs::path out = dir / "o";
  const std::string args = "solve " + Quote(kProblem) + " --quiet --out " + Quote(out);
  // The first, complete run: its files are "the old ones" (and its length scales the kill times).
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(Invoc(args, dir.path()).status, 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string old_json = Slurp(out / "result.json");
  const std::string old_csv = Slurp(out / "trajectory.csv");
  const std::string old_svg = Slurp(out / "hand.svg");
  const std::size_t rows = nlohmann::json::parse(old_json)["intervals"].get<std::size_t>() + 1;
  ASSERT_TRUE(CompleteCsv(old_csv, rows));

  std::mt19937 rng(2011);
  // Uniform over the whole run and a little past it: early kills (loading), mid-solve, and
  // kills around the writes at the end.
  std::uniform_real_distribution<double> when(0.0, 1.1 * run_s);
  int killed = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    SCOPED_TRACE("attempt " + std::to_string(attempt));
    const fs::path log = dir / ("log" + std::to_string(attempt));
    fs::create_directories(log);
    const pid_t pid = invoc::testing::SpawnInvoc(args, log);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    ::kill(pid, SIGKILL);
    const CliRun r = invoc::testing::WaitInvoc(pid, log);
    killed += r.signal == SIGKILL;
    const std::string json = Slurp(out / "result.json");
    const std::string csv = Slurp(out / "trajectory.csv");
    const std::string svg = Slurp(out / "hand.svg");
    EXPECT_TRUE(json == old_json || CompleteJson(json)) << json.size() << " bytes";
    EXPECT_TRUE(csv == old_csv || CompleteCsv(csv, rows)) << csv.size() << " bytes";
    EXPECT_TRUE(svg == old_svg || CompleteSvg(svg)) << svg.size() << " bytes";
  }
  // With kill times spread over the run, most attempts catch it running; all ten finishing
  // first would mean the test exercised nothing.
  EXPECT_GT(killed, 0);

  // A normal run afterwards: complete files and no temporary (its own renamed, the killed
  // runs' removed).
  ASSERT_EQ(Invoc(args, dir.path()).status, 0);
  EXPECT_TRUE(CompleteJson(Slurp(out / "result.json")));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
