// The layers hold (issue 14; docs/architecture.md): every `#include "folder/file.h"` in the
// library folders points downward in the layer order below, or into its own folder, and names a
// file that exists. The order is data here (kLayers), the same table as docs/architecture.md's;
// a failure names FILE:LINE, the include and the rule it breaks.
//
//   core <- models <- costs <- formulation <- problems <- dsl <- pipeline <- report <- app
//   core <- solvers <- dsl, pipeline, report, app
//
// solvers/ (Ipopt, NLopt, SuiteSparse) sits beside the chain: it uses core/ only, and only the
// layers from dsl/ up use it (dsl/ checks Ipopt options at their keys). The layers below dsl/ —
// models, costs, formulation, problems — build NLPs and data without a solver, which keeps
// them testable without Ipopt: measured on the tree of the re-cut, none of them includes
// solvers/, and this test keeps it so.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace invoc {
namespace {

namespace fs = std::filesystem;

const fs::path& Root() {
  static const fs::path root = fs::path(INVOC_SOURCE_DIR).lexically_normal();
  return root;
}

/// A library folder and the folders it may include (besides itself).
struct Layer {
  std::string folder;
  std::set<std::string> may_include;
};

// The layer order as data: each layer may include those listed, nothing else.
const std::vector<Layer> kLayers = {
    {"core", {}},
    {"models", {"core"}},
    {"costs", {"core", "models"}},
    {"formulation", {"core", "models", "costs"}},
    {"problems", {"core", "models", "costs", "formulation"}},
    {"solvers", {"core"}},
    {"dsl", {"core", "models", "costs", "formulation", "problems", "solvers"}},
    {"pipeline", {"core", "models", "costs", "formulation", "problems", "solvers", "dsl"}},
    {"report",
     {"core", "models", "costs", "formulation", "problems", "solvers", "dsl", "pipeline"}},
    {"app", {"core", "models", "costs", "formulation", "problems", "solvers", "dsl", "pipeline",
             "report"}},
};

struct Include {
  std::string file;  ///< relative to the root
  int line = 0;
  std::string target;  ///< "folder/file.h" as written
};

/// Every quoted include of a library folder's sources (subfolders such as pipeline/methods/
/// belong to their top folder).
std::vector<Include> Includes(const std::string& folder) {
  static const std::regex include(R"(^\s*#\s*include\s*"([^"]+)\")");
  std::vector<Include> found;
  const fs::path dir = Root() / folder;
  if (!fs::is_directory(dir)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc" && ext != ".in")) continue;
    std::ifstream in(entry.path());
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      std::smatch m;
      if (std::regex_search(line, m, include))
        found.push_back({entry.path().lexically_relative(Root()).generic_string(), n, m[1]});
    }
  }
  return found;
}

std::string Location(const Include& i) {
  return i.file + ":" + std::to_string(i.line) + ": #include \"" + i.target + "\"";
}

TEST(IncludeGraph, EveryIncludePointsDownTheLayers) {
  std::set<std::string> layers;
  for (const Layer& l : kLayers) layers.insert(l.folder);
  int checked = 0;
  for (const Layer& layer : kLayers) {
    for (const Include& i : Includes(layer.folder)) {
      const auto slash = i.target.find('/');
      if (slash == std::string::npos) {
        // Same-folder includes without the folder ("expr.h") would make the layer invisible.
        ADD_FAILURE() << Location(i) << ": write the folder (\"" << layer.folder << "/"
                      << i.target << "\"), as every include from the project root";
        continue;
      }
      const std::string to = i.target.substr(0, slash);
      ++checked;
      if (to == "..") {
        ADD_FAILURE() << Location(i) << ": a relative path past the folder; include from the "
                      << "root (\"folder/file.h\")";
        continue;
      }
      if (!layers.count(to)) {
        ADD_FAILURE() << Location(i) << ": " << to << "/ is not a library layer";
        continue;
      }
      if (to != layer.folder && !layer.may_include.count(to))
        ADD_FAILURE() << Location(i) << ": " << layer.folder << "/ may not include " << to
                      << "/ (layer order in docs/architecture.md: " << layer.folder
                      << " may include only its own folder and lower layers)";
    }
  }
  EXPECT_GT(checked, 300) << "the walk found too few includes: wrong root " << Root();
}

TEST(IncludeGraph, EveryIncludedFileExists) {
  // After a move (costs/ -> formulation/, app/ -> report/) an include of the old path compiles
  // only while a stale copy lingers; a generated header (app/version.h) has its .in template.
  for (const Layer& layer : kLayers) {
    for (const Include& i : Includes(layer.folder)) {
      if (i.target.find('/') == std::string::npos) continue;
      const fs::path p = Root() / i.target;
      EXPECT_TRUE(fs::is_regular_file(p) || fs::is_regular_file(p.string() + ".in"))
          << Location(i) << ": no such file";
    }
  }
}

TEST(IncludeGraph, TheTableIsAnOrder) {
  // Each layer's allowed set contains the allowed sets of the layers it may include: the table
  // is transitively closed, so it is one order (plus solvers beside the chain), not a list of
  // exceptions.
  std::map<std::string, std::set<std::string>> allowed;
  for (const Layer& l : kLayers) allowed[l.folder] = l.may_include;
  for (const Layer& l : kLayers) {
    for (const std::string& below : l.may_include) {
      ASSERT_TRUE(allowed.count(below)) << below;
      for (const std::string& further : allowed[below])
        EXPECT_TRUE(l.may_include.count(further))
            << l.folder << " may include " << below << ", which may include " << further
            << ", so " << l.folder << " should list " << further << " too";
      EXPECT_FALSE(allowed[below].count(l.folder)) << l.folder << " <-> " << below << ": a cycle";
    }
  }
}

}  // namespace
}  // namespace invoc
