// Symbolic differentiation. Every derivative is a new expression, so derivatives can be taken
// again: the Hessian is the Jacobian of the gradient, third derivatives are Jacobians of Hessian
// entries (or directional derivatives of them).
//
// Gradients use reverse mode (one sweep over the graph per scalar output, adjoints accumulated in
// decreasing node id, which is a reverse topological order). Directional derivatives use forward
// mode (tangents propagated in increasing node id). Both reuse every shared subexpression.
#ifndef INVOC_CORE_DERIVATIVE_H_
#define INVOC_CORE_DERIVATIVE_H_

#include <vector>

#include "core/expr.h"
#include "core/sparsity.h"

namespace invoc::core {

using ExprVector = std::vector<Expr>;

/// ∂f/∂x for each symbol x in `wrt` (reverse mode). Symbols not in f give exact 0.
ExprVector Gradient(const Expr& f, const ExprVector& wrt);

/// J(i, j) = ∂f_i/∂x_j, dense, row-major (f.size() × wrt.size()).
std::vector<ExprVector> Jacobian(const ExprVector& f, const ExprVector& wrt);

/// Directional derivative Σ_j ∂f/∂x_j · v_j (forward mode); `v` are expressions, so time
/// derivatives such as τ̇ = ∂τ/∂(q, q̇, q̈)·(q̇, q̈, q⃛) are one call.
Expr Directional(const Expr& f, const ExprVector& wrt, const ExprVector& v);
ExprVector Directional(const ExprVector& f, const ExprVector& wrt, const ExprVector& v);

/// A sparse matrix of expressions: pattern plus one expression per structural non-zero.
struct SparseExprMatrix {
  Sparsity pattern;
  ExprVector values;  ///< values[k] belongs to pattern.entries()[k]
};

/// Sparse Jacobian; the pattern comes from the symbols each output depends on.
SparseExprMatrix SparseJacobian(const ExprVector& f, const ExprVector& wrt);

/// Lower triangle (row ≥ col) of the Hessian of a scalar f, sparse. The pattern is H_ij ≠ 0
/// where ∂f/∂x_i depends on x_j: structural, from dependencies, never from numeric values.
/// Forward over reverse: g = ∇f by one reverse sweep, then column j is g's tangent along e_j,
/// with the partials of g's nodes built once for all columns (so the columns share them).
SparseExprMatrix SparseHessianLower(const Expr& f, const ExprVector& wrt);

/// Dependency pattern: entry (i, j) where f_i depends on wrt_j.
Sparsity DependencyPattern(const ExprVector& f, const ExprVector& wrt);

}  // namespace invoc::core

#endif  // INVOC_CORE_DERIVATIVE_H_
