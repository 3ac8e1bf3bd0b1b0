// The keys of a problem file, as one table: the parser takes each section's allowed keys from it,
// and the defaults and ranges of its scalar keys (SchemaKey::value, SchemaKey::range: a default
// is written here once, the spec's members start from it); `docs/dsl.md` documents every entry
// (a test checks that), and `invoc validate` names the allowed keys of a section in its "did you
// mean" messages.
#ifndef INVOC_DSL_PROBLEM_SCHEMA_H_
#define INVOC_DSL_PROBLEM_SCHEMA_H_

#include <optional>
#include <string>
#include <vector>

namespace invoc::dsl {

/// One key of the problem-file schema. `path` is dotted from the root ("discretization.scheme");
/// `task.start.*` stands for the keys of an endpoint (start or goal), `costs.<term>.*` for the
/// options of a cost term (their table is the cost registry's, not this one).
/// The typed default of a scalar key: what the parser leaves in the spec when the key is absent.
struct SchemaValue {
  enum class Kind { kNone, kNumber, kInteger, kBool, kString };
  Kind kind = Kind::kNone;  ///< kNone: no typed default (required, absent, or not a scalar)
  double number = 0.0;      ///< kNumber and kInteger
  bool boolean = false;     ///< kBool
  std::string text;         ///< kString
};

/// The range of a number or integer key, lo <= v <= hi (< where open), and the message after
/// "KEY: " when a value lies outside; "{got}" in it stands for the value as written.
struct SchemaRange {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  std::string message;
  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

struct SchemaKey {
  SchemaKey(std::string path, std::string type, std::string default_value, std::string doc);
  std::string path;
  std::string type;           ///< "string", "number", "integer", "bool", "map", "list", ...
  /// As docs/dsl.md gives it; "" when required or absent by default. With a typed `value` it is
  /// that value's text (a test checks the two agree).
  std::string default_value;
  std::string doc;
  SchemaValue value;
  std::optional<SchemaRange> range;  ///< checked by the parser (dsl/problem_loader.cc)

  // The table's builders: a typed default (default_value becomes its text, "%g" for numbers,
  // unless `text` spells it as the docs do) and a range.
  SchemaKey& Number(double v, std::string text = std::string());
  SchemaKey& Integer(int v);
  SchemaKey& Bool(bool v, std::string text = std::string());
  SchemaKey& String(std::string v);
  /// This key with range [lo, hi] (open ends as given) and its message.
  SchemaKey& In(double lo, double hi, std::string message, bool lo_open = false,
                bool hi_open = false);
};

/// Every key of the problem file, sections before their members.
const std::vector<SchemaKey>& ProblemSchema();

/// The schema row of `path` (std::logic_error for a path not in the table: a programming error).
const SchemaKey& SchemaEntry(const std::string& path);
/// The typed default of `path` (std::logic_error unless the row has one of that kind).
double DefaultNumber(const std::string& path);  ///< number or integer rows
int DefaultInteger(const std::string& path);
bool DefaultBool(const std::string& path);
const std::string& DefaultString(const std::string& path);
/// The range of `path` (std::logic_error unless the row has one).
const SchemaRange& RangeOf(const std::string& path);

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
