// The catalogue of hostile inputs (issue 9; docs/robustness.md): each file is written here, in
// the test's temp folder, and given to the `invoc` commands that read it. Each must end with
// exit status 2 and a message naming the file and the place (LINE:COL for YAML, LINE for CSV
// where a place exists) and saying what is wrong — within bounded resources: the child runs
// under RLIMIT_CPU (10 s: SIGXCPU kills it, and the test fails) and, outside ASan builds (whose
// shadow memory reserves terabytes of address space), RLIMIT_AS (2 GiB); its peak RSS is
// checked against 2 GiB in every build (tests/app/cli_runner.h, InvocBounded). These are
// limits on a runaway, not timings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"  // tests/app

namespace {

namespace fs = std::filesystem;

using invoc::testing::BoundedRun;
using invoc::testing::Bounds;

constexpr long kMemoryLimit = Bounds{}.address_space;  // bytes

const fs::path& Dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("invoc-hostile-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

fs::path Write(const std::string& name, const std::string& text) {
  return invoc::testing::WriteFile(Dir() / name, text);
}

/// Runs `invoc args…` under the shared hostile-input bounds (10 s CPU, 2 GiB).
BoundedRun RunInvoc(const std::vector<std::string>& args) {
  return invoc::testing::InvocBounded(args, Dir());
}

/// One catalogue entry: a file, the commands that read it ({} stands for the file), and what
/// the message must match.
struct Case {
  std::string name;
  std::string file;
  std::function<std::string()> content;
  std::vector<std::vector<std::string>> commands;
  std::string message;  ///< regex searched in stderr; "FILE" is replaced by the file's path
};

// --- generators -------------------------------------------------------------------------------

std::string Junk(std::size_t n) {
  std::mt19937 rng(9);  // fixed: the same junk every run
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

/// "Billion laughs": 9 levels of 10 aliases of the level below, 10^9 nodes once expanded.
std::string AnchorBomb() {
  std::string s = "model: planar-2link\ncosts: [hand_jerk]\nl0: &l0 [lol]\n";
  for (int level = 1; level <= 9; ++level) {
    s += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) s += (i ? ", *l" : "*l") + std::to_string(level - 1);
    s += "]\n";
  }
  return s;
}

std::string DeepFlow(int depth) {
  return "model: planar-2link\ncosts: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}

std::string DeepBlock(int depth) {
  std::string s = "model: planar-2link\ncosts: [hand_jerk]\ndescription:\n";
  for (int d = 1; d <= depth; ++d) s += std::string(2 * d, ' ') + "k:\n";
  return s;
}

const std::string kProblem =
    "model: planar-2link\n"
    "discretization: { intervals: 20, duration: 1.0 }\n"
    "task:\n"
    "  start: { q: [0.1, 0.2] }\n"
    "  goal: { q: [0.6, 0.9] }\n"
    "costs: [hand_jerk]\n";

/// A problem file with `line` replacing the discretization.
std::string ProblemWith(const std::string& discretization) {
  std::string s = kProblem;
  const std::string old = "discretization: { intervals: 20, duration: 1.0 }\n";
  return s.replace(s.find(old), old.size(), discretization);
}

/// A model file with `n` joints in a chain, each a 0.1 m link, `active` of them active.
std::string ModelWithJoints(int n, int active) {
  std::string s = "name: long-chain\njoints:\n";
  for (int i = 0; i < n; ++i)
    s += "  - { name: j" + std::to_string(i) + ", axis: [0, 0, 1]" +
         (i > 0 ? ", origin: [0.1, 0, 0]" : "") + (i < active ? "" : ", active: false") + " }\n";
  s += "points:\n  - { name: hand, joint: j" + std::to_string(n - 1) + ", position: [0.1, 0, 0] }\n";
  return s;
}

std::string ModelWithMass(const std::string& mass) {
  return "name: one-link\n"
         "joints:\n"
         "  - { name: shoulder, axis: [0, 0, 1] }\n"
         "bodies:\n"
         "  - { name: arm, joint: shoulder, mass: " + mass + ", com: [0.1, 0, 0],\n"
         "      inertia: [0, 0.01, 0.01] }\n"
         "points:\n"
         "  - { name: hand, joint: shoulder, position: [0.3, 0, 0] }\n";
}

/// A trajectory.csv: header, then rows t, x, y, z of a 0.3 m straight reach (in `scale` units
/// per metre) at `rate` samples per unit of time.
std::string Reach(double scale, double rate, int rows = 50) {
  std::ostringstream os;
  os << "t,x,y,z\n";
  for (int k = 0; k < rows; ++k) {
    const double u = static_cast<double>(k) / (rows - 1);
    os << k / rate << "," << scale * (0.3 + 0.3 * u) << "," << scale * 0.2 << ","
       << scale * -0.1 << "\n";
  }
  return os.str();
}

std::string ManyRows(long rows) {
  std::string s = "x,y,z\n";
  s.reserve(6 + 12 * rows);
  for (long k = 0; k < rows; ++k) s += "0.3,0.2,0.1\n";
  return s;
}

/// The identify file whose tracking source is `csv` (in the same folder).
std::string IdentifyWith(const std::string& csv) {
  return "model: planar-2link\n"
         "discretization: { intervals: 20 }\n"
         "source:\n  tracking: { file: " + csv + " }\n"
         "costs: [hand_jerk, joint_jerk]\n";
}

/// A TUM folder: poses.csv at `scale` units per metre (the loader's default unit is mm).
std::string Poses(double scale) {
  std::ostringstream os;
  os << "instance,time,SBRX,SBRY,SBRZ,SBLX,SBLY,SBLZ,UARX,UARY,UARZ,HARX,HARY,HARZ\n";
  for (int k = 0; k < 40; ++k) {
    const double x = 0.2 + 0.4 * k / 39.0;  // m, forward from the shoulder
    os << k << "," << 0.04 * k << "," << scale * 1.0 << "," << scale * 2.0 << "," << scale * 1.4
       << "," << scale * 1.0 << "," << scale * 2.3 << "," << scale * 1.4 << "," << scale * 1.1
       << "," << scale * 2.0 << "," << scale * 1.2 << "," << scale * (1.0 + x) << ","
       << scale * 2.0 << "," << scale * 1.2 << "\n";
  }
  return os.str();
}

std::string ClusterOn(const std::string& folder) {
  return "source:\n  tracking: { format: tum-kitchen, folder: " + folder +
         ", segmentation: speed }\ncluster: { k: 2 }\n";
}

const std::vector<std::string> kValidate = {"validate", "{}"};
const std::vector<std::string> kSolve = {"solve", "{}", "--out", "OUT"};
const std::vector<std::string> kModel = {"model", "{}"};
const std::vector<std::string> kDtw = {"dtw", "{}", "{}"};
const std::vector<std::string> kIdentify = {"identify", "IDENTIFY", "--out", "OUT", "--quiet"};
const std::vector<std::string> kCluster = {"cluster", "{}", "--out", "OUT"};

const std::string kYamlAt = "FILE:[0-9]+:[0-9]+: ";
const std::string kCsvAt = "FILE:[0-9]+: ";

std::vector<Case> Catalogue() {
  return {
      {"empty_problem", "empty.yaml", [] { return std::string(); }, {kValidate, kSolve},
       "FILE: empty problem file"},
      {"binary_junk_problem", "junk.yaml", [] { return Junk(4096); }, {kValidate, kSolve},
       kYamlAt},
      {"anchor_bomb", "bomb.yaml", AnchorBomb, {kValidate, kSolve},
       kYamlAt + "alias \\*l[0-9] expands the document beyond"},
      {"alias_cycle", "cycle.yaml", [] { return "model: &m [*m]\ncosts: [hand_jerk]\n"; },
       {kValidate}, kYamlAt + "(alias \\*m refers to a node that contains it|unknown anchor)"},
      {"deep_flow_nesting", "deep-flow.yaml", [] { return DeepFlow(100000); },
       {kValidate, kSolve}, kYamlAt + "maps and lists nested deeper than 100 levels"},
      {"deep_block_nesting", "deep-block.yaml", [] { return DeepBlock(300); },
       {kValidate}, kYamlAt + "maps and lists nested deeper than 100 levels"},
      {"duplicate_key", "duplicate.yaml",
       [] { return ProblemWith("discretization:\n  intervals: 20\n  intervals: 40\n  duration: 1\n"); },
       {kValidate, kSolve}, "FILE:4:3: duplicate key 'intervals' \\(first at 3:3\\)"},
      {"list_as_key", "list-key.yaml", [] { return "model: planar-2link\n? [costs]\n: 1\n"; },
       {kValidate}, "FILE:2:3: a key must be a name, not a list, map, alias or null"},
      {"huge_number", "huge.yaml",
       [] { return ProblemWith("discretization: { intervals: 20, duration: 1e999 }\n"); },
       {kValidate, kSolve}, kYamlAt + "discretization.duration: expected a number, got '1e999'"},
      {"huge_intervals", "intervals.yaml",
       [] { return ProblemWith("discretization: { intervals: 1000000000, duration: 1 }\n"); },
       {kValidate, kSolve}, kYamlAt + "discretization.intervals: must be in 1..10000"},
      {"nan_in_yaml", "nan.yaml",
       [] { return ProblemWith("discretization: { intervals: 20, duration: .nan }\n"); },
       {kValidate, kSolve}, kYamlAt + "discretization.duration: expected a number"},
      {"negative_duration", "negative.yaml",
       [] { return ProblemWith("discretization: { intervals: 20, duration: -1 }\n"); },
       {kValidate, kSolve}, kYamlAt + "discretization.duration: must be positive"},
      {"inf_in_model", "inf-model.yaml", [] { return ModelWithMass("1/0"); }, {kModel},
       kYamlAt + "bodies\\[0\\] \\(arm\\).mass: '1/0' is not a finite number"},
      {"nan_in_model", "nan-model.yaml", [] { return ModelWithMass("nan"); }, {kModel},
       kYamlAt + "bodies\\[0\\] \\(arm\\).mass: 'nan' is not a finite number"},
      // Each joint costs steeply more symbolic work: 40 joints took more than 4 GB.
      {"too_many_joints", "long-chain.yaml", [] { return ModelWithJoints(40, 3); }, {kModel},
       kYamlAt + "joints: 40 joints, more than 32"},
      {"too_many_active_joints", "active-chain.yaml", [] { return ModelWithJoints(20, 20); },
       {kModel}, kYamlAt + "joints: 20 active joints, more than 12"},
      {"deep_expression", "deep-expression.yaml",
       [] { return ModelWithMass("\"" + std::string(5000, '(') + "1" + std::string(5000, ')') + "\""); },
       {kModel}, kYamlAt + "bodies\\[0\\] \\(arm\\).mass: .*nested deeper than 200 levels"},
      {"huge_yaml_file", "huge-file.yaml",
       [] { return "# " + std::string(17 << 20, 'x') + "\n"; }, {kValidate},
       "FILE: [0-9]+ bytes; input files are limited to 16 MiB"},
      // A file without a size to check first (a device, a pipe): read up to the limit only.
      {"endless_file", "unused.yaml", [] { return std::string(); },
       {{"validate", "/dev/zero"}},
       "/dev/zero: more than 16 MiB; input files are limited to 16 MiB"},
      // CSV data: invoc dtw and invoc identify (the error names the CSV, not the YAML).
      {"empty_csv", "empty.csv", [] { return std::string(); }, {kDtw, kIdentify},
       "FILE: empty file"},
      {"binary_junk_csv", "junk.csv", [] { return Junk(4096); }, {kDtw, kIdentify}, kCsvAt},
      {"nan_in_csv", "nan.csv", [] { return "t,x,y,z\n0,0.3,0.2,0.1\n0.02,nan,0.2,0.1\n"; },
       {kDtw, kIdentify}, "FILE:3: column 'x': non-finite value 'nan'"},
      {"inf_in_csv", "inf.csv", [] { return "t,x,y,z\n0,0.3,0.2,0.1\n0.02,0.3,-inf,0.1\n"; },
       {kDtw, kIdentify}, "FILE:3: column 'y': non-finite value '-inf'"},
      {"huge_number_in_csv", "huge.csv", [] { return "t,x,y,z\n0,0.3,0.2,1e999\n"; },
       {kDtw, kIdentify}, "FILE:2: column 'z': expected a number, got '1e999'"},
      {"positions_in_mm_as_m", "mm.csv", [] { return Reach(1000.0, 50.0); }, {kDtw, kIdentify},
       // identify (a model named): the reach bound at row 2; dtw (no arm: no reach bound,
       // issue 21): the speed between rows 2 and 3.
       "FILE:(2: hand [0-9.]+ m from the model's base: no arm reaches 20 m|3: the hand moves at "
       "[0-9.]+ m/s from the previous row [^;]*); are the positions in mm or cm\\?"},
      {"time_in_ms_as_s", "ms.csv", [] { return Reach(1.0, 0.05); }, {kDtw, kIdentify},
       "FILE:3: 20 s after the previous row: .* is the time column in ms\\?"},
      {"ten_million_rows", "rows.csv", [] { return ManyRows(10000000); }, {kDtw},
       "FILE:1000002: more than 1000000 data rows"},
      {"one_long_line", "long-line.csv", [] { return std::string(3 << 20, '1'); }, {kDtw},
       "FILE:1: line longer than 1 MiB"},
      // A TUM folder in m where the loader expects mm (the default).
      {"tum_in_m_as_mm", "tum-m.yaml",
       [] {
         fs::create_directories(Dir() / "tum-m");
         Write("tum-m/poses.csv", Poses(1.0));
         return ClusterOn("tum-m");
       },
       {kCluster},
       "tum-m/poses.csv: the hand \\(HAR\\) is never more than [0-9.e-]+ m from the shoulder"},
  };
}

// gtest prints a parameter of a failed test: the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class HostileInput : public ::testing::TestWithParam<Case> {};

TEST_P(HostileInput, ExitsTwoWithALocatedMessageInBoundedResources) {
  const Case& c = GetParam();
  const fs::path file = Write(c.file, c.content());
  std::string message = c.message;
  for (std::size_t at; (at = message.find("FILE")) != std::string::npos;)
    message.replace(at, 4, file.string());
  for (const std::vector<std::string>& command : c.commands) {
    std::vector<std::string> args;
    for (const std::string& a : command) {
      if (a == "{}") args.push_back(file.string());
      else if (a == "OUT") args.push_back((Dir() / ("out-" + c.name)).string());
      else if (a == "IDENTIFY")
        args.push_back(Write("identify-" + c.name + ".yaml", IdentifyWith(c.file)).string());
      else args.push_back(a);
    }
    const BoundedRun o = RunInvoc(args);
    SCOPED_TRACE("invoc " + command[0] + " on " + c.file + "; stderr: " + o.err);
    EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << " (SIGXCPU = CPU limit)";
    EXPECT_EQ(o.status, 2);
    EXPECT_LT(o.max_rss, kMemoryLimit);
    EXPECT_TRUE(std::regex_search(o.err, std::regex(message))) << "expected: " << message;
  }
  fs::remove(file);  // the 10^7-row file is 120 MB
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HostileInput, ::testing::ValuesIn(Catalogue()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
