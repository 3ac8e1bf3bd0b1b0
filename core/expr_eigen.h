// Eigen support for `Expr`: small vectors and matrices of symbolic scalars (rotation matrices,
// Jacobians, inertia tensors). Include this only where matrices of expressions are needed; it
// pulls in Eigen/Core.
#ifndef INVOC_CORE_EXPR_EIGEN_H_
#define INVOC_CORE_EXPR_EIGEN_H_

#include <Eigen/Core>

#include "core/expr.h"

namespace Eigen {
template <>
struct NumTraits<invoc::core::Expr> : GenericNumTraits<invoc::core::Expr> {
  using Real = invoc::core::Expr;
  using NonInteger = invoc::core::Expr;
  using Nested = invoc::core::Expr;
  using Literal = invoc::core::Expr;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 2,
    MulCost = 2,
  };
  static inline Real epsilon() { return Real(0.0); }
  static inline Real dummy_precision() { return Real(0.0); }
  static inline int digits10() { return 0; }
};
}  // namespace Eigen

namespace invoc::core {

using Vector3e = Eigen::Matrix<Expr, 3, 1>;
using Matrix3e = Eigen::Matrix<Expr, 3, 3>;
using VectorXe = Eigen::Matrix<Expr, Eigen::Dynamic, 1>;
using MatrixXe = Eigen::Matrix<Expr, Eigen::Dynamic, Eigen::Dynamic>;

/// Converts between Eigen vectors of expressions and ExprVector.
inline std::vector<Expr> ToExprVector(const VectorXe& v) {
  return std::vector<Expr>(v.data(), v.data() + v.size());
}
inline VectorXe ToEigen(const std::vector<Expr>& v) {
  VectorXe out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}

}  // namespace invoc::core

#endif  // INVOC_CORE_EXPR_EIGEN_H_
