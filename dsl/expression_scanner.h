// The scanner the two expression parsers share (dsl/scalar_expression.h for numbers in model and
// problem files, dsl/node_expression.h for cost terms and constraints): the text, the position,
// blanks, single characters, and errors that carry the 0-based column of the position.
#ifndef INVOC_DSL_EXPRESSION_SCANNER_H_
#define INVOC_DSL_EXPRESSION_SCANNER_H_

#include <algorithm>
#include <cctype>
#include <string>

#include "dsl/scalar_expression.h"

namespace invoc::dsl {

class ExpressionScanner {
 public:
  explicit ExpressionScanner(const std::string& text) : s_(text) {}

 protected:
  /// ExpressionError "in expression 'TEXT': MSG" at the current position. A hostile expression
  /// may be megabytes long: it quotes at most 60 characters of it.
  [[noreturn]] void Fail(const std::string& msg) const {
    const std::string quoted = s_.size() <= 60 ? s_ : s_.substr(0, 57) + "...";
    throw ExpressionError("in expression '" + quoted + "': " + msg,
                          static_cast<int>(std::min(pos_, s_.size())));
  }
  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  /// Skips blanks, then consumes `c` if it is next.
  bool Eat(char c) {
    Skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  /// Whether a primary (number, name, parenthesis) follows: juxtaposition multiplies.
  bool AtPrimary() {
    Skip();
    if (pos_ >= s_.size()) return false;
    const char c = s_[pos_];
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '(' ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '.';
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace invoc::dsl

#endif  // INVOC_DSL_EXPRESSION_SCANNER_H_
