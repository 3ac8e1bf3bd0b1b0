#include "dsl/file_kind.h"

#include <algorithm>
#include <vector>

#include "dsl/model_loader.h"
#include "dsl/pipeline_loader.h"
#include "dsl/problem_loader.h"
#include "dsl/problem_schema.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {
namespace {

/// The top-level keys of the other kinds (dsl/source_loader.cc ParseClusterFile and
/// LoadSynthFile, dsl/pipeline_loader.cc, dsl/model_loader.cc).
std::vector<std::string> OtherKindsKeys() {
  std::vector<std::string> keys = {"title",   "description", "source",       "cluster",
                                   "model",   "problem",     "ground_truth", "identify_from",
                                   "seed",    "intervals",   "regularization", "tracker",
                                   "subjects", "motions",    "solver"};
  const std::vector<std::string>& model = ModelFileKeys();
  keys.insert(keys.end(), model.begin(), model.end());
  return keys;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// The kind of a YAML file by its top-level keys (FileOfAnyKind::kind).
std::string FileKind(const YAML::Node& root) {
  if (!root.IsMap()) return "problem";
  const std::vector<std::string> others = OtherKindsKeys();
  std::vector<std::string> problem_only;  // model, source, solver, ... are shared
  for (const std::string& k : SectionKeys(""))
    if (!Contains(others, k)) problem_only.push_back(k);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (Contains(problem_only, key) ||
        (!Contains(others, key) && !ClosestMatch(key, problem_only).empty()))
      return "problem";
  }
  if (root["problem"]) return "pipeline";
  if (root["subjects"] || root["motions"]) return "synth";
  if (root["source"]) return "cluster";
  if (root["joints"]) return "model";
  return "problem";
}

}  // namespace

FileOfAnyKind LoadFileOfAnyKind(const std::string& file) {
  FileOfAnyKind f;
  const YAML::Node root = LoadYamlFile(file);
  f.kind = FileKind(root);
  // Each loader checks its file whole, including the files it names.
  if (f.kind == "model") f.model = ParseModelFile(file, root);
  else if (f.kind == "problem") f.problem = ParseProblemFile(file, root);
  else if (f.kind == "pipeline") LoadPipelineFile(file);
  else if (f.kind == "synth") LoadSynthFile(file);
  else if (f.kind == "cluster") LoadClusterFile(file);
  return f;
}

models::ArmModel ModelOfFile(const std::string& file) {
  const std::string ext = file.size() > 5 ? file.substr(file.size() - 5) : "";
  if (ext == ".yaml" || (file.size() > 4 && file.substr(file.size() - 4) == ".yml")) {
    const YAML::Node root = LoadYamlFile(file);
    if (root.IsMap() && root["costs"]) return LoadProblemModel(LoadProblemFile(file));
  }
  return LoadModel(file);
}

}  // namespace invoc::dsl
