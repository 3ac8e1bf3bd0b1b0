// A partially separable NLP assembled from small compiled blocks.
//
// Every nonlinear function of a transcribed optimal control problem is local: it reads the
// variables of one node, or of one interval (two neighbouring nodes and perhaps a midpoint). So
// the NLP is written as sums of *block* outputs
//
//   f(X)   = Σ_instances Σ_o c_o · o(X[vars]; p)          (outputs that target the objective)
//   g_r(X) = Σ_instances Σ_o c_o · o(X[vars]; p)          (outputs that target constraint r)
//
// where a `BlockKind` is a vector of expressions o(y; p) of local variables y and constant
// parameters p, differentiated symbolically and compiled once (values, sparse Jacobian, and the
// lower triangle of ∇²_yy Σ_o μ_o o). A `BlockInstance` binds a kind to global variable indices,
// parameter values and, per output, a target row and coefficient. Evaluation runs each kind's
// tapes over all its instances in batches, then scatter-adds into the global vectors through
// maps precomputed by Finalize(). Set-up cost and memory of the derivatives thus depend on the
// number of kinds, not on the number of nodes N.
#ifndef INVOC_CORE_BLOCK_NLP_H_
#define INVOC_CORE_BLOCK_NLP_H_

#include <memory>
#include <string>
#include <vector>

#include "core/derivative.h"
#include "core/function.h"
#include "core/nlp.h"
#include "core/sparsity.h"

namespace invoc::core {

/// Outputs o(y; p) with exact, compiled first and second derivatives with respect to y.
class BlockKind {
 public:
  BlockKind(std::string name, ExprVector y, ExprVector p, ExprVector outputs);

  const std::string& name() const { return name_; }
  int num_vars() const { return static_cast<int>(y_.size()); }
  int num_params() const { return static_cast<int>(p_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  const ExprVector& vars() const { return y_; }
  const ExprVector& params() const { return p_; }
  const ExprVector& outputs() const { return outputs_; }

  /// Pattern of ∂o/∂y (num_outputs × num_vars).
  const Sparsity& jacobian_pattern() const { return jacobian_pattern_; }
  /// Pattern of the lower triangle of ∇²_yy Σ_o μ_o o (num_vars × num_vars).
  const Sparsity& hessian_pattern() const { return hessian_pattern_; }

  const Function& values_function() const { return values_fn_; }      ///< (y, p) → o
  const Function& jacobian_function() const { return jacobian_fn_; }  ///< (y, p) → ∂o/∂y nz
  const Function& hessian_function() const { return hessian_fn_; }    ///< (y, p, μ) → H nz

 private:
  std::string name_;
  ExprVector y_, p_, outputs_;
  Sparsity jacobian_pattern_, hessian_pattern_;
  Function values_fn_, jacobian_fn_, hessian_fn_;
};

/// Where one block's outputs go. `rows[o] < 0` sends output o to the objective. An objective
/// output may belong to a weighted term: its coefficient is then c_o · w[weight_index[o]], with
/// the weight vector w of the BlockNlp — one named, weighted sum, so that the bilevel solvers
/// only rewrite w and ∂f/∂wᵢ is term i's own value.
struct BlockInstance {
  std::vector<int> vars;          ///< global variable index of each local variable
  std::vector<double> params;     ///< parameter values
  std::vector<int> rows;          ///< per output: constraint row, or kObjective
  std::vector<double> coefs;      ///< per output: coefficient c_o
  std::vector<int> weight_index;  ///< per output: weight index or kUnweighted (empty: none)
  static constexpr int kObjective = -1;
  static constexpr int kUnweighted = -1;
};

/// The assembled NLP. Build: AddKind, AddInstance, set bounds and guess, then Finalize().
class BlockNlp : public Nlp {
 public:
  BlockNlp(int num_variables, int num_constraints);

  int AddKind(std::shared_ptr<const BlockKind> kind);
  /// Adds an instance of kind `kind`; returns its index within that kind.
  int AddInstance(int kind, BlockInstance instance);
  const BlockKind& kind(int k) const { return *kinds_[k].kind; }
  /// The shared kind itself (to reuse its compiled functions in another BlockNlp).
  std::shared_ptr<const BlockKind> kind_ptr(int k) const { return kinds_[k].kind; }
  int num_kinds() const { return static_cast<int>(kinds_.size()); }
  int num_instances(int kind) const { return static_cast<int>(kinds_[kind].instances.size()); }
  /// Weights of the weighted objective outputs (see BlockInstance::weight_index).
  void SetWeights(std::vector<double> w);
  const std::vector<double>& weights() const { return weights_; }
  int num_weights() const { return static_cast<int>(weights_.size()); }
  /// Sets the number of weights (all 1); before adding instances that use them.
  void SetNumWeights(int n) { weights_.assign(n, 1.0); }
  /// Coefficients and parameters may change after Finalize; nothing else may.
  BlockInstance& instance(int kind, int i) { return kinds_[kind].instances[i]; }
  const BlockInstance& instance(int kind, int i) const { return kinds_[kind].instances[i]; }

  std::vector<double>& x_lower() { return x_lower_; }
  std::vector<double>& x_upper() { return x_upper_; }
  std::vector<double>& g_lower() { return g_lower_; }
  std::vector<double>& g_upper() { return g_upper_; }
  std::vector<double>& x0() { return x0_; }
  std::vector<std::string>& variable_names() { return variable_names_; }
  std::vector<std::string>& constraint_names() { return constraint_names_; }

  /// Checks the instances and builds the global patterns and scatter maps.
  void Finalize();

  int num_variables() const override { return n_; }
  int num_constraints() const override { return m_; }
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
  std::string VariableName(int i) const override;
  std::string ConstraintName(int i) const override;

  /// Per output of every instance of every kind: the value at x (for reports: the value of each
  /// cost term at the solution, say). Indexed [kind][instance * num_outputs + o].
  std::vector<std::vector<double>> BlockOutputs(const double* x);

 private:
  struct KindData {
    std::shared_ptr<const BlockKind> kind;
    std::vector<BlockInstance> instances;
    // Scatter maps, per instance and local non-zero: index into the global Jacobian values
    // (−1 for objective outputs) and into the global Hessian values (with a factor 2 where two
    // local variables are one global variable).
    std::vector<long> jacobian_target;
    std::vector<long> hessian_target;
    std::vector<double> hessian_factor;
    // Batched evaluation buffers.
    std::vector<double> y, p, mu, out;
    Workspace values_ws, jacobian_ws, hessian_ws;
  };

  void Gather(KindData& kd, const double* x, int begin, int count);
  /// Evaluates a kind's values (or Jacobian) tape over all its instances, batch by batch, and
  /// hands each batch to consume(begin, count, out) with out[c * width + j] for instance begin+c.
  template <typename Consume>
  void ForEachBatch(KindData& kd, const double* x, bool jacobian, Consume&& consume);
  /// The effective coefficient of output o of an instance (weights applied).
  double Coef(const BlockInstance& in, int o) const {
    return in.weight_index.empty() || in.weight_index[o] < 0
               ? in.coefs[o]
               : in.coefs[o] * weights_[in.weight_index[o]];
  }
  // Instances per tape run. The interpreter pays one dispatch (an indirect branch, often
  // mispredicted) per instruction and batch, so wide batches win: B1-inverse's KKT node Hessian
  // (5378 instructions, 446 registers, 101 instances) took 270 µs per call in batches of 32 and
  // 105 µs in one batch of 128, its 460 KB of registers still within L2.
  static constexpr int kBatch = 128;

  int n_, m_;
  bool finalized_ = false;
  std::vector<KindData> kinds_;
  std::vector<double> weights_;
  std::vector<double> x_lower_, x_upper_, g_lower_, g_upper_, x0_;
  std::vector<std::string> variable_names_, constraint_names_;
  Sparsity jacobian_pattern_, hessian_pattern_;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_BLOCK_NLP_H_
