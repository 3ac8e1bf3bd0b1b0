// Single-level reformulation of a bilevel problem by the lower level's first-order conditions.
//
// Lower level (llp), a BlockNlp with a weighted objective, equality rows h, one-sided
// inequality rows g (g_r ≥ l_r or g_r ≤ u_r) and variable bounds X_l ≤ X ≤ X_u:
//
//   min_X  f(X | w) = Σ_o c_o m_o(w) o(X)     s.t.  h(X) = 0,  g(X) ≥ l / ≤ u,  X_l ≤ X ≤ X_u
//
// (m_o(w) = w_i for an output of term i, 1 for an unweighted one). With Ipopt's sign convention,
// L = f + λᵀ(h, g) − ζ_Lᵀ(X − X_l) + ζ_Uᵀ(X − X_u), the reformulated problem over (w, X, λ, ζ) is
//
//   min  D(X)   s.t.  ∇_X L = 0,  h(X) = 0,  g(X) ≥ l / ≤ u,  X_l ≤ X ≤ X_u,  Σᵢ wᵢ = 1,  w ≥ 0,
//                     λ_r ≤ 0 (a lower row) / ≥ 0 (an upper row),  ζ ≥ 0,
//                     −λ_r (g_r − l_r) ≤ τ,  λ_r (u_r − g_r) ≤ τ,  ζ_L (X − X_l) ≤ τ,  ζ_U (X_u − X) ≤ τ
//
// — a mathematical program with complementarity constraints (MPCC) in Scholtes' relaxation: at
// τ = 0 the products are complementarity conditions 0 ≤ μ ⟂ gap ≥ 0, which violate every
// constraint qualification, so τ is driven to 0 over warm-started solves (solvers/bilevel_kkt.h;
// docs/method.md, "Limits in the lower level"). Without inequalities or bounds there is nothing
// to relax and the problem is the paper's.
//
// where the upper-level objective D is added by the caller as further blocks. Every llp block
// kind K(y; p) with outputs o becomes one KKT block kind K'(y, w_K, λ_K; p, c) with outputs
// ∇_y (Σ_o c_o m_o o) — scatter-added into the stationarity rows of y's variables — followed by
// K's own constraint outputs. K' is differentiated symbolically like any kind, so the KKT
// Jacobian holds the llp Lagrangian Hessian, the cost gradients (the columns of w) and ∇h, and the
// KKT Hessian holds the llp's third derivatives contracted with the KKT multipliers — all exact,
// all derived once per kind, whatever N is.
#ifndef INVOC_CORE_KKT_H_
#define INVOC_CORE_KKT_H_

#include <memory>

#include "core/block_nlp.h"

namespace invoc::core {

/// Variable and row layout of the reformulated problem.
struct KktLayout {
  int num_weights = 0;
  int num_llp_variables = 0;
  int num_llp_constraints = 0;
  int num_bound_multipliers = 0;  ///< ζ: one per finite llp variable bound
  int num_extra_variables = 0;    ///< upper-level variables (e.g. arc lengths), after ζ
  int num_extra_constraints = 0;  ///< upper-level constraints, after the simplex row

  /// One complementarity pair 0 ≤ μ ⟂ gap ≥ 0 of the MPCC, relaxed to μ · gap ≤ τ in `row`.
  struct Pair {
    enum Side { kRowLower, kRowUpper, kVariableLower, kVariableUpper };
    Side side;
    int index;        ///< llp row (kRow…) or llp variable (kVariable…)
    int multiplier;   ///< KKT variable of λ_r or ζ
    int row;          ///< KKT row of the relaxed product
    double bound;     ///< l or u of the llp
  };
  std::vector<Pair> pairs;
  int num_complementarity() const { return static_cast<int>(pairs.size()); }

  int weight_offset() const { return 0; }
  int x_offset() const { return num_weights; }
  int lambda_offset() const { return num_weights + num_llp_variables; }
  int bound_multiplier_offset() const { return lambda_offset() + num_llp_constraints; }
  int extra_offset() const { return bound_multiplier_offset() + num_bound_multipliers; }
  int num_variables() const { return extra_offset() + num_extra_variables; }
  int stationarity_row() const { return 0; }
  int constraint_row() const { return num_llp_variables; }
  int complementarity_row() const { return num_llp_variables + num_llp_constraints; }
  int simplex_row() const { return complementarity_row() + num_complementarity(); }
  int extra_row() const { return simplex_row() + 1; }
  int num_constraints() const { return extra_row() + num_extra_constraints; }
};

/// Builds the reformulated problem's blocks (not finalized: the caller adds the upper-level
/// objective blocks, sets the initial guess, then calls Finalize()). Bounds: 0 ≤ w ≤ 1, the
/// llp's bounds on X and its row bounds on (h, g), the multipliers' signs; the relaxed products
/// have upper bound τ = 0 until SetComplementarityRelaxation. Throws std::invalid_argument if an
/// llp kind's instances do not share their output roles, or an inequality row is two-sided or
/// the sum of more than one block output.
/// `extra_variables` and `extra_constraints` reserve room for the upper level's own variables
/// and equality constraints (free, = 0 by default; the caller sets bounds and blocks).
std::shared_ptr<BlockNlp> BuildKktNlp(const BlockNlp& llp, KktLayout* layout,
                                      int extra_variables = 0, int extra_constraints = 0);

/// Sets the relaxation τ ≥ 0 of every complementarity product (the upper bound of its row).
void SetComplementarityRelaxation(BlockNlp* kkt, const KktLayout& layout, double tau);

/// Initial values of the bound multipliers ζ from an llp solve's z_L, z_U (Ipopt's; empty:
/// zeros), written into the KKT's x0.
void InitBoundMultipliers(BlockNlp* kkt, const KktLayout& layout,
                          const std::vector<double>& z_lower, const std::vector<double>& z_upper);

/// What the complementarity pairs look like at a KKT point x: the largest product μ · gap, and
/// how many pairs are active (gap ≤ tol), biactive (gap ≤ tol and |μ| ≤ tol) and strictly active.
struct ComplementarityState {
  double max_product = 0.0;
  int active = 0, biactive = 0, strictly_active = 0;
  std::vector<int> active_pairs;  ///< indices into layout.pairs
  std::vector<int> biactive_pairs;
};
ComplementarityState InspectComplementarity(BlockNlp& kkt, const KktLayout& layout,
                                            const double* x, double gap_tol, double mult_tol);

}  // namespace invoc::core

#endif  // INVOC_CORE_KKT_H_
