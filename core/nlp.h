// The generic nonlinear program that every solver in solvers/ consumes:
//
//   minimise f(x)  subject to  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u,
//
// with exact first derivatives, a sparse constraint Jacobian and the sparse lower triangle of the
// Hessian of the Lagrangian  σ f(x) + λᵀ g(x). Patterns are fixed at construction.
#ifndef INVOC_CORE_NLP_H_
#define INVOC_CORE_NLP_H_

#include <limits>
#include <string>
#include <vector>

#include "core/derivative.h"
#include "core/function.h"
#include "core/sparsity.h"

namespace invoc::core {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Numeric NLP interface. Evaluation methods are non-const because implementations keep their
/// workspaces inside; one Nlp object serves one solve at a time.
class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  /// Infinite bounds are ±kInf.
  virtual void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const = 0;
  virtual void InitialGuess(double* x) const = 0;

  virtual double Objective(const double* x) = 0;
  virtual void ObjectiveGradient(const double* x, double* grad) = 0;
  virtual void Constraints(const double* x, double* g) = 0;
  virtual const Sparsity& JacobianPattern() const = 0;
  virtual void JacobianValues(const double* x, double* values) = 0;
  /// Lower triangle (row ≥ col) of ∇²ₓₓ(σ f + λᵀ g).
  virtual const Sparsity& HessianPattern() const = 0;
  virtual void HessianValues(const double* x, double sigma, const double* lambda,
                             double* values) = 0;

  /// Optional names for messages ("q_3[k=12]"); empty by default.
  virtual std::string VariableName(int i) const { return "x[" + std::to_string(i) + "]"; }
  virtual std::string ConstraintName(int i) const { return "g[" + std::to_string(i) + "]"; }
};

/// The description of an NLP by whole-problem expressions (for small problems and tests; the
/// transcription builds node-structured NLPs instead).
struct SymbolicNlpSpec {
  ExprVector x;                  ///< decision variables (symbols)
  std::vector<double> x_lower;   ///< empty: unbounded
  std::vector<double> x_upper;
  std::vector<double> x0;        ///< empty: zeros
  Expr objective;
  ExprVector constraints;
  std::vector<double> g_lower;   ///< empty: equality g = 0
  std::vector<double> g_upper;
};

/// An Nlp from expressions: derivatives taken symbolically once and compiled to tapes.
class SymbolicNlp : public Nlp {
 public:
  /// Throws std::invalid_argument for inconsistent sizes.
  explicit SymbolicNlp(SymbolicNlpSpec spec);

  int num_variables() const override { return static_cast<int>(spec_.x.size()); }
  int num_constraints() const override { return static_cast<int>(spec_.constraints.size()); }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override;
  void InitialGuess(double* x) const override;
  double Objective(const double* x) override;
  void ObjectiveGradient(const double* x, double* grad) override;
  void Constraints(const double* x, double* g) override;
  const Sparsity& JacobianPattern() const override { return jacobian_pattern_; }
  void JacobianValues(const double* x, double* values) override;
  const Sparsity& HessianPattern() const override { return hessian_pattern_; }
  void HessianValues(const double* x, double sigma, const double* lambda,
                     double* values) override;

 private:
  SymbolicNlpSpec spec_;
  Sparsity jacobian_pattern_, hessian_pattern_;
  Function objective_fn_, gradient_fn_, constraints_fn_, jacobian_fn_, hessian_fn_;
  Workspace objective_ws_, gradient_ws_, constraints_ws_, jacobian_ws_, hessian_ws_;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_NLP_H_
