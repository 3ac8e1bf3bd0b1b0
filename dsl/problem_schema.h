// The keys of a problem file, as one table: the parser takes each section's allowed keys from it,
// `docs/dsl.md` documents every entry (a test checks that), and `invoc validate` names the
// allowed keys of a section in its "did you mean" messages.
#ifndef INVOC_DSL_PROBLEM_SCHEMA_H_
#define INVOC_DSL_PROBLEM_SCHEMA_H_

#include <string>
#include <vector>

namespace invoc::dsl {

/// One key of the problem-file schema. `path` is dotted from the root ("discretization.scheme");
/// `task.start.*` stands for the keys of an endpoint (start or goal), `costs.<term>.*` for the
/// options of a cost term (their table is the cost registry's, not this one).
struct SchemaKey {
  std::string path;
  std::string type;           ///< "string", "number", "integer", "bool", "map", "list", ...
  std::string default_value;  ///< "" when required or absent by default
  std::string doc;
};

/// Every key of the problem file, sections before their members.
const std::vector<SchemaKey>& ProblemSchema();

/// The allowed member keys of section `path` ("" for the root): the last path component of each
/// schema key directly below it, in table order.
std::vector<std::string> SectionKeys(const std::string& path);

/// Allowed values of the enumerated keys.
const std::vector<std::string>& IdentifyMethods();    ///< kkt, nested, nested-gradient
const std::vector<std::string>& DistanceMetrics();    ///< path, time
const std::vector<std::string>& SourceKinds();        ///< tracking, robot, icub
const std::vector<std::string>& TrackingFormats();    ///< csv, tum-kitchen
const std::vector<std::string>& LengthUnits();        ///< m, cm, mm
const std::vector<std::string>& TimeUnits();          ///< s, ms

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PROBLEM_SCHEMA_H_
