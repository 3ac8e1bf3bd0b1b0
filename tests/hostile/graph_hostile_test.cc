// Graph-shaped hostile input (docs/robustness.md, "URDF robots"): URDFs nested 60 000 deep,
// whose joints form a cycle, give a link two parents, hold 200 000 links, a 20 000-link chain,
// a million attributes, junk numbers or an entity bomb — each named by a transfer file
// (`model: robot.urdf`, source.robot.base_link/tip_link) and run through every `invoc` command
// that reads such a file, under InvocBounded (tests/app/cli_runner.h: 10 s CPU, 2 GiB). Each
// must end in exit 2 with the transfer file's FILE:LINE:COL and, where the fault has a place in
// the URDF, the URDF's FILE:LINE:COL — never a signal, never a runaway.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "tests/models/urdf_samples.h"

namespace {

namespace fs = std::filesystem;
using invoc::testing::BoundedRun;
using invoc::testing::ChainUrdf;
using invoc::testing::InvocBounded;
using invoc::testing::Replaced;
using invoc::testing::TestFolder;
using invoc::testing::WriteFile;

constexpr long kMemoryLimit = 2L << 30;

/// The commands that load a problem file's model (a URDF here) before anything else.
const std::vector<std::vector<std::string>> kCommands = {
    {"validate"}, {"check"}, {"sparsity"}, {"solve", "--out", "out"}, {"transfer", "--out", "out"}};

/// A transfer file on robot.urdf between `base` and `tip` (two active joints asked for).
std::string TransferFile(const std::string& base = "l0", const std::string& tip = "l2") {
  return "model: robot.urdf\n"
         "discretization: { intervals: 10, scheme: trapezoidal, duration: 1.0 }\n"
         "costs: [hand_jerk, joint_jerk]\n"
         "source:\n"
         "  robot:\n"
         "    base_link: " +
         base + "\n    tip_link: " + tip +
         "\n"
         "    start_q: [0.1, 0.1]\n"
         "    goal: [0.05, 0.05, 0.15]\n";
}

struct Case {
  std::string name;
  std::string urdf;     ///< robot.urdf's text
  std::string message;  ///< expected in stderr
  bool placed_in_urdf;  ///< the URDF's own LINE:COL expected
  std::string base = "l0", tip = "l2";
};

/// Writes the case and runs every command: exit 2, the transfer file's place and the message
/// (with the URDF's place where it has one), no signal, bounded memory.
void ExpectRefusedEverywhere(const Case& c) {
  TestFolder dir;
  WriteFile(dir / "robot.urdf", c.urdf);
  WriteFile(dir / "transfer.yaml", TransferFile(c.base, c.tip));
  const std::regex place(
      c.placed_in_urdf ? R"(transfer\.yaml:[0-9]+:[0-9]+: model: \S*robot\.urdf:[0-9]+:[0-9]+: )"
                       : R"(transfer\.yaml:[0-9]+:[0-9]+: model: \S*robot\.urdf: )");
  for (const auto& command : kCommands) {
    std::vector<std::string> args = {command[0], "transfer.yaml"};
    args.insert(args.end(), command.begin() + 1, command.end());
    const BoundedRun r = InvocBounded(args, dir.path());
    SCOPED_TRACE(c.name + ": invoc " + command[0]);
    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << " (SIGXCPU = CPU limit)";
    EXPECT_EQ(r.status, 2) << r.err.substr(0, 2000);
    EXPECT_TRUE(std::regex_search(r.err, place)) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err.substr(0, 2000);
    EXPECT_LT(r.err.size(), 2000u) << "one short message, not a dump";
    EXPECT_LT(r.max_rss, kMemoryLimit);
    EXPECT_FALSE(fs::exists(dir / "out" / "result.json"));
  }
}

TEST(GraphHostile, DeepNesting) {
  // 60 000 levels segfaulted urdfdom's recursive parser; the 64th level is refused where it is.
  const std::string head = "<robot name=\"r\"><link name=\"l0\">";
  std::string text = head;
  for (int i = 0; i < 60000; ++i) text += "<x>";
  for (int i = 0; i < 60000; ++i) text += "</x>";
  text += "</link></robot>";
  // robot is level 0, link 1, the k-th <x> (from 0) level 2 + k: level 64 is <x> number 62.
  const std::string column = std::to_string(head.size() + 3 * 62 + 1);
  ExpectRefusedEverywhere(
      {"deep", text, "robot.urdf:1:" + column + ": elements nested deeper than 64 levels", true});
}

TEST(GraphHostile, JointCycle) {
  const std::string two =
      "<robot name=\"r\"><link name=\"l0\"/><link name=\"l1\"/><link name=\"l2\"/>\n"
      "<joint name=\"a\" type=\"continuous\"><parent link=\"l1\"/><child link=\"l2\"/></joint>\n"
      "<joint name=\"b\" type=\"continuous\"><parent link=\"l2\"/><child link=\"l1\"/></joint>\n"
      "</robot>\n";
  ExpectRefusedEverywhere({"cycle", two, "form a cycle (2 joints", true});
  // A cycle of 20 000 joints: walked until memory ran out; found in one linear pass.
  std::ostringstream s;
  s << "<robot name=\"r\"><link name=\"l0\"/>\n";
  for (int i = 1; i <= 20000; ++i) s << "<link name=\"l" << i << "\"/>\n";
  for (int i = 1; i <= 20000; ++i)
    s << "<joint name=\"k" << i << "\" type=\"continuous\"><parent link=\"l" << i
      << "\"/><child link=\"l" << i % 20000 + 1 << "\"/></joint>\n";
  s << "</robot>\n";
  ExpectRefusedEverywhere({"long cycle", s.str(), "form a cycle (20000 joints", true});
}

TEST(GraphHostile, TwoParentsAndTwoRoots) {
  const std::string chain = ChainUrdf(3);
  ExpectRefusedEverywhere({"two parents",
                           Replaced(chain, "<parent link=\"l2\"/><child link=\"l3\"/>",
                                    "<parent link=\"l0\"/><child link=\"l2\"/>"),
                           "link 'l2' is the child of joint 'j2'", true});
  ExpectRefusedEverywhere({"two roots", Replaced(chain, "</robot>", "<link name=\"x\"/></robot>"),
                           "both have no parent joint", true});
  ExpectRefusedEverywhere({"tip is base", chain, "the same link 'l2'", false, "l2", "l2"});
  ExpectRefusedEverywhere(
      {"tip above base", chain, "link 'l1' is not below link 'l3'", true, "l3", "l1"});
}

TEST(GraphHostile, WideAndLong) {
  std::string wide = "<robot name=\"r\">\n";
  for (int i = 0; i < 200000; ++i) wide += "<link name=\"w" + std::to_string(i) + "\"/>\n";
  wide += "</robot>\n";
  ExpectRefusedEverywhere({"200000 links", wide, "more than 100000 elements", true});
  // A 20 000-link chain: urdfdom recurses once per level of the tree (25 000 overflowed 1 MiB).
  std::string deep_tree = "<robot name=\"r\"><link name=\"l0\"/>\n";
  for (int i = 1; i <= 20000; ++i)
    deep_tree += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
                 "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) +
                 "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>\n";
  deep_tree += "</robot>\n";
  ExpectRefusedEverywhere({"deep tree", deep_tree, "more than 1000 joints below the root", true});
  const std::string long_chain = ChainUrdf(900);
  ExpectRefusedEverywhere(
      {"long chain", long_chain, "has more than 32 joints", true, "l0", "l900"});
  ExpectRefusedEverywhere({"13 active joints", long_chain,
                           "13 revolute or continuous joints, more than 12", true, "l0", "l13"});
}

TEST(GraphHostile, AttributesAndEntities) {
  const std::string chain = ChainUrdf(2);
  std::string many = "<link name=\"l1\"";
  for (int i = 0; i < 1000000; ++i) many += " a" + std::to_string(i) + "=\"\"";
  ExpectRefusedEverywhere({"a million attributes", Replaced(chain, "<link name=\"l1\"", many),
                           "more than 64 attributes in <link>", true});
  ExpectRefusedEverywhere(
      {"10 MiB name",
       Replaced(chain, "name=\"chain\"", "name=\"" + std::string(10 << 20, 'x') + "\""),
       "value longer than 64 KiB", true});
  std::string bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n<!ENTITY a \"aaaaaaaaaa\">\n";
  for (char e = 'b'; e <= 'j'; ++e) {  // a billion laughs: j is 10^10 bytes, never expanded
    bomb += std::string("<!ENTITY ") + e + " \"";
    for (int k = 0; k < 10; ++k) bomb += std::string("&") + static_cast<char>(e - 1) + ";";
    bomb += "\">\n";
  }
  bomb += "]>\n" + chain;
  ExpectRefusedEverywhere({"entity bomb", bomb, "DOCTYPE with an internal subset", true});
}

TEST(GraphHostile, BadNumbers) {
  const std::string chain = ChainUrdf(2);
  ExpectRefusedEverywhere(
      {"nan origin", Replaced(chain, "<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"0 nan 0\"/>"),
       "<origin> xyz: 'nan' is not a finite number", true});
  ExpectRefusedEverywhere({"1e999 mass",
                           Replaced(chain, "<mass value=\"1\"/>", "<mass value=\"1e999\"/>"),
                           "<mass> value: '1e999' is not a finite number", true});
  ExpectRefusedEverywhere(
      {"1e300 inertia", Replaced(chain, "ixx=\"0.01\"", "ixx=\"1e300\""), "is beyond ±1e6", true});
  ExpectRefusedEverywhere({"zero axis",
                           Replaced(chain, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>"),
                           "joint 'j1' has a zero axis", true});
}

TEST(GraphHostile, NotAUrdf) {
  std::mt19937 rng(13);
  std::string junk(4096, '\0');
  for (char& c : junk) c = static_cast<char>(rng());
  ExpectRefusedEverywhere({"binary junk", junk, "robot.urdf:", true});
  ExpectRefusedEverywhere({"empty", "", "no XML element", false});
  ExpectRefusedEverywhere(
      {"17 MiB", std::string(17 << 20, ' '), "URDF files are limited to 16 MiB", false});
}

}  // namespace
