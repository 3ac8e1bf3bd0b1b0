#include "dsl/node_expression.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/expression_scanner.h"
#include "formulation/reaching_problem.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {
namespace {

using core::Expr;
using core::ExprVector;

const char* const kJointPrefixes[] = {"q", "qd", "qdd", "qddd"};
const char* const kJointUnits[] = {"rad", "rad/s", "rad/s^2", "rad/s^3"};
const char* const kPointParts[] = {"pos", "vel", "acc", "jerk"};
const char* const kPointUnits[] = {"m", "m/s", "m/s^2", "m/s^3"};
const char* const kTorqueUnit = "N m";
const char* const kTorqueRateUnit = "N m/s";
const char* const kForceUnit = "N";
const char* const kForceRateUnit = "N/s";
const char* const kTimeUnit = "s";
const char* const kAngleUnit = "rad";
const char* const kFunctions[] = {"sqrt", "exp", "log", "sin", "cos", "tan", "tanh", "atan2",
                                  "norm", "sqnorm", "dot", "cross", "sum", "smooth_abs",
                                  "smooth_max", "smooth_min"};

// ---- Units (docs/dsl.md, "Units") -------------------------------------------------------------
// A value's unit is a dimension, the exponents of the base units N, m, rad, s, or one of two
// marks: free — a bare number (or pi, or a number times a dimensionless value), which takes its
// partner's unit in a sum — and unknown — anything involving a symbol without a unit (a model
// parameter), for which the check is silent.
constexpr int kBaseUnits = 4;
const char* const kBaseUnitNames[kBaseUnits] = {"N", "m", "rad", "s"};

struct Unit {
  enum Kind { kFree, kKnown, kUnknown } kind = kFree;
  std::array<double, kBaseUnits> e{};  ///< exponents (kKnown)

  static Unit Free() { return {}; }
  static Unit Unknown() { return {kUnknown, {}}; }
  static Unit Dimensionless() { return {kKnown, {}}; }
  static Unit Of(int base, double exponent) {
    Unit u{kKnown, {}};
    u.e[base] = exponent;
    return u;
  }
  bool known() const { return kind == kKnown; }
  bool dimensionless() const {
    for (double x : e)
      if (std::abs(x) > 1e-12) return false;
    return true;
  }
  bool SameDimension(const Unit& o) const {
    for (int i = 0; i < kBaseUnits; ++i)
      if (std::abs(e[i] - o.e[i]) > 1e-12) return false;
    return true;
  }
  /// Dimensionless or an angle (rad¹): what sin, cos, exp, log, tan, tanh accept.
  bool AngleOrDimensionless() const {
    if (!known()) return true;
    const Unit rad = Of(2, 1.0);
    return dimensionless() || SameDimension(rad);
  }
  /// "m", "rad/s^2", "N m/s", "1/s", "m^0.5", "dimensionless".
  std::string Name() const {
    if (kind == kFree) return "a number";
    if (kind == kUnknown) return "unit unknown";
    auto factor = [](const char* base, double x) {
      std::string out = base;
      if (std::abs(x - 1.0) > 1e-12) {
        std::ostringstream os;
        os << x;
        out += "^" + os.str();
      }
      return out;
    };
    std::string num, den;
    int den_count = 0;
    for (int i = 0; i < kBaseUnits; ++i) {
      if (e[i] > 1e-12) num += (num.empty() ? "" : " ") + factor(kBaseUnitNames[i], e[i]);
      if (e[i] < -1e-12) {
        den += (den.empty() ? "" : " ") + factor(kBaseUnitNames[i], -e[i]);
        ++den_count;
      }
    }
    if (num.empty() && den.empty()) return "dimensionless";
    if (den.empty()) return num;
    return (num.empty() ? "1" : num) + "/" + (den_count > 1 ? "(" + den + ")" : den);
  }
};

/// The unit of a symbol table's unit text ("rad/s^2", "N m/s", "m"); "": unknown.
Unit ParseUnit(const std::string& text) {
  if (text.empty()) return Unit::Unknown();
  Unit u = Unit::Dimensionless();
  const auto slash = text.find('/');
  auto add = [&](const std::string& part, double sign) {
    std::istringstream words(part);
    std::string w;
    while (words >> w) {
      const auto caret = w.find('^');
      const std::string base = w.substr(0, caret);
      const double x = caret == std::string::npos ? 1.0 : std::stod(w.substr(caret + 1));
      for (int i = 0; i < kBaseUnits; ++i)
        if (base == kBaseUnitNames[i]) u.e[i] += sign * x;
    }
  };
  add(text.substr(0, slash), 1.0);
  if (slash != std::string::npos) add(text.substr(slash + 1), -1.0);
  return u;
}

Unit Times(const Unit& a, const Unit& b, double sign) {
  if (a.kind == Unit::kUnknown || b.kind == Unit::kUnknown) return Unit::Unknown();
  if (a.kind == Unit::kFree && b.kind == Unit::kFree) return Unit::Free();
  Unit out = Unit::Dimensionless();
  for (int i = 0; i < kBaseUnits; ++i)
    out.e[i] = (a.known() ? a.e[i] : 0.0) + sign * (b.known() ? b.e[i] : 0.0);
  // A number times a dimensionless value may still carry its partner's unit ("0.3 sin(q.J)"
  // next to a length): free.
  if ((a.kind == Unit::kFree || b.kind == Unit::kFree) && out.dimensionless()) return Unit::Free();
  return out;
}

Unit Scaled(const Unit& a, double p) {
  if (!a.known()) return a;
  Unit out = a;
  for (double& x : out.e) x *= p;
  return out;
}

/// A value: its components, their units, and the text it was parsed from [begin, end).
struct Value {
  ExprVector v;
  std::vector<Unit> u;
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return v.size(); }
};

Value Uniform(ExprVector v, Unit u) {
  Value out;
  out.u.assign(v.size(), u);
  out.v = std::move(v);
  return out;
}

// Resolves a name to its value (a vector of expressions; size 1 = scalar) and its unit,
// building the node's symbols on demand; nullopt for an unknown name.
class SymbolTable {
 public:
  explicit SymbolTable(costs::ArmSymbols& arm) : arm_(arm) {}

  std::optional<Value> Lookup(const std::string& name) {
    const models::ArmModel& model = arm_.model();
    const auto joints = model.ActiveJointNames();
    const auto dot = name.find('.');
    const std::string head = name.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : name.substr(dot + 1);
    for (int d = 0; d < 4; ++d) {
      if (head != kJointPrefixes[d]) continue;
      const ExprVector& v = d == 0 ? arm_.q() : d == 1 ? arm_.qd() : d == 2 ? arm_.qdd() : arm_.qddd();
      const Unit u = ParseUnit(kJointUnits[d]);
      if (dot == std::string::npos) return Uniform(v, u);
      for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i] == rest) return Uniform({v[i]}, u);
      return std::nullopt;
    }
    if (head == "tau" || head == "taud") {
      const ExprVector& v = head == "tau" ? arm_.Torque() : arm_.TorqueRate();
      const Unit u = ParseUnit(head == "tau" ? kTorqueUnit : kTorqueRateUnit);
      if (dot == std::string::npos) return Uniform(v, u);
      for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i] == rest) return Uniform({v[i]}, u);
      return std::nullopt;
    }
    if ((head == "F" || head == "Fd") && arm_.num_muscles() > 0) {
      const ExprVector& v = head == "F" ? arm_.forces() : arm_.force_rates();
      const Unit u = ParseUnit(head == "F" ? kForceUnit : kForceRateUnit);
      if (dot == std::string::npos) return Uniform(v, u);
      for (std::size_t i = 0; i < model.muscles.size(); ++i)
        if (model.muscles[i].name == rest) return Uniform({v[i]}, u);
      return std::nullopt;
    }
    if (dot != std::string::npos && model.PointIndex(head) >= 0) {
      const auto dot2 = rest.find('.');
      const std::string part = rest.substr(0, dot2);
      for (int d = 0; d < 4; ++d) {
        if (part != kPointParts[d]) continue;
        const models::PointMotion& m = arm_.Point(head);
        const ExprVector& v = d == 0 ? m.position : d == 1 ? m.velocity
                              : d == 2 ? m.acceleration : m.jerk;
        const Unit u = ParseUnit(kPointUnits[d]);
        if (dot2 == std::string::npos) return Uniform(v, u);
        const std::string axis = rest.substr(dot2 + 1);
        if (axis == "x") return Uniform({v[0]}, u);
        if (axis == "y") return Uniform({v[1]}, u);
        if (axis == "z") return Uniform({v[2]}, u);
        return std::nullopt;
      }
      return std::nullopt;
    }
    if (dot == std::string::npos) {
      // Model parameters carry no unit: the check is silent for them.
      const auto it = model.parameters.find(name);
      if (it != model.parameters.end()) return Uniform({Expr(it->second)}, Unit::Unknown());
      if (name == "t") return Uniform({formulation::NodeTime()}, ParseUnit(kTimeUnit));
      if (name == "pi") return Uniform({Expr(M_PI)}, Unit::Free());
      if (name == "deg") return Uniform({Expr(M_PI / 180.0)}, ParseUnit(kAngleUnit));
    }
    return std::nullopt;
  }

  std::vector<std::string> Known() const {
    std::vector<std::string> names;
    for (const NodeSymbolInfo& s : ListNodeSymbols(arm_.model())) names.push_back(s.name);
    for (const char* f : kFunctions) names.push_back(f);
    return names;
  }

 private:
  costs::ArmSymbols& arm_;
};

class Parser : ExpressionScanner {
 public:
  Parser(const std::string& text, SymbolTable& table) : ExpressionScanner(text), table_(table) {}

  ExprVector ParseVector() {
    if (s_.size() > kMaxExpressionLength)
      Fail("longer than " + std::to_string(kMaxExpressionLength) + " characters");
    Skip();
    if (pos_ >= s_.size()) Fail("empty expression");
    const Value v = Sum();
    Skip();
    if (pos_ < s_.size()) Fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v.v;
  }

  Expr Parse() {
    Skip();
    const std::size_t start = pos_;
    const ExprVector v = ParseVector();
    if (v.size() != 1) {
      pos_ = start;
      Fail("the expression is a vector of " + std::to_string(v.size()) +
           " components; a cost or constraint needs a scalar (sqnorm(v), dot(a, b), v[i])");
    }
    return v[0];
  }

 private:
  [[noreturn]] void FailAt(std::size_t at, const std::string& msg) {
    pos_ = at;
    Fail(msg);
  }
  static std::string Size(const Value& v) {
    return v.size() == 1 ? "a scalar" : "a vector of " + std::to_string(v.size());
  }
  /// The text of `v`, blanks trimmed, at most 40 characters.
  std::string Text(const Value& v) const {
    std::size_t b = std::min(v.begin, s_.size()), e = std::min(std::max(v.end, b), s_.size());
    while (b < e && std::isspace(static_cast<unsigned char>(s_[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s_[e - 1]))) --e;
    const std::string t = s_.substr(b, e - b);
    return t.size() <= 40 ? t : t.substr(0, 37) + "...";
  }
  static std::string Component(const Value& v, std::size_t i) {
    return v.size() == 1 ? "" : "[" + std::to_string(i) + "]";
  }
  /// The unit of a sum of a (component i) and b (component j): equal dimensions, a number
  /// adapting to its partner, or unknown; else a located "unit mismatch" error at `at`.
  Unit SumUnit(const Value& a, std::size_t i, const Value& b, std::size_t j, const std::string& op,
               std::size_t at) {
    const Unit &x = a.u[i], &y = b.u[j];
    if (x.kind == Unit::kUnknown || y.kind == Unit::kUnknown) return Unit::Unknown();
    if (x.kind == Unit::kFree) return y;
    if (y.kind == Unit::kFree) return x;
    if (x.SameDimension(y)) return x;
    FailAt(at, "unit mismatch: " + Text(a) + Component(a, i) + " (" + x.Name() + ") " + op + " " +
                   Text(b) + Component(b, j) + " (" + y.Name() + ")");
  }
  /// The common unit of the components of `v` (summed by norm, sqnorm, sum).
  Unit CommonUnit(const Value& v, const std::string& f, std::size_t at) {
    Unit u = v.u.empty() ? Unit::Free() : v.u[0];
    for (std::size_t i = 1; i < v.size(); ++i) {
      const Unit& x = v.u[i];
      if (u.kind == Unit::kUnknown || x.kind == Unit::kUnknown) return Unit::Unknown();
      if (x.kind == Unit::kFree) continue;
      if (u.kind == Unit::kFree || u.SameDimension(x)) {
        u = x;
        continue;
      }
      FailAt(at, "unit mismatch in " + f + ": the components of " + Text(v) + " differ (" +
                     u.Name() + ", " + x.Name() + " at [" + std::to_string(i) + "])");
    }
    return u;
  }

  // a ± b elementwise; a scalar broadcasts.
  Value Combine(const Value& a, const Value& b, char op, std::size_t at) {
    if (a.size() != b.size() && a.size() != 1 && b.size() != 1)
      FailAt(at, std::string("'") + op + "' of " + Size(a) + " and " + Size(b));
    const std::size_t n = std::max(a.size(), b.size());
    Value out;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = a.size() == 1 ? 0 : k, j = b.size() == 1 ? 0 : k;
      out.v.push_back(op == '+' ? a.v[i] + b.v[j] : a.v[i] - b.v[j]);
      out.u.push_back(SumUnit(a, i, b, j, std::string(1, op), at));
    }
    return out;
  }
  Value Multiply(const Value& a, const Value& b, std::size_t at) {
    if (a.size() != 1 && b.size() != 1)
      FailAt(at, "'*' of " + Size(a) + " and " + Size(b) + " (use dot(a, b) or cross(a, b))");
    const Value& s = a.size() == 1 ? a : b;
    const Value& v = a.size() == 1 ? b : a;
    Value out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      out.v.push_back(s.v[0] * v.v[i]);
      out.u.push_back(Times(s.u[0], v.u[i], 1.0));
    }
    return out;
  }
  Value Divide(const Value& a, const Value& b, std::size_t at) {
    if (b.size() != 1) FailAt(at, "'/' by " + Size(b) + " (a divisor must be a scalar)");
    if (b.v[0].is_zero()) FailAt(at, "division by zero");
    Value out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      out.v.push_back(a.v[i] / b.v[0]);
      out.u.push_back(Times(a.u[i], b.u[0], -1.0));
    }
    return out;
  }
  void CheckScalar(const Value& v, std::size_t at, const std::string& what) {
    if (v.size() != 1) FailAt(at, what + " needs a scalar, got " + Size(v));
  }
  /// `v` with its text span [begin, pos_).
  Value Spanned(Value v, std::size_t begin) const {
    v.begin = begin;
    v.end = pos_;
    return v;
  }

  Value Sum() {
    Skip();
    const std::size_t begin = pos_;
    Value v = Term();
    for (;;) {
      Skip();
      const std::size_t at = pos_;
      if (Eat('+')) v = Spanned(Combine(v, Term(), '+', at), begin);
      else if (Eat('-')) v = Spanned(Combine(v, Term(), '-', at), begin);
      else return v;
    }
  }
  Value Term() {
    Skip();
    const std::size_t begin = pos_;
    Value v = Unary();
    for (;;) {
      Skip();
      const std::size_t at = pos_;
      if (Eat('*')) v = Spanned(Multiply(v, Unary(), at), begin);
      else if (Eat('/')) v = Spanned(Divide(v, Unary(), at), begin);
      else if (AtPrimary()) v = Spanned(Multiply(v, Power(), at), begin);  // "30 deg"
      else return v;
    }
  }
  Value Unary() {
    // Every recursion passes here: bound it, so that a hostile "((((...))))" is an error, not a
    // stack overflow.
    if (++depth_ > kMaxDepth) Fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    Skip();
    const std::size_t begin = pos_;
    Value v;
    if (Eat('-')) {
      v = Unary();
      for (Expr& x : v.v) x = -x;
      v = Spanned(std::move(v), begin);
    } else if (Eat('+')) {
      v = Spanned(Unary(), begin);
    } else {
      v = Power();
    }
    --depth_;
    return v;
  }
  Value Power() {
    Skip();
    const std::size_t at = pos_;
    Value base = Postfix();
    Skip();
    const std::size_t op = pos_;
    if (!Eat('^')) return base;
    CheckScalar(base, at, "'^'");
    const Expr b = base.v[0];
    Skip();
    const std::size_t eat = pos_;
    const Value exponent = Unary();
    CheckScalar(exponent, eat, "an exponent");
    const Expr e = exponent.v[0];
    const Unit& ue = exponent.u[0];
    if (ue.known() && !ue.dimensionless())
      FailAt(eat, "unit mismatch: the exponent " + Text(exponent) + " is in " + ue.Name() +
                      " (an exponent must be dimensionless)");
    Unit u = base.u[0];
    if (e.is_constant()) {
      u = Scaled(u, e.constant_value());
    } else if (u.known() && !u.dimensionless()) {
      FailAt(eat, "unit mismatch: " + Text(base) + " (" + u.Name() +
                      ") to the power " + Text(exponent) +
                      ", which is not a constant (the result would have no unit)");
    }
    Value out;
    out.u = {u};
    if (e.is_constant()) {
      const double p = e.constant_value();
      if (p == 2.0) {
        out.v = {core::square(b)};
      } else {
        if (b.is_zero() && p < 0.0) FailAt(op, "0 to a negative power");
        out.v = {core::pow(b, p)};
      }
    } else {
      out.v = {core::exp(e * core::log(b))};
    }
    return Spanned(std::move(out), at);
  }
  Value Postfix() {
    Skip();
    const std::size_t begin = pos_;
    Value v = Primary();
    for (;;) {
      Skip();
      const std::size_t at = pos_;
      if (!Eat('[')) return v;
      Skip();
      const std::size_t start = pos_;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      if (pos_ == start) Fail("expected a component index (0, 1, ...)");
      const std::string digits = s_.substr(start, pos_ - start);
      const std::size_t i = digits.size() > 6 ? v.size() : std::stoul(digits);
      if (!Eat(']')) Fail("expected ']'");
      if (i >= v.size())
        FailAt(at, "component " + digits + " of " + Size(v) + " (indices start at 0)");
      Value c;
      c.v = {v.v[i]};
      c.u = {v.u[i]};
      v = Spanned(std::move(c), begin);
    }
  }
  std::vector<std::pair<Value, std::size_t>> Arguments(const std::string& f) {
    std::vector<std::pair<Value, std::size_t>> args;
    if (!Eat('(')) Fail("expected '(' after " + f);
    do {
      Skip();
      const std::size_t at = pos_;
      args.push_back({Sum(), at});
    } while (Eat(','));
    if (!Eat(')')) Fail("expected ')' or ','");
    return args;
  }
  Value Call(const std::string& f, std::size_t at) {
    const auto args = Arguments(f);
    auto expect = [&](std::size_t n) {
      if (args.size() != n)
        FailAt(at, f + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                       ", got " + std::to_string(args.size()));
    };
    auto scalar = [&](std::size_t i) {
      CheckScalar(args[i].first, args[i].second, f);
      return args[i].first.v[0];
    };
    auto constant = [&](std::size_t i) {
      const Expr e = scalar(i);
      if (!e.is_constant() || !(e.constant_value() > 0.0))
        FailAt(args[i].second, f + ": eps must be a positive constant");
      return e.constant_value();
    };
    auto vec3 = [&](std::size_t i) {
      if (args[i].first.size() != 3)
        FailAt(args[i].second, f + " needs 3-vectors, got " + Size(args[i].first));
      return args[i].first;
    };
    auto result = [&](ExprVector v, std::vector<Unit> u) {
      Value out;
      out.v = std::move(v);
      out.u = std::move(u);
      return out;
    };
    if (f == "sqrt" || f == "exp" || f == "log" || f == "sin" || f == "cos" || f == "tan" ||
        f == "tanh") {
      expect(1);
      const Expr x = scalar(0);
      const Unit& ux = args[0].first.u[0];
      if (f == "sqrt") return result({core::sqrt(x)}, {Scaled(ux, 0.5)});
      if (!ux.AngleOrDimensionless())
        FailAt(args[0].second, "unit mismatch: " + f + " of " + Text(args[0].first) + " (" +
                                   ux.Name() + "); its argument must be dimensionless or in rad");
      const Unit u = ux.kind == Unit::kFree ? Unit::Free() : Unit::Dimensionless();
      if (f == "exp") return result({core::exp(x)}, {u});
      if (f == "log") return result({core::log(x)}, {u});
      if (f == "sin") return result({core::sin(x)}, {u});
      if (f == "cos") return result({core::cos(x)}, {u});
      if (f == "tan") return result({core::tan(x)}, {u});
      return result({core::tanh(x)}, {u});
    }
    if (f == "atan2") {
      expect(2);
      const Expr y = scalar(0), x = scalar(1);
      const Unit u = SumUnit(args[0].first, 0, args[1].first, 0, "vs", args[1].second);
      return result({core::atan2(y, x)},
                    {u.kind == Unit::kFree ? Unit::Free() : ParseUnit(kAngleUnit)});
    }
    if (f == "norm" || f == "sqnorm" || f == "sum") {
      expect(1);
      const Unit u = CommonUnit(args[0].first, f, args[0].second);
      Expr s(0.0);
      for (const Expr& x : args[0].first.v) s += f == "sum" ? x : core::square(x);
      if (f == "norm") return result({core::sqrt(s)}, {u});
      return result({s}, {f == "sum" ? u : Scaled(u, 2.0)});
    }
    if (f == "dot") {
      expect(2);
      const Value &a = args[0].first, &b = args[1].first;
      if (a.size() != b.size())
        FailAt(args[1].second, "dot of " + Size(a) + " and " + Size(b));
      Value products;
      for (std::size_t i = 0; i < a.size(); ++i) {
        products.v.push_back(a.v[i] * b.v[i]);
        products.u.push_back(Times(a.u[i], b.u[i], 1.0));
      }
      products.begin = a.begin;
      products.end = b.end;
      const Unit u = CommonUnit(products, f, args[0].second);
      Expr s(0.0);
      for (const Expr& x : products.v) s += x;
      return result({s}, {u});
    }
    if (f == "cross") {
      expect(2);
      const Value a = vec3(0), b = vec3(1);
      ExprVector v;
      std::vector<Unit> u;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        v.push_back(a.v[j] * b.v[k] - a.v[k] * b.v[j]);
        Value terms;
        terms.v = {a.v[j] * b.v[k], a.v[k] * b.v[j]};
        terms.u = {Times(a.u[j], b.u[k], 1.0), Times(a.u[k], b.u[j], 1.0)};
        terms.begin = a.begin;
        terms.end = b.end;
        u.push_back(CommonUnit(terms, f, at));
      }
      return result(v, u);
    }
    if (f == "smooth_abs") {
      expect(2);
      const Expr x = scalar(0);
      return result({core::smooth_abs(x, constant(1))}, {args[0].first.u[0]});
    }
    if (f == "smooth_max" || f == "smooth_min") {
      expect(3);
      const double eps = constant(2);
      const Expr a = scalar(0), b = scalar(1);
      const Unit u = SumUnit(args[0].first, 0, args[1].first, 0, "vs", args[1].second);
      if (f == "smooth_max") return result({core::smooth_max(a, b, eps)}, {u});
      return result({-core::smooth_max(-a, -b, eps)}, {u});
    }
    FailAt(at, "unknown function '" + f + "'");
  }
  static bool IsFunction(const std::string& name) {
    for (const char* f : kFunctions)
      if (name == f) return true;
    return false;
  }

  Value Primary() {
    Skip();
    if (pos_ >= s_.size()) Fail("unexpected end");
    const std::size_t begin = pos_;
    const char c = s_[pos_];
    if (Eat('(')) {
      Value v = Sum();
      if (!Eat(')')) Fail("expected ')'");
      return Spanned(std::move(v), begin);
    }
    if (Eat('[')) {
      Value v;
      do {
        Skip();
        const std::size_t at = pos_;
        const Value component = Sum();
        CheckScalar(component, at, "a vector's component");
        v.v.push_back(component.v[0]);
        v.u.push_back(component.u[0]);
      } while (Eat(','));
      if (!Eat(']')) Fail("expected ']' or ','");
      return Spanned(std::move(v), begin);
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* first = s_.c_str() + pos_;
      char* last = nullptr;
      const double v = std::strtod(first, &last);
      if (last == first || !std::isfinite(v)) Fail("bad number");
      pos_ += static_cast<std::size_t>(last - first);
      return Spanned(Uniform({Expr(v)}, Unit::Free()), begin);
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      // A name: letters, digits and '_', with '.' joining parts ("hand.pos.x", "q.elbow").
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
              (s_[pos_] == '.' && pos_ + 1 < s_.size() &&
               (std::isalpha(static_cast<unsigned char>(s_[pos_ + 1])) || s_[pos_ + 1] == '_'))))
        ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      if (IsFunction(name)) return Spanned(Call(name, start), begin);
      if (auto v = table_.Lookup(name)) return Spanned(std::move(*v), begin);
      FailAt(start, "unknown symbol '" + name + "'" + DidYouMean(name, table_.Known()) +
                        " (invoc list symbols FILE lists them)");
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  static constexpr int kMaxDepth = 200;
  SymbolTable& table_;
  int depth_ = 0;
};

}  // namespace

std::vector<NodeSymbolInfo> ListNodeSymbols(const models::ArmModel& model) {
  std::vector<NodeSymbolInfo> out;
  const auto joints = model.ActiveJointNames();
  const int n = static_cast<int>(joints.size());
  const char* const joint_docs[] = {"joint angle", "joint velocity", "joint acceleration",
                                    "joint jerk"};
  const char* const joint_plurals[] = {"joint angles", "joint velocities", "joint accelerations",
                                       "joint jerks (the control)"};
  for (int d = 0; d < 4; ++d) {
    out.push_back({kJointPrefixes[d], n, kJointUnits[d],
                   std::string(joint_plurals[d]) + " of the active joints, in model order"});
    for (const auto& j : joints)
      out.push_back({std::string(kJointPrefixes[d]) + "." + j, 1, kJointUnits[d],
                     std::string(joint_docs[d]) + " of " + j});
  }
  out.push_back({"tau", n, kTorqueUnit, "joint torques tau = ID(q, qd, qdd)"});
  for (const auto& j : joints) out.push_back({"tau." + j, 1, kTorqueUnit, "torque of " + j});
  out.push_back({"taud", n, kTorqueRateUnit, "rates of the joint torques d tau/dt"});
  for (const auto& j : joints) out.push_back({"taud." + j, 1, kTorqueRateUnit, "torque rate of " + j});
  if (!model.muscles.empty()) {
    out.push_back({"F", static_cast<int>(model.muscles.size()), kForceUnit, "net muscle-pair forces"});
    for (const auto& m : model.muscles)
      out.push_back({"F." + m.name, 1, kForceUnit, "net force of muscle pair " + m.name});
    out.push_back({"Fd", static_cast<int>(model.muscles.size()), kForceRateUnit, "their rates"});
    for (const auto& m : model.muscles)
      out.push_back({"Fd." + m.name, 1, kForceRateUnit, "force rate of muscle pair " + m.name});
  }
  const char* const point_docs[] = {"position", "velocity", "acceleration", "jerk"};
  for (const auto& p : model.points)
    for (int d = 0; d < 4; ++d) {
      out.push_back({p.name + "." + kPointParts[d], 3, kPointUnits[d],
                     std::string(point_docs[d]) + " of point " + p.name +
                         " (base frame; .x .y .z: components)"});
    }
  for (const auto& kv : model.parameters)
    out.push_back({kv.first, 1, "", "model parameter (value " + std::to_string(kv.second) + ")"});
  out.push_back({"t", 1, kTimeUnit, "time at the node, from 0 at the start to T at the goal"});
  out.push_back({"pi", 1, "", "3.14159..."});
  out.push_back({"deg", 1, kAngleUnit, "pi/180 (\"30 deg\")"});
  return out;
}

core::Expr CompileNodeExpression(const std::string& text, costs::ArmSymbols& arm) {
  SymbolTable table(arm);
  return Parser(text, table).Parse();
}

core::ExprVector CompileNodeVectorExpression(const std::string& text, costs::ArmSymbols& arm) {
  SymbolTable table(arm);
  return Parser(text, table).ParseVector();
}

}  // namespace invoc::dsl
