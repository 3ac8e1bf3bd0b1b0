#include "dsl/problem_loader.h"

#include "core/work_budget.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "core/key_error.h"
#include "costs/arm_symbols.h"
#include "dsl/initial_guess.h"
#include "dsl/node_expression.h"
#include "dsl/problem_schema.h"
#include "dsl/robot_source_parser.h"
#include "dsl/source_registry.h"
#include "dsl/yaml_reader.h"
#include "solvers/bilevel_nested.h"
#include "formulation/motion_resample.h"
#include "problems/motion_csv.h"
#include "problems/path_checks.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

/// Largest joint angle of an endpoint (rad): 159 turns, far beyond any joint.
constexpr double kMaxJointAngle = 1000.0;
/// Upper bound of discretization.duration (s).
constexpr double kMaxDuration = 3600.0;

Location LocationOf(const YAML::Node& n) {
  if (!n.IsDefined()) return {};
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

std::string Join(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// The parser of one file. Every check throws an InputError at the node concerned.
class ProblemParser {
 public:
  ProblemParser(std::string file, std::string directory, const costs::CostRegistry& registry)
      : file_(std::move(file)), directory_(std::move(directory)), registry_(registry) {}

  ProblemSpec Parse(const YAML::Node& root) {
    ProblemSpec spec;
    spec.file = file_;
    spec.directory = directory_;
    if (!root.IsDefined() || root.IsNull()) throw InputError(file_, 0, 0, "empty problem file");
    if (!root.IsMap()) throw Error(root, "expected a map of sections (model, task, costs, ...)");
    spec.root_where = LocationOf(root);
    CheckMapKeys(file_, root, "the problem file", SectionKeys(""));

    if (root["description"]) spec.description = String(root["description"], "description");
    ParseModel(root, &spec);
    ParseDiscretization(root["discretization"], &spec);
    ParseTask(root["task"], &spec);
    ParseCosts(RequireKey(file_, root, "the problem file", "costs"), &spec);
    if (root["regularization"])
      spec.regularization = RangedNumber(root["regularization"], "regularization");
    ParseBounds(root["bounds"], &spec);
    if (const YAML::Node g = root["initial_guess"]) {
      // A trajectory.csv or a result folder (docs/dsl.md, "Initial guesses"); read when the
      // problem is made (MakeReachingSpec), against the model and the grid.
      spec.initial_guess = Path(String(g, "initial_guess"));
      spec.initial_guess_where = LocationOf(g);
    }
    ParseSolver(root["solver"], &spec);
    ParseSource(root["source"], &spec);
    ParseIdentify(root["identify"], &spec);
    if (root["transfer"]) spec.transfer = ParseTransferBlock(file_, root["transfer"]);
    // The duration search starts at the given duration: beyond max_duration, it sets the
    // transfer's samples.
    if (spec.transfer && spec.duration && *spec.duration > spec.transfer->max_duration)
      CheckTransferBudget(file_, root["discretization"]["duration"], *spec.transfer,
                          *spec.duration);
    return spec;
  }

 private:
  InputError Error(const YAML::Node& n, const std::string& message,
                   ErrorCode code = ErrorCode::kInvalid, const std::string& key = "") const {
    return dsl::ErrorAt(file_, n, message, code, key);
  }
  InputError TypeError(const YAML::Node& n, const std::string& where,
                       const std::string& message) const {
    return Error(n, where + ": " + message, ErrorCode::kBadType, where);
  }

  /// `v` (read from `n`, labelled `where` in messages) inside the range of schema key `path`
  /// (dsl/problem_schema.cc), else "where: <the range's message>" at `n` (kOutOfRange).
  template <typename T>
  T InRange(const YAML::Node& n, const std::string& path, const std::string& where, T v) const {
    const SchemaRange& r = RangeOf(path);
    if (r.Contains(static_cast<double>(v))) return v;
    std::string message = r.message;
    if (const std::size_t at = message.find("{got}"); at != std::string::npos)
      message.replace(at, 5, n.Scalar());
    throw Error(n, where + ": " + message, ErrorCode::kOutOfRange, where);
  }
  /// A number or integer key of the schema, read and checked against its range.
  double RangedNumber(const YAML::Node& n, const std::string& path) const {
    return InRange(n, path, path, Number(n, path));
  }
  int RangedInteger(const YAML::Node& n, const std::string& path) const {
    return InRange(n, path, path, Integer(n, path));
  }

  // --- scalars ---------------------------------------------------------------------------------
  std::string String(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw TypeError(n, where, "expected a string");
    return n.Scalar();
  }
  double Number(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw TypeError(n, where, "expected a number");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
      throw TypeError(n, where, "expected a number, got '" + s + "'");
    return v;
  }
  int Integer(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw TypeError(n, where, "expected an integer");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || v > 1000000000L ||
        v < -1000000000L)
      throw TypeError(n, where, "expected an integer, got '" + s + "'");
    return static_cast<int>(v);
  }
  bool Bool(const YAML::Node& n, const std::string& where) const {
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "False" || s == "no" || s == "off") return false;
    }
    throw TypeError(n, where, "expected true or false");
  }
  std::vector<double> Numbers(const YAML::Node& n, const std::string& where,
                              int size = -1) const {
    const std::string what =
        size < 0 ? "a list of numbers" : "a list of " + std::to_string(size) + " numbers";
    if (!n.IsSequence()) throw TypeError(n, where, "expected " + what);
    if (size >= 0 && static_cast<int>(n.size()) != size)
      throw TypeError(n, where, "expected " + what + ", got " + std::to_string(n.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(Number(n[i], where + "[" + std::to_string(i) + "]"));
    return v;
  }
  std::string Enum(const YAML::Node& n, const std::string& where,
                   const std::vector<std::string>& allowed) const {
    const std::string s = String(n, where);
    if (!Contains(allowed, s))
      throw Error(n, where + ": unknown value '" + s + "' (allowed: " + Join(allowed, " | ") +
                         ")" + DidYouMean(s, allowed),
                  ErrorCode::kUnknownName, where);
    return s;
  }
  std::string Path(const std::string& p) const {
    const fs::path path(p);
    if (path.is_absolute() || directory_.empty()) return p;
    return (fs::path(directory_) / path).lexically_normal().string();
  }
  void Section(const YAML::Node& n, const std::string& where) const {
    CheckMapKeys(file_, n, where, SectionKeys(where));
  }

  // --- sections --------------------------------------------------------------------------------
  void ParseModel(const YAML::Node& root, ProblemSpec* spec) const {
    YAML::Node m = RequireKey(file_, root, "the problem file", "model");
    spec->model_where = LocationOf(m);
    if (m.IsMap()) {
      // A URDF arm with its chain: model: {urdf: FILE, base_link, tip_link[, elbow_link]}.
      CheckMapKeys(file_, m, "model", SectionKeys("model"));
      const YAML::Node urdf = RequireKey(file_, m, "model", "urdf");
      spec->urdf_base_link = String(RequireKey(file_, m, "model", "base_link"), "model.base_link");
      spec->urdf_tip_link = String(RequireKey(file_, m, "model", "tip_link"), "model.tip_link");
      if (m["elbow_link"]) spec->urdf_elbow_link = String(m["elbow_link"], "model.elbow_link");
      if (!IsUrdfPath(String(urdf, "model.urdf")))
        throw Error(urdf, "model.urdf: expected a URDF file (a name ending in .urdf)");
      m = urdf;
    }
    spec->model = String(m, "model");
    // A path (a '/' or a .yaml/.urdf suffix) relative to this file's folder, else a shipped
    // name: a file in the current folder never stands in for a shipped model.
    try {
      spec->model_path = ResolveModelPath(spec->model, directory_);
    } catch (const InputError& e) {
      throw Error(m, "model: " + e.message());
    }
    if (const YAML::Node p = root["parameters"]) {
      if (!p.IsMap()) throw Error(p, "parameters: expected a map of name: number");
      for (const auto& kv : p) {
        const std::string name = kv.first.as<std::string>();
        spec->parameters[name] = Number(kv.second, "parameters." + name);
        spec->parameter_locations[name] = LocationOf(kv.first);
      }
    }
  }

  void ParseDiscretization(const YAML::Node& d, ProblemSpec* spec) const {
    if (!d) return;
    Section(d, "discretization");
    spec->discretization_where = LocationOf(d);
    if (d["intervals"]) {
      // The NLP has O(N) variables and a KKT system of O(N) non-zeros per variable block: a
      // mistyped 1e9 would exhaust memory long before Ipopt could report anything (the range,
      // 1..10000, is the schema's; docs/formats.md, "Input limits"; the benchmarks use N ≤ 200).
      spec->intervals = RangedInteger(d["intervals"], "discretization.intervals");
      spec->intervals_where = LocationOf(d["intervals"]);
    }
    if (d["scheme"]) {
      const std::string s =
          Enum(d["scheme"], "discretization.scheme", core::SchemeNames());
      spec->scheme = core::ParseScheme(s);
    }
    if (d["duration"] && d["duration"].IsMap()) {
      ParseFreeDuration(d["duration"], spec);
    } else if (d["duration"]) {
      spec->duration_where = LocationOf(d["duration"]);
      const double t = Number(d["duration"], "discretization.duration");
      if (!(t > 0.0)) throw Error(d["duration"], "discretization.duration: must be positive (s)");
      // A reach of an hour is no reach; the bound keeps the transfer's samples (T × rate) and
      // the identify source's resampling finite.
      if (t > kMaxDuration)
        throw Error(d["duration"], "discretization.duration: at most 3600 s, got " + d["duration"].Scalar());
      spec->duration = t;
    }
  }

  // duration: {free: true, min: 0.3, max: 3.0, initial: 1.0}; free: false fixes T at initial.
  void ParseFreeDuration(const YAML::Node& d, ProblemSpec* spec) const {
    const std::string w = "discretization.duration";
    Section(d, w);
    spec->duration_where = LocationOf(d);
    const bool free = d["free"] ? Bool(d["free"], w + ".free") : DefaultBool(w + ".free");
    auto positive = [&](const char* key) {
      const YAML::Node n = RequireKey(file_, d, w, key);
      const double t = Number(n, w + "." + key);
      if (!(t > 0.0) || t > kMaxDuration)
        throw Error(n, w + "." + key + ": must be in (0, 3600] s, got " + n.Scalar());
      return t;
    };
    if (!free) {
      spec->duration = positive("initial");
      return;
    }
    const double lo = positive("min"), hi = positive("max");
    if (!(lo < hi)) throw Error(d["max"], w + ".max: must exceed min (" + d["min"].Scalar() + ")");
    // Default start: the geometric mean, the middle of [min, max] on the scale of a duration.
    const double t0 = d["initial"] ? positive("initial") : std::sqrt(lo * hi);
    if (t0 < lo || t0 > hi)
      throw Error(d["initial"], w + ".initial: must lie in [min, max] = [" + d["min"].Scalar() +
                                    ", " + d["max"].Scalar() + "]");
    spec->duration = t0;
    spec->duration_free = true;
    spec->duration_min = lo;
    spec->duration_max = hi;
  }

  EndpointSpec ParseEndpoint(const YAML::Node& e, const std::string& where) const {
    CheckMapKeys(file_, e, where, SectionKeys("task.start"));
    EndpointSpec out;
    out.where = LocationOf(e);
    const bool has_q = e["q"].IsDefined(), has_hand = e["hand"].IsDefined(),
               has_position = e["position"].IsDefined();
    const int given = has_q + has_hand + has_position;
    if (given != 1)
      throw Error(e, where + ": give exactly one of 'q' (joint angles), 'hand' (hand position) "
                             "or 'point' + 'position'");
    if (e["point"] && !has_position)
      throw Error(e["point"], where + ": 'point' goes with 'position'");
    if (has_q) {
      out.q = Numbers(e["q"], where + ".q");
      if (out.q.empty()) throw Error(e["q"], where + ".q: expected at least one joint angle");
      // No posture is a thousand radians; inverse kinematics seeded there (the goal's, from
      // the start) would lose all precision and report a reachable goal as out of reach.
      for (std::size_t i = 0; i < out.q.size(); ++i)
        if (std::abs(out.q[i]) > kMaxJointAngle)
          throw Error(e["q"][i], where + ".q[" + std::to_string(i) + "]: " +
                                     e["q"][i].Scalar() + " rad is not a joint angle (|q| <= " +
                                     std::to_string(static_cast<int>(kMaxJointAngle)) + " rad)");
      out.values = LocationOf(e["q"]);
    } else {
      const YAML::Node p = has_hand ? e["hand"] : e["position"];
      out.position = Numbers(p, where + (has_hand ? ".hand" : ".position"), 3);
      out.values = LocationOf(p);
      if (e["point"]) out.point = String(e["point"], where + ".point");
    }
    return out;
  }

  void ParseTask(const YAML::Node& t, ProblemSpec* spec) const {
    if (!t) return;
    Section(t, "task");
    spec->task_where = LocationOf(t);
    spec->start = ParseEndpoint(RequireKey(file_, t, "task", "start"), "task.start");
    spec->goal = ParseEndpoint(RequireKey(file_, t, "task", "goal"), "task.goal");
  }

  void CheckTermName(const YAML::Node& key, const std::string& name) const {
    if (registry_.Find(name)) return;
    const auto names = registry_.Names();
    throw Error(key, "unknown cost term '" + name + "'" + DidYouMean(name, names) +
                         " (known terms: " + Join(names) + ")",
                ErrorCode::kUnknownName, "costs." + name);
  }

  std::string Axes(const YAML::Node& n, const std::string& where) const {
    std::string axes;
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string a = String(n[i], where + "[" + std::to_string(i) + "]");
        if (a.size() != 1) throw Error(n[i], where + ": expected axis letters x, y, z");
        axes += a;
      }
    } else if (n.IsScalar()) {
      axes = n.Scalar();
    } else {
      throw Error(n, where + ": expected axes as a list [x, y] or a string \"xy\"");
    }
    if (axes.empty()) throw Error(n, where + ": expected at least one axis");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const char c = axes[i];
      if (c != 'x' && c != 'y' && c != 'z')
        throw Error(n, where + ": unknown axis '" + std::string(1, c) + "' (allowed: x, y, z)");
      if (axes.find(c) != i)
        throw Error(n, where + ": axis '" + std::string(1, c) + "' given twice");
    }
    return axes;
  }

  /// Where the text of a scalar begins: a quoted scalar's mark is its quote.
  static Location TextLocation(const YAML::Node& n) {
    Location l = LocationOf(n);
    if (l.line > 0 && n.Tag() == "!") ++l.column;
    return l;
  }

  /// A user-defined term, `NAME: {expression: TEXT[, weight, reference, at]}`; the expression is
  /// compiled against the model in CheckAgainstModel and MakeReachingSpec.
  CostSpec ParseUserTerm(const YAML::Node& key, const std::string& name,
                         const YAML::Node& options) const {
    const std::string where = "costs." + name;
    if (registry_.Find(name))
      throw Error(key, where + ": '" + name +
                           "' is a built-in term; give a user-defined term a name of its own");
    for (char c : name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        throw Error(key, where + ": a term's name takes letters, digits, '_' and '-'");
    CheckMapKeys(file_, options, where, {"expression", "weight", "reference", "at"});
    CostSpec term;
    term.name = name;
    term.where = LocationOf(key);
    const YAML::Node e = options["expression"];
    term.expression = String(e, where + ".expression");
    term.expression_where = TextLocation(e);
    if (const YAML::Node v = options["weight"]) {
      const double x = Number(v, where + ".weight");
      if (x < 0.0) throw Error(v, where + ".weight: must be >= 0");
      term.weight = x;
    }
    if (const YAML::Node v = options["reference"]; v && !(v.IsScalar() && v.Scalar() == "auto")) {
      const double x = Number(v, where + ".reference (a positive number or 'auto')");
      if (!(x > 0.0)) throw Error(v, where + ".reference: must be positive or 'auto'");
      term.reference = x;
    }
    // `at`: a point term, at a fraction of the duration as bounds.expressions' at (same range).
    if (const YAML::Node v = options["at"])
      term.at = InRange(v, "bounds.expressions.at", where + ".at", Number(v, where + ".at"));
    return term;
  }

  CostSpec ParseTerm(const YAML::Node& key, const YAML::Node& options) const {
    const std::string name = key.as<std::string>();
    if (options.IsMap() && options["expression"]) return ParseUserTerm(key, name, options);
    CheckTermName(key, name);
    CostSpec term;
    term.name = name;
    term.where = LocationOf(key);
    term.options = registry_.Defaults(name);
    if (!options.IsDefined() || options.IsNull()) return term;
    const std::string where = "costs." + name;
    const auto specs = registry_.AllOptions(name);
    std::vector<std::string> keys;
    for (const auto& o : specs) keys.push_back(o.key);
    CheckMapKeys(file_, options, where, keys);
    for (const auto& o : specs) {
      const YAML::Node v = options[o.key];
      if (!v) continue;
      const std::string w = where + "." + o.key;
      if (o.key == "weight") {
        const double x = Number(v, w);
        if (x < 0.0) throw Error(v, w + ": must be >= 0");
        term.weight = x;
      } else if (o.key == "reference") {
        if (v.IsScalar() && v.Scalar() == "auto") continue;
        const double x = Number(v, w + " (a positive number or 'auto')");
        if (!(x > 0.0)) throw Error(v, w + ": must be positive or 'auto'");
        term.reference = x;
      } else if (o.type == "number") {
        term.options.SetNumber(o.key, Number(v, w));
      } else if (o.type == "axes") {
        term.options.SetString(o.key, Axes(v, w));
      } else {
        term.options.SetString(o.key, String(v, w));
      }
    }
    return term;
  }

  void ParseCosts(const YAML::Node& c, ProblemSpec* spec) const {
    if (c.IsSequence()) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c[i].IsScalar())
          throw Error(c[i], "costs[" + std::to_string(i) +
                                "]: expected a term name (use a map for options)");
        spec->costs.push_back(ParseTerm(c[i], YAML::Node()));
      }
    } else if (c.IsMap()) {
      for (const auto& kv : c) spec->costs.push_back(ParseTerm(kv.first, kv.second));
    } else {
      throw Error(c, "costs: expected a map of term name: options, or a list of term names");
    }
    if (spec->costs.empty()) throw Error(c, "costs: expected at least one term");
    for (std::size_t i = 0; i < spec->costs.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (spec->costs[i].name == spec->costs[j].name)
          throw InputError(file_, spec->costs[i].where.line, spec->costs[i].where.column,
                           "cost term '" + spec->costs[i].name + "' given twice");
  }

  void ParseBounds(const YAML::Node& b, ProblemSpec* spec) const {
    if (!b) return;
    Section(b, "bounds");
    spec->has_bounds = true;
    spec->bounds_where = LocationOf(b);
    if (b["joints"]) spec->joint_bounds = Bool(b["joints"], "bounds.joints");
    if (b["velocities"]) spec->velocity_bounds = Bool(b["velocities"], "bounds.velocities");
    formulation::MotionLimits& limits = spec->limits;
    if (const YAML::Node v = b["velocity_limits"])
      limits.velocity = Limits(v, "bounds.velocity_limits");
    if (const YAML::Node a = b["accelerations"])
      limits.acceleration = Limits(a, "bounds.accelerations");
    if (const YAML::Node t = b["torques"]) {
      limits.torques = t.IsSequence() || Bool(t, "bounds.torques");
      if (t.IsSequence()) limits.torque = Limits(t, "bounds.torques");
    }
    if (const YAML::Node planes = b["planes"]) {
      if (!planes.IsSequence())
        throw Error(planes, "bounds.planes: expected a list of {point, normal, offset}");
      for (std::size_t i = 0; i < planes.size(); ++i) {
        const YAML::Node pl = planes[i];
        const std::string where = "bounds.planes[" + std::to_string(i) + "]";
        if (!pl.IsMap()) throw Error(pl, where + ": expected a map {point, normal, offset}");
        CheckMapKeys(file_, pl, "bounds.planes", SectionKeys("bounds.planes"));
        formulation::PlaneLimit plane;
        plane.point = pl["point"] ? String(pl["point"], where + ".point")
                                  : DefaultString("bounds.planes.point");
        const std::vector<double> n =
            Numbers(RequireKey(file_, pl, where, "normal"), where + ".normal", 3);
        const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(norm > 0.0)) throw Error(pl["normal"], where + ".normal: must not be zero");
        for (int a = 0; a < 3; ++a) plane.normal[a] = n[a] / norm;
        plane.offset = Number(RequireKey(file_, pl, where, "offset"), where + ".offset");
        limits.planes.push_back(plane);
      }
    }
    if (const YAML::Node e = b["expressions"]) ParseExpressionConstraints(e, spec);
  }

  /// `bounds.expressions`: [{expression, lower | upper | equal, name}].
  void ParseExpressionConstraints(const YAML::Node& list, ProblemSpec* spec) const {
    if (!list.IsSequence())
      throw Error(list, "bounds.expressions: expected a list of {expression, lower, upper}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node c = list[i];
      const std::string where = "bounds.expressions[" + std::to_string(i) + "]";
      if (!c.IsMap()) throw Error(c, where + ": expected a map {expression, lower, upper}");
      CheckMapKeys(file_, c, "bounds.expressions", SectionKeys("bounds.expressions"));
      ExpressionConstraintSpec out;
      const YAML::Node e = RequireKey(file_, c, where, "expression");
      out.expression = String(e, where + ".expression");
      out.expression_where = TextLocation(e);
      out.where = LocationOf(c);
      out.name = c["name"] ? String(c["name"], where + ".name") : where;
      if (c["equal"]) {
        if (c["lower"] || c["upper"])
          throw Error(c["equal"], where + ": give either equal or lower/upper");
        if (c["equal"].IsSequence()) {
          // A vector expression (a via-point's position): one equality per component.
          for (std::size_t j = 0; j < c["equal"].size(); ++j)
            out.equal_vector.push_back(
                Number(c["equal"][j], where + ".equal[" + std::to_string(j) + "]"));
          if (out.equal_vector.empty()) throw Error(c["equal"], where + ".equal: an empty list");
        } else {
          out.lower = out.upper = Number(c["equal"], where + ".equal");
        }
      } else {
        if (c["lower"]) out.lower = Number(c["lower"], where + ".lower");
        if (c["upper"]) out.upper = Number(c["upper"], where + ".upper");
        if (!c["lower"] && !c["upper"])
          throw Error(c, where + ": expected lower, upper or equal");
        if (!(out.lower <= out.upper))
          throw Error(c, where + ": lower must not exceed upper");
      }
      // Where in time (fractions of the duration): a point, a window, or (neither) every node.
      auto fraction = [&](const char* key) {
        const std::string w = where + "." + key;
        return InRange(c[key], std::string("bounds.expressions.") + key, w, Number(c[key], w));
      };
      if (c["at"]) {
        if (c["from"] || c["to"]) throw Error(c["at"], where + ": give either at or from/to");
        out.at = fraction("at");
      }
      if (c["from"]) out.from = fraction("from");
      if (c["to"]) out.to = fraction("to");
      if (!(out.from <= out.to)) throw Error(c["to"], where + ": 'to' must not precede 'from'");
      spec->constraint_expressions.push_back(out);
    }
  }

  /// A per-joint list of limits: numbers > 0, or .inf (none for that joint).
  std::vector<double> Limits(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence())
      throw Error(n, where + ": expected a list of limits, one per active joint (.inf: none)");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      const std::string s = n[i].IsScalar() ? n[i].Scalar() : "";
      if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "inf") {
        v.push_back(core::kInf);
        continue;
      }
      const double x = Number(n[i], at);
      if (!(x > 0.0)) throw Error(n[i], at + ": a limit must be > 0 (.inf: none)");
      v.push_back(x);
    }
    return v;
  }

  void ParseSolver(const YAML::Node& s, ProblemSpec* spec) const {
    if (!s) return;
    Section(s, "solver");
    if (const YAML::Node ip = s["ipopt"])
      spec->solver.ipopt = ParseIpoptOptions(file_, ip, "solver.ipopt");
    if (s["max_iter"]) spec->solver.max_iter = RangedInteger(s["max_iter"], "solver.max_iter");
    if (s["max_cpu_time"])
      spec->solver.max_cpu_time = RangedNumber(s["max_cpu_time"], "solver.max_cpu_time");
    if (s["max_wall_time"])
      spec->solver.max_wall_time = RangedNumber(s["max_wall_time"], "solver.max_wall_time");
    if (s["print_level"])
      spec->solver.print_level = RangedInteger(s["print_level"], "solver.print_level");
  }

  void ParseSource(const YAML::Node& s, ProblemSpec* spec) const {
    if (!s) return;
    if (!s.IsMap() || s.size() != 1)
      throw Error(s, "source: expected exactly one source kind (" + Join(SourceKinds(), " | ") +
                         ")");
    const auto kv = *s.begin();
    const std::string kind = kv.first.as<std::string>();
    if (!Contains(SourceKinds(), kind))
      throw Error(kv.first, "source: unknown kind '" + kind + "' (allowed: " +
                                Join(SourceKinds(), " | ") + ")" + DidYouMean(kind, SourceKinds()));
    SourceSpec src;
    src.kind = kind;
    src.where = LocationOf(kv.first);
    if (kind == "robot" || kind == "icub") {  // transfer: dsl/robot_source_loader.cc
      src.robot = ParseRobotSource(file_, directory_, kind, kv.second, registry_, &spec->costs);
      spec->source = src;
      return;
    }
    const YAML::Node t = kv.second;
    Section(t, "source.tracking");
    const YAML::Node f = RequireKey(file_, t, "source.tracking", "file");
    src.file = Path(String(f, "source.tracking.file"));
    src.file_where = LocationOf(f);
    // A regular file: a FIFO or a device would block or never end the read.
    if (const std::string why = problems::NotRegularFileReason(src.file); !why.empty())
      throw Error(f, "source.tracking.file: " + (why == "no such file"
                                                     ? "no such file '" + src.file + "'"
                                                     : "'" + src.file + "' " + why));
    if (t["format"]) src.format = Enum(t["format"], "source.tracking.format", TrackingFormats());
    if (const YAML::Node c = t["columns"]) {
      Section(c, "source.tracking.columns");
      ColumnMapSpec map;
      map.where = LocationOf(c);
      if (c["time"]) map.time = String(c["time"], "source.tracking.columns.time");
      map.hand = Names(RequireKey(file_, c, "source.tracking.columns", "hand"),
                       "source.tracking.columns.hand", 3);
      if (c["elbow"]) map.elbow = Names(c["elbow"], "source.tracking.columns.elbow", 3);
      if (src.format != "csv")
        throw Error(c, "source.tracking.columns: a column map goes with format csv");
      src.columns = map;
    }
    if (src.format == "tum-kitchen") {
      // The TUM keys as a cluster file's (dsl/source_registry.h: one parser); the recording
      // is read by the source registry's loader (dsl::LoadSourceRecording).
      NodeReader reader(file_, directory_);
      ParseTumKitchenKeys(reader, t, "source.tracking", &src.tum);
      if (const YAML::Node g = t["segment"]) {
        src.segment = String(g, "source.tracking.segment");
        src.segment_where = LocationOf(g);
      }
      spec->source = src;
      return;
    }
    for (const char* k : {"segment", "joints", "heading", "segmentation", "label", "label_column",
                          "speed", "min_duration", "shoulder_origin", "rest_window"})
      if (t[k])
        throw Error(t[k], std::string("source.tracking.") + k + ": only with format tum-kitchen");
    if (t["length_unit"])
      src.length_unit = Enum(t["length_unit"], "source.tracking.length_unit", LengthUnits());
    if (t["time_unit"])
      src.time_unit = Enum(t["time_unit"], "source.tracking.time_unit", TimeUnits());
    if (t["rate"]) {
      src.rate = Number(t["rate"], "source.tracking.rate");
      if (!(src.rate > 0.0)) throw Error(t["rate"], "source.tracking.rate: must be positive (Hz)");
      if (src.rate > 100000.0)
        throw Error(t["rate"], "source.tracking.rate: at most 100000 Hz, got " + t["rate"].Scalar());
    }
    spec->source = src;
  }

  std::vector<std::string> Names(const YAML::Node& n, const std::string& where, int size) const {
    const std::string what = "a list of " + std::to_string(size) + " column names";
    if (!n.IsSequence() || static_cast<int>(n.size()) != size)
      throw Error(n, where + ": expected " + what);
    std::vector<std::string> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(String(n[i], where + "[" + std::to_string(i) + "]"));
    return v;
  }

  void ParseIdentify(const YAML::Node& i, ProblemSpec* spec) const {
    if (!i) return;
    Section(i, "identify");
    IdentifySpec id;
    id.where = LocationOf(i);
    if (i["method"]) id.method = Enum(i["method"], "identify.method", IdentifyMethods());
    if (i["distance"]) id.distance = Enum(i["distance"], "identify.distance", DistanceMetrics());
    if (i["match_elbow"]) id.match_elbow = Bool(i["match_elbow"], "identify.match_elbow");
    if (i["lower_level_limits"])
      id.lower_level_limits = Bool(i["lower_level_limits"], "identify.lower_level_limits");
    if (i["nlopt_algorithm"])
      id.nlopt_algorithm = Enum(i["nlopt_algorithm"], "identify.nlopt_algorithm",
                                solvers::NloptAlgorithmNames());
    if (i["max_evaluations"])
      id.max_evaluations = RangedInteger(i["max_evaluations"], "identify.max_evaluations");
    if (i["max_time"]) id.max_time = RangedNumber(i["max_time"], "identify.max_time");
    if (i["path_fit_degree"])
      id.path_fit_degree = RangedInteger(i["path_fit_degree"], "identify.path_fit_degree");
    if (const YAML::Node w = i["initial_weights"]) {
      if (w.IsScalar()) {
        id.initial_weights = Enum(w, "identify.initial_weights", {"costs", "equal"});
      } else if (w.IsMap()) {
        id.initial_weights = "map";
        std::vector<std::string> names;
        for (const CostSpec& c : spec->costs) names.push_back(c.name);
        for (const auto& kv : w) {
          const std::string name = kv.first.as<std::string>();
          if (!Contains(names, name))
            throw Error(kv.first, "identify.initial_weights: '" + name +
                                      "' is not one of the cost terms (" + Join(names) + ")" +
                                      DidYouMean(name, names));
          const double x = Number(kv.second, "identify.initial_weights." + name);
          if (x < 0.0) throw Error(kv.second, "identify.initial_weights." + name + ": must be >= 0");
          id.initial_weight_map[name] = x;
        }
      } else {
        throw Error(w, "identify.initial_weights: expected costs, equal, or a map term: weight");
      }
    }
    if (i["smoothing"]) {
      id.smoothing = Integer(i["smoothing"], "identify.smoothing");
      if (id.smoothing != 0 && (id.smoothing < 5 || id.smoothing > 30))
        throw Error(i["smoothing"], "identify.smoothing: must be 0 (none) or in 5..30");
    }
    if (i["smoothing_rest_ends"])
      id.smoothing_rest_ends = Bool(i["smoothing_rest_ends"], "identify.smoothing_rest_ends");
    if (i["single_terms"]) id.single_terms = Bool(i["single_terms"], "identify.single_terms");
    if (const YAML::Node noise = i["noise"]) {
      Section(noise, "identify.noise");
      for (const char* key : {"hand_mm", "elbow_mm"}) {
        if (!noise[key]) continue;
        const double v = RangedNumber(noise[key], std::string("identify.noise.") + key);
        (key[0] == 'h' ? id.noise_hand_mm : id.noise_elbow_mm) = v;
      }
      if (id.noise_hand_mm <= 0.0)
        throw Error(noise, "identify.noise: needs hand_mm (the hand's tracker noise, mm)");
      if (id.match_elbow && id.noise_elbow_mm <= 0.0)
        throw Error(noise, "identify.noise: match_elbow needs elbow_mm too");
    }
    if (const YAML::Node trim = i["trim"]) ParseTrim(trim, &id);
    if (const YAML::Node f = i["free_ends"]) {
      // identify.free_ends: off | {tolerance: rad}.
      id.free_ends_where = LocationOf(f);
      if (f.IsScalar()) {
        if (f.Scalar() != "off" && f.Scalar() != "false")
          throw Error(f, "identify.free_ends: expected off or a map {tolerance: rad}, got '" +
                             f.Scalar() + "'");
      } else {
        Section(f, "identify.free_ends");
        if (!f["tolerance"])
          throw Error(f, "identify.free_ends: needs tolerance (rad, per joint)");
        id.free_ends_tolerance = RangedNumber(f["tolerance"], "identify.free_ends.tolerance");
      }
    }
    if (const YAML::Node p = i["prior"]) ParsePrior(p, i["noise"], *spec, &id);
    spec->identify = id;
  }

  // identify.prior: {gaussian: {mean: [w_1..w_K], sd: s}} | {dirichlet: {alpha: [α_1..α_K]}},
  // one value per cost term in the file's order; needs identify.noise (σ scales the prior
  // against the mean squared distance, docs/method.md, "MAP estimate").
  void ParsePrior(const YAML::Node& p, const YAML::Node& noise, const ProblemSpec& spec,
                  IdentifySpec* id) const {
    id->prior_where = LocationOf(p);
    Section(p, "identify.prior");
    if (p.size() != 1)
      throw Error(p, "identify.prior: expected exactly one of gaussian or dirichlet");
    if (!noise)
      throw Error(p, "identify.prior: needs identify.noise (the tracker's σ scales the prior "
                     "against the distance)");
    if (id->match_elbow && id->noise_elbow_mm != id->noise_hand_mm)
      throw Error(p, "identify.prior: with match_elbow needs noise.elbow_mm equal to hand_mm "
                     "(the distance weighs hand and elbow alike)");
    const std::size_t k = spec.costs.size();
    auto list = [&](const YAML::Node& n, const std::string& where) {
      if (!n) throw Error(p, where + ": missing");
      if (!n.IsSequence() || n.size() != k)
        throw Error(n, where + ": expected a list of " + std::to_string(k) +
                           " numbers, one per cost term");
      std::vector<double> v;
      for (std::size_t j = 0; j < n.size(); ++j)
        v.push_back(Number(n[j], where + "[" + std::to_string(j) + "]"));
      return v;
    };
    if (const YAML::Node g = p["gaussian"]) {
      Section(g, "identify.prior.gaussian");
      id->prior_kind = "gaussian";
      id->prior_mean = list(g["mean"], "identify.prior.gaussian.mean");
      double sum = 0.0;
      for (std::size_t j = 0; j < k; ++j) {
        if (id->prior_mean[j] < 0.0)
          throw Error(g["mean"][j], "identify.prior.gaussian.mean: must be >= 0 (on the simplex)");
        sum += id->prior_mean[j];
      }
      if (std::abs(sum - 1.0) > 1e-9)
        throw Error(g["mean"], "identify.prior.gaussian.mean: must sum to 1 (on the simplex), "
                               "sums to " + std::to_string(sum));
      if (!g["sd"]) throw Error(g, "identify.prior.gaussian.sd: missing");
      id->prior_sd = RangedNumber(g["sd"], "identify.prior.gaussian.sd");
    } else if (const YAML::Node d = p["dirichlet"]) {
      Section(d, "identify.prior.dirichlet");
      id->prior_kind = "dirichlet";
      id->prior_alpha = list(d["alpha"], "identify.prior.dirichlet.alpha");
      for (std::size_t j = 0; j < k; ++j)
        if (!(id->prior_alpha[j] >= 1.0) || id->prior_alpha[j] > 1e12)
          throw Error(d["alpha"][j], "identify.prior.dirichlet.alpha: must be >= 1 and <= 1e12 "
                                     "(a mode inside the simplex or on its faces)");
    } else {
      throw Error(p, "identify.prior: expected gaussian or dirichlet");
    }
  }

  // identify.trim: off | speed | {rule: speed, fraction, floor_m_s, min_duration_s, smoothing_s,
  // back_to_minimum} (problems/motion_onset.h).
  void ParseTrim(const YAML::Node& trim, IdentifySpec* id) const {
    id->trim_where = LocationOf(trim);
    // The schema's defaults (identify.trim.*), for `trim: speed` and the keys a map leaves out.
    problems::MotionOnsetOptions& o = id->trim_options;
    o.fraction = DefaultNumber("identify.trim.fraction");
    o.floor_m_s = DefaultNumber("identify.trim.floor_m_s");
    o.min_duration_s = DefaultNumber("identify.trim.min_duration_s");
    o.smoothing_s = DefaultNumber("identify.trim.smoothing_s");
    o.back_to_minimum = DefaultBool("identify.trim.back_to_minimum");
    if (trim.IsScalar()) {
      const std::string s = trim.Scalar();
      if (s == "speed" || s == "on" || s == "true") id->trim = true;
      else if (s == "off" || s == "false") id->trim = false;
      else throw Error(trim, "identify.trim: expected off, speed or a map, got '" + s + "'");
      return;
    }
    Section(trim, "identify.trim");
    id->trim = true;
    if (trim["rule"]) Enum(trim["rule"], "identify.trim.rule", {"speed"});
    if (trim["fraction"]) o.fraction = Number(trim["fraction"], "identify.trim.fraction");
    if (trim["floor_m_s"]) o.floor_m_s = Number(trim["floor_m_s"], "identify.trim.floor_m_s");
    if (trim["min_duration_s"])
      o.min_duration_s = Number(trim["min_duration_s"], "identify.trim.min_duration_s");
    if (trim["smoothing_s"])
      o.smoothing_s = Number(trim["smoothing_s"], "identify.trim.smoothing_s");
    if (trim["back_to_minimum"])
      o.back_to_minimum = Bool(trim["back_to_minimum"], "identify.trim.back_to_minimum");
    const std::string e = problems::MotionOnsetOptionsError(o);
    if (!e.empty()) {
      const std::string key = e.substr(0, e.find(':'));
      throw Error(trim[key] ? trim[key] : trim, "identify.trim." + e);
    }
  }

  std::string file_, directory_;
  const costs::CostRegistry& registry_;
};

void CheckEndpoint(const ProblemSpec& spec, const EndpointSpec& e, const std::string& where,
                   const models::ArmModel& model) {
  if (e.is_position()) {
    if (model.PointIndex(e.point) < 0) {
      std::vector<std::string> names;
      for (const auto& p : model.points) names.push_back(p.name);
      throw spec.ErrorAt(e.where, where + ": model " + model.name + " has no point '" + e.point +
                                      "'" + DidYouMean(e.point, names) + " (points: " +
                                      Join(names) + ")");
    }
    return;
  }
  const int n = model.dof();
  if (static_cast<int>(e.q.size()) != n)
    throw spec.ErrorAt(e.values, where + ".q: expected " + std::to_string(n) +
                                     " joint angles (model " + model.name + ": " +
                                     Join(model.ActiveJointNames()) + "), got " +
                                     std::to_string(e.q.size()));
}

}  // namespace

ProblemSpec ParseProblem(const std::string& yaml_text, const std::string& file_label,
                         const std::string& directory, const costs::CostRegistry& registry) {
  const YAML::Node root = LoadYamlString(yaml_text, file_label);
  return ProblemParser(file_label, directory, registry).Parse(root);
}

ProblemSpec LoadProblemFile(const std::string& path, const costs::CostRegistry& registry) {
  return ParseProblemFile(path, LoadYamlFile(path), registry);
}

ProblemSpec ParseProblemFile(const std::string& path, const YAML::Node& root,
                             const costs::CostRegistry& registry) {
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  return ProblemParser(path, dir, registry).Parse(root);
}

models::ArmModel LoadProblemModel(const ProblemSpec& spec) {
  if (IsUrdfPath(spec.model_path)) {
    if (!spec.parameters.empty())
      throw spec.ErrorAt(spec.parameter_locations.begin()->second,
                         "parameters: a URDF model has no parameters to override");
    return LoadUrdfRobot(spec);  // dsl/robot_source_loader.h
  }
  if (spec.parameters.empty()) return LoadModelFile(spec.model_path);
  // Check the override names here, so that an unknown one is reported at its key in the
  // problem file rather than in the model file.
  const models::ArmModel plain = LoadModelFile(spec.model_path);
  std::vector<std::string> names;
  for (const auto& kv : plain.parameters) names.push_back(kv.first);
  for (const auto& kv : spec.parameters) {
    if (plain.parameters.count(kv.first)) continue;
    throw spec.ErrorAt(spec.parameter_locations.at(kv.first),
                       "parameters: model " + plain.name + " has no parameter '" + kv.first +
                           "'" + DidYouMean(kv.first, names) +
                           (names.empty() ? " (it has no parameters)"
                                          : " (parameters: " + Join(names) + ")"));
  }
  // The model file is valid as shipped, so an error now comes from the overrides (a negative
  // mass, a lower limit above the upper one): report it at the override's key in this file, not
  // at a line of the model file the user did not write. One override at a time finds the cause.
  try {
    return LoadModelFile(spec.model_path, spec.parameters);
  } catch (const InputError& e) {
    std::string culprit = OverrideCulprit(spec.model_path, spec.parameters);
    if (culprit.empty()) culprit = spec.parameters.begin()->first;  // only together
    std::ostringstream value;
    value.precision(17);
    value << spec.parameters.at(culprit);
    throw spec.ErrorAt(spec.parameter_locations.at(culprit),
                       "parameters." + culprit + ": the value " + value.str() +
                           " makes model " + plain.name + " invalid: " + e.message() + " (" +
                           e.file() + ":" + std::to_string(e.line()) + ":" +
                           std::to_string(e.column()) + ")");
  }
}

double EstimateNlpBytes(int intervals, const models::ArmModel& model) {
  // intervals × the model's state per node (s = 4·dof + 2·muscle pairs variables) sets the NLP
  // and Ipopt's factorisation. Measured peak per interval (N 250..2000, 3 iterations): planar
  // 2-link (s = 8) 14 KB, human arm (s = 34) 92 KB, i.e. ≈ 1460·s + 37·s² bytes; estimated at
  // about twice that, 3000·s + 80·s², over a base of 32 MiB.
  const double state = 4.0 * model.dof() + 2.0 * model.muscles.size();
  return 32.0 * (1 << 20) + double(intervals) * (3000.0 * state + 80.0 * state * state);
}

static core::Expr CompileAt(const ProblemSpec& spec, const std::string& text, const Location& at,
                     const std::string& where, costs::ArmSymbols& symbols) {
  try {
    return CompileNodeExpression(text, symbols);
  } catch (const ExpressionError& e) {
    // Point into the expression when it sits on one line.
    const bool one_line = text.find('\n') == std::string::npos;
    throw spec.ErrorAt({at.line, at.column + (one_line ? e.column() : 0)},
                       where + ": " + e.what());
  }
}

/// A vector constraint's components, of the size of its `equal` list (InputError otherwise).
static core::ExprVector CompileVectorAt(const ProblemSpec& spec,
                                        const ExpressionConstraintSpec& c,
                                        costs::ArmSymbols& symbols) {
  core::ExprVector v;
  try {
    v = CompileNodeVectorExpression(c.expression, symbols);
  } catch (const ExpressionError& e) {
    const bool one_line = c.expression.find('\n') == std::string::npos;
    throw spec.ErrorAt({c.expression_where.line,
                        c.expression_where.column + (one_line ? e.column() : 0)},
                       c.name + ".expression: " + e.what());
  }
  if (v.size() != c.equal_vector.size())
    throw spec.ErrorAt(c.where, c.name + ": the expression has " + std::to_string(v.size()) +
                                    " components but equal lists " +
                                    std::to_string(c.equal_vector.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].is_constant())
      throw spec.ErrorAt(c.where, c.name + ": component " + std::to_string(i) +
                                      " of the expression is a constant on this model: it "
                                      "constrains nothing (pick the components, [p.x, p.y])");
  return v;
}

void CheckAgainstModel(const ProblemSpec& spec, const models::ArmModel& model,
                       const costs::CostRegistry& registry) {
  if (spec.start) CheckEndpoint(spec, *spec.start, "task.start", model);
  if (spec.goal) CheckEndpoint(spec, *spec.goal, "task.goal", model);
  // Building each integrand checks its options against the model (points, muscles); the
  // symbols are computed on demand, so this costs only what the terms need.
  costs::ArmSymbols symbols(model);
  for (const CostSpec& c : spec.costs) {
    if (!c.expression.empty()) {
      CompileAt(spec, c.expression, c.expression_where, "costs." + c.name + ".expression",
                symbols);
      continue;
    }
    const costs::CostTermInfo* info = registry.Find(c.name);
    if (!info) throw spec.ErrorAt(c.where, "unknown cost term '" + c.name + "'");
    try {
      info->integrand(symbols, c.options);
    } catch (const std::invalid_argument& e) {
      throw spec.ErrorAt(c.where, "costs." + c.name + ": " + e.what());
    }
  }
  for (const ExpressionConstraintSpec& c : spec.constraint_expressions)
    if (!c.equal_vector.empty()) {
      CompileVectorAt(spec, c, symbols);
    } else if (CompileAt(spec, c.expression, c.expression_where, c.name + ".expression", symbols)
            .is_constant())
      throw spec.ErrorAt(c.where, c.name + ": the expression '" + c.expression.substr(0, 60) +
                                      "' is a constant on this model: it constrains nothing");
  const std::string excess = core::MemoryExcess(
      EstimateNlpBytes(spec.intervals, model),
      "the NLP of " + std::to_string(spec.intervals) + " intervals of model " + model.name,
      "lower discretization.intervals");
  if (!excess.empty())
    throw spec.ErrorAt(spec.intervals_where.line ? spec.intervals_where
                       : spec.discretization_where.line ? spec.discretization_where
                                                        : spec.root_where,
                       "discretization.intervals: " + excess);
}

/// The integrand of an expression, checked against `model` here (so that an error is an
/// InputError at its place, not a failure inside ReachingProblem) and compiled again against the
/// problem's own symbols when it is built.
static std::function<core::Expr(costs::ArmSymbols&)> UserExpression(const ProblemSpec& spec,
                                                            const std::string& text,
                                                            const Location& at,
                                                            const std::string& where,
                                                            const models::ArmModel& model) {
  costs::ArmSymbols check(model);
  CompileAt(spec, text, at, where, check);
  return [spec_file = spec.file, text, at, where](costs::ArmSymbols& arm) {
    ProblemSpec context;
    context.file = spec_file;
    return CompileAt(context, text, at, where, arm);
  };
}

std::shared_ptr<const formulation::Motion> LoadInitialGuess(
    const ProblemSpec& spec, const formulation::ReachingSpec& r) {
  namespace fs = std::filesystem;
  const std::string& from = spec.initial_guess_from;
  auto fail = [&](const std::string& message) {
    return spec.initial_guess_where.line ? spec.ErrorAt(spec.initial_guess_where, from + ": " + message)
                                         : InputError(from, 0, 0, message);
  };
  std::error_code ec;
  fs::path path = spec.initial_guess;
  if (fs::is_directory(path, ec)) path /= "trajectory.csv";
  if (!fs::is_regular_file(path, ec))
    throw fail("no file " + path.string() +
               " (give a trajectory.csv or a result folder that holds one)");
  std::vector<std::string> muscles;
  for (const auto& m : r.model.muscles) muscles.push_back(m.name);
  formulation::Motion motion;
  try {
    motion = problems::ReadMotionCsv(path.string(), r.model.ActiveJointNames(), muscles);
  } catch (const problems::DataError& e) {
    throw fail(e.what());
  }
  const std::string outside = formulation::GridOutsideMotion(motion, r.duration);
  if (!outside.empty())
    throw fail(path.string() + ": " + outside +
               " (discretization.duration); a guess is interpolated, never extrapolated");
  return std::make_shared<const formulation::Motion>(std::move(motion));
}

formulation::ReachingSpec MakeReachingSpec(const ProblemSpec& spec, models::ArmModel model) {
  if (!spec.start || !spec.goal)
    throw spec.ErrorAt(spec.root_where, "the problem file: missing 'task' (start and goal)");
  if (!spec.duration)
    throw spec.ErrorAt(spec.discretization_where.line ? spec.discretization_where
                                                      : spec.root_where,
                       "discretization: missing 'duration' (s)");
  CheckEndpoint(spec, *spec.start, "task.start", model);
  CheckEndpoint(spec, *spec.goal, "task.goal", model);
  formulation::ReachingSpec r;
  r.model = std::move(model);
  const std::vector<double> w = spec.Weights();
  for (std::size_t i = 0; i < spec.costs.size(); ++i) {
    const CostSpec& c = spec.costs[i];
    r.terms.push_back({c.name, c.options, w[i], c.reference});
    if (!c.expression.empty()) r.terms.back().integrand = UserExpression(spec, c.expression,
        c.expression_where, "costs." + c.name + ".expression", r.model);
    r.terms.back().at = c.at;
  }
  auto endpoint = [](const EndpointSpec& e) {
    formulation::Endpoint out;
    out.q = e.q;
    out.position = e.position;
    out.point = e.point;
    return out;
  };
  r.start = endpoint(*spec.start);
  r.goal = endpoint(*spec.goal);
  r.duration = *spec.duration;
  r.free_duration = spec.duration_free;
  r.duration_min = spec.duration_min;
  r.duration_max = spec.duration_max;
  r.intervals = spec.intervals;
  r.scheme = spec.scheme;
  r.regularization = spec.regularization;
  r.joint_bounds = spec.joint_bounds;
  r.velocity_bounds = spec.velocity_bounds;
  r.limits = spec.limits;
  for (const ExpressionConstraintSpec& c : spec.constraint_expressions) {
    formulation::ExpressionLimit limit;
    limit.name = c.name;
    limit.lower = c.lower;
    limit.upper = c.upper;
    limit.at = c.at;
    limit.from = c.from;
    limit.to = c.to;
    if (!c.equal_vector.empty()) {
      // One equality per component, named NAME[i].
      {
        costs::ArmSymbols check(r.model);
        CompileVectorAt(spec, c, check);
      }
      for (std::size_t i = 0; i < c.equal_vector.size(); ++i) {
        formulation::ExpressionLimit component = limit;
        component.name = c.name + "[" + std::to_string(i) + "]";
        component.lower = component.upper = c.equal_vector[i];
        component.expression = [spec_file = spec.file, c, i](costs::ArmSymbols& arm) {
          ProblemSpec context;
          context.file = spec_file;
          return CompileVectorAt(context, c, arm)[i];
        };
        r.limits.expressions.push_back(std::move(component));
      }
      continue;
    }
    limit.expression =
        UserExpression(spec, c.expression, c.expression_where, c.name + ".expression", r.model);
    r.limits.expressions.push_back(std::move(limit));
  }
  for (const formulation::ExpressionLimit& limit : r.limits.expressions) {
    if (limit.everywhere()) continue;
    try {
      formulation::ExpressionLimitNodes(limit, r.intervals);
    } catch (const std::invalid_argument& e) {
      for (const ExpressionConstraintSpec& c : spec.constraint_expressions)
        if (limit.name.rfind(c.name, 0) == 0) throw spec.ErrorAt(c.where, e.what());
      throw spec.ErrorAt(spec.bounds_where, e.what());
    }
  }
  if (!spec.initial_guess.empty()) r.initial_guess = LoadInitialGuess(spec, r);
  // The postures the solve starts from (inverse kinematics of position endpoints, and of a
  // joint goal's hand for the reference motion), found here so that validate refuses an
  // unreachable goal at its key exactly where the solve would; kept in the spec, so that the
  // solve does not search them again.
  try {
    r.postures = formulation::ResolveReachPostures(r);
  } catch (const core::KeyError& e) {  // task.start or task.goal
    throw spec.ErrorAtKey(e.key(), e.what());
  } catch (const std::invalid_argument& e) {  // inverse kinematics' own: the goal's search
    throw spec.ErrorAt(spec.goal->where, e.what(), ErrorCode::kBuild, "task.goal");
  }
  return r;
}

std::vector<double> InitialWeights(const ProblemSpec& spec) {
  const IdentifySpec id = spec.identify ? *spec.identify : IdentifySpec{};
  std::vector<double> w;
  if (id.initial_weights == "equal") {
    w.assign(spec.costs.size(), 1.0 / spec.costs.size());
  } else if (id.initial_weights == "map") {
    for (const CostSpec& c : spec.costs) {
      const auto it = id.initial_weight_map.find(c.name);
      w.push_back(it == id.initial_weight_map.end() ? 0.0 : it->second);
    }
  } else {
    w = spec.Weights();
  }
  double sum = 0.0;
  for (double x : w) sum += x;
  if (!(sum > 0.0))
    throw spec.ErrorAt(id.where.line ? id.where : spec.root_where,
                       "identify.initial_weights: the initial weights sum to zero");
  for (double& x : w) x /= sum;
  return w;
}

std::map<std::string, std::string> ParseIpoptOptions(const std::string& file,
                                                     const YAML::Node& node,
                                                     const std::string& where) {
  if (!node.IsMap()) throw ErrorAt(file, node, where + ": expected a map of Ipopt option: value");
  std::map<std::string, std::string> out;
  const std::vector<std::string>& names = solvers::IpoptOptionNames();
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string w = where + "." + key;
    if (!std::binary_search(names.begin(), names.end(), key))
      throw ErrorAt(file, kv.first, w + ": unknown Ipopt option '" + key + "'" +
                                        DidYouMean(key, names));
    if (solvers::IsFileIpoptOption(key))
      throw ErrorAt(file, kv.first, w + ": " + solvers::CheckIpoptOption(key, ""));
    if (!kv.second.IsScalar())
      throw ErrorAt(file, kv.second, w + ": expected a number or a string");
    const std::string error = solvers::CheckIpoptOption(key, kv.second.Scalar());
    if (!error.empty()) throw ErrorAt(file, kv.second, w + ": " + error);
    out[key] = kv.second.Scalar();
  }
  return out;
}

const std::map<std::string, std::string>& WarmStartIpoptOptions() {
  static const std::map<std::string, std::string> options = {
      {"mu_init", "1e-9"}, {"bound_push", "1e-9"}, {"bound_frac", "1e-9"},
      {"bound_mult_init_method", "mu-based"}};
  return options;
}

solvers::IpoptSolverOptions MakeSolverOptions(const ProblemSpec& spec) {
  solvers::IpoptSolverOptions o;
  o.ipopt = spec.solver.ipopt;
  o.max_iter = spec.solver.max_iter;
  o.max_cpu_time = spec.solver.max_cpu_time;
  o.max_wall_time = spec.solver.max_wall_time;
  o.print_level = spec.solver.print_level;
  if (spec.warm_start) {
    // --warm-start: the guess is (near) a solution, so the barrier starts near its end and the
    // bound multipliers from it (docs/dsl.md, "Initial guesses"); the file's own settings win.
    for (const auto& [name, value] : WarmStartIpoptOptions()) o.ipopt.emplace(name, value);
  }
  return o;
}

}  // namespace invoc::dsl
