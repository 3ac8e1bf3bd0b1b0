// InputErrors (dsl/input_error.h) at YAML nodes, and "did you mean" suggestions. Shared by the
// model-file and problem-file parsers: every error a user can cause is an InputError whose what()
// reads "FILE:LINE:COL: message" (1-based line and column, as editors and compilers print them).
// Internal to dsl/: the layers above catch InputError through dsl/input_error.h.
#ifndef INVOC_DSL_YAML_ERROR_H_
#define INVOC_DSL_YAML_ERROR_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dsl/input_error.h"

namespace invoc::dsl {

/// An InputError at a YAML node (yaml-cpp marks are 0-based; a node without a mark gives 0:0).
InputError ErrorAt(const std::string& file, const YAML::Node& node, const std::string& message,
                   ErrorCode code = ErrorCode::kInvalid, const std::string& key = std::string());
InputError ErrorAt(const std::string& file, const YAML::Mark& mark, const std::string& message,
                   ErrorCode code = ErrorCode::kInvalid, const std::string& key = std::string());

/// The dotted path of `key` in section `where` ("task" + "goal": "task.goal"; key "": `where`
/// itself); a `where` that describes rather than names ("the problem file", "") gives `key`.
std::string KeyPath(const std::string& where, const std::string& key);

/// Edit distance: insertions, deletions, substitutions and adjacent transpositions count 1
/// each (optimal string alignment), so "lne" is 1 from "len".
int EditDistance(const std::string& a, const std::string& b);

/// The closest of `allowed` to `key` if it is close enough to be a plausible typo (distance at
/// most max(1, |key|/3), or a case-insensitive match), else "".
std::string ClosestMatch(const std::string& key, const std::vector<std::string>& allowed);

/// "; did you mean 'x'?" for the closest match, or "" when nothing is close.
std::string DidYouMean(const std::string& key, const std::vector<std::string>& allowed);

/// Parses a YAML file; a syntax error or an unreadable file becomes an InputError (kSyntax).
YAML::Node LoadYamlFile(const std::string& path);
/// Parses YAML text; errors are reported against `file_label`.
YAML::Node LoadYamlString(const std::string& text, const std::string& file_label);

/// Throws unless `node` is a map whose keys are all in `allowed`:
/// "unknown key 'intertia' in bodies[2]; did you mean 'inertia'?" (at the key), or
/// "bodies[2]: expected a map" (at the node). `where` names the node in messages. Codes
/// kUnknownKey and kBadType, key KeyPath(where, key).
void CheckMapKeys(const std::string& file, const YAML::Node& node, const std::string& where,
                  const std::vector<std::string>& allowed);

/// Throws "where: missing 'key'" at the map unless `node[key]` is present (kMissingKey).
YAML::Node RequireKey(const std::string& file, const YAML::Node& node, const std::string& where,
                      const std::string& key);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_YAML_ERROR_H_
