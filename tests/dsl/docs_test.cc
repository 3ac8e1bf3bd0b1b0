// docs/dsl.md documents every key of the problem file (the schema table), every cost term of the
// registry with each of its options, the schemes and the enumerated values. The docs can drift
// from the code only by failing this test.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "dsl/problem_schema.h"

namespace invoc::dsl {
namespace {

std::string ReadDocs() {
  std::ifstream in(std::string(INVOC_SOURCE_DIR) + "/docs/dsl.md");
  EXPECT_TRUE(in) << "docs/dsl.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool Mentions(const std::string& text, const std::string& code) {
  return text.find("`" + code + "`") != std::string::npos;
}

TEST(DslDocs, EverySchemaKeyIsDocumented) {
  const std::string docs = ReadDocs();
  for (const SchemaKey& k : ProblemSchema()) {
    // task.start.* stands for the keys of both endpoints; documented once as task.start.<key>.
    EXPECT_TRUE(Mentions(docs, k.path)) << "docs/dsl.md does not mention `" << k.path << "`";
  }
}

TEST(DslDocs, EveryCostTermAndOptionIsDocumentedInItsSection) {
  const std::string docs = ReadDocs();
  const costs::CostRegistry& registry = costs::CostRegistry::Builtin();
  for (const std::string& name : registry.Names()) {
    const std::string heading = "### `" + name + "`";
    const std::size_t begin = docs.find(heading);
    ASSERT_NE(begin, std::string::npos) << "docs/dsl.md has no section '" << heading << "'";
    const std::size_t end = docs.find("\n### ", begin + heading.size());
    const std::string section = docs.substr(begin, end == std::string::npos ? end : end - begin);
    for (const costs::OptionSpec& o : registry.Find(name)->options) {
      EXPECT_TRUE(Mentions(section, o.key))
          << "section " << name << " does not document option `" << o.key << "`";
      EXPECT_NE(section.find(o.default_value), std::string::npos)
          << "section " << name << " does not give the default of `" << o.key << "` ("
          << o.default_value << ")";
    }
  }
  for (const costs::OptionSpec& o : costs::CostRegistry::CommonOptions())
    EXPECT_TRUE(Mentions(docs, o.key)) << "common option `" << o.key << "`";
}

TEST(DslDocs, EnumeratedValuesAreDocumented) {
  const std::string docs = ReadDocs();
  for (const std::string& s : core::SchemeNames()) EXPECT_TRUE(Mentions(docs, s)) << s;
  for (const std::string& s : IdentifyMethods()) EXPECT_TRUE(Mentions(docs, s)) << s;
  for (const std::string& s : DistanceMetrics()) EXPECT_TRUE(Mentions(docs, s)) << s;
  for (const std::string& s : SourceKinds()) EXPECT_TRUE(Mentions(docs, s)) << s;
  for (const std::string& s : TrackingFormats()) EXPECT_TRUE(Mentions(docs, s)) << s;
}

TEST(DslDocs, DefaultNormalisationIsStated) {
  const std::string docs = ReadDocs();
  EXPECT_NE(docs.find("reference: auto"), std::string::npos);
  EXPECT_NE(docs.find("minimum-jerk"), std::string::npos);
  EXPECT_NE(docs.find("inverse kinematics"), std::string::npos);
}

}  // namespace
}  // namespace invoc::dsl
