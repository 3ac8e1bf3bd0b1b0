// Files that try to make invoc write, read or obey what the command line did not name
// (docs/robustness.md, "Planted and path-valued inputs"): Ipopt options that name files, an
// `ipopt.opt` or a model file planted in the working folder, a FIFO or a device where a file is
// expected. Each runs the real `invoc` under InvocBounded (tests/app/cli_runner.h) in a fresh
// folder that is also its working directory.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using invoc::testing::BoundedRun;
using invoc::testing::InvocBounded;
using invoc::testing::kSourceDir;
using invoc::testing::Slurp;
using invoc::testing::TestFolder;
using invoc::testing::WriteFile;

/// The planar B1 reach (examples/planar-reach.yaml without the comments), N = 20: solved in a
/// fraction of a second, with `extra` appended (e.g. a solver block).
std::string PlanarProblem(const std::string& model = "planar-2link",
                          const std::string& extra = "solver:\n  ipopt: { tol: 1.0e-8 }\n") {
  return "model: " + model +
         "\n"
         "discretization: { intervals: 20, scheme: trapezoidal, duration: 1.0 }\n"
         "task:\n"
         "  start: { q: [0.3, 1.9] }\n"
         "  goal:  { q: [0.9, 1.2] }\n"
         "costs:\n"
         "  hand_jerk:     { weight: 0.5, reference: 25.0 }\n"
         "  joint_jerk:    { weight: 0.3, reference: 666.666666666666667 }\n"
         "  torque_change: { weight: 0.2, reference: 11.9047619047619048 }\n"
         "regularization: 0\n"
         "bounds: { joints: false, velocities: false }\n" +
         extra;
}

/// A valid one-joint model file whose joint is called `planted`: were it loaded in place of a
/// shipped model, every check below would see one joint instead of the shipped model's.
const char kPlantedModel[] =
    "name: planted\n"
    "joints:\n  - { name: planted, axis: [0, 0, 1] }\n"
    "bodies:\n  - { name: b, joint: planted, mass: 1, com: [0.1, 0, 0], inertia: [0, 0.01, 0.01] }\n"
    "points:\n  - { name: hand, joint: planted, position: [0.3, 0, 0] }\n";

/// stderr must name `file` at LINE:COL and match `message`.
void ExpectLocated(const BoundedRun& r, const std::string& file, const std::string& message) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: .*" + message))) << r.err;
}

nlohmann::json Result(const fs::path& out) {
  return nlohmann::json::parse(Slurp(out / "result.json"));
}

// --- Ipopt options that name files -----------------------------------------------------------

TEST(SecurityHostile, IpoptOutputFileIsRefusedAndItsTargetUntouched) {
  TestFolder dir;
  const fs::path victim = dir / "victim.txt", absent = dir / "nowhere" / "created.txt";
  WriteFile(victim, "precious\n");
  for (const fs::path& target : {fs::path("victim.txt"), victim, absent}) {
    const fs::path problem = dir / "problem.yaml";
    WriteFile(problem, PlanarProblem("planar-2link", "solver:\n  ipopt:\n    tol: 1.0e-8\n"
                                                 "    output_file: " + target.string() + "\n"));
    for (const char* command : {"validate", "solve"}) {
      std::vector<std::string> args = {command, problem.string()};
      if (std::string(command) == "solve")
        args.insert(args.end(), {"--out", (dir / "out").string()});
      const BoundedRun r = InvocBounded(args, dir.path());
      // The key's place: line 15 (`output_file:`), column 5.
      ExpectLocated(r, problem.string(), "solver.ipopt.output_file: .*refused");
      EXPECT_NE(r.err.find(problem.string() + ":15:5:"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("solver.print_level"), std::string::npos)
          << "the message names the supported alternative: " << r.err;
    }
    EXPECT_EQ(Slurp(victim), "precious\n");
    EXPECT_FALSE(fs::exists(absent));
  }
}

TEST(SecurityHostile, IpoptOptionFileNameIsRefused) {
  TestFolder dir;
  WriteFile(dir / "evil.opt", "max_iter 1\n");
  const fs::path problem = dir / "problem.yaml";
  WriteFile(problem, PlanarProblem("planar-2link",
                               "solver:\n  ipopt: { option_file_name: evil.opt }\n"));
  const BoundedRun r = InvocBounded({"validate", problem.string()}, dir.path());
  ExpectLocated(r, problem.string(), "solver.ipopt.option_file_name: .*refused");
}

TEST(SecurityHostile, SynthFileIpoptOutputFileIsRefused) {
  TestFolder dir;
  // The shipped synthetic set with a solver block that names an output file.
  std::string synth = Slurp(fs::path(kSourceDir) / "data/synthetic-kitchen/synth.yaml");
  ASSERT_FALSE(synth.empty());
  const auto solver = synth.find("\nsolver:");
  if (solver != std::string::npos) synth.resize(solver + 1);
  synth += "solver:\n  ipopt: { output_file: victim.txt }\n";
  WriteFile(dir / "victim.txt", "precious\n");
  WriteFile(dir / "synth.yaml", synth);
  const BoundedRun r =
      InvocBounded({"synth", (dir / "synth.yaml").string(), "--out", (dir / "out").string()},
                   dir.path());
  ExpectLocated(r, (dir / "synth.yaml").string(), "solver.ipopt.output_file: .*refused");
  EXPECT_EQ(Slurp(dir / "victim.txt"), "precious\n");
}

// --- a planted ipopt.opt ----------------------------------------------------------------------

TEST(SecurityHostile, PlantedIpoptOptInTheWorkingFolderIsIgnored) {
  // Without the guard Ipopt reads ./ipopt.opt: `max_iter 1` would stop the solve after one
  // iteration (status maximum_iterations, exit 1) and `output_file` would write a file here.
  TestFolder clean, planted;
  WriteFile(clean / "problem.yaml", PlanarProblem());
  WriteFile(planted / "problem.yaml", PlanarProblem());
  WriteFile(planted / "ipopt.opt", "max_iter 1\noutput_file ipopt-planted.out\ntol 1e-1\n");
  const BoundedRun a = InvocBounded(
      {"solve", "problem.yaml", "--out", (clean / "out").string()}, clean.path());
  const BoundedRun b = InvocBounded(
      {"solve", "problem.yaml", "--out", (planted / "out").string()}, planted.path());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const nlohmann::json ra = Result(clean / "out"), rb = Result(planted / "out");
  EXPECT_EQ(rb["status"], "solved");
  EXPECT_EQ(ra["iterations"], rb["iterations"]);
  // The same solve, so the same objective up to rounding: Ipopt's runs are deterministic.
  EXPECT_NEAR(ra["objective"].get<double>(), rb["objective"].get<double>(),
              1e-12 * std::abs(ra["objective"].get<double>()));
  EXPECT_FALSE(fs::exists(planted / "ipopt-planted.out"));
}

// --- a model file planted under a shipped model's name ---------------------------------------

TEST(SecurityHostile, PlantedModelFileDoesNotReplaceTheShippedModel) {
  TestFolder dir;
  // Every name a lookup of `planar-2link` could have tried in the working folder and in the
  // problem file's folder.
  for (const char* name : {"planar-2link", "planar-2link.yaml"}) WriteFile(dir / name, kPlantedModel);
  WriteFile(dir / "problem.yaml", PlanarProblem());
  // validate: the 2 joint angles of the task fit the shipped 2-link arm, not the planted one.
  const BoundedRun v = InvocBounded({"validate", "problem.yaml"}, dir.path());
  EXPECT_EQ(v.status, 0) << v.err;
  const BoundedRun m = InvocBounded({"model", "planar-2link"}, dir.path());
  EXPECT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.out.find("planted"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("elbow"), std::string::npos) << m.out;
  const BoundedRun s = InvocBounded(
      {"solve", "problem.yaml", "--max-iter", "1", "--out", (dir / "out").string()}, dir.path());
  EXPECT_NE(s.status, 2) << s.err;
  EXPECT_EQ(Result(dir / "out")["joint_names"], nlohmann::json::array({"shoulder", "elbow"}));
}

TEST(SecurityHostile, ModelPathIsRelativeToTheFileThatNamesIt) {
  TestFolder dir;
  // ./sub/problem.yaml names ./model.yaml: the one in sub/, not the planted one in the
  // working folder.
  WriteFile(dir / "model.yaml", kPlantedModel);
  std::string model = Slurp(fs::path(kSourceDir) / "models/data/planar-2link.yaml");
  WriteFile(dir / "sub" / "model.yaml", model);
  WriteFile(dir / "sub" / "problem.yaml", PlanarProblem("./model.yaml"));
  const BoundedRun v = InvocBounded({"validate", "sub/problem.yaml"}, dir.path());
  EXPECT_EQ(v.status, 0) << v.err;
  // A name with a suffix is a path too, and one that does not exist is an error at `model`.
  WriteFile(dir / "sub" / "missing.yaml", PlanarProblem("no-such-model.yaml"));
  const BoundedRun e = InvocBounded({"validate", "sub/missing.yaml"}, dir.path());
  ExpectLocated(e, "sub/missing.yaml", "model: no such model file 'sub/no-such-model.yaml'");
  EXPECT_NE(e.err.find("sub/missing.yaml:1:8:"), std::string::npos) << e.err;
}

TEST(SecurityHostile, UnknownModelNameSaysHowToNameAFile) {
  TestFolder dir;
  WriteFile(dir / "planar-2lnk", kPlantedModel);  // a file of that name does not make it a path
  WriteFile(dir / "problem.yaml", PlanarProblem("planar-2lnk"));
  const BoundedRun r = InvocBounded({"validate", "problem.yaml"}, dir.path());
  ExpectLocated(r, "problem.yaml", "model: unknown model 'planar-2lnk'; did you mean 'planar-2link'");
  EXPECT_NE(r.err.find("a model file needs a '/'"), std::string::npos) << r.err;
}

// --- FIFOs and devices where files are expected ------------------------------------------------

/// Runs `args` while a watchdog waits: should invoc block on the FIFO for more than 20 s, the
/// watchdog opens its write end and closes it (the reader then sees end-of-file and returns),
/// and the test fails. RLIMIT_CPU cannot catch this: a process blocked in open(2) uses no CPU.
BoundedRun RunWithFifoWatchdog(const std::vector<std::string>& args, const fs::path& dir,
                               const fs::path& fifo, bool* hung) {
  std::mutex m;
  std::condition_variable done_cv;
  bool done = false;
  std::atomic<bool> fired{false};
  std::thread watchdog([&] {
    std::unique_lock<std::mutex> lock(m);
    if (done_cv.wait_for(lock, std::chrono::seconds(20), [&] { return done; })) return;
    fired = true;
    while (!done) {
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
      done_cv.wait_for(lock, std::chrono::milliseconds(50));
    }
  });
  const BoundedRun r = InvocBounded(args, dir);
  {
    std::lock_guard<std::mutex> lock(m);
    done = true;
  }
  done_cv.notify_all();
  watchdog.join();
  *hung = fired;
  return r;
}

TEST(SecurityHostile, FifoInputsAreRefusedWithoutBlocking) {
  TestFolder dir;
  const fs::path fifo = dir / "fifo.csv", fifo_yaml = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(fifo_yaml.c_str(), 0600), 0);
  struct Case {
    std::string file, text;                   ///< a file naming the FIFO ("" : none)
    std::vector<std::string> args;            ///< "{}" stands for the file
    std::string message;
  };
  const std::string identify =
      "model: planar-2link\ndiscretization: { intervals: 10 }\n"
      "source:\n  tracking: { file: fifo.csv }\ncosts: [hand_jerk, joint_jerk]\n";
  const std::vector<Case> cases = {
      {"", "", {"validate", fifo_yaml.string()}, "is a FIFO"},
      {"identify.yaml", identify, {"validate", "{}"}, "source.tracking.file: .*is a FIFO"},
      {"identify.yaml", identify, {"identify", "{}", "--out", "out"}, "is a FIFO"},
      {"model.yaml", PlanarProblem("./fifo.yaml"), {"validate", "{}"}, "model: .*not a regular file"},
      {"cluster.yaml",
       "source:\n  tracking: { file: fifo.csv, columns: { hand: [x, y, z] }, rate: 50 }\n",
       {"cluster", "{}", "--out", "out"}, "is a FIFO"},
      {"dev.yaml",
       "model: planar-2link\nsource:\n  tracking: { file: /dev/zero }\ncosts: [hand_jerk]\n",
       {"validate", "{}"}, "source.tracking.file: '/dev/zero' is a device"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    if (!c.file.empty()) {
      WriteFile(dir / c.file, c.text);
      for (std::string& a : args)
        if (a == "{}") a = (dir / c.file).string();
    }
    bool hung = false;
    const auto start = std::chrono::steady_clock::now();
    const BoundedRun r = RunWithFifoWatchdog(args, dir.path(), fifo, &hung);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    SCOPED_TRACE(args[0] + " " + c.file);
    EXPECT_FALSE(hung) << "invoc blocked on the FIFO";
    EXPECT_LT(seconds, 15.0);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(c.message))) << r.err;
    if (!c.file.empty()) {  // braces: EXPECT_* is an if/else (gcc's -Wdangling-else)
      EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: "))) << r.err;
    }
  }
}

}  // namespace
