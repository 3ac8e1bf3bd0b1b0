#include "dsl/pipeline_loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/yaml_error.h"
#include "dsl/yaml_guard.h"
#include "problems/path_checks.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

/// A path value resolved against `directory`; must name an existing file.
std::string ExistingFile(const std::string& label, const std::string& directory,
                         const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty())
    throw ErrorAt(label, node, key + ": expected a file name");
  fs::path p(node.Scalar());
  if (p.is_relative() && !directory.empty()) p = fs::path(directory) / p;
  p = p.lexically_normal();
  if (!problems::IsRegularFile(p))
    throw ErrorAt(label, node, key + ": no such file '" + p.string() + "'");
  return p.string();
}

}  // namespace

PipelineFileSpec ParsePipelineFile(const std::string& text, const std::string& label,
                                   const std::string& directory) {
  PipelineFileSpec spec;
  spec.file = label;
  spec.directory = directory;
  spec.cluster =
      ParseClusterFile(text, label, directory, {"problem", "ground_truth", "identify_from"});
  spec.title = spec.cluster.title;
  const YAML::Node root = LoadYamlString(text, label);
  // k-medoids by default: the representatives are recorded motions (a DBA barycentre smooths
  // the paths and biases the identified weights towards the smoothest term).
  const YAML::Node c = root["cluster"] ? root["cluster"] : root["source"]["cluster"];
  if (!c || !c["method"]) spec.cluster.cluster.method = problems::ClusterMethod::kKMedoids;

  const YAML::Node p = RequireKey(label, root, "the pipeline file", "problem");
  spec.problem_file = ExistingFile(label, directory, p, "problem");
  spec.problem = LoadProblemFile(spec.problem_file);
  if (spec.problem.source)
    throw ErrorAt(label, p,
                  "problem: " + spec.problem_file +
                      " has a 'source'; in a pipeline the recorded motions are the clusters' "
                      "representatives (remove it)");
  if (root["ground_truth"])
    spec.ground_truth = ExistingFile(label, directory, root["ground_truth"], "ground_truth");
  if (const YAML::Node f = root["identify_from"]) {
    if (!f.IsScalar() || (f.Scalar() != "members" && f.Scalar() != "medoid"))
      throw ErrorAt(label, f, "identify_from: expected members or medoid");
    spec.identify_from = f.Scalar();
    const std::string method =
        spec.problem.identify ? spec.problem.identify->method : IdentifySpec{}.method;
    if (spec.identify_from == "members" && method != "kkt")
      throw ErrorAt(label, f,
                    "identify_from: members needs identify.method kkt in " + spec.problem_file +
                        " (it has " + method + "); use identify_from: medoid for the nested "
                        "methods");
  }
  return spec;
}

PipelineFileSpec LoadPipelineFile(const std::string& path) {
  const std::string text = ReadInputFile(path);
  return ParsePipelineFile(text, path, fs::path(path).parent_path().string());
}

}  // namespace invoc::dsl
