#include "formulation/recording_smoothing.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace invoc::formulation {
namespace {

using Path = std::vector<std::array<double, 3>>;

/// Rows of T_j(x) for j = 0..d.
Eigen::RowVectorXd ChebyshevRow(double x, int d) {
  Eigen::RowVectorXd r(d + 1);
  r[0] = 1.0;
  if (d >= 1) r[1] = x;
  for (int j = 2; j <= d; ++j) r[j] = 2.0 * x * r[j - 1] - r[j - 2];
  return r;
}

/// d/dx and d²/dx² of T_j at x = ±1: T_j′(±1) = (±1)^{j+1} j², T_j″(±1) = (±1)^j j²(j² − 1)/3.
/// (Scaling to s = (x + 1)/2 multiplies by 2 and 4: irrelevant for "= 0".)
Eigen::MatrixXd RestConstraints(int d) {
  Eigen::MatrixXd c(4, d + 1);
  for (int j = 0; j <= d; ++j) {
    const double j2 = static_cast<double>(j) * j;
    const double sign = (j % 2 == 0) ? 1.0 : -1.0;  // (−1)^j
    c(0, j) = j2;                                   // T_j′(1)
    c(1, j) = -sign * j2;                           // T_j′(−1) = (−1)^{j+1} j²
    c(2, j) = j2 * (j2 - 1.0) / 3.0;                // T_j″(1)
    c(3, j) = sign * j2 * (j2 - 1.0) / 3.0;         // T_j″(−1)
  }
  return c;
}

}  // namespace

Recording SmoothRecording(const Recording& r, const SmoothingOptions& o, SmoothingReport* report) {
  if (o.degree <= 0) {
    if (report) *report = SmoothingReport{};
    return r;
  }
  const int n = static_cast<int>(r.t.size());
  const int constraints = o.rest_ends ? 4 : 0;
  if (n < 2 || n < constraints + 2)
    throw std::invalid_argument("recording: smoothing needs at least " +
                                std::to_string(constraints + 2) + " samples, got " +
                                std::to_string(n));
  for (int k = 1; k < n; ++k)
    if (!(r.t[k] > r.t[k - 1]))
      throw std::invalid_argument("recording: times must increase (sample " + std::to_string(k) +
                                  ")");
  // No more free coefficients than samples − 1 (keep a residual to report).
  int d = o.degree;
  while (d > 1 && (d + 1 - constraints) > n - 1) --d;
  if (o.rest_ends && d < 5) d = 5;  // the lowest degree with rest ends and a non-constant path
  const double t0 = r.t.front(), span = r.t.back() - r.t.front();
  // Rows: the samples at their times, then the rest samples at s = 0 (before) and s = 1 (after).
  const int nb = static_cast<int>(r.hand_before.size()), na = static_cast<int>(r.hand_after.size());
  const bool elbow_rest = static_cast<int>(r.elbow_before.size()) == nb &&
                          static_cast<int>(r.elbow_after.size()) == na;
  Eigen::MatrixXd a(n + nb + na, d + 1);
  for (int k = 0; k < n; ++k) a.row(k) = ChebyshevRow(2.0 * (r.t[k] - t0) / span - 1.0, d);
  for (int k = 0; k < nb; ++k) a.row(n + k) = ChebyshevRow(-1.0, d);
  for (int k = 0; k < na; ++k) a.row(n + nb + k) = ChebyshevRow(1.0, d);
  Eigen::MatrixXd z = Eigen::MatrixXd::Identity(d + 1, d + 1);
  if (o.rest_ends) {
    // ker C: the last d + 1 − 4 columns of the full Q of Cᵀ (C has rank 4 for d ≥ 4).
    const Eigen::MatrixXd ct = RestConstraints(d).transpose();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(ct);
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(d + 1, d + 1);
    z = q.rightCols(d + 1 - 4);
  }
  const Eigen::MatrixXd az = a * z;
  const auto with_rest = az.colPivHouseholderQr();
  const auto without_rest = Eigen::MatrixXd(az.topRows(n)).colPivHouseholderQr();
  // Fitted values at the samples: A_n Z (A Z)⁺ y over the rows that have data.
  auto fit = [&](const Path& p, const Path& before, const Path& after, double* sum2) {
    const bool rest = (nb > 0 || na > 0) && static_cast<int>(before.size()) == nb &&
                      static_cast<int>(after.size()) == na;
    Path out(p.size());
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::VectorXd y(rest ? n + nb + na : n);
      for (int k = 0; k < n; ++k) y[k] = p[k][axis];
      if (rest) {
        for (int k = 0; k < nb; ++k) y[n + k] = before[k][axis];
        for (int k = 0; k < na; ++k) y[n + nb + k] = after[k][axis];
      }
      const Eigen::VectorXd c = rest ? with_rest.solve(y) : without_rest.solve(y);
      const Eigen::VectorXd v = az.topRows(n) * c;
      for (int k = 0; k < n; ++k) out[k][axis] = v[k];
      if (sum2) *sum2 += (v - y.head(n)).squaredNorm();
    }
    return out;
  };
  Recording out;
  out.t = r.t;
  double sum2 = 0.0;
  out.hand = fit(r.hand, r.hand_before, r.hand_after, &sum2);
  if (!r.elbow.empty())
    out.elbow = elbow_rest ? fit(r.elbow, r.elbow_before, r.elbow_after, nullptr)
                           : fit(r.elbow, {}, {}, nullptr);
  if (report) {
    report->degree = d;
    report->residual_mm = 1e3 * std::sqrt(sum2 / (3.0 * n));
  }
  return out;
}

}  // namespace invoc::formulation
