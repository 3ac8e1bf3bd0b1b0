#include "dsl/model_catalog.h"

#include <algorithm>
#include <filesystem>

#include "dsl/model_loader.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {

std::vector<ModelEntry> ShippedModels() {
  namespace fs = std::filesystem;
  std::vector<ModelEntry> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(ModelDirectory(), ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    ModelEntry m;
    m.path = entry.path().string();
    m.name = entry.path().stem().string();
    try {
      const YAML::Node root = LoadYamlFile(m.path);
      if (root.IsMap() && root["name"] && root["name"].IsScalar()) m.name = root["name"].Scalar();
      if (root.IsMap() && root["description"] && root["description"].IsScalar())
        m.description = root["description"].Scalar();
    } catch (const std::exception& e) {
      m.description = std::string("(unreadable: ") + e.what() + ")";
    }
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(),
            [](const ModelEntry& a, const ModelEntry& b) { return a.name < b.name; });
  return out;
}

}  // namespace invoc::dsl
