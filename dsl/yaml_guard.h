// Limits on YAML input checked before the text is turned into a YAML::Node tree (docs/formats.md,
// "Input limits"). yaml-cpp accepts three kinds of hostile text that a loader walking the tree
// cannot defend against afterwards:
//
//   - duplicate keys: yaml-cpp keeps one of them silently, so `duration: 1` then `duration: 2`
//     would run with a value the user may not have meant;
//   - alias bombs ("billion laughs"): `b: [*a, *a, ...]`, `c: [*b, *b, ...]` share nodes, so the
//     tree is small, but every walk over it (ours, a result echo) visits 10^k nodes;
//   - very large files, read whole into memory.
//
// CheckYamlText makes one event-driven pass (yaml-cpp's Parser, no tree) that finds the first
// duplicate key of any map, and counts the nodes of the document with every alias expanded:
//
//   size(scalar) = 1,  size(collection) = 1 + Σ size(child),  size(*a) = size(&a),
//
// which bounds the work of any walk over the tree. yaml-cpp's parser itself stops at 2000
// nested collections (YAML::DeepRecursion), well inside the default 8 MiB stack.
#ifndef INVOC_DSL_YAML_GUARD_H_
#define INVOC_DSL_YAML_GUARD_H_

#include <cstddef>
#include <string>

namespace invoc::dsl {

/// Input files (YAML, and JSON read as YAML) larger than this are refused unread.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;  // 16 MiB
/// Nodes of a document with its aliases expanded. The largest shipped file has ~2000.
inline constexpr double kMaxExpandedNodes = 1e6;
/// Nesting of maps and lists. The schemas nest at most ~6 deep; 100 leaves room for any
/// plausible hand-written file and bounds every recursive walk.
inline constexpr int kMaxNesting = 100;

/// Throws InputError (named `file_label`, at the offending key or alias) for: a text longer
/// than kMaxInputFileBytes, a YAML syntax error, a duplicate key ("duplicate key 'x' (first at
/// L:C)"), nesting deeper than kMaxNesting, or more than kMaxExpandedNodes nodes once aliases are
/// expanded. Only the first document is checked (the only one the loaders read).
void CheckYamlText(const std::string& text, const std::string& file_label);

/// Reads a whole input file: InputError "FILE: cannot read the file", "FILE: is a directory" or
/// "FILE: N bytes; input files are limited to 16 MiB".
std::string ReadInputFile(const std::string& path);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_YAML_GUARD_H_
