// Direct transcription of a fixed-duration optimal control problem into a BlockNlp.
//
// The continuous problem, with node vector z = (s, u), state s and control u:
//
//   minimise  ∫₀ᵀ Σᵢ wᵢ σᵢ ℓᵢ(s, u) + r(s, u) dt
//   s.t.      ṡ = f(s, u),  c(s, u) = 0 on [0, T],  b₀(z(0)) = 0,  b_T(z(T)) = 0,
//             z_lower ≤ z ≤ z_upper,  c_I(s, u) ≥ 0 or ≤ 0 (one-sided path inequalities)
//
// with integrands ℓᵢ (the cost terms, scale σᵢ, weight wᵢ), a fixed regularisation r, dynamics f,
// path constraints c and boundary conditions b. On N intervals of length h = T/N with nodes
// k = 0…N, the variables are X = (z₀, …, z_N[, u_c,0 … u_c,N−1]) and the schemes are
//
//   trapezoidal      s_{k+1} − s_k − h/2 (f_k + f_{k+1}) = 0;  ∫ ≈ Σ βₖ ℓ(z_k), β = h/2, h, …, h, h/2
//   euler (implicit) s_{k+1} − s_k − h f_{k+1} = 0;           ∫ ≈ Σ_{k≥1} h ℓ(z_k);
//                    u₀ enters neither, so it is pinned by the constraint u₀ = 0
//   hermite-simpson  s_c = (s_k + s_{k+1})/2 + h/8 (f_k − f_{k+1}),  f_c = f(s_c, u_c),
//                    s_{k+1} − s_k − h/6 (f_k + 4 f_c + f_{k+1}) = 0;
//                    ∫ ≈ Σ h/6 (ℓ(z_k) + 4 ℓ(s_c, u_c) + ℓ(z_{k+1}))  (Simpson)
//
// Integrands, path and boundary functions are node-local and the defects interval-local, so the
// NLP has four block kinds whatever N is: node, interval, start and goal.
//
// Free final time (OcpSpec::free_duration): T is one more variable, the last of X, within
// [duration_min, duration_max]. The grid is fixed in normalised time τ = t/T ∈ [0, 1], nodes
// τ_k = k/N; with d/dt = (1/T) d/dτ the dynamics ds/dτ = T f(s, u) and dt = T dτ, so every scheme
// above holds with h = T/N written as an expression of the variable T (the defects) and every
// quadrature weight βₖ = β̂ₖ T, β̂ the weights on the normalised grid (h = 1/N), the factor T in
// the block's output (T ℓ(z_k)) and β̂ₖ its coefficient. The node and interval kinds then take
// T as a local variable, so the first and second derivatives in T are as exact as the others.
//
// Time at a node (OcpSpec::time): a symbol the node functions may use for t. Each node instance
// carries its normalised time τ_k = k/N as a parameter and the symbol is replaced by τ_k T (T the
// fixed duration, or the variable T), so t costs no variable and its derivatives in T are exact;
// a Hermite–Simpson midpoint has τ = (k + ½)/N.
//
// Point terms (OcpSpec::term_nodes): a term i with term_nodes[i] = k ≥ 0 is evaluated at node k
// instead of integrated, σᵢ ℓᵢ(z_k) in place of σᵢ ∫ ℓᵢ dt: a coefficient σᵢ at node k's instance
// and none elsewhere (no quadrature weight, no factor T with a free duration, no Simpson
// midpoint), so its derivatives are those of the block core like every other term's.
//
// Node constraints (OcpSpec::node_constraint): lower ≤ g(s, u) ≤ upper at a chosen subset of the
// nodes only (a via-point at one node, a path constraint over a time window), an equality where
// lower == upper, else one-sided like the path inequalities. Each is a block kind of its own whose
// instances sit at its nodes, so the derivatives are those of the block core, exact to any order.
#ifndef INVOC_CORE_TRANSCRIPTION_H_
#define INVOC_CORE_TRANSCRIPTION_H_

#include <memory>
#include <string>
#include <vector>

#include "core/block_nlp.h"
#include "core/expr.h"

namespace invoc::core {

enum class Scheme { kTrapezoidal, kEuler, kHermiteSimpson };

/// "trapezoidal", "euler", "hermite-simpson".
const char* SchemeName(Scheme s);
/// Parses a scheme name; throws std::invalid_argument listing the allowed names.
Scheme ParseScheme(const std::string& name);
std::vector<std::string> SchemeNames();
/// Order of accuracy of the scheme's state approximation (2, 1, 4).
int SchemeOrder(Scheme s);

/// The continuous problem, in symbols of one node. Parameters are symbols with values fixed per
/// problem (start and goal, say) that any function may use; they are inputs, not variables.
struct OcpSpec {
  ExprVector state;           ///< s
  ExprVector control;         ///< u
  ExprVector dynamics;        ///< f(s, u) = ṡ, one per state
  std::vector<std::string> term_names;
  ExprVector terms;           ///< ℓᵢ(s, u)
  std::vector<double> term_scales;   ///< σᵢ (empty: all 1)
  std::vector<double> weights;       ///< wᵢ (empty: all 1)
  /// Per term: −1 integrated, k in 0…N evaluated at node k only (a point term, see above);
  /// empty: all integrated.
  std::vector<int> term_nodes;
  Expr regularization = Expr(0.0);   ///< r(s, u), weight 1
  ExprVector path;            ///< c(s, u) = 0 at every node
  /// One-sided path inequalities at every node: lower ≤ c_I(s, u) (upper = +∞) or
  /// c_I(s, u) ≤ upper (lower = −∞). One-sided, so that the KKT reformulation (core/kkt.h) can
  /// give each its sign-constrained multiplier; write a two-sided limit as two outputs.
  ExprVector path_inequality;
  std::vector<double> path_inequality_lower, path_inequality_upper;
  std::vector<std::string> path_inequality_names;  ///< for messages; optional
  /// Constraints at chosen nodes (see above): g_c with bounds, its nodes (0…N, ascending) and name.
  ExprVector node_constraint;
  std::vector<double> node_constraint_lower, node_constraint_upper;
  std::vector<std::vector<int>> node_constraint_nodes;
  std::vector<std::string> node_constraint_names;
  /// The symbol for the time t (s) at a node in terms, path functions and node constraints (see
  /// above); a non-symbol (the default): none.
  Expr time = Expr(0.0);
  ExprVector start;           ///< b₀(s, u) = 0 at node 0
  ExprVector goal;            ///< b_T(s, u) = 0 at node N
  ExprVector parameters;      ///< symbols
  std::vector<double> parameter_values;
  std::vector<double> lower, upper;  ///< bounds on z = (s, u) at every node; empty: none
  std::vector<std::string> state_names, control_names;  ///< for messages; optional
  double duration = 1.0;      ///< T (s); with free_duration its initial value
  /// T a decision variable within [duration_min, duration_max] (see above).
  bool free_duration = false;
  double duration_min = 0.0, duration_max = kInf;
  /// With free_duration, the symbol the terms may use for the final time T itself (a cost of
  /// time that is a function of T, not an integral: costs/duration.cc), replaced by the variable
  /// T; a non-symbol (the default): none. With a fixed duration the caller replaces it by the
  /// value before (ReachingProblem does).
  Expr final_time = Expr(0.0);
  int intervals = 50;
  Scheme scheme = Scheme::kTrapezoidal;
};

/// The transcribed problem: a BlockNlp plus the maps between X and the nodes.
class Transcription {
 public:
  /// Throws std::invalid_argument for inconsistent sizes or a non-positive duration or N.
  explicit Transcription(const OcpSpec& spec);

  BlockNlp& nlp() { return *nlp_; }
  const BlockNlp& nlp() const { return *nlp_; }
  std::shared_ptr<BlockNlp> shared_nlp() const { return nlp_; }

  int intervals() const { return n_; }
  int node_size() const { return nz_; }
  int num_states() const { return ns_; }
  int num_controls() const { return nu_; }
  int num_terms() const { return nt_; }
  /// h = T/N and T; with a free duration at its initial value (use Duration(x) at a solution).
  double step() const { return h_; }
  double duration() const { return h_ * n_; }
  bool free_duration() const { return free_; }
  /// Global index of the variable T (free duration), else −1.
  int DurationIndex() const { return free_ ? duration_index_ : -1; }
  /// T at x: the variable T, or the fixed duration.
  double Duration(const double* x) const { return free_ ? x[duration_index_] : duration(); }
  Scheme scheme() const { return scheme_; }
  /// Global index of component i of z_k.
  int NodeIndex(int k, int i) const { return k * nz_ + i; }
  /// Global index of component j of the midpoint control of interval k (hermite-simpson).
  int MidpointIndex(int k, int j) const { return (n_ + 1) * nz_ + k * nu_ + j; }
  /// Quadrature weight βₖ of node k (free duration: β̂ₖ on the normalised grid, βₖ = β̂ₖ T).
  double NodeWeight(int k) const { return beta_[k]; }

  /// Sets the weights wᵢ (the objective coefficients change; nothing is recompiled).
  void SetWeights(const std::vector<double>& w);
  const std::vector<double>& weights() const { return nlp_->weights(); }
  const std::vector<double>& term_scales() const { return scales_; }

  /// Initial guess from node values z_k (N+1 rows of node_size()); midpoint controls are set to
  /// the mean of their neighbours' controls.
  void SetInitialGuess(const std::vector<std::vector<double>>& nodes);
  /// The node values z_k of a solution vector.
  std::vector<std::vector<double>> Nodes(const double* x) const;
  /// Times t_k = k h (free duration: at its initial value).
  std::vector<double> Times() const;
  /// Times t_k = k T(x)/N at x.
  std::vector<double> Times(const double* x) const;

  /// ∫ σᵢ ℓᵢ dt under the scheme's quadrature (unweighted, scaled), per term, at x.
  /// (A point term's entry is its scaled value at its node.)
  std::vector<double> TermIntegrals(const double* x) const;
  /// ∫ r dt at x.
  double RegularizationIntegral(const double* x) const;

  /// Number of path inequalities per node, and the row of inequality c at node k (rows after
  /// the defects, path equalities, start and goal).
  int num_path_inequalities() const { return ni_; }
  int PathInequalityRow(int k, int c) const { return inequality_row0_ + k * ni_ + c; }
  /// Number of node constraints, and the row of node constraint c at the j-th of its nodes.
  int num_node_constraints() const { return static_cast<int>(node_constraint_row0_.size()); }
  int NodeConstraintRow(int c, int j) const { return node_constraint_row0_[c] + j; }

  /// Kind indices inside nlp(): node kind outputs are [terms…, r, path…, path inequalities…];
  /// the interval kind's
  /// [defects…, (hermite-simpson) midpoint terms…, midpoint r].
  int node_kind() const { return node_kind_; }
  int interval_kind() const { return interval_kind_; }

 private:
  std::shared_ptr<BlockNlp> nlp_;
  Scheme scheme_;
  int n_, ns_, nu_, nz_, nt_, nc_, ni_ = 0, inequality_row0_ = 0;
  bool free_ = false;
  int duration_index_ = -1;
  double h_;
  double quad_h_;  ///< the step in the quadrature coefficients: h, or 1/N with a free duration
  std::vector<double> beta_, scales_;
  std::vector<int> term_nodes_;  ///< OcpSpec::term_nodes, −1 filled in
  std::vector<int> node_constraint_row0_;
  int node_kind_ = -1, interval_kind_ = -1, start_kind_ = -1, goal_kind_ = -1;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_TRANSCRIPTION_H_
