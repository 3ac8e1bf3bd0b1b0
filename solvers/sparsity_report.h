// Where the non-zeros of a node-structured NLP come from, and what they cost Ipopt's linear solver.
//
// For a BlockNlp (the forward transcription, or its KKT single-level reformulation) the report
// derives every count from the block kinds alone — each kind's local Jacobian and Hessian
// patterns mapped through its instances' variable indices and target rows — so the totals are
// the union of the blocks, computed independently of BlockNlp::Finalize:
//
//   J_g entries:  (rows[o], vars[v]) for every local entry (o, v) of ∂o/∂y with rows[o] ≥ 0
//   ∇²L entries:  (max(vars[i], vars[j]), min(·)) for every local lower entry (i, j)
//
// Ipopt factorises, in every iteration, the augmented (KKT) system of the barrier problem
//
//   [ W + Σ_x + δ_x I       0        J_cᵀ      J_dᵀ  ]     W = ∇²L (lower triangle from the NLP)
//   [       0          Σ_s + δ_x I    0        −I    ]     c: equality rows, d: inequality rows
//   [      J_c              0       −δ_c I      0    ]     s: one slack per inequality row
//   [      J_d             −I         0      −δ_c I  ]
//
// of dimension n + m_d + m_c + m_d (n free variables: Ipopt removes fixed ones, x_l = x_u, by
// default), whose pattern is the Hessian's lower triangle with its diagonal, the Jacobian and the
// diagonals. Its fill-in under a fill-reducing ordering is what the symbolic analysis of a
// Cholesky / LDLᵀ factorisation predicts: nnz(L) from the elimination tree's column counts, and
// flops Σⱼ cⱼ² (cⱼ: non-zeros of column j of L) — CHOLMOD's figure for LLᵀ; an LDLᵀ with pivoting
// (MUMPS) follows the same pattern when it does not delay pivots.
#ifndef INVOC_SOLVERS_SPARSITY_REPORT_H_
#define INVOC_SOLVERS_SPARSITY_REPORT_H_

#include <string>
#include <vector>

#include "core/block_nlp.h"
#include "core/kkt.h"
#include "core/sparsity.h"

namespace invoc::solvers {

/// The non-zeros one block kind contributes.
struct BlockSparsity {
  std::string kind;   ///< the kind's name ("node", "interval", "kkt_node", "simplex", …)
  std::string role;   ///< what its rows are: "path", "defects", "boundary", "stationarity + …",
                      ///< "weights", "upper level"
  int instances = 0;
  int outputs = 0;           ///< per instance
  int constraint_rows = 0;   ///< distinct global rows its outputs target
  long jacobian_local = 0;   ///< Σ over instances of the local Jacobian entries of constraint outputs
  long jacobian_touched = 0; ///< distinct global Jacobian entries it writes
  long jacobian_own = 0;     ///< of those, the ones no earlier kind writes (Σ over kinds = total)
  long hessian_local = 0;
  long hessian_touched = 0;
  long hessian_own = 0;
};

/// A named range [begin, end) of variables or constraint rows.
struct IndexGroup {
  std::string name;
  int begin = 0;
  int end = 0;
};

/// The non-zeros of the global Jacobian (rows × cols group) or Hessian (lower: row ≥ col group).
struct RegionCount {
  std::string rows;
  std::string cols;
  long nnz = 0;
};

/// One fill-reducing ordering's symbolic factorisation of the augmented system.
struct OrderingStats {
  std::string ordering;  ///< natural, amd, colamd, symamd, metis, nesdis
  bool available = true;
  std::string note;      ///< why not available, or how it was computed
  long nnz_l = 0;        ///< non-zeros of the factor L, diagonal included
  long fill = 0;         ///< nnz(L) − nnz(lower triangle of the matrix)
  double flops = 0.0;    ///< Σⱼ cⱼ²
  double analyse_s = 0.0;
};

/// The augmented system Ipopt factorises (see the file comment).
struct AugmentedSystem {
  int dimension = 0;
  int free_variables = 0;
  int slacks = 0;
  long nnz_lower = 0;          ///< lower triangle, diagonal included
  core::Sparsity pattern;      ///< lower triangle
  std::vector<IndexGroup> groups;  ///< variable, slack and row blocks along the diagonal
  std::vector<OrderingStats> orderings;
};

struct SparsityReport {
  std::string name;  ///< "forward", "kkt"
  int variables = 0;
  int constraints = 0;
  int equality_constraints = 0;
  int fixed_variables = 0;   ///< x_l = x_u: Ipopt removes them (fixed_variable_treatment)
  long jacobian_nnz = 0;     ///< union of the blocks
  long hessian_nnz = 0;      ///< lower triangle, union of the blocks
  /// What Ipopt counts: entries in columns (Hessian: rows or columns) of fixed variables dropped,
  /// the Jacobian split into equality and inequality rows.
  long ipopt_equality_jacobian_nnz = 0;
  long ipopt_inequality_jacobian_nnz = 0;
  long ipopt_hessian_nnz = 0;
  std::vector<BlockSparsity> blocks;
  std::vector<IndexGroup> variable_groups, row_groups;
  std::vector<RegionCount> jacobian_regions, hessian_regions;
  core::Sparsity jacobian, hessian;  ///< the global patterns, assembled from the blocks
  AugmentedSystem kkt;
};

/// Which orderings to analyse; all by default.
struct SparsityOptions {
  bool natural = true;
  bool amd = true;
  bool colamd = true;
  bool symamd = true;
  bool metis = true;
  bool nesdis = true;
  bool orderings = true;  ///< false: skip the symbolic analyses altogether
};

/// The report of a finalized BlockNlp. `layout` (for a KKT reformulation) names the variable and
/// row groups (weights, x, λ, upper level; stationarity, llp constraints, simplex, upper level);
/// without it the rows are grouped by the kind that targets them and the variables form one group.
SparsityReport AnalyzeSparsity(const core::BlockNlp& nlp, const std::string& name,
                               const core::KktLayout* layout = nullptr,
                               const SparsityOptions& options = {});

/// The augmented system's lower pattern for given patterns and bounds (see the file comment).
AugmentedSystem AugmentedSystemOf(const core::Sparsity& jacobian, const core::Sparsity& hessian,
                                  const std::vector<bool>& fixed_variable,
                                  const std::vector<bool>& equality_row);

/// Symbolic factorisations of a symmetric pattern given by its lower triangle (row ≥ col), one per
/// ordering: AMD, METIS and CHOLMOD's nested dissection through cholmod_analyze; COLAMD (a column
/// ordering of the full symmetric pattern, as an LU would use) and SYMAMD through colamd.h, their
/// permutations then analysed by cholmod_analyze_p; natural as the baseline.
std::vector<OrderingStats> AnalyzeOrderings(const core::Sparsity& lower,
                                            const SparsityOptions& options = {});

/// The role of a block kind from its name (see BlockSparsity::role).
std::string BlockRole(const std::string& kind_name);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_SPARSITY_REPORT_H_
