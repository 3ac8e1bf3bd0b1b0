// docs/dsl.md documents every key of the problem file (the schema table), every cost term of the
// registry with each of its options, the schemes and the enumerated values. The docs can drift
// from the code only by failing this test.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "dsl/problem_schema.h"
#include "dsl/source_registry.h"

namespace invoc::dsl {
namespace {

std::string ReadDocs() {
  std::ifstream in(std::string(INVOC_SOURCE_DIR) + "/docs/dsl.md");
  EXPECT_TRUE(in) << "docs/dsl.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The part of `docs` from `heading` (a whole line) to the next heading of the same or a higher
/// level outside code blocks; "" when absent.
std::string Section(const std::string& docs, const std::string& heading) {
  const std::size_t level = heading.find(' ');  // 2 for "## ", 3 for "### "
  std::istringstream in(docs);
  std::string line, out;
  bool inside = false, fence = false;
  while (std::getline(in, line)) {
    if (line.compare(0, 3, "```") == 0) fence = !fence;
    if (!inside) {
      inside = line == heading;
    } else if (!fence) {
      const std::size_t hashes = line.find_first_not_of('#');
      if (hashes > 0 && hashes != std::string::npos && hashes <= level && line[hashes] == ' ')
        break;
    }
    if (inside) out += line + "\n";
  }
  return out;
}

/// The rows of the Markdown tables in `text` whose first cell is one `code` span: that code
/// mapped to the row's cells (the first one included, without the backticks).
std::map<std::string, std::vector<std::string>> TableRows(const std::string& text) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 4 || line.compare(0, 3, "| `") != 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|' && line[i - 1] != '\\') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    for (std::string& c : cells) {
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
    }
    const std::string& first = cells.front();
    if (first.size() < 2 || first.back() != '`' || first.find('`', 1) != first.size() - 1) continue;
    const std::string key = first.substr(1, first.size() - 2);
    cells.front() = key;
    rows[key] = cells;
  }
  return rows;
}

template <typename Map>
std::set<std::string> KeysOf(const Map& m) {
  std::set<std::string> s;
  for (const auto& kv : m) s.insert(kv.first);
  return s;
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

TEST(DslDocs, KeysTableEqualsTheSchema) {
  // The "Keys" section's tables (the keys and the endpoint forms) list exactly the schema's
  // keys, and a key with a default gives it in its default column (endpoints: in the row).
  const std::string keys = Section(ReadDocs(), "## Keys");
  ASSERT_FALSE(keys.empty()) << "docs/dsl.md has no '## Keys' section";
  const auto rows = TableRows(keys);
  std::set<std::string> schema;
  for (const SchemaKey& k : ProblemSchema()) schema.insert(k.path);
  for (const std::string& k : schema)
    EXPECT_TRUE(rows.count(k)) << "docs/dsl.md's key table has no row `" << k << "`";
  for (const std::string& k : KeysOf(rows))
    EXPECT_TRUE(schema.count(k)) << "docs/dsl.md's key table has a row `" << k
                                 << "` that is not a key of dsl/problem_schema.cc";
  for (const SchemaKey& k : ProblemSchema()) {
    if (k.default_value.empty() || !rows.count(k.path)) continue;
    const std::vector<std::string>& row = rows.at(k.path);
    const std::string where = row.size() >= 4 ? row[2] : row.back() + " " + row[1];
    EXPECT_NE(where.find(k.default_value), std::string::npos)
        << "`" << k.path << "`: the docs give the default '" << where << "', the schema '"
        << k.default_value << "'";
  }
}

TEST(DslDocs, EachCostTermsOptionTableEqualsTheRegistry) {
  const std::string docs = ReadDocs();
  const costs::CostRegistry& registry = costs::CostRegistry::Builtin();
  for (const std::string& name : registry.Names()) {
    const auto rows = TableRows(Section(docs, "### `" + name + "`"));
    std::set<std::string> options;
    for (const costs::OptionSpec& o : registry.Find(name)->options) options.insert(o.key);
    EXPECT_EQ(KeysOf(rows), options) << "the option table of `" << name << "` in docs/dsl.md";
    for (const costs::OptionSpec& o : registry.Find(name)->options) {
      if (!rows.count(o.key) || rows.at(o.key).size() < 4) continue;
      EXPECT_NE(rows.at(o.key)[2].find(o.default_value), std::string::npos)
          << name << "." << o.key << ": the docs' default '" << rows.at(o.key)[2]
          << "', the registry's '" << o.default_value << "'";
    }
  }
}

TEST(DslDocs, SourcesTableEqualsTheSourceRegistry) {
  // `invoc list sources` prints the registry; docs/dsl.md's "Sources" table lists the same
  // names, each with the commands that read it.
  const auto rows = TableRows(Section(ReadDocs(), "### Sources"));
  const SourceRegistry& registry = SourceRegistry::Builtin();
  const std::vector<std::string> names = registry.Names();
  EXPECT_EQ(KeysOf(rows), std::set<std::string>(names.begin(), names.end()))
      << "docs/dsl.md's '### Sources' table against dsl/source_registry.cc";
  for (const SourceInfo& s : registry.All()) {
    if (!rows.count(s.name)) continue;
    EXPECT_EQ(rows.at(s.name).back(), s.commands) << "read by, of `" << s.name << "`";
  }
}

TEST(DslDocs, SchemesTableEqualsTheCore) {
  // The scheme row of the key table names every scheme with its order.
  const auto rows = TableRows(Section(ReadDocs(), "## Keys"));
  ASSERT_TRUE(rows.count("discretization.scheme"));
  const std::string& meaning = rows.at("discretization.scheme").back();
  for (const std::string& s : core::SchemeNames()) {
    const std::string order = "order " + std::to_string(core::SchemeOrder(core::ParseScheme(s)));
    const std::size_t at = meaning.find("`" + s + "`");
    ASSERT_NE(at, std::string::npos) << s;
    // Its own parenthesis: up to the next scheme's name.
    const std::string own = meaning.substr(at, meaning.find('`', at + s.size() + 2) - at);
    EXPECT_NE(own.find(order), std::string::npos) << s << ": " << order << " in '" << own << "'";
  }
}

TEST(DslDocs, DefaultNormalisationIsStated) {
  const std::string docs = ReadDocs();
  EXPECT_NE(docs.find("reference: auto"), std::string::npos);
  EXPECT_NE(docs.find("minimum-jerk"), std::string::npos);
  EXPECT_NE(docs.find("inverse kinematics"), std::string::npos);
}

}  // namespace
}  // namespace invoc::dsl
