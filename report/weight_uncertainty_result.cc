// result.json's weight_uncertainty object (see weight_uncertainty_result.h).
#include "report/weight_uncertainty_result.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "report/identify_result.h"
#include "report/result_files.h"
#include "report/svg_plot.h"

namespace invoc::report {

nlohmann::json WeightUncertaintyJson(const pipeline::WeightUncertainty& u) {
  nlohmann::json j;
  if (!u.ok) {
    j["status"] = "failed";
    j["reason"] = u.error;
    return j;
  }
  j["status"] = "ok";
  j["noise"] = {{"source", u.noise_source},
                {"hand_mm", u.hand_noise_mm},
                {"elbow_mm", u.elbow_noise_mm},
                {"dof", u.noise_source == "file" ? nlohmann::json(nullptr) : nlohmann::json(u.noise_dof)}};
  j["covariance_of"] = u.covariance_of;  // likelihood | posterior (Laplace), with a prior
  j["confidence"] = 1.0 - std::erfc(u.z / std::sqrt(2.0));
  j["z"] = u.z;
  j["warn_fraction"] = u.warn_fraction;
  j["weights"] = TermMap(u.terms, u.weights);
  j["half_width"] = TermMap(u.terms, u.weight_half_width);
  j["covariance"] = u.covariance;
  nlohmann::json dirs = nlohmann::json::array();
  for (const pipeline::WeightDirection& d : u.directions)
    dirs.push_back({{"combination", d.text},
                    {"direction", TermMap(u.terms, d.direction)},
                    {"value", d.value},
                    {"sd", d.sd},
                    {"half_width", d.half_width},
                    {"rmsd_mm_per_unit_weight", d.rmsd_mm_per_unit},
                    {"simplex_width", d.simplex_width},
                    {"identifiable", d.identifiable}});
  j["directions"] = dirs;
  j["condition_number_mm"] = Finite(u.condition_number);
  j["weak_direction_rmsd_mm_per_unit_weight"] = Finite(u.weak_direction_rmsd_mm_per_unit);
  j["active_set"] = u.sensitivity_message;
  j["one_sided"] = u.one_sided;
  j["residuals"] = u.residuals;
  j["noise_samples"] = u.noise_samples;
  j["seconds"] = u.seconds;
  j["warnings"] = u.warnings;
  return j;
}

nlohmann::json WeightUncertaintySummaryJson(const pipeline::WeightUncertainty& u) {
  if (!u.ok) return {{"status", "failed"}, {"reason", u.error}};
  nlohmann::json dirs = nlohmann::json::array();
  for (const pipeline::WeightDirection& d : u.directions)
    dirs.push_back({{"combination", d.text},
                    {"sd", d.sd},
                    {"half_width", d.half_width},
                    {"identifiable", d.identifiable}});
  return {{"status", "ok"},
          {"half_width", TermMap(u.terms, u.weight_half_width)},
          {"directions", dirs}};
}

nlohmann::json WeightBootstrapJson(const pipeline::WeightBootstrap& b,
                                   const pipeline::WeightUncertainty& u) {
  nlohmann::json j;
  j["replicas"] = b.replicas;
  j["converged"] = b.converged;
  j["seed"] = b.seed;
  j["jobs"] = b.jobs;
  j["mode"] = b.mode;
  j["interrupted"] = b.interrupted;
  j["resumed"] = b.resumed;
  nlohmann::json mean = nlohmann::json::object(), half = nlohmann::json::object();
  for (std::size_t i = 0; i < u.terms.size() && i < b.mean.size(); ++i) {
    mean[u.terms[i]] = Finite(b.mean[i]);
    half[u.terms[i]] = Finite(u.z * std::sqrt(std::max(0.0, b.covariance[i][i])));
  }
  j["mean"] = mean;
  j["half_width"] = half;
  j["covariance"] = b.covariance;
  nlohmann::json dirs = nlohmann::json::array();
  for (std::size_t d = 0; d < u.directions.size() && d < b.direction_sd.size(); ++d)
    dirs.push_back({{"combination", u.directions[d].text},
                    {"linearised_sd", Finite(u.directions[d].sd)},
                    {"bootstrap_sd", Finite(b.direction_sd[d])},
                    {"ratio", Finite(b.sd_ratio[d])}});
  j["directions"] = dirs;
  j["total_s"] = b.total_s;
  return j;
}

std::string WeightsTernarySvg(const pipeline::WeightUncertainty& u, const std::string& title,
                              const pipeline::WeightBootstrap* cloud) {
  if (!u.ok || u.terms.size() != 3 || u.covariance.size() != 3) return "";
  // Vertices (px): term 0 bottom left, term 1 bottom right, term 2 top; p(w) = Σ wᵢ Vᵢ = M w.
  const double side = 400.0, x0 = 120.0, y0 = 470.0;
  Eigen::Matrix<double, 2, 3> M;
  M << x0, x0 + side, x0 + side / 2, y0, y0, y0 - side * std::sqrt(3.0) / 2;
  const Eigen::Vector3d w(u.weights[0], u.weights[1], u.weights[2]);
  Eigen::Matrix3d cov;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov(i, j) = u.covariance[i][j];
  const Eigen::Vector2d c = M * w;
  // The region in the plane: p − c = M δw with δw ~ N(0, Cov) on Σδw = 0, so Cov_p = M Cov Mᵀ
  // (rank 2: M is one-to-one on the tangent space), and the 95 % ellipse is
  // (p − c)ᵀ Cov_p⁻¹ (p − c) = χ²₂(0.95) = 5.991.
  const Eigen::Matrix2d cp = M * cov * M.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cp);
  const double chi2 = 5.991464547107979;
  std::string points;
  char buf[256];
  for (int a = 0; a <= 120; ++a) {
    const double t = 2 * M_PI * a / 120;
    const Eigen::Vector2d p =
        c + std::sqrt(chi2 * std::max(0.0, es.eigenvalues()[0])) * std::cos(t) * es.eigenvectors().col(0) +
        std::sqrt(chi2 * std::max(0.0, es.eigenvalues()[1])) * std::sin(t) * es.eigenvectors().col(1);
    std::snprintf(buf, sizeof buf, "%s%.3f,%.3f", a ? " " : "", p[0], p[1]);
    points += buf;
  }
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"540\" "
      "viewBox=\"0 0 640 540\" font-family=\"sans-serif\" font-size=\"13\">\n";
  svg += "<text x=\"320\" y=\"22\" text-anchor=\"middle\">" + XmlEscape(title) + "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<clipPath id=\"simplex\"><polygon points=\"%.3f,%.3f %.3f,%.3f %.3f,%.3f\"/>"
                "</clipPath>\n<polygon points=\"%.3f,%.3f %.3f,%.3f %.3f,%.3f\" fill=\"#f7f7f7\" "
                "stroke=\"#444\"/>\n",
                M(0, 0), M(1, 0), M(0, 1), M(1, 1), M(0, 2), M(1, 2), M(0, 0), M(1, 0), M(0, 1),
                M(1, 1), M(0, 2), M(1, 2));
  svg += buf;
  const char* anchor[3] = {"middle", "middle", "middle"};
  const double dx[3] = {0, 0, 0}, dy[3] = {20, 20, -8};
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"%s\">", M(0, i) + dx[i],
                  M(1, i) + dy[i], anchor[i]);
    svg += buf + XmlEscape(u.terms[i]) + " = 1</text>\n";
  }
  std::snprintf(buf, sizeof buf,
                "<polyline class=\"ellipse\" clip-path=\"url(#simplex)\" fill=\"#3b7dd8\" "
                "fill-opacity=\"0.25\" stroke=\"#3b7dd8\" data-chi2=\"%.6f\" points=\"",
                chi2);
  svg += buf + points + "\"/>\n";
  // The bootstrap's replicas under the estimate, each at p = M w_r.
  int shown = 0;
  if (cloud)
    for (const std::vector<double>& wr : cloud->weights) {
      if (wr.size() != 3) continue;
      const Eigen::Vector2d p = M * Eigen::Vector3d(wr[0], wr[1], wr[2]);
      std::snprintf(buf, sizeof buf,
                    "<circle class=\"replica\" cx=\"%.3f\" cy=\"%.3f\" r=\"2\" "
                    "fill=\"#555\" fill-opacity=\"0.6\"/>\n",
                    p[0], p[1]);
      svg += buf;
      ++shown;
    }
  std::snprintf(buf, sizeof buf,
                "<circle class=\"estimate\" cx=\"%.3f\" cy=\"%.3f\" r=\"4\" fill=\"#c0392b\"/>\n",
                c[0], c[1]);
  svg += buf;
  std::snprintf(buf, sizeof buf,
                "<text x=\"320\" y=\"520\" text-anchor=\"middle\">estimate (%.3f, %.3f, %.3f) "
                "and its linearised 95 %% region (noise %.3g mm, %s)%s</text>\n",
                w[0], w[1], w[2], u.hand_noise_mm, u.noise_source.c_str(),
                shown ? "; grey: the bootstrap's replicas" : "");
  svg += buf;
  if (shown) {
    std::snprintf(buf, sizeof buf,
                  "<text x=\"320\" y=\"537\" text-anchor=\"middle\" font-size=\"11\">%d "
                  "replicas identified again from the identified motion with fresh noise</text>\n",
                  shown);
    svg += buf;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace invoc::report
