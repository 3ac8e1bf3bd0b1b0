#include "core/nlp.h"

#include <algorithm>
#include <stdexcept>

namespace invoc::core {
namespace {

void CheckSize(const std::vector<double>& v, std::size_t n, const char* what) {
  if (!v.empty() && v.size() != n)
    throw std::invalid_argument(std::string("SymbolicNlp: ") + what + " has " +
                                std::to_string(v.size()) + " entries, expected " +
                                std::to_string(n));
}

}  // namespace

SymbolicNlp::SymbolicNlp(SymbolicNlpSpec spec) : spec_(std::move(spec)) {
  const std::size_t n = spec_.x.size(), m = spec_.constraints.size();
  CheckSize(spec_.x_lower, n, "x_lower");
  CheckSize(spec_.x_upper, n, "x_upper");
  CheckSize(spec_.x0, n, "x0");
  CheckSize(spec_.g_lower, m, "g_lower");
  CheckSize(spec_.g_upper, m, "g_upper");

  const ExprVector& x = spec_.x;
  objective_fn_ = Function("f", {x}, {{spec_.objective}});
  gradient_fn_ = Function("grad_f", {x}, {Gradient(spec_.objective, x)});
  constraints_fn_ = Function("g", {x}, {spec_.constraints});

  SparseExprMatrix jac = SparseJacobian(spec_.constraints, x);
  jacobian_pattern_ = jac.pattern;
  jacobian_fn_ = Function("jac_g", {x}, {jac.values});

  // Hessian of the Lagrangian σ f + λᵀ g with σ and λ as extra symbolic inputs.
  const Expr sigma = Expr::Symbol("sigma");
  const ExprVector lambda = Expr::Symbols("lambda", static_cast<int>(m));
  Expr lagrangian = sigma * spec_.objective;
  for (std::size_t i = 0; i < m; ++i) lagrangian += lambda[i] * spec_.constraints[i];
  SparseExprMatrix hess = SparseHessianLower(lagrangian, x);
  hessian_pattern_ = hess.pattern;
  hessian_fn_ = Function("hess_L", {x, {sigma}, lambda}, {hess.values});

  objective_ws_ = objective_fn_.MakeWorkspace();
  gradient_ws_ = gradient_fn_.MakeWorkspace();
  constraints_ws_ = constraints_fn_.MakeWorkspace();
  jacobian_ws_ = jacobian_fn_.MakeWorkspace();
  hessian_ws_ = hessian_fn_.MakeWorkspace();
}

void SymbolicNlp::Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  const std::size_t n = spec_.x.size(), m = spec_.constraints.size();
  for (std::size_t i = 0; i < n; ++i) {
    x_l[i] = spec_.x_lower.empty() ? -kInf : spec_.x_lower[i];
    x_u[i] = spec_.x_upper.empty() ? kInf : spec_.x_upper[i];
  }
  for (std::size_t i = 0; i < m; ++i) {
    g_l[i] = spec_.g_lower.empty() ? 0.0 : spec_.g_lower[i];
    g_u[i] = spec_.g_upper.empty() ? 0.0 : spec_.g_upper[i];
  }
}

void SymbolicNlp::InitialGuess(double* x) const {
  if (spec_.x0.empty()) std::fill_n(x, spec_.x.size(), 0.0);
  else std::copy(spec_.x0.begin(), spec_.x0.end(), x);
}

double SymbolicNlp::Objective(const double* x) {
  double f = 0.0;
  double* out = &f;
  objective_fn_.Eval(&x, &out, &objective_ws_);
  return f;
}

void SymbolicNlp::ObjectiveGradient(const double* x, double* grad) {
  gradient_fn_.Eval(&x, &grad, &gradient_ws_);
}

void SymbolicNlp::Constraints(const double* x, double* g) {
  constraints_fn_.Eval(&x, &g, &constraints_ws_);
}

void SymbolicNlp::JacobianValues(const double* x, double* values) {
  jacobian_fn_.Eval(&x, &values, &jacobian_ws_);
}

void SymbolicNlp::HessianValues(const double* x, double sigma, const double* lambda,
                                double* values) {
  const double* in[3] = {x, &sigma, lambda};
  hessian_fn_.Eval(in, &values, &hessian_ws_);
}

}  // namespace invoc::core
