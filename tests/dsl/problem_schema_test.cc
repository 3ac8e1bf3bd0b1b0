// The schema (dsl/problem_schema.cc) as the single source of the problem file's defaults and
// ranges: every typed default is what the parser leaves in the spec for a file without that
// key, its documented text spells the same value, and the parser's range checks are the table's
// (the boundary accepted, the next value refused with the range's message, code and key).
#include "dsl/problem_schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>

#include "dsl/problem_loader.h"

namespace invoc::dsl {
namespace {

const std::string kRoot = INVOC_SOURCE_DIR;

// Every section present, none of the typed keys given (the goal by position without `point`,
// one expression bounded above only and one below only, a plane without `point`, a duration
// map without `free`).
const char* const kMinimal = R"(model: planar-2link
discretization: { duration: { min: 0.5, max: 2.0 } }
task:
  start: { q: [0.3, 1.9] }
  goal:  { position: [0.3, 0.3, 0.0] }
costs: [hand_jerk]
bounds:
  planes: [ { normal: [0, 1, 0], offset: -1 } ]
  expressions:
    - { expression: "q1", upper: 1 }
    - { expression: "q2", lower: 0 }
solver: {}
source: { tracking: { file: data/planar-reach.csv } }
identify: {}
transfer: {}
)";

// identify.trim as a map without its keys: the options' defaults (trim itself is then on).
const char* const kTrim = R"(model: planar-2link
discretization: { duration: 1.0 }
costs: [hand_jerk]
identify: { trim: { rule: speed } }
)";

const char* const kRobot = R"(model: icub-arm
discretization: { duration: 1.0 }
costs: [hand_jerk]
source: { icub: { goal: [-0.30, 0.10, 0.12] } }
)";

/// A value of the spec as the schema types it.
using Getter = std::function<SchemaValue(const ProblemSpec&)>;

SchemaValue Num(double v) {
  SchemaValue s;
  s.kind = SchemaValue::Kind::kNumber;
  s.number = v;
  return s;
}
SchemaValue Int(int v) {
  SchemaValue s = Num(v);
  s.kind = SchemaValue::Kind::kInteger;
  return s;
}
SchemaValue Bool(bool v) {
  SchemaValue s;
  s.kind = SchemaValue::Kind::kBool;
  s.boolean = v;
  return s;
}
SchemaValue Str(const std::string& v) {
  SchemaValue s;
  s.kind = SchemaValue::Kind::kString;
  s.text = v;
  return s;
}

/// Where each typed key's value lands in the spec (the parser's mapping, written independently).
const std::map<std::string, Getter>& Getters() {
  static const std::map<std::string, Getter> g = {
      {"discretization.intervals", [](const ProblemSpec& s) { return Int(s.intervals); }},
      {"discretization.scheme",
       [](const ProblemSpec& s) { return Str(core::SchemeName(s.scheme)); }},
      {"discretization.duration.free", [](const ProblemSpec& s) { return Bool(s.duration_free); }},
      {"task.start.point", [](const ProblemSpec& s) { return Str(s.goal->point); }},
      {"regularization", [](const ProblemSpec& s) { return Num(s.regularization); }},
      {"bounds.joints", [](const ProblemSpec& s) { return Bool(s.joint_bounds); }},
      {"bounds.velocities", [](const ProblemSpec& s) { return Bool(s.velocity_bounds); }},
      {"bounds.torques", [](const ProblemSpec& s) { return Bool(s.limits.torques); }},
      {"bounds.planes.point", [](const ProblemSpec& s) { return Str(s.limits.planes.at(0).point); }},
      {"bounds.expressions.lower",
       [](const ProblemSpec& s) { return Num(s.constraint_expressions.at(0).lower); }},
      {"bounds.expressions.upper",
       [](const ProblemSpec& s) { return Num(s.constraint_expressions.at(1).upper); }},
      {"bounds.expressions.from",
       [](const ProblemSpec& s) { return Num(s.constraint_expressions.at(0).from); }},
      {"bounds.expressions.to",
       [](const ProblemSpec& s) { return Num(s.constraint_expressions.at(0).to); }},
      {"solver.print_level", [](const ProblemSpec& s) { return Int(s.solver.print_level); }},
      {"source.tracking.format", [](const ProblemSpec& s) { return Str(s.source->format); }},
      {"source.tracking.length_unit",
       [](const ProblemSpec& s) { return Str(s.source->length_unit); }},
      {"source.tracking.time_unit", [](const ProblemSpec& s) { return Str(s.source->time_unit); }},
      {"identify.method", [](const ProblemSpec& s) { return Str(s.identify->method); }},
      {"identify.distance", [](const ProblemSpec& s) { return Str(s.identify->distance); }},
      {"identify.match_elbow", [](const ProblemSpec& s) { return Bool(s.identify->match_elbow); }},
      {"identify.max_evaluations",
       [](const ProblemSpec& s) { return Int(s.identify->max_evaluations); }},
      {"identify.initial_weights",
       [](const ProblemSpec& s) { return Str(s.identify->initial_weights); }},
      {"identify.path_fit_degree",
       [](const ProblemSpec& s) { return Int(s.identify->path_fit_degree); }},
      {"identify.smoothing", [](const ProblemSpec& s) { return Int(s.identify->smoothing); }},
      {"identify.smoothing_rest_ends",
       [](const ProblemSpec& s) { return Bool(s.identify->smoothing_rest_ends); }},
      {"identify.single_terms", [](const ProblemSpec& s) { return Bool(s.identify->single_terms); }},
      {"identify.trim", [](const ProblemSpec& s) { return Bool(s.identify->trim); }},
      {"identify.trim.fraction",
       [](const ProblemSpec& s) { return Num(s.identify->trim_options.fraction); }},
      {"identify.trim.floor_m_s",
       [](const ProblemSpec& s) { return Num(s.identify->trim_options.floor_m_s); }},
      {"identify.trim.min_duration_s",
       [](const ProblemSpec& s) { return Num(s.identify->trim_options.min_duration_s); }},
      {"identify.trim.smoothing_s",
       [](const ProblemSpec& s) { return Num(s.identify->trim_options.smoothing_s); }},
      {"identify.trim.back_to_minimum",
       [](const ProblemSpec& s) { return Bool(s.identify->trim_options.back_to_minimum); }},
      {"transfer.rate", [](const ProblemSpec& s) { return Num(s.transfer->rate); }},
      {"transfer.kp", [](const ProblemSpec& s) { return Num(s.transfer->kp); }},
      {"transfer.duration",
       [](const ProblemSpec& s) { return Str(s.transfer->free_duration ? "free" : "fixed"); }},
      {"transfer.time_weight", [](const ProblemSpec& s) { return Num(s.transfer->time_weight); }},
      {"transfer.max_duration", [](const ProblemSpec& s) { return Num(s.transfer->max_duration); }},
      {"transfer.velocity_margin",
       [](const ProblemSpec& s) { return Num(s.transfer->velocity_margin); }},
      {"transfer.joint_margin", [](const ProblemSpec& s) { return Num(s.transfer->joint_margin); }},
      {"transfer.settle", [](const ProblemSpec& s) { return Num(s.transfer->settle); }},
      {"source.robot.human.model",
       [](const ProblemSpec& s) { return Str(s.source->robot->human_model); }},
  };
  return g;
}

void ExpectSame(const SchemaValue& table, const SchemaValue& parsed, const std::string& path) {
  ASSERT_EQ(static_cast<int>(parsed.kind), static_cast<int>(table.kind)) << path;
  EXPECT_EQ(parsed.number, table.number) << path;  // exact: the same double, copied
  EXPECT_EQ(parsed.boolean, table.boolean) << path;
  EXPECT_EQ(parsed.text, table.text) << path;
}

TEST(ProblemSchema, EveryTypedDefaultIsTheParsersValueForAFileWithoutTheKey) {
  const ProblemSpec minimal = ParseProblem(kMinimal, "minimal.yaml", kRoot);
  const ProblemSpec robot = ParseProblem(kRobot, "robot.yaml", kRoot);
  const ProblemSpec trim = ParseProblem(kTrim, "trim.yaml", kRoot);
  int typed = 0;
  for (const SchemaKey& k : ProblemSchema()) {
    if (k.value.kind == SchemaValue::Kind::kNone) continue;
    ++typed;
    const auto it = Getters().find(k.path);
    ASSERT_NE(it, Getters().end()) << k.path << " has a typed default but no getter here";
    const bool is_robot = k.path.rfind("source.robot.", 0) == 0;
    const bool is_trim = k.path.rfind("identify.trim.", 0) == 0;
    ExpectSame(k.value, it->second(is_robot ? robot : is_trim ? trim : minimal), k.path);
  }
  EXPECT_EQ(typed, static_cast<int>(Getters().size()));  // no getter of a key without a default
}

TEST(ProblemSchema, TheTrimDefaultsAreTheOnsetDetectorsOwn) {
  // problems/ keeps its own defaults for callers without a file; the two must not drift.
  const problems::MotionOnsetOptions o;
  EXPECT_EQ(DefaultNumber("identify.trim.fraction"), o.fraction);
  EXPECT_EQ(DefaultNumber("identify.trim.floor_m_s"), o.floor_m_s);
  EXPECT_EQ(DefaultNumber("identify.trim.min_duration_s"), o.min_duration_s);
  EXPECT_EQ(DefaultNumber("identify.trim.smoothing_s"), o.smoothing_s);
  EXPECT_EQ(DefaultBool("identify.trim.back_to_minimum"), o.back_to_minimum);
}

TEST(ProblemSchema, TheDocumentedTextOfATypedDefaultIsItsValue) {
  for (const SchemaKey& k : ProblemSchema()) {
    const std::string& text = k.default_value;
    switch (k.value.kind) {
      case SchemaValue::Kind::kNone:
        break;
      case SchemaValue::Kind::kNumber:
      case SchemaValue::Kind::kInteger: {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);  // "-inf", "+inf" read as ∓∞
        EXPECT_TRUE(!text.empty() && *end == '\0') << k.path << ": '" << text << "'";
        EXPECT_EQ(v, k.value.number) << k.path << ": '" << text << "'";
        break;
      }
      case SchemaValue::Kind::kBool:
        // As the parser reads a bool (true/false, or off for identify.trim).
        EXPECT_EQ(k.value.boolean, text == "true" || text == "on") << k.path;
        EXPECT_TRUE(text == "true" || text == "false" || text == "on" || text == "off") << k.path;
        break;
      case SchemaValue::Kind::kString:
        EXPECT_EQ(text, k.value.text) << k.path;
        break;
    }
  }
}

/// The error of parsing `text` ("" and a failure when there is none).
InputError ErrorOf(const std::string& text) {
  try {
    ParseProblem(text, "test.yaml", kRoot);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, 0, "");
}

const char* const kPlanar = R"(model: planar-2link
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs: [hand_jerk]
)";

TEST(ProblemSchema, TheParsersRangesAreTheTables) {
  // Each key: a section line with the value at its boundary (accepted) and just beyond it.
  struct Case {
    std::string path, inside, outside;
  };
  const Case cases[] = {
      {"discretization.intervals", "10000", "10001"}, {"discretization.intervals", "1", "0"},
      {"regularization", "0", "-1e-12"},               {"solver.print_level", "12", "13"},
      {"solver.max_iter", "0", "-1"},                  {"solver.max_cpu_time", "1e-9", "0"},
      {"identify.path_fit_degree", "40", "41"},        {"identify.max_evaluations", "1", "0"},
      {"transfer.time_weight", "1e6", "1.000001e6"},   {"transfer.velocity_margin", "0", "1"},
      {"transfer.joint_margin", "0", "-1e-12"},
  };
  for (const Case& c : cases) {
    const std::string section = c.path.substr(0, c.path.find('.'));
    const std::string key = c.path.substr(section.size() + (c.path == section ? 0 : 1));
    auto file = [&](const std::string& v) {
      return std::string(kPlanar) +
             (c.path == section ? section + ": " + v : section + ": { " + key + ": " + v + " }") +
             "\n";
    };
    EXPECT_NO_THROW(ParseProblem(file(c.inside), "test.yaml", kRoot)) << c.path << " " << c.inside;
    const InputError e = ErrorOf(file(c.outside));
    EXPECT_EQ(e.message(), c.path + ": " + RangeOf(c.path).message) << c.path;
    EXPECT_EQ(e.code(), ErrorCode::kOutOfRange) << c.path;
    EXPECT_EQ(e.key(), c.path);
    EXPECT_EQ(e.line(), 6) << e.what();  // the value's line
  }
}

TEST(ProblemSchema, ErrorsCarryTheirCodeAndKey) {
  struct Case {
    std::string tail;
    ErrorCode code;
    std::string key;
  };
  const Case cases[] = {
      {"discretization: { intervalz: 10 }", ErrorCode::kUnknownKey, "discretization.intervalz"},
      {"identify: { method: kktt }", ErrorCode::kUnknownName, "identify.method"},
      {"discretization: { intervals: ten }", ErrorCode::kBadType, "discretization.intervals"},
      {"bounds: { joints: maybe }", ErrorCode::kBadType, "bounds.joints"},
  };
  for (const Case& c : cases) {
    const InputError e = ErrorOf(std::string(kPlanar) + c.tail + "\n");
    EXPECT_EQ(e.code(), c.code) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
  }
  const InputError missing = ErrorOf("model: planar-2link\n");
  EXPECT_EQ(missing.code(), ErrorCode::kMissingKey) << missing.what();
  EXPECT_EQ(missing.key(), "costs");
  EXPECT_STREQ(ErrorCodeName(ErrorCode::kOutOfRange), "out-of-range");
  const InputError syntax = ErrorOf("model: [planar-2link\n");
  EXPECT_EQ(syntax.code(), ErrorCode::kSyntax) << syntax.what();
}

TEST(ProblemSpecKeys, AKeyPathIsPlacedAtItsKeyAndAnUnreachableGoalCarriesIt) {
  const ProblemSpec spec = ParseProblem(std::string(kPlanar) + "regularization: 1e-3\n",
                                        "test.yaml", kRoot);
  // kPlanar: the goal's map `{ q: ... }` on line 4 at column 10, the start's on line 3, the task's
  // block map where its first key is (line 3), the costs' list entry on line 5 at column 9.
  EXPECT_EQ(spec.WhereOf("task.goal").line, 4);
  EXPECT_EQ(spec.WhereOf("task.goal").column, 10);
  EXPECT_EQ(spec.WhereOf("task.goal.q").line, 4);
  EXPECT_EQ(spec.WhereOf("task.start").line, 3);
  EXPECT_EQ(spec.WhereOf("task").line, 3);
  EXPECT_EQ(spec.WhereOf("costs.hand_jerk").line, 5);
  EXPECT_EQ(spec.WhereOf("costs.hand_jerk").column, 9);
  EXPECT_EQ(spec.WhereOf("costs.hand_jerkx").line, 1);  // no such term: the root
  EXPECT_EQ(spec.WhereOf("bounds.planes").line, 1);     // no bounds block: the root
  const InputError e = spec.ErrorAtKey("costs.hand_jerk", "m");
  EXPECT_EQ(e.code(), ErrorCode::kBuild);
  EXPECT_EQ(e.key(), "costs.hand_jerk");
  EXPECT_EQ(std::string(e.what()), "test.yaml:5:9: m");

  // A goal 2 m away from the planar arm (links 0.31 m and 0.34 m, models/data/planar-2link.yaml):
  // inverse kinematics refuses it with a core::KeyError, placed at the goal's map.
  const ProblemSpec far = ParseProblem(
      "model: planar-2link\ndiscretization: { duration: 1.0 }\ntask:\n  start: { q: [0.3, 1.9] }\n"
      "  goal: { hand: [2.0, 0.0, 0.0] }\ncosts: [hand_jerk]\n",
      "far.yaml", kRoot);
  try {
    MakeReachingSpec(far, LoadProblemModel(far));
    ADD_FAILURE() << "no error for a goal out of reach";
  } catch (const InputError& err) {
    EXPECT_EQ(err.line(), 5) << err.what();
    EXPECT_EQ(err.code(), ErrorCode::kBuild);
    EXPECT_EQ(err.key(), "task.goal");
    EXPECT_EQ(err.message().rfind("task.goal: hand position (2.0000, 0.0000, 0.0000) m is out of "
                                  "reach of model planar-2link", 0),
              0u)
        << err.what();
  }
}

}  // namespace
}  // namespace invoc::dsl
