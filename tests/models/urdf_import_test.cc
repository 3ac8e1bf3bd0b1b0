// A URDF written for the test imports to the same kinematics and dynamics as its YAML twin; a
// hostile URDF (deep, cyclic, wide, a long chain, junk numbers, an entity bomb) ends in one
// located std::invalid_argument, quickly (models/xml_prescan.h, docs/robustness.md).
#include "models/urdf_import.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"
#include "models/xml_prescan.h"
#include "tests/models/test_util.h"
#include "tests/models/urdf_samples.h"

namespace invoc::models {
namespace {

using invoc::testing::ChainUrdf;
using invoc::testing::Replaced;

const std::string kData = std::string(INVOC_SOURCE_DIR) + "/tests/data/models/";

TEST(UrdfImportTest, MatchesYamlTwin) {
  UrdfImportOptions opt;
  opt.base_link = "base";
  opt.tip_link = "hand";
  const ArmModel urdf = ImportUrdfFile(kData + "three-link.urdf", opt);
  const ArmModel yaml = dsl::LoadModelFile(kData + "three-link.yaml");
  ASSERT_EQ(urdf.dof(), 3);
  ASSERT_EQ(urdf.joints.size(), 4u);
  EXPECT_FALSE(urdf.joints[1].active);
  EXPECT_DOUBLE_EQ(urdf.joints[0].torque_limit, 40);
  EXPECT_DOUBLE_EQ(urdf.joints[0].upper, 2.5);
  const ArmFunctions fu(urdf), fy(yaml);
  std::mt19937 rng(9);
  double worst = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto q = testing::RandomVector(3, 1.5, &rng), qd = testing::RandomVector(3, 2, &rng),
               qdd = testing::RandomVector(3, 5, &rng);
    worst = std::max(worst, testing::MaxRelativeError(fu.InverseDynamics(q, qd, qdd),
                                                      fy.InverseDynamics(q, qd, qdd)));
    worst = std::max(worst, testing::MaxRelativeError(fu.PointPositions(q), fy.PointPositions(q)));
  }
  // Same maths on numbers parsed two ways (URDF quaternion vs rpy → matrix): rounding only.
  EXPECT_LT(worst, 1e-12);
}

TEST(UrdfImportTest, BadChainIsAnError) {
  UrdfImportOptions opt;
  opt.base_link = "hand";
  opt.tip_link = "base";
  EXPECT_THROW(ImportUrdfFile(kData + "three-link.urdf", opt), std::invalid_argument);
  opt.base_link = "base";
  opt.tip_link = "hnad";
  EXPECT_THROW(ImportUrdfFile(kData + "three-link.urdf", opt), std::invalid_argument);
}

UrdfImportOptions Chain(const std::string& base, const std::string& tip) {
  UrdfImportOptions o;
  o.base_link = base;
  o.tip_link = tip;
  return o;
}

/// The message of the std::invalid_argument that importing `text` throws ("" if none).
std::string ImportError(const std::string& text, const UrdfImportOptions& o) {
  try {
    ImportUrdf(text, o, "robot.urdf");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// The line (1-based) of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// "robot.urdf:LINE:COL: " at the start of `message`, LINE as given.
void ExpectLocatedAtLine(const std::string& message, int line) {
  EXPECT_TRUE(
      std::regex_search(message, std::regex("^robot\\.urdf:" + std::to_string(line) + ":[0-9]+: ")))
      << message;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(UrdfImportTest, GeneratedChainImports) {
  const ArmModel m = ImportUrdf(ChainUrdf(5), Chain("l0", "l5"));
  EXPECT_EQ(m.dof(), 5);
  EXPECT_EQ(m.bodies.size(), 5u);
  EXPECT_DOUBLE_EQ(m.TotalMass(), 5.0);
}

// 60 000 levels: urdfdom's TinyXML recursed once per level and overflowed the stack (and took
// seconds, quadratic in depth). The scan stops at level 64, at the element that goes too deep.
TEST(UrdfImportTest, DeepNestingIsRefusedAtTheLevelThatIsTooDeep) {
  const std::string head = "<robot name=\"r\"><link name=\"a\">";
  std::string text = head;
  for (int i = 0; i < 60000; ++i) text += "<x>";
  for (int i = 0; i < 60000; ++i) text += "</x>";
  text += "</link></robot>";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = ImportError(text, Chain("a", "a"));
  // robot is level 0, link 1, the k-th <x> (from 0) level 2 + k: level 64 is <x> number 62.
  const int column = static_cast<int>(head.size()) + 3 * 62 + 1;
  EXPECT_EQ(
      e.rfind("robot.urdf:1:" + std::to_string(column) + ": elements nested deeper than 64 levels",
              0),
      0u)
      << e;
  EXPECT_LT(Seconds(t0), 5.0);  // a runaway bound (measured: milliseconds)
}

TEST(UrdfImportTest, CycleIsNamedAtAJointOfIt) {
  const std::string text =
      "<robot name=\"r\">\n<link name=\"world\"/><link name=\"a\"/><link name=\"b\"/>\n"
      "<joint name=\"up\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "<joint name=\"down\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n"
      "</robot>";
  const std::string e = ImportError(text, Chain("world", "a"));
  EXPECT_NE(e.find("form a cycle"), std::string::npos) << e;
  EXPECT_NE(e.find("'up'"), std::string::npos) << e;
  EXPECT_NE(e.find("'down'"), std::string::npos) << e;
  EXPECT_TRUE(std::regex_search(e, std::regex("^robot\\.urdf:[34]:1: "))) << e;
}

// A cycle of 20 000 joints hanging off the root's tree: found in one linear pass, not walked
// until memory runs out.
TEST(UrdfImportTest, LongCycleIsFoundQuickly) {
  std::ostringstream s;
  const int n = 20000;
  s << "<robot name=\"r\"><link name=\"root\"/>";
  for (int i = 0; i < n; ++i) s << "<link name=\"c" << i << "\"/>";
  for (int i = 0; i < n; ++i)
    s << "<joint name=\"k" << i << "\" type=\"fixed\"><parent link=\"c" << i
      << "\"/><child link=\"c" << (i + 1) % n << "\"/></joint>";
  s << "</robot>";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = ImportError(s.str(), Chain("root", "c5"));
  EXPECT_NE(e.find("form a cycle (20000 joints"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(Seconds(t0), 5.0);
}

TEST(UrdfImportTest, SelfLoopIsACycle) {
  const std::string text = Replaced(ChainUrdf(2), "<child link=\"l2\"/>", "<child link=\"l1\"/>");
  const std::string e = ImportError(text, Chain("l0", "l2"));
  EXPECT_NE(e.find("joint 'j2' joins link 'l1' to itself"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(text, "<joint name=\"j2\""));
}

TEST(UrdfImportTest, LinkWithTwoParentsIsRefused) {
  const std::string text = Replaced(ChainUrdf(3), "<parent link=\"l2\"/><child link=\"l3\"/>",
                                    "<parent link=\"l0\"/><child link=\"l2\"/>");
  const std::string e = ImportError(text, Chain("l0", "l2"));
  EXPECT_NE(e.find("link 'l2' is the child of joint 'j2'"), std::string::npos) << e;
  EXPECT_NE(e.find("and of joint 'j3'"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(text, "<joint name=\"j3\""));
}

TEST(UrdfImportTest, TwoRootsAreRefused) {
  std::string two = ChainUrdf(2);
  two.insert(two.find("</robot>"), "<link name=\"island\"/>\n");
  const std::string e = ImportError(two, Chain("l0", "l2"));
  EXPECT_NE(e.find("both have no parent joint"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(two, "island"));
}

TEST(UrdfImportTest, BrokenReferencesAreLocated) {
  const std::string text = Replaced(ChainUrdf(2), "<child link=\"l2\"/>", "<child link=\"l9\"/>");
  std::string e = ImportError(text, Chain("l0", "l2"));
  EXPECT_NE(e.find("joint 'j2': no <link name='l9'>"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(text, "l9"));

  std::string dup = ChainUrdf(2);
  dup.insert(dup.find("</robot>"), "<link name=\"l1\"/>\n");
  e = ImportError(dup, Chain("l0", "l2"));
  EXPECT_NE(e.find("link 'l1' defined twice (first at 3:1)"), std::string::npos) << e;
}

TEST(UrdfImportTest, ChainEndsAreChecked) {
  const std::string text = ChainUrdf(3);
  std::string e = ImportError(text, Chain("l2", "l2"));
  EXPECT_EQ(e,
            "robot.urdf: base link and tip link are the same link 'l2': the chain has no joints");
  e = ImportError(text, Chain("l3", "l1"));
  EXPECT_NE(e.find("link 'l1' is not below link 'l3'"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(text, "<link name=\"l1\""));
  e = ImportError(text, Chain("l0", "hand"));
  EXPECT_NE(e.find("tip link 'hand': no such link in robot 'chain' (links: l0, l1, l2, l3)"),
            std::string::npos)
      << e;
}

// The chain is bounded (each joint costs symbolic work, active ones most): 32 joints, 12 of them
// active. The file may hold more links.
TEST(UrdfImportTest, ChainLengthIsBounded) {
  const std::string all_active = ChainUrdf(1000);
  UrdfImportOptions o = Chain("l0", "l12");
  EXPECT_EQ(ImportUrdf(all_active, o).dof(), 12);  // the default limit, exactly
  o.tip_link = "l13";
  std::string e = ImportError(all_active, o);
  EXPECT_NE(e.find("has 13 revolute or continuous joints, more than 12"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(all_active, "<link name=\"l13\""));

  const std::string sparse = ChainUrdf(1000, 4);  // j1, j5, j9, … revolute
  o.tip_link = "l32";
  const ArmModel m = ImportUrdf(sparse, o);
  EXPECT_EQ(m.joints.size(), 32u);
  EXPECT_EQ(m.dof(), 8);
  o.tip_link = "l33";
  e = ImportError(sparse, o);
  EXPECT_NE(e.find("has more than 32 joints"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(sparse, "<link name=\"l33\""));
  o.tip_link = "l1000";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(ImportError(sparse, o).find("has more than 32 joints"), std::string::npos);
  EXPECT_LT(Seconds(t0), 5.0);
  o.max_chain_joints = 3;
  o.tip_link = "l4";
  EXPECT_NE(ImportError(sparse, o).find("more than 3 joints"), std::string::npos);

  o = Chain("l1", "l4");  // j2, j3, j4 all fixed
  EXPECT_EQ(ImportError(sparse, o),
            "robot.urdf: the chain from 'l1' to 'l4' has no revolute or continuous joint");
}

TEST(UrdfImportTest, NumbersMustBeFiniteAndSane) {
  const std::string base = ChainUrdf(2);
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"0 nan 0.1\"/>",
       "<origin> xyz: 'nan' is not a finite number"},
      {"<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"0 0 -inf\"/>", "'-inf' is not a finite number"},
      {"<mass value=\"1\"/>", "<mass value=\"1e999\"/>",
       "<mass> value: '1e999' is not a finite number"},
      {"<mass value=\"1\"/>", "<mass value=\"-2\"/>", "link 'l1': negative mass"},
      {"ixx=\"0.01\"", "ixx=\"1e300\"", "<inertia> ixx: '1e300' is beyond ±1e6"},
      {"<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>", "joint 'j1' has a zero axis"},
      {"<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1\"/>", "<axis> xyz: expected 3 numbers, got 2"},
      {"<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0,1,0\"/>", "expected a number, got '0,1,0'"},
      {"lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"",
       "joint 'j1': lower limit above the upper limit"},
      {"type=\"revolute\"", "type=\"prismatic\"", "joint 'j1' is of type 'prismatic'"},
      // Joint and link names on the chain become CSV columns (q_<joint>) and JSON keys.
      {"<joint name=\"j1\"", "<joint name=\"j,1\"", "the name 'j,1' on the chain"},
  };
  for (const Case& c : cases) {
    const std::string text = Replaced(base, c.from, c.to);
    const std::string e = ImportError(text, Chain("l0", "l2"));
    EXPECT_NE(e.find(c.message), std::string::npos) << c.to << " → " << e;
    // The line of the first changed element (the first link's or joint's).
    ExpectLocatedAtLine(e, LineOf(text, c.to));
  }
}

// A link name with a newline (a character reference) would split a CSV header row.
TEST(UrdfImportTest, NamesOnTheChainArePlain) {
  std::string text = ChainUrdf(2);
  for (std::size_t at; (at = text.find("\"l1\"")) != std::string::npos;)
    text.replace(at, 4, "\"l&#10;1\"");
  const std::string e = ImportError(text, Chain("l0", "l2"));
  EXPECT_NE(e.find("the name 'l\\x0A1' on the chain"), std::string::npos) << e;
  ExpectLocatedAtLine(e, LineOf(text, "<link name=\"l&#10;1\""));
}

TEST(UrdfImportTest, XmlLimitsAreLocated) {
  const std::string base = ChainUrdf(2);
  UrdfImportOptions o = Chain("l0", "l2");
  o.xml.max_bytes = 100;
  EXPECT_EQ(ImportError(base, o), "robot.urdf: " + std::to_string(base.size()) +
                                      " bytes; URDF files are limited to 100 bytes");
  o = Chain("l0", "l2");
  o.xml.max_elements = 5;
  std::string e = ImportError(base, o);
  EXPECT_NE(e.find("more than 5 elements"), std::string::npos) << e;
  o = Chain("l0", "l2");
  std::string attrs = base;
  std::string many = "<link name=\"l1\"";
  for (int i = 0; i < 100000; ++i) many += " a" + std::to_string(i) + "=\"\"";
  attrs = Replaced(attrs, "<link name=\"l1\"", many);
  const auto t0 = std::chrono::steady_clock::now();
  e = ImportError(attrs, o);  // TinyXML compares each new attribute with all before it
  EXPECT_NE(e.find("more than 64 attributes in <link>"), std::string::npos) << e;
  ExpectLocatedAtLine(e, 3);
  EXPECT_LT(Seconds(t0), 5.0);
  std::string twice = base;
  twice = Replaced(twice, "ixy=\"0\"", "ixx=\"0\"");
  EXPECT_NE(ImportError(twice, o).find("attribute 'ixx' given twice"), std::string::npos);
  std::string huge = base;
  huge = Replaced(huge, "name=\"chain\"", "name=\"" + std::string(1 << 20, 'x') + "\"");
  e = ImportError(huge, o);
  EXPECT_EQ(e, "robot.urdf:1:8: attribute 'name': value longer than 64 KiB");
}

TEST(UrdfImportTest, MalformedXmlIsLocated) {
  const UrdfImportOptions o = Chain("l0", "l2");
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"", "robot.urdf: no XML element"},
      {"<robot name=\"r\">\n<link name=\"a\">\n", "robot.urdf:2:1: <link> is never closed"},
      {"<robot>\n  <link></joint>", "robot.urdf:2:9: </joint> closes <link> (opened at 2:3)"},
      {"<robot name=\"r\"><link name=a/></robot>",
       "robot.urdf:1:23: attribute 'name': value not in quotes"},
      {"<robot name=\"r\">\n<!-- no end", "robot.urdf:2:1: comment never closed"},
      {"<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n<!ENTITY a \"aaaaaaaaaa\">\n]>\n<robot "
       "name=\"&a;\"/>",
       "robot.urdf:2:1: a DOCTYPE with an internal subset (entity declarations) is not supported"},
      {std::string("<robot name=\"r\">\0</robot>", 25), "robot.urdf:1:17: NUL byte"},
      {"<link name=\"l0\"/>", "robot.urdf:1:1: no <robot> element"},
      // TinyXML would end it at the first '>' and read the rest as markup.
      {"<robot name=\"r\">\n <?pi <link name=\"x\"/> ?>",
       "robot.urdf:2:2: '>' inside a processing"},
      {"<robot name=\"r\"><1link/></robot>",
       "robot.urdf:1:17: '<' not followed by an element name"},
      {"<robot name=\"r\" a=\"&#xffff;\"/>",
       "robot.urdf:1:17: attribute 'a': character reference '&#xffff;'"},
  };
  for (const Case& c : cases)
    EXPECT_EQ(ImportError(c.text, o).rfind(c.message, 0), 0u) << ImportError(c.text, o);
}

// Each construct is scanned to its own end only: a million DOCTYPEs (12 MB) take one pass, not a
// search to the end of the text for each.
TEST(UrdfImportTest, ScanIsLinear) {
  std::string text;
  for (int i = 0; i < 1000000; ++i) text += "<!DOCTYPE a>";
  text += ChainUrdf(2);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(ImportUrdf(text, Chain("l0", "l2")).dof(), 2);
  EXPECT_LT(Seconds(t0), 5.0);  // measured: well under a second
}

// Comments, CDATA, processing instructions, '>' and '<'-free markup in quoted attributes,
// entities and multi-line tags are read as urdfdom reads them: the decorated file imports to the
// same model, and a later error still names the right line.
TEST(UrdfImportTest, XmlConstructsAreScannedAsUrdfdomReadsThem) {
  std::ifstream in(kData + "three-link.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string plain = ss.str();
  std::string text = plain;
  text.insert(
      text.find("<link name=\"base\"/>"),
      "<!-- <joint name=\"ghost\"> a commented-out joint </robot> -->\n"
      "<?processing instruction with <tags ?>\n"
      "<gazebo reference=\"a > b\"><plugin><![CDATA[ </robot> <link name=\"x\"> ]]></plugin>"
      "</gazebo>\n");
  text = Replaced(text, "<link name=\"hand\">", "<link\n   name=\"h&#97;nd\"\n  >");
  text = Replaced(text, "<child link=\"upper\"/>", "<child link='&#x75;pper'/>");
  UrdfImportOptions opt;
  opt.base_link = "base";
  opt.tip_link = "hand";
  const ArmModel a = ImportUrdf(plain, opt), b = ImportUrdf(text, opt);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t k = 0; k < a.joints.size(); ++k) {
    EXPECT_EQ(a.joints[k].name, b.joints[k].name);
    EXPECT_EQ(a.joints[k].pre.translation, b.joints[k].pre.translation);
  }
  EXPECT_DOUBLE_EQ(a.TotalMass(), b.TotalMass());
  std::string bad = text;
  bad = Replaced(bad, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>");
  ExpectLocatedAtLine(ImportError(bad, opt), LineOf(bad, "<axis xyz=\"0 0 0\"/>"));
}

// urdfdom recurses once per level of the link tree (a 25 000-link chain overflowed a 1 MiB
// stack): the tree's depth is bounded where the chain's is not yet in question.
TEST(UrdfImportTest, TreeDepthIsBounded) {
  const std::string text = ChainUrdf(1001);
  const std::string e = ImportError(text, Chain("l0", "l2"));
  EXPECT_NE(e.find("link 'l1001' is more than 1000 joints below the root link"), std::string::npos)
      << e;
  ExpectLocatedAtLine(e, LineOf(text, "<link name=\"l1001\""));
  UrdfImportOptions o = Chain("l0", "l2");
  o.max_tree_depth = 2000;
  EXPECT_EQ(ImportUrdf(text, o).dof(), 2);
}

// A file that is not a regular file is refused before it is opened: a FIFO would block, a
// device (/dev/zero) never ends.
TEST(UrdfImportTest, OnlyRegularFilesAreRead) {
  const UrdfImportOptions o = Chain("l0", "l2");
  auto error_of = [&](const std::string& path) {
    try {
      ImportUrdfFile(path, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: not a regular file (a URDF is a text file)");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("urdf-import-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "fifo.urdf").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), fifo + ": not a regular file (a URDF is a text file)");
  EXPECT_EQ(error_of(dir.string()), dir.string() + ": not a regular file (a URDF is a text file)");
  EXPECT_EQ(error_of((dir / "none.urdf").string()), (dir / "none.urdf").string() + ": no such file");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace invoc::models
