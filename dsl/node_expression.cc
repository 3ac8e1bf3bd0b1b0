#include "dsl/node_expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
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

// Resolves a name to its value (a vector of expressions; size 1 = scalar), building the node's
// symbols on demand; nullopt for an unknown name.
class SymbolTable {
 public:
  explicit SymbolTable(costs::ArmSymbols& arm) : arm_(arm) {}

  std::optional<ExprVector> Lookup(const std::string& name) {
    const models::ArmModel& model = arm_.model();
    const auto joints = model.ActiveJointNames();
    const auto dot = name.find('.');
    const std::string head = name.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : name.substr(dot + 1);
    for (int d = 0; d < 4; ++d) {
      if (head != kJointPrefixes[d]) continue;
      const ExprVector& v = d == 0 ? arm_.q() : d == 1 ? arm_.qd() : d == 2 ? arm_.qdd() : arm_.qddd();
      if (dot == std::string::npos) return v;
      for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i] == rest) return ExprVector{v[i]};
      return std::nullopt;
    }
    if (head == "tau" || head == "taud") {
      const ExprVector& v = head == "tau" ? arm_.Torque() : arm_.TorqueRate();
      if (dot == std::string::npos) return v;
      for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i] == rest) return ExprVector{v[i]};
      return std::nullopt;
    }
    if ((head == "F" || head == "Fd") && arm_.num_muscles() > 0) {
      const ExprVector& v = head == "F" ? arm_.forces() : arm_.force_rates();
      if (dot == std::string::npos) return v;
      for (std::size_t i = 0; i < model.muscles.size(); ++i)
        if (model.muscles[i].name == rest) return ExprVector{v[i]};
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
        if (dot2 == std::string::npos) return v;
        const std::string axis = rest.substr(dot2 + 1);
        if (axis == "x") return ExprVector{v[0]};
        if (axis == "y") return ExprVector{v[1]};
        if (axis == "z") return ExprVector{v[2]};
        return std::nullopt;
      }
      return std::nullopt;
    }
    if (dot == std::string::npos) {
      const auto it = model.parameters.find(name);
      if (it != model.parameters.end()) return ExprVector{Expr(it->second)};
      if (name == "t") return ExprVector{formulation::NodeTime()};
      if (name == "pi") return ExprVector{Expr(M_PI)};
      if (name == "deg") return ExprVector{Expr(M_PI / 180.0)};
    }
    return std::nullopt;
  }

  std::vector<std::string> Known() const {
    std::vector<std::string> names;
    for (const NodeSymbolInfo& s : ListNodeSymbols(arm_.model())) names.push_back(s.name);
    for (const char* f : {"sqrt", "exp", "log", "sin", "cos", "tan", "tanh", "atan2", "norm",
                          "sqnorm", "dot", "cross", "sum", "smooth_abs", "smooth_max",
                          "smooth_min"})
      names.push_back(f);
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
    const ExprVector v = Sum();
    Skip();
    if (pos_ < s_.size()) Fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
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
  static std::string Size(const ExprVector& v) {
    return v.size() == 1 ? "a scalar" : "a vector of " + std::to_string(v.size());
  }

  // a ± b elementwise; a scalar broadcasts.
  ExprVector Combine(const ExprVector& a, const ExprVector& b, char op, std::size_t at) {
    if (a.size() != b.size() && a.size() != 1 && b.size() != 1)
      FailAt(at, std::string("'") + op + "' of " + Size(a) + " and " + Size(b));
    const std::size_t n = std::max(a.size(), b.size());
    ExprVector out;
    for (std::size_t i = 0; i < n; ++i) {
      const Expr& x = a[a.size() == 1 ? 0 : i];
      const Expr& y = b[b.size() == 1 ? 0 : i];
      out.push_back(op == '+' ? x + y : x - y);
    }
    return out;
  }
  ExprVector Multiply(const ExprVector& a, const ExprVector& b, std::size_t at) {
    if (a.size() != 1 && b.size() != 1)
      FailAt(at, "'*' of " + Size(a) + " and " + Size(b) + " (use dot(a, b) or cross(a, b))");
    const ExprVector& s = a.size() == 1 ? a : b;
    const ExprVector& v = a.size() == 1 ? b : a;
    ExprVector out;
    for (const Expr& x : v) out.push_back(s[0] * x);
    return out;
  }
  ExprVector Divide(const ExprVector& a, const ExprVector& b, std::size_t at) {
    if (b.size() != 1) FailAt(at, "'/' by " + Size(b) + " (a divisor must be a scalar)");
    if (b[0].is_zero()) FailAt(at, "division by zero");
    ExprVector out;
    for (const Expr& x : a) out.push_back(x / b[0]);
    return out;
  }
  Expr Scalar(const ExprVector& v, std::size_t at, const std::string& what) {
    if (v.size() != 1) FailAt(at, what + " needs a scalar, got " + Size(v));
    return v[0];
  }

  ExprVector Sum() {
    ExprVector v = Term();
    for (;;) {
      Skip();
      const std::size_t at = pos_;
      if (Eat('+')) v = Combine(v, Term(), '+', at);
      else if (Eat('-')) v = Combine(v, Term(), '-', at);
      else return v;
    }
  }
  ExprVector Term() {
    ExprVector v = Unary();
    for (;;) {
      Skip();
      const std::size_t at = pos_;
      if (Eat('*')) v = Multiply(v, Unary(), at);
      else if (Eat('/')) v = Divide(v, Unary(), at);
      else if (AtPrimary()) v = Multiply(v, Power(), at);  // juxtaposition: "30 deg"
      else return v;
    }
  }
  ExprVector Unary() {
    // Every recursion passes here: bound it, so that a hostile "((((...))))" is an error, not a
    // stack overflow.
    if (++depth_ > kMaxDepth) Fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    ExprVector v;
    if (Eat('-')) {
      for (const Expr& x : Unary()) v.push_back(-x);
    } else if (Eat('+')) {
      v = Unary();
    } else {
      v = Power();
    }
    --depth_;
    return v;
  }
  ExprVector Power() {
    Skip();
    const std::size_t at = pos_;
    ExprVector base = Postfix();
    Skip();
    const std::size_t op = pos_;
    if (!Eat('^')) return base;
    const Expr b = Scalar(base, at, "'^'");
    const std::size_t eat = pos_;
    const Expr e = Scalar(Unary(), eat, "an exponent");
    if (e.is_constant()) {
      const double p = e.constant_value();
      if (p == 2.0) return {core::square(b)};
      if (b.is_zero() && p < 0.0) FailAt(op, "0 to a negative power");
      return {core::pow(b, p)};
    }
    return {core::exp(e * core::log(b))};
  }
  ExprVector Postfix() {
    ExprVector v = Primary();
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
      v = ExprVector{v[i]};
    }
  }
  std::vector<std::pair<ExprVector, std::size_t>> Arguments(const std::string& f) {
    std::vector<std::pair<ExprVector, std::size_t>> args;
    if (!Eat('(')) Fail("expected '(' after " + f);
    do {
      Skip();
      const std::size_t at = pos_;
      args.push_back({Sum(), at});
    } while (Eat(','));
    if (!Eat(')')) Fail("expected ')' or ','");
    return args;
  }
  ExprVector Call(const std::string& f, std::size_t at) {
    const auto args = Arguments(f);
    auto expect = [&](std::size_t n) {
      if (args.size() != n)
        FailAt(at, f + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                       ", got " + std::to_string(args.size()));
    };
    auto scalar = [&](std::size_t i) { return Scalar(args[i].first, args[i].second, f); };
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
    if (f == "sqrt" || f == "exp" || f == "log" || f == "sin" || f == "cos" || f == "tan" ||
        f == "tanh") {
      expect(1);
      const Expr x = scalar(0);
      if (f == "sqrt") return {core::sqrt(x)};
      if (f == "exp") return {core::exp(x)};
      if (f == "log") return {core::log(x)};
      if (f == "sin") return {core::sin(x)};
      if (f == "cos") return {core::cos(x)};
      if (f == "tan") return {core::tan(x)};
      return {core::tanh(x)};
    }
    if (f == "atan2") {
      expect(2);
      return {core::atan2(scalar(0), scalar(1))};
    }
    if (f == "norm" || f == "sqnorm" || f == "sum") {
      expect(1);
      Expr s(0.0);
      for (const Expr& x : args[0].first) s += f == "sum" ? x : core::square(x);
      return {f == "norm" ? core::sqrt(s) : s};
    }
    if (f == "dot") {
      expect(2);
      const ExprVector &a = args[0].first, &b = args[1].first;
      if (a.size() != b.size())
        FailAt(args[1].second, "dot of " + Size(a) + " and " + Size(b));
      Expr s(0.0);
      for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
      return {s};
    }
    if (f == "cross") {
      expect(2);
      const ExprVector a = vec3(0), b = vec3(1);
      return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
    if (f == "smooth_abs") {
      expect(2);
      return {core::smooth_abs(scalar(0), constant(1))};
    }
    if (f == "smooth_max" || f == "smooth_min") {
      expect(3);
      const double eps = constant(2);
      if (f == "smooth_max") return {core::smooth_max(scalar(0), scalar(1), eps)};
      return {-core::smooth_max(-scalar(0), -scalar(1), eps)};
    }
    FailAt(at, "unknown function '" + f + "'");
  }
  static bool IsFunction(const std::string& name) {
    for (const char* f : {"sqrt", "exp", "log", "sin", "cos", "tan", "tanh", "atan2", "norm",
                          "sqnorm", "dot", "cross", "sum", "smooth_abs", "smooth_max",
                          "smooth_min"})
      if (name == f) return true;
    return false;
  }

  ExprVector Primary() {
    Skip();
    if (pos_ >= s_.size()) Fail("unexpected end");
    const char c = s_[pos_];
    if (Eat('(')) {
      ExprVector v = Sum();
      if (!Eat(')')) Fail("expected ')'");
      return v;
    }
    if (Eat('[')) {
      ExprVector v;
      do {
        Skip();
        const std::size_t at = pos_;
        v.push_back(Scalar(Sum(), at, "a vector's component"));
      } while (Eat(','));
      if (!Eat(']')) Fail("expected ']' or ','");
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin || !std::isfinite(v)) Fail("bad number");
      pos_ += static_cast<std::size_t>(end - begin);
      return {Expr(v)};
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
      if (IsFunction(name)) return Call(name, start);
      if (auto v = table_.Lookup(name)) return *v;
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
  out.push_back({"tau", n, "N m", "joint torques tau = ID(q, qd, qdd)"});
  for (const auto& j : joints) out.push_back({"tau." + j, 1, "N m", "torque of " + j});
  out.push_back({"taud", n, "N m/s", "rates of the joint torques d tau/dt"});
  for (const auto& j : joints) out.push_back({"taud." + j, 1, "N m/s", "torque rate of " + j});
  if (!model.muscles.empty()) {
    out.push_back({"F", static_cast<int>(model.muscles.size()), "N", "net muscle-pair forces"});
    for (const auto& m : model.muscles)
      out.push_back({"F." + m.name, 1, "N", "net force of muscle pair " + m.name});
    out.push_back({"Fd", static_cast<int>(model.muscles.size()), "N/s", "their rates"});
    for (const auto& m : model.muscles)
      out.push_back({"Fd." + m.name, 1, "N/s", "force rate of muscle pair " + m.name});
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
  out.push_back({"t", 1, "s", "time at the node, from 0 at the start to T at the goal"});
  out.push_back({"pi", 1, "", "3.14159..."});
  out.push_back({"deg", 1, "rad", "pi/180 (\"30 deg\")"});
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
