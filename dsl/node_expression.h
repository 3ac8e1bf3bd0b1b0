// Expressions over the symbols of one node of a reaching problem, compiled into core::Expr with
// exact derivatives of every order: the language of user-defined cost terms (`costs: NAME:
// {expression: ...}`) and of constraints (`bounds.expressions`), docs/dsl.md "Expressions".
//
// The grammar is that of dsl/scalar_expression.h (numbers, + − * / ^, juxtaposition, pi, deg)
// over values that are scalars or 3-vectors (points' positions and their derivatives) or per-joint
// vectors (q, qd, ...):
//
//   expr := term (('+' | '-') term)* ;  term := unary (('*' | '/') unary | primary)* ;
//   unary := ('-' | '+') unary | power ;  power := postfix ('^' unary)? ;
//   postfix := primary ('[' integer ']')* ;
//   primary := number | name | name '(' expr (',' expr)* ')' | '(' expr ')' | '[' expr, ... ']'
//
// + and − act elementwise on equal sizes (a scalar broadcasts); * and / need a scalar on one side
// (the right one for /); ^ takes scalars. Functions: sqrt exp log sin cos tan tanh atan2(y, x),
// norm(v) = ‖v‖, sqnorm(v) = ‖v‖², dot(a, b), cross(a, b) (3-vectors), sum(v),
// smooth_abs(x, eps) = √(x² + ε²) − ε, smooth_max(a, b, eps) = (a + b + √((a − b)² + ε²))/2,
// smooth_min(a, b, eps) = −smooth_max(−a, −b, eps). v[i] is component i (0-based) and
// `hand.pos.x` the x component of a named vector.
//
// Symbols (`invoc list symbols FILE` prints them with units): q.J qd.J qdd.J qddd.J (rad, rad/s,
// rad/s², rad/s³) per active joint J and q qd qdd qddd as vectors; tau.J and taud.J (N m, N m/s:
// τ = ID(q, q̇, q̈) and τ̇ as costs::ArmSymbols defines them) and tau taud; with muscles F.M and
// Fd.M (N, N/s) per muscle pair M; P.pos P.vel P.acc P.jerk (m, m/s, m/s², m/s³, base frame) for
// every named point P (hand, elbow, ...); the model's parameters by name; t (s), the time at the
// node (formulation::NodeTime, 0 at the start; a model parameter named t takes precedence);
// pi, deg.
//
// Errors are ExpressionError with the 0-based column of the offending text: unknown names with a
// "did you mean" (qdd_elbow → qdd.elbow), size mismatches, a division by the constant 0, nesting
// deeper than 200 levels, texts longer than kMaxExpressionLength.
#ifndef INVOC_DSL_NODE_EXPRESSION_H_
#define INVOC_DSL_NODE_EXPRESSION_H_

#include <string>
#include <vector>

#include "costs/arm_symbols.h"
#include "dsl/scalar_expression.h"

namespace invoc::dsl {

/// Longest expression text accepted (characters).
constexpr std::size_t kMaxExpressionLength = 20000;

/// One symbol of a node expression, for `invoc list symbols` and docs.
struct NodeSymbolInfo {
  std::string name;
  int size = 1;  ///< 1: scalar
  std::string unit;
  std::string doc;
};

/// Every symbol available for `model` (the names the compiler resolves), in a fixed order.
std::vector<NodeSymbolInfo> ListNodeSymbols(const models::ArmModel& model);

/// Compiles a scalar expression over the node symbols of `arm` (computed on demand: a term that
/// names only q.elbow builds no dynamics). Throws ExpressionError (with the column) for a syntax
/// error, an unknown name, a size mismatch, or a result that is not a scalar.
core::Expr CompileNodeExpression(const std::string& text, costs::ArmSymbols& arm);
/// The same for an expression that may be a vector (`hand.pos` for a via-point): its components.
core::ExprVector CompileNodeVectorExpression(const std::string& text, costs::ArmSymbols& arm);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_NODE_EXPRESSION_H_
