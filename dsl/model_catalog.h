// The shipped model files (models/data, or share/invoc/models of an installation): where they
// are searched, their names and one-line descriptions (`invoc list models`).
#ifndef INVOC_DSL_MODEL_CATALOG_H_
#define INVOC_DSL_MODEL_CATALOG_H_

#include <string>
#include <vector>

namespace invoc::dsl {

struct ModelEntry {
  std::string name;         ///< the file's `name:` (or its stem)
  std::string description;  ///< the file's `description:`, "" if absent
  std::string path;
};

/// Every *.yaml file in the folders of ModelSearchPath() (a stem found in an earlier folder
/// hides the same stem in a later one), sorted by name. A file that does not parse is listed
/// with the description "(unreadable: <reason>)" rather than dropped.
std::vector<ModelEntry> ShippedModels();

/// The folders searched, in this order, for a model given by name (docs/models.md, "Where
/// models are found"):
///   1. each folder of the environment variable INVOC_MODEL_PATH (colon-separated);
///   2. INVOC_MODEL_DIR (one folder; the older variable);
///   3. <the executable's folder>/../share/invoc/models, when it exists: an installed invoc
///      (`cmake --install`) finds its models beside it, wherever the prefix was moved;
///   4. the source tree's models/data compiled into the build, when it exists (a build tree).
/// An installed invoc thus never depends on the source tree, and a build tree needs no
/// installation.
std::vector<std::string> ModelSearchPath();

/// The same from explicit inputs (the rule above, testable): `model_path` and `model_dir` the
/// variables' values ("" when unset), `executable` the running program's path, `source_models`
/// the compiled-in folder. Empty entries of `model_path` are skipped.
std::vector<std::string> ModelSearchPath(const std::string& model_path, const std::string& model_dir,
                                         const std::string& executable,
                                         const std::string& source_models);

/// The file `name`.yaml in the first folder of ModelSearchPath() that has it; "" when none.
std::string FindModelFile(const std::string& name);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_MODEL_CATALOG_H_
