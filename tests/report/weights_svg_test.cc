// weights.svg (report/weight_uncertainty_result.h): the ellipse drawn on the ternary plot is the
// linearised 95 % region of the covariance — every point of the polyline, mapped back to weights
// through the triangle's own vertices, lies at Mahalanobis distance² χ²₂(0.95) = 5.991 from the
// estimate under the covariance's pseudo-inverse on the simplex's tangent space.
#include "report/weight_uncertainty_result.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <regex>
#include <sstream>

namespace invoc::report {
namespace {

std::vector<Eigen::Vector2d> Points(const std::string& list) {
  std::vector<Eigen::Vector2d> out;
  std::istringstream in(list);
  for (std::string pair; in >> pair;) {
    const auto comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

TEST(WeightsSvg, TheEllipseIsTheCovariancesNinetyFivePercentRegion) {
  pipeline::WeightUncertainty u;
  u.ok = true;
  u.terms = {"hand_jerk", "joint_jerk", "torque_change"};
  u.weights = {0.5, 0.3, 0.2};
  u.noise_source = "file";
  u.hand_noise_mm = 1.0;
  // A covariance of rank 2 on Σδw = 0: B diag(0.01², 0.002²) Bᵀ for an orthonormal B of the
  // tangent space, rotated so that its axes are not the plot's.
  Eigen::Matrix<double, 3, 2> B;
  B << 1 / std::sqrt(2.0), 1 / std::sqrt(6.0), -1 / std::sqrt(2.0), 1 / std::sqrt(6.0), 0,
      -2 / std::sqrt(6.0);
  Eigen::Matrix2d R;
  R << std::cos(0.4), -std::sin(0.4), std::sin(0.4), std::cos(0.4);
  const Eigen::Matrix3d cov = B * R * Eigen::Vector2d(1e-4, 4e-6).asDiagonal() * R.transpose() *
                              B.transpose();
  u.covariance.assign(3, std::vector<double>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) u.covariance[i][j] = cov(i, j);
  const std::string svg = WeightsTernarySvg(u, "test");
  ASSERT_FALSE(svg.empty());
  std::smatch m;
  // The triangle: the first polygon after the clip path's; its vertices are terms 0, 1, 2.
  const std::string after_clip = svg.substr(svg.find("</clipPath>"));
  ASSERT_TRUE(std::regex_search(after_clip, m, std::regex("<polygon points=\"([^\"]+)\"")));
  const std::vector<Eigen::Vector2d> v = Points(m[1]);
  ASSERT_EQ(v.size(), 3u);
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("class=\"ellipse\"[^>]* points=\"([^\"]+)\"")));
  const std::vector<Eigen::Vector2d> ellipse = Points(m[1]);
  ASSERT_GE(ellipse.size(), 100u);
  // Weights of a point p: barycentric coordinates in the triangle.
  Eigen::Matrix3d T;
  T << v[0][0], v[1][0], v[2][0], v[0][1], v[1][1], v[2][1], 1, 1, 1;
  const Eigen::Matrix3d Tinv = T.inverse();
  const Eigen::Matrix2d cov_t = B.transpose() * cov * B;  // tangent coordinates, invertible
  const Eigen::Vector3d w(0.5, 0.3, 0.2);
  for (const Eigen::Vector2d& p : ellipse) {
    const Eigen::Vector3d wp = Tinv * Eigen::Vector3d(p[0], p[1], 1.0);
    EXPECT_NEAR(wp.sum(), 1.0, 1e-12);
    const Eigen::Vector2d d = B.transpose() * (wp - w);
    // Points are written to 1e-3 px on a 400 px triangle: weights to ~3e-6, the distance² of a
    // point ~2.4 sd out (sd ≥ 0.002) to ~1e-2.
    EXPECT_NEAR(d.dot(cov_t.inverse() * d), 5.991464547107979, 0.05);
  }
  // The estimate's dot is at ŵ.
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("class=\"estimate\" cx=\"([^\"]+)\" cy=\"([^\"]+)\"")));
  const Eigen::Vector3d we = Tinv * Eigen::Vector3d(std::stod(m[1]), std::stod(m[2]), 1.0);
  EXPECT_NEAR((we - w).norm(), 0.0, 1e-5);
  // Two terms: no figure.
  u.terms.pop_back();
  EXPECT_TRUE(WeightsTernarySvg(u, "test").empty());
}

}  // namespace
}  // namespace invoc::report
