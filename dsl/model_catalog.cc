#include "dsl/model_catalog.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "dsl/model_loader.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {

#ifndef INVOC_MODEL_DIR
#define INVOC_MODEL_DIR "models/data"
#endif

namespace fs = std::filesystem;

std::vector<std::string> ModelSearchPath(const std::string& model_path, const std::string& model_dir,
                                         const std::string& executable,
                                         const std::string& source_models) {
  std::vector<std::string> out;
  auto add = [&out](const std::string& folder) {
    if (!folder.empty() && std::find(out.begin(), out.end(), folder) == out.end())
      out.push_back(folder);
  };
  for (std::size_t a = 0; a <= model_path.size();) {
    const std::size_t colon = std::min(model_path.find(':', a), model_path.size());
    add(model_path.substr(a, colon - a));
    a = colon + 1;
  }
  add(model_dir);
  std::error_code ec;
  if (!executable.empty()) {
    const fs::path installed =
        (fs::path(executable).parent_path() / ".." / "share" / "invoc" / "models")
            .lexically_normal();
    if (fs::is_directory(installed, ec)) add(installed.string());
  }
  if (fs::is_directory(source_models, ec)) add(source_models);
  return out;
}

std::vector<std::string> ModelSearchPath() {
  const char* path = std::getenv("INVOC_MODEL_PATH");
  const char* dir = std::getenv("INVOC_MODEL_DIR");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux: the running binary
  return ModelSearchPath(path ? path : "", dir ? dir : "", ec ? std::string() : exe.string(),
                         INVOC_MODEL_DIR);
}

std::string FindModelFile(const std::string& name) {
  std::error_code ec;
  for (const std::string& folder : ModelSearchPath()) {
    const fs::path p = fs::path(folder) / (name + ".yaml");
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

std::vector<ModelEntry> ShippedModels() {
  std::vector<ModelEntry> out;
  std::set<std::string> seen;  // stems: an earlier folder's file hides a later one's
  std::vector<fs::directory_entry> entries;
  for (const std::string& folder : ModelSearchPath()) {
    std::error_code ec;
    std::vector<fs::directory_entry> here;
    for (const auto& entry : fs::directory_iterator(folder, ec)) here.push_back(entry);
    for (const auto& entry : here)
      if (entry.path().extension() == ".yaml" && seen.insert(entry.path().stem().string()).second)
        entries.push_back(entry);
  }
  for (const auto& entry : entries) {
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
