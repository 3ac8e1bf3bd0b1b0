#include "formulation/identifiability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

namespace invoc::formulation {
namespace {

/// P G = G − Jᵀ(JJᵀ)⁻¹ J G. Sparse LDLᵀ of JJᵀ with one step of iterative refinement (the
/// normal equations square J's condition); where JJᵀ is singular (rank-deficient J), a dense
/// column-pivoted QR of Jᵀ: P G = Q₂Q₂ᵀ G with Q₂ the columns of Q beyond the rank.
Eigen::MatrixXd ProjectOnNullSpace(const Eigen::MatrixXd& G, const Eigen::SparseMatrix<double>& J,
                                   int* rank) {
  if (J.rows() == 0) {
    *rank = 0;
    return G;
  }
  const Eigen::SparseMatrix<double> Jt = J.transpose();
  const Eigen::SparseMatrix<double> A = J * Jt;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  bool ok = ldlt.info() == Eigen::Success;
  if (ok) {
    const Eigen::VectorXd d = ldlt.vectorD();
    const double dmax = d.cwiseAbs().maxCoeff();
    ok = dmax > 0.0 && d.minCoeff() > 1e-12 * dmax;
  }
  if (ok) {
    const Eigen::MatrixXd JG = J * G;
    Eigen::MatrixXd Y = ldlt.solve(JG);
    Eigen::MatrixXd PG = G - Jt * Y;
    Y = ldlt.solve(J * PG);  // refinement: J P G should be 0
    PG -= Jt * Y;
    *rank = static_cast<int>(J.rows());
    return PG;
  }
  const Eigen::MatrixXd Jt_dense = Eigen::MatrixXd(Jt);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Jt_dense);
  const int r = static_cast<int>(qr.rank());
  Eigen::MatrixXd QtG = qr.householderQ().transpose() * G;
  QtG.topRows(r).setZero();
  *rank = r;
  return qr.householderQ() * QtG;
}

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

IdentifiabilityReport AnalyzeProjectedGradients(const Eigen::MatrixXd& G,
                                                const Eigen::SparseMatrix<double>& J,
                                                const std::vector<double>& weights,
                                                const std::vector<std::string>& terms,
                                                const IdentifiabilityOptions& options) {
  const int n = static_cast<int>(G.rows()), k = static_cast<int>(G.cols());
  if (J.cols() != n || static_cast<int>(weights.size()) != k ||
      static_cast<int>(terms.size()) != k)
    throw std::invalid_argument("identifiability: inconsistent sizes of G, J, weights, terms");
  IdentifiabilityReport rep;
  rep.terms = terms;
  rep.variables = n;
  rep.constraints = static_cast<int>(J.rows());
  const Eigen::MatrixXd PG = ProjectOnNullSpace(G, J, &rep.constraint_rank);

  for (int i = 0; i < k; ++i) {
    rep.gradient_norms.push_back(G.col(i).norm());
    rep.projected_norms.push_back(PG.col(i).norm());
  }
  if (k == 0) return rep;
  rep.singular_values = ToVector(Eigen::JacobiSVD<Eigen::MatrixXd>(PG).singularValues());

  // The simplex tangent space: the columns of a Householder Q of the ones vector beyond the
  // first form an orthonormal basis of {δw : Σδw = 0}.
  if (k >= 2) {
    const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(k, 1);
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(ones).householderQ();
    const Eigen::MatrixXd B = Q.rightCols(k - 1);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(PG * B, Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    rep.simplex_singular_values = ToVector(s);
    const double smin = s[s.size() - 1];
    rep.condition_number = smin > 0.0 ? s[0] / smin : std::numeric_limits<double>::infinity();
    Eigen::VectorXd dir = B * svd.matrixV().col(s.size() - 1);
    Eigen::Index imax = 0;
    dir.cwiseAbs().maxCoeff(&imax);
    if (dir[imax] < 0.0) dir = -dir;
    rep.weak_direction = ToVector(dir);
  }

  rep.cosines.assign(k, std::vector<double>(k, 0.0));
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      const double na = rep.projected_norms[a], nb = rep.projected_norms[b];
      rep.cosines[a][b] = na > 0.0 && nb > 0.0 ? PG.col(a).dot(PG.col(b)) / (na * nb) : 0.0;
    }

  auto stationary = [&](int i) {
    return rep.projected_norms[i] <= options.stationary_fraction * rep.gradient_norms[i];
  };
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b) {
      double total = 0.0;
      for (double v : weights) total += std::max(0.0, v);
      const double share =
          total > 0.0 ? (std::max(0.0, weights[a]) + std::max(0.0, weights[b])) / total : 1.0;
      TermPair pair{a, b, rep.cosines[a][b], ""};
      if (share >= options.pair_weight_share) {
        // w_A P∇F_A + w_B P∇F_B ≈ 0 forces parallel gradients: ask instead whether the motion
        // is optimal for each of the two alone.
        if (!(stationary(a) && stationary(b))) continue;
        pair.reason = "the motion is stationary for each alone (projected gradients " +
                      Format("%.2g", rep.projected_norms[a] / rep.gradient_norms[a]) + " and " +
                      Format("%.2g", rep.projected_norms[b] / rep.gradient_norms[b]) +
                      " of their full norms)";
      } else {
        if (std::abs(pair.cos) <= options.parallel_cos) continue;
        pair.reason = "projected gradients parallel, |cos| = " + Format("%.4f", std::abs(pair.cos));
      }
      rep.warnings.push_back("terms " + terms[a] + " and " + terms[b] +
                             " cannot be told apart on this motion (" + pair.reason + ")");
      rep.indistinguishable.push_back(pair);
    }
  return rep;
}

IdentifiabilityReport AnalyzeIdentifiability(core::BlockNlp& llp, const std::vector<double>& x,
                                             const std::vector<double>& weights,
                                             const std::vector<std::string>& terms,
                                             const IdentifiabilityOptions& options) {
  const int n = llp.num_variables(), m = llp.num_constraints(), k = llp.num_weights();
  if (static_cast<int>(x.size()) != n)
    throw std::invalid_argument("identifiability: x has the wrong size");
  // The columns ∇Fᵢ = ∇f(w = eᵢ) − ∇f(w = 0): the objective is affine in w.
  const std::vector<double> saved = llp.weights();
  Eigen::MatrixXd G(n, k);
  Eigen::VectorXd g0(n), gi(n);
  llp.SetWeights(std::vector<double>(k, 0.0));
  llp.ObjectiveGradient(x.data(), g0.data());
  for (int i = 0; i < k; ++i) {
    std::vector<double> e(k, 0.0);
    e[i] = 1.0;
    llp.SetWeights(e);
    llp.ObjectiveGradient(x.data(), gi.data());
    G.col(i) = gi - g0;
  }
  llp.SetWeights(saved);

  // Equality rows of J and fixed variables.
  std::vector<double> xl(n), xu(n), gl(m), gu(m);
  llp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  std::vector<int> row_of(m, -1);
  int rows = 0;
  for (int r = 0; r < m; ++r)
    if (gl[r] == gu[r]) row_of[r] = rows++;
  const core::Sparsity& pattern = llp.JacobianPattern();
  std::vector<double> values(pattern.nnz());
  llp.JacobianValues(x.data(), values.data());
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t e = 0; e < pattern.nnz(); ++e) {
    const auto& en = pattern.entries()[e];
    if (row_of[en.row] >= 0 && values[e] != 0.0)
      triplets.emplace_back(row_of[en.row], en.col, values[e]);
  }
  for (int j = 0; j < n; ++j)
    if (xl[j] == xu[j]) triplets.emplace_back(rows++, j, 1.0);
  Eigen::SparseMatrix<double> J(rows, n);
  J.setFromTriplets(triplets.begin(), triplets.end());
  return AnalyzeProjectedGradients(G, J, weights, terms, options);
}

}  // namespace invoc::formulation
