#include "core/derivative_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace invoc::core {
namespace {

double EntryError(double exact, double fd) {
  const double e = std::abs(exact - fd) / std::max(1.0, std::abs(fd));
  return std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
}

std::string Format(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Records an entry into the worst-of and the failure list.
class Recorder {
 public:
  Recorder(const DerivativeCheckOptions& options, DerivativeCheckReport* report)
      : options_(options), report_(report) {}

  void Add(DerivativeError* worst, double exact, double fd, bool in_pattern, int row, int col,
           const std::string& where) {
    const double error = EntryError(exact, fd);
    if (error > worst->error || worst->where.empty())
      *worst = DerivativeError{error, exact, fd, row, col, where};
    if (error > options_.tolerance) {
      if (!in_pattern) ++report_->pattern_violations;
      if (static_cast<int>(report_->failures.size()) < options_.max_reported) {
        report_->failures.push_back(where + ": exact " + Format(exact) + ", finite difference " +
                                    Format(fd) + (in_pattern ? "" : " (not in the pattern)"));
      }
    }
  }

 private:
  const DerivativeCheckOptions& options_;
  DerivativeCheckReport* report_;
};

// ∇L = σ ∇f + J_gᵀ λ at x.
void LagrangianGradient(Nlp& nlp, const double* x, double sigma, const std::vector<double>& lambda,
                        std::vector<double>* grad, std::vector<double>* jac_values) {
  nlp.ObjectiveGradient(x, grad->data());
  for (double& v : *grad) v *= sigma;
  nlp.JacobianValues(x, jac_values->data());
  const auto& entries = nlp.JacobianPattern().entries();
  for (std::size_t k = 0; k < entries.size(); ++k)
    (*grad)[entries[k].col] += lambda[entries[k].row] * (*jac_values)[k];
}

}  // namespace

std::string DerivativeCheckReport::Summary() const {
  std::ostringstream os;
  os.precision(3);
  auto line = [&](const char* what, const DerivativeError& e) {
    os << "  " << what << ": worst error " << e.error;
    if (!e.where.empty())
      os << " at " << e.where << " (exact " << e.exact << ", finite difference "
         << e.finite_difference << ")";
    os << '\n';
  };
  os << (ok() ? "ok" : "FAILED") << " (tolerance " << tolerance << ")\n";
  line("gradient", gradient);
  line("jacobian", jacobian);
  line("hessian ", hessian);
  if (pattern_violations > 0)
    os << "  " << pattern_violations
       << " finite-difference non-zeros outside the declared pattern\n";
  for (const std::string& f : failures) os << "  failed: " << f << '\n';
  return os.str();
}

DerivativeCheckReport CheckDerivatives(Nlp& nlp, const double* x0,
                                       const DerivativeCheckOptions& options) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  DerivativeCheckReport report;
  report.tolerance = options.tolerance;
  Recorder recorder(options, &report);

  std::vector<double> lambda = options.lambda;
  if (lambda.empty()) {
    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<double> dist(-1.0, 1.0);
    lambda.resize(m);
    for (double& l : lambda) l = dist(rng);
  } else if (static_cast<int>(lambda.size()) != m) {
    throw std::invalid_argument("CheckDerivatives: lambda has " + std::to_string(lambda.size()) +
                                " entries, expected " + std::to_string(m));
  }

  const Sparsity& jp = nlp.JacobianPattern();
  const Sparsity& hp = nlp.HessianPattern();
  std::vector<double> x(x0, x0 + n);
  std::vector<double> grad(n), jac(jp.nnz()), hess(hp.nnz());
  nlp.ObjectiveGradient(x.data(), grad.data());
  nlp.JacobianValues(x.data(), jac.data());
  nlp.HessianValues(x.data(), options.sigma, lambda.data(), hess.data());

  std::vector<double> g_plus(m), g_minus(m), lg_plus(n), lg_minus(n), jac_scratch(jp.nnz());
  for (int j = 0; j < n; ++j) {
    const double h = options.step * std::max(1.0, std::abs(x0[j]));
    // Forward and backward points; the actual step (x + h) − x is representable exactly.
    x[j] = x0[j] + h;
    const double xp = x[j];
    const double f_plus = nlp.Objective(x.data());
    nlp.Constraints(x.data(), g_plus.data());
    LagrangianGradient(nlp, x.data(), options.sigma, lambda, &lg_plus, &jac_scratch);
    x[j] = x0[j] - h;
    const double xm = x[j];
    const double f_minus = nlp.Objective(x.data());
    nlp.Constraints(x.data(), g_minus.data());
    LagrangianGradient(nlp, x.data(), options.sigma, lambda, &lg_minus, &jac_scratch);
    x[j] = x0[j];
    const double two_h = xp - xm;
    const std::string var = nlp.VariableName(j);

    recorder.Add(&report.gradient, grad[j], (f_plus - f_minus) / two_h, true, -1, j,
                 "d f / d " + var);
    for (int i = 0; i < m; ++i) {
      const long k = jp.Find(i, j);
      recorder.Add(&report.jacobian, k >= 0 ? jac[k] : 0.0, (g_plus[i] - g_minus[i]) / two_h,
                   k >= 0, i, j, "d " + nlp.ConstraintName(i) + " / d " + var);
    }
    // Column j of the Hessian gives the lower-triangle entries (i, j), i ≥ j.
    for (int i = j; i < n; ++i) {
      const long k = hp.Find(i, j);
      recorder.Add(&report.hessian, k >= 0 ? hess[k] : 0.0, (lg_plus[i] - lg_minus[i]) / two_h,
                   k >= 0, i, j, "d2 L / d " + nlp.VariableName(i) + " d " + var);
    }
  }
  return report;
}

}  // namespace invoc::core
