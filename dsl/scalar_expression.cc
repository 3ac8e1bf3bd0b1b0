#include "dsl/scalar_expression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dsl/expression_scanner.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {
namespace {

class Parser : ExpressionScanner {
 public:
  Parser(const std::string& text, const std::map<std::string, double>& vars)
      : ExpressionScanner(text), vars_(vars) {}

  double Parse() {
    const double v = Expr();
    Skip();
    if (pos_ < s_.size()) Fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  double Expr() {
    double v = Term();
    for (;;) {
      if (Eat('+')) v += Term();
      else if (Eat('-')) v -= Term();
      else return v;
    }
  }
  double Term() {
    double v = Unary();
    for (;;) {
      if (Eat('*')) v *= Unary();
      else if (Eat('/')) v /= Unary();
      else if (AtPrimary()) v *= Power();  // juxtaposition: "105 deg"
      else return v;
    }
  }
  double Unary() {
    // Every recursion (parentheses, signs, powers, function arguments) passes here: bound it,
    // so that "((((...1...))))" from a hostile file is an error, not a stack overflow.
    if (++depth_ > kMaxDepth) Fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    double v;
    if (Eat('-')) v = -Unary();
    else if (Eat('+')) v = Unary();
    else v = Power();
    --depth_;
    return v;
  }
  double Power() {
    const double base = Primary();
    if (Eat('^')) return std::pow(base, Unary());
    return base;
  }
  double Primary() {
    Skip();
    if (pos_ >= s_.size()) Fail("unexpected end");
    const char c = s_[pos_];
    if (Eat('(')) {
      const double v = Expr();
      if (!Eat(')')) Fail("expected ')'");
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) Fail("bad number");
      pos_ += static_cast<std::size_t>(end - begin);
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
        ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      if (name == "sqrt" || name == "sin" || name == "cos") {
        if (!Eat('(')) Fail("expected '(' after " + name);
        const double a = Expr();
        if (!Eat(')')) Fail("expected ')'");
        return name == "sqrt" ? std::sqrt(a) : name == "sin" ? std::sin(a) : std::cos(a);
      }
      auto it = vars_.find(name);
      if (it != vars_.end()) return it->second;
      if (name == "pi") return M_PI;
      if (name == "deg") return M_PI / 180.0;
      std::vector<std::string> known = {"pi", "deg", "sqrt", "sin", "cos"};
      for (const auto& kv : vars_) known.push_back(kv.first);
      pos_ = start;
      Fail("unknown name '" + name + "'" + DidYouMean(name, known));
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  static constexpr int kMaxDepth = 200;
  const std::map<std::string, double>& vars_;
  int depth_ = 0;
};

}  // namespace

double EvaluateScalarExpression(const std::string& text,
                                const std::map<std::string, double>& variables) {
  return Parser(text, variables).Parse();
}

}  // namespace invoc::dsl
