// Arithmetic on named parameters inside input files: "0.0271 * body_mass", "-105 deg", "pi/2",
// "(0.285 * L1)^2". Grammar (usual precedence, ^ right-associative):
//
//   expr := term (('+' | '-') term)* ;  term := unary (('*' | '/') unary | primary)* ;
//   unary := ('-' | '+') unary | power ;  power := primary ('^' unary)? ;
//   primary := number | name | name '(' expr ')' | '(' expr ')'
//
// Juxtaposition multiplies ("105 deg" = 105 · π/180). Names: the given variables, then `pi`,
// `deg` (π/180); functions sqrt, sin, cos.
#ifndef INVOC_DSL_SCALAR_EXPRESSION_H_
#define INVOC_DSL_SCALAR_EXPRESSION_H_

#include <map>
#include <stdexcept>
#include <string>

namespace invoc::dsl {

/// A syntax error or unknown name; `column` is the 0-based offset in the text.
class ExpressionError : public std::invalid_argument {
 public:
  ExpressionError(const std::string& message, int column)
      : std::invalid_argument(message), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

/// Evaluates `text`. Unknown names throw ExpressionError with a "did you mean" suggestion.
double EvaluateScalarExpression(const std::string& text,
                                const std::map<std::string, double>& variables);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_SCALAR_EXPRESSION_H_
