// Single-level reformulation of a bilevel problem by the lower level's first-order conditions.
//
// Lower level (llp), a BlockNlp with equality constraints only and a weighted objective:
//
//   min_X  f(X | w) = Σ_o c_o m_o(w) o(X)     s.t.  h(X) = 0
//
// (m_o(w) = w_i for an output of term i, 1 for an unweighted one). With L = f + λᵀh, the
// reformulated problem over (w, X, λ) is
//
//   min  D(X)   s.t.  ∇_X L(X, λ | w) = 0,  h(X) = 0,  Σᵢ wᵢ = 1,  w ≥ 0,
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
  int num_extra_variables = 0;    ///< upper-level variables (e.g. arc lengths), after λ
  int num_extra_constraints = 0;  ///< upper-level constraints, after the simplex row
  int weight_offset() const { return 0; }
  int x_offset() const { return num_weights; }
  int lambda_offset() const { return num_weights + num_llp_variables; }
  int extra_offset() const { return lambda_offset() + num_llp_constraints; }
  int num_variables() const { return extra_offset() + num_extra_variables; }
  int stationarity_row() const { return 0; }
  int constraint_row() const { return num_llp_variables; }
  int simplex_row() const { return num_llp_variables + num_llp_constraints; }
  int extra_row() const { return simplex_row() + 1; }
  int num_constraints() const { return extra_row() + num_extra_constraints; }
};

/// Builds the reformulated problem's blocks (not finalized: the caller adds the upper-level
/// objective blocks, sets the initial guess, then calls Finalize()). Bounds: 0 ≤ w ≤ 1, X and λ
/// free (the llp's own bounds are dropped — docs/method.md: bounds would make the conditions a
/// complementarity problem). Throws std::invalid_argument if an llp kind's instances do not share
/// their output roles.
/// `extra_variables` and `extra_constraints` reserve room for the upper level's own variables
/// and equality constraints (free, = 0 by default; the caller sets bounds and blocks).
std::shared_ptr<BlockNlp> BuildKktNlp(const BlockNlp& llp, KktLayout* layout,
                                      int extra_variables = 0, int extra_constraints = 0);

}  // namespace invoc::core

#endif  // INVOC_CORE_KKT_H_
