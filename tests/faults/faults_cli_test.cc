// Faults end to end, with real processes: nothing finished is lost and every output folder stays
// consistent (docs/robustness.md, "Faults"). Each test stages one fault against the built
// `invoc` on the planar arm (tests/data/sweep/planar-sweep.yaml: ~0.1 s per identification;
// examples/planar-reach.yaml for solves):
//   two sweeps on one folder, a sweep over finished runs, --resume of another problem or with a
//   damaged journal, a worker or the parent SIGKILLed, SIGINT during a sweep and a solve, a full
//   disk (RLIMIT_FSIZE in the child, SIGXFSZ ignored: write(2) fails with EFBIG — no privilege
//   needed), identify --out at its recording's folder, symlinks planted in the output folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "process_list.h"

namespace {

using invoc::testing::Alive;
using invoc::testing::ChildrenOf;
using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::kSourceDir;
using invoc::testing::Quote;
using invoc::testing::Slurp;
using invoc::testing::SpawnInvoc;
using invoc::testing::TestFolder;
using invoc::testing::WaitInvoc;

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kSweepData = fs::path(kSourceDir) / "tests/data/sweep";
const fs::path kPlanarReach = fs::path(kSourceDir) / "examples/planar-reach.yaml";

/// The sweep file and its recording copied into `dir` (so that a test may change them).
fs::path SweepProblem(const fs::path& dir) {
  fs::copy_file(kSweepData / "planar-sweep.yaml", dir / "planar-sweep.yaml",
                fs::copy_options::overwrite_existing);
  fs::copy_file(kSweepData / "planar-recording.csv", dir / "planar-recording.csv",
                fs::copy_options::overwrite_existing);
  return dir / "planar-sweep.yaml";
}

std::string SweepArgs(const fs::path& file, const fs::path& out, int inits, int jobs) {
  return "sweep " + Quote(file) + " --inits " + std::to_string(inits) + " --seed 5 --jobs " +
         std::to_string(jobs) + " --quiet --out " + Quote(out);
}

/// The run lines of a journal (its header skipped): index → line. Fails on anything else,
/// unless `polling`: a journal read while its sweep appends may end in half a line, which is
/// then skipped, not a failure.
std::map<int, Json> Runs(const fs::path& journal, bool polling = false) {
  std::map<int, Json> runs;
  std::ifstream in(journal);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const Json j = Json::parse(line, nullptr, false);
    if (polling && !j.is_object()) continue;
    EXPECT_TRUE(j.is_object()) << journal << ":" << number << ": " << line;
    if (!j.is_object()) continue;
    if (number == 1) {
      EXPECT_TRUE(polling || j.contains("journal")) << "no header: " << line;
      continue;
    }
    if (polling && !(j.contains("run") && j["run"].is_number_integer())) continue;
    runs[j["run"].get<int>()] = j;  // a later attempt replaces a crashed one
  }
  return runs;
}

/// Every file of a folder (not the lock) with its bytes.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".invoc.lock") files[e.path().filename().string()] = Slurp(e.path());
  return files;
}

void ExpectNoTemporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

/// Final weights run by run against a reference sweep (each run is a function of its start;
/// what is left is MUMPS's rounding, measured ≤ 1e-13: tests/app/sweep_cli_test.cc).
void ExpectSameRuns(const std::map<int, Json>& a, const std::map<int, Json>& b, int count) {
  ASSERT_EQ(a.size(), static_cast<std::size_t>(count));
  ASSERT_EQ(b.size(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    ASSERT_TRUE(a.count(i) && b.count(i)) << "run " << i;
    EXPECT_EQ(a.at(i)["status"], b.at(i)["status"]) << "run " << i;
    const auto wa = a.at(i)["final_weights"].get<std::vector<double>>();
    const auto wb = b.at(i)["final_weights"].get<std::vector<double>>();
    ASSERT_EQ(wa.size(), wb.size()) << "run " << i;
    for (std::size_t j = 0; j < wa.size(); ++j) EXPECT_NEAR(wa[j], wb[j], 1e-9) << "run " << i;
  }
}

/// Polls `done` every 5 ms for up to `seconds`.
bool WaitFor(const std::function<bool()>& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

/// invoc with `args` (argv words) under RLIMIT_FSIZE = `max_file_bytes` with SIGXFSZ ignored, so
/// that a write past the limit fails with EFBIG as on a full disk. stdout and stderr go to
/// dir/stdout.txt and dir/stderr.txt (opened before the limit; keep them small: --quiet).
CliRun InvocWithFileLimit(const std::vector<std::string>& args, const fs::path& dir,
                          rlim_t max_file_bytes) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(out.c_str(), "w", stdout);
    std::freopen(err.c_str(), "w", stderr);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{max_file_bytes, max_file_bytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::vector<char*> argv;
    std::string exe = INVOC_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  CliRun r;
  if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) r.signal = WTERMSIG(raw);
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

// Two sweeps on one output folder: the second is refused at once (exit 2, the folder and the
// first's pid named), and so is a solve; the first, stopped afterwards, has every finished run
// in its journal. The first is long (400 runs of ~0.1 s, many times what the refusals take even
// under ASan) and interrupted once the refusals are checked, so it cannot end before them.
TEST(Faults, ASecondWriterOfAnOutputFolderIsRefused) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  fs::create_directories(dir / "log");
  const pid_t first = SpawnInvoc(SweepArgs(file, out, 400, 1), dir / "log");
  ASSERT_GT(first, 0);
  // The lock is taken once the problem is loaded, before the first run: wait for the journal.
  ASSERT_TRUE(WaitFor([&] { return fs::exists(out / "results.jsonl"); }, 30));
  const CliRun second = Invoc(SweepArgs(file, out, 8, 1) + " --resume", dir.path());
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_NE(second.err.find("in use by another invoc (pid " + std::to_string(first) + ")"),
            std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find(out.string()), std::string::npos) << second.err;
  // A solve into the same folder is refused too: the lock is every command's.
  const CliRun solve = Invoc("solve " + Quote(kPlanarReach) + " --quiet --out " + Quote(out),
                             dir.path());
  EXPECT_EQ(solve.status, 2) << solve.err;
  EXPECT_NE(solve.err.find("in use by another invoc (pid " + std::to_string(first) + ")"),
            std::string::npos)
      << solve.err;
  ASSERT_EQ(::kill(first, SIGINT), 0);
  const CliRun r = WaitInvoc(first, dir / "log");
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.status, 130) << r.err;
  const auto runs = Runs(out / "results.jsonl");
  const Json summary = Json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(summary["runs_done"].get<std::size_t>(), runs.size());
  ExpectNoTemporaries(out);
  // Once the first has ended, the folder is free (the kernel dropped the lock with the process).
  EXPECT_EQ(Invoc("solve " + Quote(kPlanarReach) + " --quiet --out " + Quote(dir / "out2"),
                  dir.path()).status, 0);
}

// A sweep started over a folder with finished runs, without --resume: refused, nothing changed;
// --overwrite discards them deliberately.
TEST(Faults, ASweepOverFinishedRunsIsRefusedWithoutResumeOrOverwrite) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  ASSERT_LE(Invoc(SweepArgs(file, out, 3, 1), dir.path()).status, 1);
  const auto before = Snapshot(out);
  const CliRun again = Invoc(SweepArgs(file, out, 3, 1), dir.path());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("holds 3 runs of an earlier sweep"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(Snapshot(out), before) << "the refused sweep changed the folder";
  const CliRun overwrite = Invoc(SweepArgs(file, out, 2, 1) + " --overwrite", dir.path());
  EXPECT_LE(overwrite.status, 1) << overwrite.err;
  EXPECT_EQ(Runs(out / "results.jsonl").size(), 2u);
}

// --resume of a journal made for other content or options: refused, saying what differs.
TEST(Faults, ResumeWithAnotherProblemOrSeedIsRefused) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  ASSERT_LE(Invoc(SweepArgs(file, out, 4, 1) + " --stop-after 2", dir.path()).status, 1);
  const std::string journal = Slurp(out / "results.jsonl");
  // The recording changed (one value in the last row): same starts, another problem.
  std::string csv = Slurp(file.parent_path() / "planar-recording.csv");
  const auto last = csv.rfind(',');
  ASSERT_NE(last, std::string::npos);
  csv.insert(last + 1, "0");
  std::ofstream(file.parent_path() / "planar-recording.csv", std::ios::trunc) << csv;
  CliRun r = Invoc(SweepArgs(file, out, 4, 1) + " --resume", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("recording_file: journal"), std::string::npos) << r.err;
  SweepProblem(dir.path());  // the original back
  r = Invoc("sweep " + Quote(file) + " --inits 4 --seed 6 --jobs 1 --quiet --resume --out " +
                Quote(out),
            dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("seed: journal 5, now 6"), std::string::npos) << r.err;
  std::ofstream(file, std::ios::app) << "# a comment: the file's content is another\n";
  r = Invoc(SweepArgs(file, out, 4, 1) + " --resume", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("problem_file: journal"), std::string::npos) << r.err;
  EXPECT_EQ(Slurp(out / "results.jsonl"), journal) << "a refused resume changed the journal";
}

// A TUM Kitchen recording is two files: poses.csv and labels.csv, whose labels segment the poses
// into reaches and name them. Another labels.csv is another recording, so --resume refuses it and
// names the key (labels_file); with the original labels back, the same resume is accepted (the
// identity hashes content, not dates). No identification runs: --stop-after 0 writes the journal
// header only (~0.3 s in all).
TEST(Faults, ResumeWithAnotherTumKitchenLabelsFileIsRefused) {
  TestFolder dir;
  const fs::path kitchen = fs::path(kSourceDir) / "data/synthetic-kitchen";
  for (const char* name : {"poses.csv", "labels.csv"})
    fs::copy_file(kitchen / name, dir / name, fs::copy_options::overwrite_existing);
  const fs::path file = dir / "reach.yaml", out = dir / "out";
  std::ofstream(file) << "model: human-arm\n"
                         "discretization: { intervals: 20, scheme: trapezoidal }\n"
                         "source:\n"
                         "  tracking: { file: poses.csv, format: tum-kitchen, "
                         "segmentation: labels, rate: 50, segment: 0 }\n"
                         "costs: [hand_jerk, joint_jerk, torque_change]\n"
                         "identify: { method: kkt }\n";
  const std::string args = "sweep " + Quote(file) + " --inits 2 --jobs 1 --quiet --stop-after 0 " +
                           "--out " + Quote(out);
  ASSERT_EQ(Invoc(args, dir.path()).status, 0);
  const std::string journal = Slurp(out / "results.jsonl");
  ASSERT_NE(journal.find("\"labels_file\""), std::string::npos) << journal;
  // Row 0's trunk label changed: the poses file and the problem file are the same bytes, and the
  // reach (segment 0, cut by the right hand's labels) still loads.
  const std::string labels = Slurp(dir / "labels.csv");
  std::string changed = labels;
  const std::string row0 = "0,Idle,ReleasingGraspOfSomething,StandingStill\n";
  const auto at = changed.find(row0);
  ASSERT_NE(at, std::string::npos) << "the synthetic set's first labels row changed";
  changed.replace(at, row0.size(), "0,Idle,ReleasingGraspOfSomething,Walking\n");
  std::ofstream(dir / "labels.csv", std::ios::trunc) << changed;
  CliRun r = Invoc(args + " --resume", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("labels_file: journal"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("recording_file"), std::string::npos) << "only the labels differ: " << r.err;
  EXPECT_EQ(Slurp(out / "results.jsonl"), journal) << "a refused resume changed the journal";
  std::ofstream(dir / "labels.csv", std::ios::trunc) << labels;
  r = Invoc(args + " --resume", dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
}

// Damaged journal lines. Decided: a torn last line (no newline: a kill inside a write) is
// dropped with a note and its run runs again; any other damage is an error naming FILE:LINE
// (exit 2, the journal untouched), since resuming past it would lose or repeat runs silently.
TEST(Faults, DamagedJournalLinesAreLocatedErrors) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  ASSERT_LE(Invoc(SweepArgs(file, out, 4, 1) + " --stop-after 3", dir.path()).status, 1);
  const std::string good = Slurp(out / "results.jsonl");
  std::vector<std::string> lines;
  {
    std::istringstream in(good);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 4u);  // header + 3 runs
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  auto with_line = [&](int at, const std::string& text) {
    auto v = lines;
    v[at] = text;
    return join(v);
  };
  Json run1 = Json::parse(lines[1]);
  auto changed = [&](const std::string& key, const Json& value) {
    Json j = run1;
    j[key] = value;
    return j.dump();
  };
  const struct {
    std::string name, journal, expected;
  } cases[] = {
      {"malformed", with_line(2, "{\"run\": 1, \"status\": "), "results.jsonl:3: not a JSON"},
      {"binary", with_line(2, std::string("\x01\xff\xfe garbage", 12)), "results.jsonl:3:"},
      {"wrong type", with_line(1, changed("run", "zero")), "results.jsonl:2: 'run' is not"},
      {"weights type", with_line(1, changed("initial_weights", "heavy")),
       "results.jsonl:2: 'initial_weights'"},
      {"out of range", with_line(1, changed("run", 40)), "results.jsonl:2: run 40 is outside"},
      {"negative", with_line(1, changed("run", -1)), "results.jsonl:2: run -1 is outside"},
      {"duplicate", with_line(2, lines[1]), "results.jsonl:3: run 0 again (also at line 2)"},
      {"status word", with_line(1, changed("status", "great")), "'great' is not a status word"},
      {"long line", with_line(2, std::string(3 << 20, 'x')), "longer than 1 MiB"},
      {"no header", join({lines[1], lines[2]}), "results.jsonl:1: no journal header"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::ofstream(out / "results.jsonl", std::ios::trunc | std::ios::binary) << c.journal;
    const CliRun r = Invoc(SweepArgs(file, out, 4, 1) + " --resume", dir.path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.signal, 0);
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err.substr(0, 2000);
    EXPECT_EQ(Slurp(out / "results.jsonl"), c.journal) << "the journal was changed";
  }
  // A torn last line: dropped with a note; the sweep completes.
  std::ofstream(out / "results.jsonl", std::ios::trunc) << good << "{\"run\": 3, \"sta";
  const CliRun r = Invoc(SweepArgs(file, out, 4, 1) + " --resume", dir.path());
  EXPECT_LE(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("results.jsonl:5: a torn last line"), std::string::npos) << r.err;
  EXPECT_EQ(Runs(out / "results.jsonl").size(), 4u);
}

// A worker SIGKILLed in the middle of a run: recorded as worker_crashed; --resume runs it again
// (attempt 2) and the crash's time is not in the timing statistics.
TEST(Faults, AWorkerKilledMidRunIsRetriedByResume) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  fs::create_directories(dir / "log");
  const pid_t pid = SpawnInvoc(SweepArgs(file, out, 8, 2), dir / "log");
  pid_t victim = -1;
  ASSERT_TRUE(WaitFor([&] {
    const auto workers = ChildrenOf(pid);
    if (workers.size() < 2) return false;
    victim = workers.front();
    return true;
  }, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const CliRun first = WaitInvoc(pid, dir / "log");
  ASSERT_EQ(first.signal, 0);
  ASSERT_EQ(first.status, 1) << first.err;
  int crashed = -1;
  for (const auto& [i, run] : Runs(out / "results.jsonl"))
    if (run["status"] == "worker_crashed") crashed = i;
  ASSERT_GE(crashed, 0) << "the killed worker's run is not recorded";
  EXPECT_EQ(Json::parse(Slurp(out / "result.json"))["crashed"], 1);

  const CliRun resumed = Invoc(SweepArgs(file, out, 8, 2) + " --resume", dir.path());
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("running again 1 run whose worker crashed"), std::string::npos)
      << resumed.err;
  const auto runs = Runs(out / "results.jsonl");
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs.at(crashed)["status"], "solved");
  EXPECT_EQ(runs.at(crashed)["attempts"], 2);
  const Json summary = Json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(summary["crashed"], 0);
  EXPECT_EQ(summary["succeeded"], 8);
}

// The parent SIGKILLed: its workers die with it (PR_SET_PDEATHSIG), not ~30 s later.
TEST(Faults, WorkersDieWithTheirParent) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  fs::create_directories(dir / "log");
  const pid_t pid = SpawnInvoc(SweepArgs(file, out, 200, 2), dir / "log");
  std::vector<pid_t> workers;
  ASSERT_TRUE(WaitFor([&] {
    workers = ChildrenOf(pid);
    return workers.size() >= 2;
  }, 60));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  const CliRun r = WaitInvoc(pid, dir / "log");
  EXPECT_EQ(r.signal, SIGKILL);
  const auto t0 = std::chrono::steady_clock::now();
  const bool gone = WaitFor([&] {
    for (pid_t w : workers)
      if (Alive(w)) return false;
    return true;
  }, 2.0);
  EXPECT_TRUE(gone) << "a worker outlived its parent by 2 s";
  std::printf("workers gone %.3f s after the parent\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  for (pid_t w : workers)
    if (Alive(w)) ::kill(w, SIGKILL);
}

// Ctrl-C (SIGINT to the process group, as a terminal sends it) in the middle of a sweep: exit
// 130, result.json summarises the finished runs and says how to resume; --resume then completes
// to the runs of an uninterrupted sweep. With worker processes (--jobs 2: the coordinator kills
// them) and in one process (--jobs 1: the running solve stops at its next iteration).
TEST(Faults, CtrlCDuringASweepSummarisesAndResumes) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path());
  ASSERT_LE(Invoc(SweepArgs(file, dir / "reference", 16, 1), dir.path()).status, 1);
  for (int jobs : {2, 1}) {
    SCOPED_TRACE("--jobs " + std::to_string(jobs));
    const fs::path out = dir / ("out" + std::to_string(jobs)), log = dir / ("log" + std::to_string(jobs));
    fs::create_directories(log);
    const pid_t pid = SpawnInvoc(SweepArgs(file, out, 16, jobs), log);
    ASSERT_TRUE(WaitFor([&] {
      return fs::exists(out / "results.jsonl") &&
             Runs(out / "results.jsonl", /*polling=*/true).size() >= 3;
    }, 60));
    ASSERT_EQ(::kill(-pid, SIGINT), 0);
    const CliRun r = WaitInvoc(pid, log);
    EXPECT_EQ(r.signal, 0);
    ASSERT_EQ(r.status, 130) << r.err;
    EXPECT_NE(r.err.find("interrupted by SIGINT"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
    const auto saved = Runs(out / "results.jsonl");
    const Json summary = Json::parse(Slurp(out / "result.json"));
    EXPECT_EQ(summary["interrupted"], true);
    EXPECT_EQ(summary["runs_done"].get<std::size_t>(), saved.size());
    EXPECT_LT(saved.size(), 16u) << "the sweep finished before the interrupt: nothing tested";
    for (const auto& [i, run] : saved) EXPECT_EQ(run["status"], "solved") << i;
    EXPECT_TRUE(ChildrenOf(pid).empty());
    const CliRun resumed = Invoc(SweepArgs(file, out, 16, jobs) + " --resume", dir.path());
    ASSERT_LE(resumed.status, 1) << resumed.err;
    ExpectSameRuns(Runs(dir / "reference/results.jsonl"), Runs(out / "results.jsonl"), 16);
  }
}

// Ctrl-C during `invoc solve` and `invoc identify`: the last iterate is written with status
// interrupted, exit 130.
TEST(Faults, CtrlCDuringASolveOrIdentifyWritesTheLastIterate) {
  TestFolder dir;
  // A solve that cannot end by itself before its iteration limit: the tolerance (1e-30) is out
  // of reach, the acceptable-point stop is off (acceptable_tol 1e-30 and 10^6 acceptable
  // iterates: with Ipopt 3.11's acceptable_iter 0 it stopped as "acceptable" at once, after 23
  // to 64 iterations, sometimes before the signal came), and so are the tiny-step stops.
  // Measured: still iterating after 120 s at 2000 intervals. So only the signal ends it (the
  // iteration limit, minutes away, only keeps a broken handler from hanging the test).
  std::string text = Slurp(kPlanarReach);
  const auto at = text.find("solver:");
  ASSERT_NE(at, std::string::npos);
  text = text.substr(0, at) +
         "solver:\n  max_iter: 3000\n  ipopt: { tol: 1.0e-30, acceptable_tol: 1.0e-30, "
         "acceptable_iter: 1000000, tiny_step_tol: 0, tiny_step_y_tol: 0 }\n";
  const auto intervals = text.find("intervals: 50\n");
  ASSERT_NE(intervals, std::string::npos);
  text.replace(intervals, std::string("intervals: 50").size(), "intervals: 2000");
  std::ofstream(dir / "long.yaml") << text;
  const fs::path out = dir / "out";
  fs::create_directories(dir / "log");
  const pid_t pid =
      SpawnInvoc("solve " + Quote(dir / "long.yaml") + " --out " + Quote(out), dir / "log");
  // Wait for Ipopt's iterations (solve prints every fifth).
  ASSERT_TRUE(WaitFor([&] { return Slurp(dir / "log/stdout.txt").find("\n     5") !=
                                   std::string::npos; }, 60))
      << Slurp(dir / "log/stdout.txt") << Slurp(dir / "log/stderr.txt");
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const CliRun r = WaitInvoc(pid, dir / "log");
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.status, 130) << r.err;
  const Json j = Json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["point"], "last_iterate");
  EXPECT_GE(j["iterations"].get<int>(), 5);
  const std::string csv = Slurp(out / "trajectory.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), j["intervals"].get<int>() + 2);
  EXPECT_EQ(j["files"]["trajectory.csv"]["bytes"].get<std::size_t>(), csv.size());

  // identify with the nested method on the human arm (~60 inner solves, a few seconds): the
  // NLopt loop stops at its next evaluation; its files are written, status interrupted.
  const fs::path id_out = dir / "identify";
  fs::create_directories(dir / "log-identify");
  const pid_t id = SpawnInvoc("identify " +
                                  Quote(fs::path(kSourceDir) / "examples/identify-reach.yaml") +
                                  " --method nested --out " + Quote(id_out),
                              dir / "log-identify");
  // Wait for the first evaluation's line (the nested loop prints one per evaluation, flushed),
  // so that the signal comes in the middle of the loop however slow the build (ASan).
  ASSERT_TRUE(WaitFor([&] {
    const std::string s = Slurp(dir / "log-identify/stdout.txt");
    const auto header = s.find("  eval ");
    if (header == std::string::npos) return false;
    const auto end = s.find('\n', header);
    return end != std::string::npos && s.find('\n', end + 1) != std::string::npos;
  }, 60)) << Slurp(dir / "log-identify/stdout.txt") << Slurp(dir / "log-identify/stderr.txt");
  ASSERT_EQ(::kill(id, SIGINT), 0);
  const CliRun ri = WaitInvoc(id, dir / "log-identify");
  EXPECT_EQ(ri.status, 130) << ri.err;
  const Json ji = Json::parse(Slurp(id_out / "result.json"));
  EXPECT_EQ(ji["status"], "interrupted") << ji["message"];
  for (const char* name : {"trajectory.csv", "paths.svg", "single_terms.svg"})
    EXPECT_EQ(ji["files"][name]["bytes"].get<std::size_t>(), Slurp(id_out / name).size()) << name;
}

// A full disk (RLIMIT_FSIZE): the sweep stops at the first failed journal write with a clear
// message and exit 2, the journal ends in a complete line, no run is half-written and no
// temporary is left; resumed with room, it completes to the uninterrupted sweep's runs. A solve
// whose trajectory.csv cannot be written leaves the previous run's files, all of them.
TEST(Faults, AFullDiskStopsCleanlyAndResumeCompletes) {
  TestFolder dir;
  const fs::path file = SweepProblem(dir.path()), out = dir / "out";
  ASSERT_LE(Invoc(SweepArgs(file, dir / "reference", 8, 1), dir.path()).status, 1);
  const std::vector<std::string> args = {"sweep", file.string(), "--inits", "8", "--seed", "5",
                                         "--jobs", "1", "--quiet", "--out", out.string()};
  // The header and a few run lines (~500 bytes each) fit in 2500 bytes, not eight.
  const CliRun full = InvocWithFileLimit(args, dir.path(), 2500);
  EXPECT_EQ(full.signal, 0);
  EXPECT_EQ(full.status, 2) << full.err;
  EXPECT_NE(full.err.find("cannot write " + (out / "results.jsonl").string() + ": File too large"),
            std::string::npos)
      << full.err;
  EXPECT_NE(full.err.find("--resume"), std::string::npos) << full.err;
  const std::string journal = Slurp(out / "results.jsonl");
  ASSERT_FALSE(journal.empty());
  EXPECT_EQ(journal.back(), '\n') << "a cut-off line was left";
  const auto saved = Runs(out / "results.jsonl");
  EXPECT_GE(saved.size(), 1u);
  EXPECT_LT(saved.size(), 8u);
  ExpectNoTemporaries(out);
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  const CliRun resumed = InvocWithFileLimit(resume, dir.path(), RLIM_INFINITY);
  ASSERT_LE(resumed.status, 1) << resumed.err;
  ExpectSameRuns(Runs(dir / "reference/results.jsonl"), Runs(out / "results.jsonl"), 8);

  // solve: a complete first run, then one that cannot write its trajectory.csv.
  const fs::path solved = dir / "solved";
  ASSERT_EQ(Invoc("solve " + Quote(kPlanarReach) + " --quiet --out " + Quote(solved),
                  dir.path()).status, 0);
  const auto before = Snapshot(solved);
  ASSERT_GT(before.at("trajectory.csv").size(), 6000u);
  const CliRun cut = InvocWithFileLimit({"solve", kPlanarReach.string(), "--quiet", "--max-iter",
                                         "3", "--out", solved.string()}, dir.path(), 6000);
  EXPECT_EQ(cut.status, 2) << cut.err;
  EXPECT_NE(cut.err.find("File too large"), std::string::npos) << cut.err;
  EXPECT_EQ(Snapshot(solved), before) << "a failed write changed the previous run's files";
  ExpectNoTemporaries(solved);
}

// identify --out at the recording's own folder: refused before anything is written, the
// recording byte for byte as it was (also through a second name for the folder).
TEST(Faults, AnOutputOverAnInputIsRefused) {
  TestFolder dir;
  fs::create_directories(dir / "rec");
  fs::copy_file(kSweepData / "planar-recording.csv", dir / "rec/trajectory.csv");
  std::string text = Slurp(kSweepData / "planar-sweep.yaml");
  const auto at = text.find("file: planar-recording.csv");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("file: planar-recording.csv").size(), "file: rec/trajectory.csv");
  std::ofstream(dir / "identify.yaml") << text;
  const std::string recording = Slurp(dir / "rec/trajectory.csv");
  fs::create_directory_symlink(dir / "rec", dir / "alias");
  for (const fs::path& out : {dir / "rec", dir / "alias"}) {
    SCOPED_TRACE(out.string());
    const CliRun r =
        Invoc("identify " + Quote(dir / "identify.yaml") + " --quiet --out " + Quote(out),
              dir.path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(Slurp(dir / "rec/trajectory.csv"), recording);
    EXPECT_FALSE(fs::exists(dir / "rec/result.json"));
    // Refused before the folder is touched: not even the lock file is left among the inputs.
    EXPECT_FALSE(fs::exists(dir / "rec" / ".invoc.lock"));
  }
  // solve --out at the folder of its problem file, which it would not overwrite: allowed.
  fs::copy_file(kPlanarReach, dir / "rec/planar-reach.yaml");
  EXPECT_EQ(Invoc("solve " + Quote(dir / "rec/planar-reach.yaml") + " --quiet --out " +
                      Quote(dir / "rec"),
                  dir.path()).status, 0);
  EXPECT_EQ(Slurp(dir / "rec/trajectory.csv").size() > 0, true);
}

// Symlinks planted in the output folder: at temporary names of the old scheme (result.json.tmp,
// <file>.tmp.<pid> for the pids that come next), at the final names and at the lock. No target
// is written; final names become regular files (rename replaces the link itself).
TEST(Faults, PlantedSymlinksAreNeverFollowed) {
  TestFolder dir;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const std::string secret = "a file the attacker wants overwritten\n";
  std::ofstream(dir / "victim.txt") << secret;
  const fs::path victim = dir / "victim.txt";
  for (const char* name : {"result.json", "trajectory.csv", "hand.svg"}) {
    fs::create_symlink(victim, out / (std::string(name) + ".tmp"));
    for (pid_t p = ::getpid(); p < ::getpid() + 400; ++p)
      fs::create_symlink(victim, out / (std::string(name) + ".tmp." + std::to_string(p)));
  }
  fs::create_symlink(victim, out / "hand.svg");
  const CliRun r = Invoc("solve " + Quote(kPlanarReach) + " --quiet --out " + Quote(out),
                         dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Slurp(victim), secret);
  EXPECT_FALSE(fs::is_symlink(out / "hand.svg"));
  EXPECT_TRUE(fs::is_regular_file(out / "hand.svg"));
  // A symlink at the lock's name: refused (the pid would be written through it), not followed.
  const fs::path out2 = dir / "out2";
  fs::create_directories(out2);
  fs::create_symlink(victim, out2 / ".invoc.lock");
  const CliRun locked = Invoc("solve " + Quote(kPlanarReach) + " --quiet --out " + Quote(out2),
                              dir.path());
  EXPECT_EQ(locked.status, 2) << locked.err;
  EXPECT_NE(locked.err.find("cannot lock output folder"), std::string::npos) << locked.err;
  EXPECT_EQ(Slurp(victim), secret);
  // The sweep's journal temporary and the journal itself.
  const fs::path file = SweepProblem(dir.path()), out3 = dir / "out3";
  fs::create_directories(out3);
  fs::create_symlink(victim, out3 / "results.jsonl.tmp");
  EXPECT_LE(Invoc(SweepArgs(file, out3, 2, 1), dir.path()).status, 1);
  EXPECT_EQ(Slurp(victim), secret);
  EXPECT_EQ(Runs(out3 / "results.jsonl").size(), 2u);
}

}  // namespace
