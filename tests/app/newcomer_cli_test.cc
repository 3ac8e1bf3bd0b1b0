// The mistakes a newcomer makes and the words that must come back (issue 21): messages that
// name the cause, and plausibility warnings that say which unit was probably meant
// (dsl/plausibility.h). Each test puts the mistake in and checks the words out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "solvers/ipopt_solver.h"

namespace invoc::testing {
namespace {

const std::string kExamples = kSourceDir + "/examples/";
const std::string kHumanReach = kSourceDir + "/data/human-reach.csv";

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(Slurp(p)); }

/// Text with `from` replaced by `to` (which must occur once: the test's mistake is exact).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// examples/NAME with one edit, written to the test folder.
fs::path EditedExample(const TestFolder& dir, const std::string& name, const std::string& from,
                       const std::string& to) {
  return WriteFile(dir / name, Replace(Slurp(kExamples + name), from, to));
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(NewcomerCli, AMistypedCommandGetsDidYouMean) {
  TestFolder dir;
  const CliRun r = Invoc("slove x.yaml", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, "unknown command 'slove'; did you mean 'solve'?")) << r.err;
  // After a global option and its value, too.
  const CliRun g = Invoc("--max-work 1e9 identfy x.yaml", dir.path());
  EXPECT_EQ(g.status, 2);
  EXPECT_TRUE(Contains(g.err, "did you mean 'identify'?")) << g.err;
  // Nothing close: the commands are listed.
  const CliRun n = Invoc("frobnicate", dir.path());
  EXPECT_EQ(n.status, 2);
  EXPECT_TRUE(Contains(n.err, "unknown command 'frobnicate' (commands: solve identify")) << n.err;
}

TEST(NewcomerCli, AMissingFileSaysNoSuchFile) {
  TestFolder dir;
  for (const char* command : {"solve", "validate", "identify", "check"}) {
    const CliRun r = Invoc(std::string(command) + " missing.yaml", dir.path());
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_TRUE(Contains(r.err, "missing.yaml: no such file")) << command << ": " << r.err;
  }
}

TEST(NewcomerCli, TimeDistanceIsNotCalledAPathFit) {
  TestFolder dir;
  std::string text = Slurp(kExamples + "identify-reach.yaml");
  text = Replace(text, "file: ../data/human-reach.csv", "file: " + kHumanReach);
  text = Replace(text, "distance: path", "distance: time");
  const fs::path file = WriteFile(dir / "time.yaml", text);
  const CliRun r = Invoc("identify " + Quote(file) + " --out " + Quote(dir / "o"), dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "at equal times)")) << r.out;  // "(nodes uniform in time, at equal times)"
  EXPECT_FALSE(Contains(r.out, "path fit")) << r.out;
}

TEST(NewcomerCli, AnUnavailableLinearSolverIsNamedWithTheAvailableOnes) {
  const std::vector<std::string> available = solvers::IpoptLinearSolvers();
  // MUMPS is what invoc's defaults use: every build it runs on has it.
  ASSERT_NE(std::find(available.begin(), available.end(), "mumps"), available.end());
  if (std::find(available.begin(), available.end(), "ma57") != available.end())
    GTEST_SKIP() << "this Ipopt build can load MA57 (libhsl.so)";
  TestFolder dir;
  const fs::path file = EditedExample(dir, "reach-mixed.yaml", "ipopt: { tol: 1.0e-8 }",
                                      "ipopt: { tol: 1.0e-8, linear_solver: ma57 }");
  for (const std::string& command : {std::string("validate"), "solve --out " + Quote(dir / "o")}) {
    const CliRun r = Invoc(command + " " + Quote(file), dir.path());
    EXPECT_EQ(r.status, 2) << command << r.err;
    EXPECT_TRUE(Contains(r.err, "'ma57' for Ipopt option 'linear_solver': not available in this "
                                "Ipopt build (available: mumps")) << r.err;
    // FILE:LINE:COL of the value, line 19 of the example.
    EXPECT_TRUE(Contains(r.err, "reach-mixed.yaml:19:")) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "o")) << "solve wrote an output folder";
}

TEST(NewcomerCli, CheckKktAcceptsIdentifyFiles) {
  TestFolder dir;
  const CliRun r = Invoc("check " + Quote(kExamples + "identify-planar.yaml") + " --kkt",
                         dir.path());
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, "KKT reformulation")) << r.out;
  EXPECT_TRUE(Contains(r.out, "forward problem")) << r.out;
}

TEST(NewcomerCli, DtwNeedsNoArmReach) {
  TestFolder dir;
  // 50 m from the origin: no arm reaches there, but DTW compares two paths and names no arm.
  WriteFile(dir / "a.csv", "hand_x,hand_y,hand_z\n50,0,0\n51,0,0\n");
  WriteFile(dir / "b.csv", "hand_x,hand_y,hand_z\n50,0,0\n50,0,0\n");
  const CliRun r = Invoc("dtw " + Quote(dir / "a.csv") + " " + Quote(dir / "b.csv"), dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  // γ(2,2) = ‖a2 − b2‖ + min(γ(1,2), γ(2,1), γ(1,1)) = 1 + min(0, 1, 0) = 1.
  EXPECT_EQ(std::stod(r.out), 1.0) << r.out;
}

TEST(NewcomerCli, AnInfeasibleProblemNamesTheWorstViolation) {
  TestFolder dir;
  const CliRun r = Invoc("solve " + Quote(kSourceDir + "/tests/data/failures/infeasible-reach.yaml") +
                             " --quiet --out " + Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  const std::string status = j["status"], message = j["message"];
  ASSERT_TRUE(status == "infeasible" || status == "restoration_failed") << status;
  // "… is constraint 'defect q_elbow[k=10]' = -0.02944 outside [0, 0] by 0.02944": a name of the
  // NLP's (a defect, a bound of a named variable), and the amount, which is the reported
  // constraint violation (the largest over all bounds and constraints).
  const std::regex named("the largest violation at the last iterate is (constraint|the bound of) "
                         "'[a-z_]+ ?[a-z_]*\\[k=[0-9]+\\]' = [-0-9.e]+ outside \\[.*\\] by "
                         "([0-9.e-]+)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, named)) << message;
  const double by = std::stod(m[2].str()), violation = j["constraint_violation"];
  EXPECT_NEAR(by, violation, 1e-3 * violation);  // printed with 4 significant digits
}

TEST(NewcomerCli, AnInfeasibleDurationNamesTheShortestOne) {
  TestFolder dir;
  const CliRun r = Invoc("solve " + Quote(kSourceDir + "/tests/data/failures/infeasible-reach.yaml") +
                             " --out " + Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  // The terminal's warning and result.json say the same (pipeline/shortest_duration.h); its
  // number is checked against the 7 s bound in tests/pipeline/shortest_duration_test.cc.
  EXPECT_TRUE(Contains(r.out, "warning: the shortest motion within the limits takes ")) << r.out;
  EXPECT_TRUE(Contains(r.out, "velocity of elbow binds")) << r.out;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  ASSERT_TRUE(j["shortest_duration"].is_object()) << j.dump();
  EXPECT_TRUE(j["shortest_duration"]["found"].get<bool>());
  EXPECT_GE(j["shortest_duration"]["seconds"].get<double>(), 7.0);
}

TEST(NewcomerCli, NestedEvaluationsThatRepeatArePrintedOnce) {
  TestFolder dir;
  const CliRun r = Invoc("identify " + Quote(kExamples + "identify-planar.yaml") +
                             " --method nested --out " + Quote(dir / "o"),
                         dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // The evaluation lines "%6d D w1 w2 w3" between the header and the status line: no two in a
  // row print the same D and weights; a held run of repeats is one "a–b the same point" line.
  const std::regex eval("^ *([0-9]+) +([-+0-9.e]+( +[0-9.]+)+)$");
  const std::regex same("^ *([0-9]+)(–([0-9]+))? +the same point as evaluation ([0-9]+)$");
  std::istringstream in(r.out);
  std::string line, previous;
  long counted = 0, last_number = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, eval)) {
      EXPECT_NE(m[2].str(), previous) << "evaluation " << m[1] << " repeats the line before";
      previous = m[2].str();
      last_number = std::stol(m[1].str());
      ++counted;
    } else if (std::regex_match(line, m, same)) {
      const long a = std::stol(m[1].str()), b = m[3].matched ? std::stol(m[3].str()) : a;
      EXPECT_EQ(std::stol(m[4].str()), last_number) << line;
      EXPECT_EQ(a, last_number + 1) << line;
      counted += b - a + 1;
      last_number = b;
    }
  }
  // Every evaluation is accounted for, printed or held: as many as the summary's count.
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  EXPECT_EQ(counted, j["iterations"].get<long>()) << r.out;
}

TEST(NewcomerCli, PipedSweepProgressIsOneLinePerFinishedRun) {
  TestFolder dir;
  const CliRun r = Invoc("sweep " + Quote(kExamples + "identify-planar.yaml") +
                             " --inits 4 --jobs 2 --out " + Quote(dir / "o"),
                         dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  // stderr is a file here, not a terminal: the first line (0/4 done) and one per finished run.
  std::vector<std::string> done;
  std::size_t at = 0;
  while ((at = r.err.find("sweep: ", at)) != std::string::npos) {
    const std::size_t slash = r.err.find('/', at);
    done.push_back(r.err.substr(at + 7, slash - at - 7));
    at = slash;
  }
  EXPECT_EQ(done, (std::vector<std::string>{"0", "1", "2", "3", "4"})) << r.err;
}

TEST(NewcomerCli, AUrdfArmIsAModelMapInAnySolveFile) {
  TestFolder dir;
  const std::string task = R"(
discretization: { intervals: 20, duration: 1.0 }
task:
  start: { q: [0.2, 0.3, 0.0] }
  goal: { q: [0.5, 0.6, 0.1] }
costs: [hand_jerk, joint_jerk]
)";
  const std::string urdf = kSourceDir + "/tests/data/models/three-link.urdf";
  const fs::path file = WriteFile(
      dir / "urdf.yaml", "model: { urdf: " + urdf + ", base_link: base, tip_link: hand }" + task);
  const CliRun r = Invoc("solve " + Quote(file) + " --quiet --out " + Quote(dir / "o"), dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  // three-link.urdf: revolute j1, fixed j1_fixed, revolute j2, continuous j3 from base to hand.
  EXPECT_EQ(j["joint_names"], nlohmann::json::array({"j1", "j2", "j3"}));
  EXPECT_EQ(j["status"], "solved");
  // The chain is required in the map, at the map.
  const fs::path bad =
      WriteFile(dir / "bad.yaml", "model: { urdf: " + urdf + ", base_link: base }" + task);
  const CliRun b = Invoc("validate " + Quote(bad), dir.path());
  EXPECT_EQ(b.status, 2);
  EXPECT_TRUE(Contains(b.err, "bad.yaml:1:8: model: missing 'tip_link'")) << b.err;
}

TEST(NewcomerCli, DegreesForRadiansAreNamed) {
  TestFolder dir;
  // elbow_flexion 90 is outside 0..150° = 0..2.62 rad, and 90° = 1.57 rad is inside.
  const fs::path file = EditedExample(dir, "reach-mixed.yaml", "q: [0.1, 0.1, 0.3, 1.6, 0.0]",
                                      "q: [6, 6, 17, 92, 0]");
  const CliRun r = Invoc("validate " + Quote(file), dir.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "ok (1 warning)")) << r.out;
  EXPECT_TRUE(Contains(r.err, "reach-mixed.yaml:12:")) << r.err;
  EXPECT_TRUE(Contains(r.err, "elbow_flexion = 92 (range 0 .. 2.62 rad)")) << r.err;
  EXPECT_TRUE(Contains(r.err, "read as degrees they are inside: joint angles are in radians"))
      << r.err;
}

TEST(NewcomerCli, DurationsOutsideAHumanReachAreNamed) {
  TestFolder dir;
  const fs::path ms = EditedExample(dir, "planar-reach.yaml", "duration: 1.0", "duration: 800");
  const CliRun v = Invoc("validate " + Quote(ms), dir.path());
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_TRUE(Contains(v.err, "duration 800 s is longer than a human reach (0.2–5 s); probably "
                              "milliseconds"))
      << v.err;
  // The same words in the solve's result.json and on its terminal.
  const CliRun s = Invoc("solve " + Quote(ms) + " --out " + Quote(dir / "o"), dir.path());
  EXPECT_TRUE(Contains(s.out, "warning: ") && Contains(s.out, "probably milliseconds")) << s.out;
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"];
  EXPECT_TRUE(Contains(j["warnings"][0].get<std::string>(), "probably milliseconds"));

  // 0.02 s: too short, and the hand would be far too fast.
  const fs::path fast = EditedExample(dir, "reach-mixed.yaml", "duration: 1.1", "duration: 0.02");
  const CliRun f = Invoc("validate " + Quote(fast), dir.path());
  EXPECT_EQ(f.status, 0) << f.err;
  EXPECT_TRUE(Contains(f.out, "ok (2 warnings)")) << f.out;
  EXPECT_TRUE(Contains(f.err, "duration 0.02 s is shorter than a human reach")) << f.err;
  EXPECT_TRUE(Contains(f.err, "m/s") && Contains(f.err, "is the duration in seconds?")) << f.err;
}

TEST(NewcomerCli, AnExampleHasNoWarnings) {
  TestFolder dir;
  for (const char* name : {"reach-mixed.yaml", "planar-reach.yaml", "identify-reach.yaml"}) {
    const CliRun r = Invoc("validate " + Quote(kExamples + name), dir.path());
    EXPECT_EQ(r.status, 0) << name << r.err;
    EXPECT_EQ(r.err, "") << name;
  }
}

TEST(NewcomerCli, AGoalInMmIsRefusedByValidate) {
  TestFolder dir;
  const fs::path file = EditedExample(dir, "reach-mixed.yaml", "hand: [0.42, -0.05, -0.08]",
                                      "hand: [420, -50, -80]");
  const CliRun r = Invoc("validate " + Quote(file), dir.path());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(Contains(r.err, "reach-mixed.yaml:13:")) << r.err;
  EXPECT_TRUE(Contains(r.err, "out of reach")) << r.err;
}

TEST(NewcomerCli, ARecordingInMmDeclaredAsCmIsNamed) {
  TestFolder dir;
  // data/human-reach.csv (metres, 0.24 m of hand path) written in mm, declared as cm: every
  // position 10× too large.
  std::string csv = "stamp,HX,HY,HZ\n";
  {
    const std::string text = Slurp(kHumanReach);
    std::size_t line = text.find('\n') + 1;
    while (line < text.size()) {
      const std::size_t end = text.find('\n', line);
      std::vector<double> v;
      std::size_t at = line;
      while (at < end) {
        const std::size_t comma = std::min(text.find(',', at), end);
        v.push_back(std::stod(text.substr(at, comma - at)));
        at = comma + 1;
      }
      // t, 5 joint angles, hand x y z, elbow x y z
      csv += std::to_string(v[0]) + "," + std::to_string(1000 * v[6]) + "," +
             std::to_string(1000 * v[7]) + "," + std::to_string(1000 * v[8]) + "\n";
      line = end + 1;
    }
  }
  WriteFile(dir / "mm.csv", csv);
  const fs::path file = WriteFile(dir / "mmcm.yaml", R"(model: human-arm
discretization: { intervals: 12, scheme: trapezoidal }
source:
  tracking: { file: mm.csv, columns: { time: stamp, hand: [HX, HY, HZ] }, length_unit: cm }
costs: [hand_jerk, joint_jerk, torque_change]
identify: { method: kkt, smoothing: 0 }
)");
  // The human arm's hand point is L1 + L2 = 0.282 + 0.269 = 0.551 m from the shoulder at most
  // (models/data/human-arm.yaml): a 2.4 m path is no reach of it.
  const std::string words = "but model human-arm's hand reaches at most 0.551 m from its base";
  const CliRun v = Invoc("validate " + Quote(file), dir.path());
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_TRUE(Contains(v.err, words)) << v.err;
  EXPECT_TRUE(Contains(v.err, "about 10× too large: positions in mm declared as cm?")) << v.err;
  const CliRun r = Invoc("identify " + Quote(file) + " --out " + Quote(dir / "o"), dir.path());
  const nlohmann::json j = ReadJson(dir / "o" / "result.json");
  const std::string first = j["warnings"].at(0);
  EXPECT_TRUE(Contains(first, words)) << first;
  bool rmsd = false;
  for (const auto& w : j["warnings"])
    rmsd = rmsd || Contains(w.get<std::string>(), "is more than half the recording's extent");
  EXPECT_TRUE(rmsd) << j["warnings"];
  EXPECT_TRUE(Contains(r.out, "mm.csv: the hand's path spans")) << r.out;
}

}  // namespace
}  // namespace invoc::testing
