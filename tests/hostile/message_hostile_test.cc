// Bad inputs that once ended in a bare library message, a message without its place, a place in
// the shipped model file instead of the user's, or a refusal by the solving command of a file
// that `invoc validate` had accepted (docs/robustness.md, "Messages"). Found by mutating the
// example files one node at a time; each case here stands for a family of such mutations. Every
// case runs the real `invoc` under InvocBounded (tests/app/cli_runner.h) and must end with exit
// status 2 and FILE:LINE:COL at the user's key, with no C++ library text.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using invoc::testing::BoundedRun;
using invoc::testing::InvocBounded;
using invoc::testing::kSourceDir;
using invoc::testing::Slurp;
using invoc::testing::WriteFile;
using invoc::testing::TestFolder;

/// An example file without its comment lines (so that the line numbers below are the file's
/// own and do not move when the example's comments change), with `from` replaced by `to`.
std::string Example(const std::string& name, const std::string& from = "",
                    const std::string& to = "") {
  const std::string text = Slurp(fs::path(kSourceDir) / "examples" / name);
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  if (!from.empty()) {
    const auto at = out.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << name;
    if (at != std::string::npos) out.replace(at, from.size(), to);
  }
  return out;
}

/// Text a message must never contain: what the C++ library or yaml-cpp print on their own.
const char* const kLibraryText[] = {"vector::", "stoi", "stod", "basic_string", "bad_alloc",
                                    "bad conversion", "what():", "filesystem error", "std::"};

struct Case {
  std::string name;
  std::string text;                       ///< the file, written as case.yaml
  std::vector<std::vector<std::string>> commands;  ///< each gets the file as its 2nd word
  std::string at;                         ///< "LINE:COL" in case.yaml
  std::string message;                    ///< regex after "case.yaml:LINE:COL: "
};

void RunCase(const Case& c) {
  TestFolder dir;
  const fs::path file = dir / "case.yaml";
  WriteFile(file, c.text);
  for (std::vector<std::string> args : c.commands) {
    SCOPED_TRACE(c.name + ": invoc " + args[0]);
    args.insert(args.begin() + 1, file.string());
    if (args[0] != "validate") args.insert(args.end(), {"--max-iter", "1", "--out", "out"});
    const BoundedRun r = InvocBounded(args, dir.path());
    EXPECT_EQ(r.signal, 0);
    EXPECT_EQ(r.status, 2) << r.err;
    const std::string place = file.string() + ":" + c.at + ": ";
    EXPECT_NE(r.err.find(place), std::string::npos) << "expected " << place << " in " << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(c.message))) << r.err;
    for (const char* t : kLibraryText) EXPECT_EQ(r.err.find(t), std::string::npos) << r.err;
  }
}

const std::vector<std::string> kValidate = {"validate"};
const std::vector<std::string> kSolve = {"solve"};
const std::vector<std::string> kTransfer = {"transfer"};

// --- checks that lived only in the solving command: validate accepted, the command refused ----

TEST(MessageHostile, UnreachableHandGoalIsRefusedByValidateAsBySolve) {
  RunCase({"goal 1.5 m away", Example("reach-minjerk.yaml", "hand: [0.40,", "hand: [1.5,"),
           {kValidate, kSolve}, "9:10",
           "task.goal: hand position \\(1.5000, -0.1600, -0.0500\\) m is out of reach"});
}

TEST(MessageHostile, ProblemFileWithSourceAndATypoIsValidatedAsAProblemFile) {
  // `source:` without `costs:` once made validate read the file as a cluster file, and the user
  // got the cluster schema's complaints about keys of a problem file.
  const std::string message = "unknown key 'cost' in .*; did you mean 'costs'\\?";
  RunCase({"identify file, cost:", Example("identify-planar.yaml", "costs:", "cost:"),
           {kValidate, kSolve}, "6:1", message});
  // No key but the typo that only problem files have: the typo is close to one.
  RunCase({"model, source, cost:",
           "model: planar-2link\nsource:\n  tracking: { file: x.csv }\ncost: [hand_jerk]\n",
           {kValidate, kSolve}, "4:1", message});
}

TEST(MessageHostile, AbsurdJointAngleIsRefusedAtItsValue) {
  // 1e308 rad once passed validate and made the goal's inverse kinematics (seeded there) fail.
  RunCase({"start q 1e308", Example("reach-minjerk.yaml", "q: [0.3,", "q: [1e308,"),
           {kValidate, kSolve}, "8:16", "task.start.q\\[0\\]: 1e308 rad is not a joint angle"});
}

TEST(MessageHostile, TransferStartOutsideTheRangesIsRefusedByValidate) {
  RunCase({"start_q outside", Example("transfer-icub.yaml", "start_q: [-0.5236,", "start_q: [1.5,"),
           {kValidate, kTransfer}, "13:14",
           "source.icub.start_q: joint shoulder_pitch at 85.94 deg is outside its range"});
  RunCase({"start_q short", Example("transfer-icub.yaml", "start_q: [-0.5236, 0.5236, 0.0, 0.7854]",
                                    "start_q: [1, 2]"),
           {kValidate, kTransfer}, "13:14", "source.icub.start_q: expected 4 joint angles"});
}

TEST(MessageHostile, TransferGoalOutsideTheWorkspaceIsRefusedByValidate) {
  RunCase({"goal 1 m away", Example("transfer-icub.yaml", "goal: [-0.30,", "goal: [-1.0,"),
           {kValidate, kTransfer}, "14:11",
           "source.icub.goal: goal hand position .* is outside the workspace of icub-arm"});
}

TEST(MessageHostile, IpoptOptionsAreCheckedByValidate) {
  // Once passed through to Ipopt: the solve ended as invalid_option, and Ipopt printed its own
  // complaint on stdout.
  RunCase({"unknown option", Example("planar-reach.yaml", "{ tol: 1.0e-8 }", "{ tool: 1.0e-8 }"),
           {kValidate, kSolve}, "17:12",
           "solver.ipopt.tool: unknown Ipopt option 'tool'; did you mean 'tol'\\?"});
  RunCase({"out of range", Example("planar-reach.yaml", "{ tol: 1.0e-8 }", "{ tol: -1 }"),
           {kValidate, kSolve}, "17:17",
           "solver.ipopt.tol: invalid value '-1' for Ipopt option 'tol' \\(a number, 0 < tol\\)"});
  RunCase({"not a setting", Example("planar-reach.yaml", "{ tol: 1.0e-8 }", "{ mu_strategy: fast }"),
           {kValidate}, "17:25", "invalid value 'fast' .* \\(one of monotone adaptive\\)"});
  // Beyond int: stol accepted it and the cast wrapped it to a negative iteration limit.
  RunCase({"beyond int", Example("planar-reach.yaml", "{ tol: 1.0e-8 }", "{ max_iter: 99999999999 }"),
           {kValidate}, "17:22", "invalid value '99999999999' for Ipopt option 'max_iter'"});
  RunCase({"a map", Example("planar-reach.yaml", "{ tol: 1.0e-8 }", "{ tol: { a: 1 } }"),
           {kValidate}, "17:17", "solver.ipopt.tol: expected a number or a string"});
}

TEST(MessageHostile, TumKitchenSourceInAProblemFileIsReadByIdentify) {
  // Once accepted by validate and refused only by identify ("not yet available"); then refused
  // by validate too. Now every format the schema accepts is read (dsl/source_registry.h, issue
  // 14), and validate reads the recording as identify does (its plausibility, issue 21): both
  // refuse the poses file at its line.
  const std::string text =
      "model: human-arm\ndiscretization: { intervals: 10 }\n"
      "source:\n  tracking: { file: poses.csv, format: tum-kitchen }\ncosts: [hand_jerk]\n";
  TestFolder dir;
  WriteFile(dir / "poses.csv", "t\n");
  WriteFile(dir / "case.yaml", text);
  const BoundedRun v = InvocBounded({"validate", "case.yaml"}, dir.path());
  EXPECT_EQ(v.status, 2) << v.err;
  EXPECT_NE(v.err.find("poses.csv:1: "), std::string::npos) << v.err;
  const BoundedRun r = InvocBounded({"identify", "case.yaml", "--out", "out"}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("poses.csv:1: "), std::string::npos) << r.err;
}

// --- places in the user's file, not in the shipped model ---------------------------------------

TEST(MessageHostile, ParameterOverrideErrorsPointAtTheOverride) {
  // m1 is a mass in models/data/planar-2link.yaml: a negative one was reported at that file's
  // line 31, a file the user did not write.
  RunCase({"negative mass", Example("planar-reach.yaml", "model: planar-2link\n",
                                    "model: planar-2link\nparameters: { m1: -1 }\n"),
           {kValidate, kSolve}, "3:15",
           "parameters.m1: the value -1 makes model planar-2link invalid: .*mass: must be "
           "positive"});
  RunCase({"unknown parameter", Example("planar-reach.yaml", "model: planar-2link\n",
                                        "model: planar-2link\nparameters: { m3: 1 }\n"),
           {kValidate}, "3:15", "parameters: model planar-2link has no parameter 'm3'"});
}

TEST(MessageHostile, ModelCommandParamErrorsNameTheFlag) {
  // `invoc model NAME --param`: the override, not the shipped file's line, is the cause.
  TestFolder dir;
  const BoundedRun r = InvocBounded({"model", "human-arm", "--param", "body_mass=-5"}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("invoc model: --param body_mass makes model human-arm invalid: "),
            std::string::npos)
      << r.err;
  const BoundedRun u = InvocBounded({"model", "human-arm", "--param", "bogus=1"}, dir.path());
  EXPECT_EQ(u.status, 2) << u.err;
  EXPECT_NE(u.err.find("invoc model: --param bogus: unknown parameter 'bogus'"), std::string::npos)
      << u.err;
}

// --- odd but parseable values -----------------------------------------------------------------

TEST(MessageHostile, HugeUnknownKeyGivesAShortMessageQuickly) {
  // A 300 000-character key: the "did you mean" search was O(key length × name length) in time
  // and memory; now no suggestion is sought for keys over 256 characters.
  // (An explicit key: YAML allows implicit ones up to 1024 characters.)
  RunCase({"huge key", "model: planar-2link\ncosts: [hand_jerk]\n? " + std::string(300000, 'k') +
                           "\n: 1\n",
           {kValidate}, "3:3", "unknown key 'kkkk"});
}

TEST(MessageHostile, ModelNamesAndPathsAreLocated) {
  RunCase({"missing path", Example("planar-reach.yaml", "model: planar-2link", "model: arm.yaml"),
           {kValidate, kSolve}, "2:8", "model: no such model file '.*arm.yaml'"});
  RunCase({"NUL in a name", Example("planar-reach.yaml", "model: planar-2link",
                                    "model: \"planar-2link\\0/x.yaml\""),
           {kValidate}, "2:8", "model: no such model file"});
  RunCase({"a list", Example("planar-reach.yaml", "model: planar-2link", "model: [1, 2]"),
           {kValidate}, "2:8", "model: expected a string"});
}

TEST(MessageHostile, SynthFileIpoptValuesAreChecked) {
  // A map as a value was read as "" (yaml-cpp's Scalar() of a map) and passed to Ipopt.
  TestFolder dir;
  std::string synth = Slurp(fs::path(kSourceDir) / "data/synthetic-kitchen/synth.yaml");
  const auto solver = synth.find("\nsolver:");
  if (solver != std::string::npos) synth.resize(solver + 1);
  synth += "solver:\n  ipopt: { tol: { a: 1 } }\n";
  WriteFile(dir / "synth.yaml", synth);
  const BoundedRun r = InvocBounded({"validate", "synth.yaml"}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("synth.yaml:[0-9]+:17: solver.ipopt.tol: "
                                                   "expected a number or a string")))
      << r.err;
}

// --- the property: what validate accepts, the solving command does not refuse -------------------

/// Every number of `text` replaced in turn by each of `values`.
std::vector<std::string> NumberMutations(const std::string& text,
                                         const std::vector<std::string>& values) {
  std::vector<std::string> out;
  const std::regex number("-?[0-9]+(\\.[0-9]+)?(e-?[0-9]+)?");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::size_t at = static_cast<std::size_t>(it->position());
    // Not inside a word (a name such as planar-2link or icub-arm) nor a key.
    if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '-' ||
                   text[at - 1] == '_'))
      continue;
    for (const std::string& v : values)
      out.push_back(text.substr(0, at) + v + text.substr(at + it->length()));
  }
  return out;
}

TEST(MessageHostile, WhatValidateAcceptsTheSolvingCommandDoesNotRefuse) {
  struct Seed {
    std::string example, command;
    std::vector<std::string> values;
  };
  // The forward and the transfer examples; each solve is stopped after one iteration (exit 0 or
  // 1 are both fine: the property is about bad input, status 2). One value for the transfer,
  // whose duration search takes about 1.5 s even so (1.5 rad or m is out of range or reach
  // for most of its numbers, in range for the rest).
  const std::vector<std::string> all = {"-1", "1e308", "1.5", "abc"};
  const std::vector<Seed> seeds = {{"planar-reach.yaml", "solve", all},
                                   {"reach-minjerk.yaml", "solve", all},
                                   {"transfer-icub.yaml", "transfer", {"1.5"}}};
  TestFolder dir;
  int accepted = 0, refused = 0;
  for (const Seed& s : seeds) {
    for (const std::string& text : NumberMutations(Example(s.example), s.values)) {
      WriteFile(dir / "m.yaml", text);
      const BoundedRun v = InvocBounded({"validate", "m.yaml"}, dir.path());
      ASSERT_EQ(v.signal, 0) << text;
      ASSERT_TRUE(v.status == 0 || v.status == 2) << v.status << "\n" << text << "\n" << v.err;
      if (v.status == 2) {
        ++refused;
        EXPECT_TRUE(std::regex_search(v.err, std::regex("m\\.yaml:[0-9]+:[0-9]+: "))) << v.err;
        continue;
      }
      ++accepted;
      // Each command its own folder: a command refuses another command's results (issue 18).
      const BoundedRun r = InvocBounded(
          {s.command, "m.yaml", "--max-iter", "1", "--out", "out-" + s.command}, dir.path());
      EXPECT_EQ(r.signal, 0) << text;
      EXPECT_NE(r.status, 2) << s.command << " refused what validate accepted:\n"
                             << text << "\n" << r.err;
    }
  }
  // Both outcomes occur, so the property is not vacuous.
  EXPECT_GT(accepted, 20);
  EXPECT_GT(refused, 20);
}

}  // namespace
