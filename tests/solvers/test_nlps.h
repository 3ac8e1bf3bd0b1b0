// Test helpers: an Nlp decorator that forwards to another Nlp and lets a test corrupt or count
// single callbacks.
#ifndef INVOC_TESTS_SOLVERS_TEST_NLPS_H_
#define INVOC_TESTS_SOLVERS_TEST_NLPS_H_

#include <functional>

#include "core/nlp.h"

namespace invoc::testing {

class WrappedNlp : public core::Nlp {
 public:
  explicit WrappedNlp(core::Nlp* inner) : inner_(inner) {}

  int num_variables() const override { return inner_->num_variables(); }
  int num_constraints() const override { return inner_->num_constraints(); }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    inner_->Bounds(x_l, x_u, g_l, g_u);
  }
  void InitialGuess(double* x) const override { inner_->InitialGuess(x); }
  double Objective(const double* x) override {
    ++objective_calls;
    return inner_->Objective(x);
  }
  void ObjectiveGradient(const double* x, double* grad) override {
    inner_->ObjectiveGradient(x, grad);
    if (corrupt_gradient) corrupt_gradient(x, grad);
  }
  void Constraints(const double* x, double* g) override { inner_->Constraints(x, g); }
  const core::Sparsity& JacobianPattern() const override {
    return jacobian_pattern_override ? *jacobian_pattern_override : inner_->JacobianPattern();
  }
  void JacobianValues(const double* x, double* values) override {
    if (jacobian_pattern_override) {
      // Values of the inner pattern restricted to the override (a sub-pattern).
      std::vector<double> all(inner_->JacobianPattern().nnz());
      inner_->JacobianValues(x, all.data());
      const auto& entries = jacobian_pattern_override->entries();
      for (std::size_t k = 0; k < entries.size(); ++k)
        values[k] = all[inner_->JacobianPattern().Find(entries[k].row, entries[k].col)];
      return;
    }
    inner_->JacobianValues(x, values);
  }
  const core::Sparsity& HessianPattern() const override { return inner_->HessianPattern(); }
  void HessianValues(const double* x, double sigma, const double* lambda, double* values) override {
    ++hessian_calls;
    inner_->HessianValues(x, sigma, lambda, values);
    if (corrupt_hessian) corrupt_hessian(values);
  }
  std::string VariableName(int i) const override { return "v" + std::to_string(i); }

  std::function<void(const double*, double*)> corrupt_gradient;
  std::function<void(double*)> corrupt_hessian;
  const core::Sparsity* jacobian_pattern_override = nullptr;
  int objective_calls = 0;
  int hessian_calls = 0;

 private:
  core::Nlp* inner_;
};

}  // namespace invoc::testing

#endif  // INVOC_TESTS_SOLVERS_TEST_NLPS_H_
