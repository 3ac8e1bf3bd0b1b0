// result.json's weight_uncertainty object (see weight_uncertainty_result.h).
#include "report/weight_uncertainty_result.h"

#include <cmath>

#include "report/identify_result.h"

namespace invoc::report {

nlohmann::json WeightUncertaintyJson(const pipeline::WeightUncertainty& u) {
  nlohmann::json j;
  if (!u.ok) {
    j["status"] = "failed";
    j["reason"] = u.error;
    return j;
  }
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["status"] = "ok";
  j["noise"] = {{"source", u.noise_source},
                {"hand_mm", u.hand_noise_mm},
                {"elbow_mm", u.elbow_noise_mm},
                {"dof", u.noise_source == "file" ? nlohmann::json(nullptr) : nlohmann::json(u.noise_dof)}};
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
  j["condition_number_mm"] = number(u.condition_number);
  j["weak_direction_rmsd_mm_per_unit_weight"] = number(u.weak_direction_rmsd_mm_per_unit);
  j["active_set"] = u.sensitivity_message;
  j["one_sided"] = u.one_sided;
  j["residuals"] = u.residuals;
  j["noise_samples"] = u.noise_samples;
  j["seconds"] = u.seconds;
  j["warnings"] = u.warnings;
  return j;
}

}  // namespace invoc::report
