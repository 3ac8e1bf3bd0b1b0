#include "solvers/lower_level_sensitivity.h"

#include <suitesparse/umfpack.h>

#include <cmath>
#include <cstdio>

namespace invoc::solvers {
namespace {

bool Near(double value, double bound, double tol) {
  return std::isfinite(bound) && std::abs(value - bound) <= tol * (1.0 + std::abs(bound));
}

void NoteWeak(ActiveSet* a, const std::string& name) {
  ++a->weakly_active;
  if (a->weakly_active_names.size() < 5) a->weakly_active_names.push_back(name);
}

std::string Describe(const ActiveSet& a, const SensitivityOptions& options) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "active set: %d equality rows, %d of %d inequality rows active, %d fixed "
                "variables, %d variables at a bound",
                a.equality_rows, a.active_inequality_rows,
                a.active_inequality_rows + a.inactive_inequality_rows, a.fixed_variables,
                a.active_bounds);
  std::string text = buf;
  if (a.weakly_active > 0) {
    std::snprintf(buf, sizeof buf,
                  "; %d weakly active (multiplier <= %.3g: strict complementarity fails, the "
                  "derivative is one-sided and the hypergradient is not defined there:",
                  a.weakly_active, options.multiplier_tol);
    text += buf;
    for (const std::string& n : a.weakly_active_names) text += " " + n;
    if (a.weakly_active > static_cast<int>(a.weakly_active_names.size())) text += " ...";
    text += ")";
  }
  return text;
}

}  // namespace

ActiveSet FindActiveSet(core::BlockNlp& nlp, const std::vector<double>& x,
                        const std::vector<double>& lambda, const std::vector<double>& z_lower,
                        const std::vector<double>& z_upper, const SensitivityOptions& options) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> xl(n), xu(n), gl(m), gu(m), g(m);
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  nlp.Constraints(x.data(), g.data());
  const double tol = options.activity_tol;
  ActiveSet a;
  for (int r = 0; r < m; ++r) {
    if (gl[r] == gu[r]) {
      ++a.equality_rows;
      a.rows.push_back(r);
      continue;
    }
    if (!Near(g[r], gl[r], tol) && !Near(g[r], gu[r], tol)) {
      ++a.inactive_inequality_rows;
      continue;
    }
    ++a.active_inequality_rows;
    a.rows.push_back(r);
    if (!lambda.empty() && std::abs(lambda[r]) <= options.multiplier_tol)
      NoteWeak(&a, nlp.ConstraintName(r));
  }
  for (int j = 0; j < n; ++j) {
    if (xl[j] == xu[j]) {
      ++a.fixed_variables;
      a.held.push_back(j);
      continue;
    }
    const bool at_lower = Near(x[j], xl[j], tol), at_upper = Near(x[j], xu[j], tol);
    if (!at_lower && !at_upper) continue;
    ++a.active_bounds;
    a.held.push_back(j);
    const std::vector<double>& z = at_lower ? z_lower : z_upper;
    if (!z.empty() && std::abs(z[j]) <= options.multiplier_tol) NoteWeak(&a, nlp.VariableName(j));
  }
  return a;
}

bool LowerLevelSensitivity(core::BlockNlp& nlp, const std::vector<double>& x,
                           const std::vector<double>& lambda, const std::vector<double>& z_lower,
                           const std::vector<double>& z_upper, Sensitivity* out,
                           std::string* error, const SensitivityOptions& options) {
  const int n = nlp.num_variables(), m = nlp.num_constraints(), nw = nlp.num_weights();
  out->variables = n;
  out->weights = nw;
  out->active = FindActiveSet(nlp, x, lambda, z_lower, z_upper, options);
  out->message = Describe(out->active, options);
  // Index maps: free variable j → position, kept row r → position after the free variables.
  std::vector<long> var_pos(n, -1), row_pos(m, -1);
  std::vector<char> held(n, 0);
  for (int j : out->active.held) held[j] = 1;
  long dim = 0;
  for (int j = 0; j < n; ++j)
    if (!held[j]) var_pos[j] = dim++;
  for (int r : out->active.rows) row_pos[r] = dim++;

  // Triplets of the reduced symmetric KKT matrix [H_FF J_AFᵀ; J_AF 0].
  std::vector<SuiteSparse_long> ti, tj;
  std::vector<double> tx;
  auto add = [&](long i, long j, double v) {
    ti.push_back(i);
    tj.push_back(j);
    tx.push_back(v);
  };
  const auto& hp = nlp.HessianPattern();
  std::vector<double> hv(hp.nnz());
  std::vector<double> lam = lambda;
  lam.resize(m, 0.0);
  nlp.HessianValues(x.data(), 1.0, lam.data(), hv.data());
  for (std::size_t k = 0; k < hp.nnz(); ++k) {
    const auto& e = hp.entries()[k];
    const long i = var_pos[e.row], j = var_pos[e.col];
    if (i < 0 || j < 0) continue;
    add(i, j, hv[k]);
    if (i != j) add(j, i, hv[k]);
  }
  const auto& jp = nlp.JacobianPattern();
  std::vector<double> jv(jp.nnz());
  nlp.JacobianValues(x.data(), jv.data());
  for (std::size_t k = 0; k < jp.nnz(); ++k) {
    const auto& e = jp.entries()[k];
    const long r = row_pos[e.row], j = var_pos[e.col];
    if (r < 0 || j < 0) continue;
    add(r, j, jv[k]);
    add(j, r, jv[k]);
  }
  const SuiteSparse_long nz = static_cast<SuiteSparse_long>(tx.size());
  std::vector<SuiteSparse_long> ap(dim + 1), ai(nz);
  std::vector<double> ax(nz);
  if (dim == 0) {  // every variable held: x* does not move
    out->dx_dw.assign(static_cast<std::size_t>(n) * nw, 0.0);
    return true;
  }
  if (umfpack_dl_triplet_to_col(dim, dim, nz, ti.data(), tj.data(), tx.data(), ap.data(),
                                ai.data(), ax.data(), nullptr) != UMFPACK_OK) {
    if (error) *error = "UMFPACK could not assemble the KKT matrix";
    return false;
  }
  void* symbolic = nullptr;
  void* numeric = nullptr;
  int status = umfpack_dl_symbolic(dim, dim, ap.data(), ai.data(), ax.data(), &symbolic,
                                   nullptr, nullptr);
  if (status == UMFPACK_OK)
    status = umfpack_dl_numeric(ap.data(), ai.data(), ax.data(), symbolic, &numeric, nullptr,
                                nullptr);
  umfpack_dl_free_symbolic(&symbolic);
  if (status != UMFPACK_OK) {
    if (numeric) umfpack_dl_free_numeric(&numeric);
    if (error)
      *error = status == UMFPACK_WARNING_singular_matrix
                   ? "the lower-level KKT matrix on the active set is singular at this "
                     "solution (" + out->message + ")"
                   : "UMFPACK factorisation failed (status " + std::to_string(status) + ")";
    return false;
  }
  // ∇Fᵢ = ∇f(x | w = eᵢ) − ∇f(x | w = 0): the objective is affine in the weights.
  const std::vector<double> saved = nlp.weights();
  std::vector<double> base(n), gi(n), rhs(dim), sol(dim);
  nlp.SetWeights(std::vector<double>(nw, 0.0));
  nlp.ObjectiveGradient(x.data(), base.data());
  out->dx_dw.assign(static_cast<std::size_t>(n) * nw, 0.0);
  for (int i = 0; i < nw && status == UMFPACK_OK; ++i) {
    std::vector<double> e(nw, 0.0);
    e[i] = 1.0;
    nlp.SetWeights(e);
    nlp.ObjectiveGradient(x.data(), gi.data());
    std::fill(rhs.begin(), rhs.end(), 0.0);
    for (int j = 0; j < n; ++j)
      if (var_pos[j] >= 0) rhs[var_pos[j]] = -(gi[j] - base[j]);
    status = umfpack_dl_solve(UMFPACK_A, ap.data(), ai.data(), ax.data(), sol.data(),
                              rhs.data(), numeric, nullptr, nullptr);
    for (int j = 0; j < n; ++j)
      if (var_pos[j] >= 0) out->dx_dw[static_cast<std::size_t>(i) * n + j] = sol[var_pos[j]];
  }
  nlp.SetWeights(saved);
  umfpack_dl_free_numeric(&numeric);
  if (status != UMFPACK_OK) {
    if (error) *error = "UMFPACK solve failed (status " + std::to_string(status) + ")";
    return false;
  }
  return true;
}

}  // namespace invoc::solvers
