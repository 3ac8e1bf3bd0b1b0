// The shipped model files (models/data): names and one-line descriptions, for `invoc list models`.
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

/// Every *.yaml file in ModelDirectory(), sorted by name. A file that does not parse is listed
/// with the description "(unreadable: <reason>)" rather than dropped.
std::vector<ModelEntry> ShippedModels();

}  // namespace invoc::dsl

#endif  // INVOC_DSL_MODEL_CATALOG_H_
