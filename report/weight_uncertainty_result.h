// result.json's `weight_uncertainty` object from a pipeline::WeightUncertainty
// (pipeline/weight_uncertainty.h; docs/method.md, "Confidence region of the weights").
#ifndef INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_
#define INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_

#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/weight_uncertainty.h"

namespace invoc::report {

/// {status, noise{source, hand_mm, elbow_mm, dof}, confidence, covariance, half_width per term,
/// directions[{combination, direction, value, sd, half_width, rmsd_mm_per_unit_weight,
/// simplex_width, identifiable}], condition_number_mm, active_set, one_sided, warnings, ...};
/// {status: "failed", reason} when it could not be computed.
nlohmann::json WeightUncertaintyJson(const pipeline::WeightUncertainty& u);

/// The region in brief, for the pipeline's result.json per cluster and per recording:
/// {status, half_width per term, directions[{combination, sd, half_width, identifiable}]}, or
/// {status: "failed", reason}.
nlohmann::json WeightUncertaintySummaryJson(const pipeline::WeightUncertainty& u);

/// result.json's `weight_bootstrap`: {replicas, converged, seed, jobs, interrupted, resumed, mean and
/// half_width (z × sd) per term, covariance, directions[{combination, linearised_sd,
/// bootstrap_sd, ratio}], total_s}.
nlohmann::json WeightBootstrapJson(const pipeline::WeightBootstrap& b,
                                   const pipeline::WeightUncertainty& u);

/// weights.svg: for three terms, the simplex as a ternary plot (term i at vertex i: bottom left,
/// bottom right, top) with the estimate and its linearised 95 % confidence ellipse (χ²₂ = 5.991
/// in the plane of the triangle, clipped to it); "" for any other number of terms or a region
/// that could not be computed. The ellipse is one <polyline class="ellipse"> in the pixel
/// coordinates of the triangle, the first <polygon> after the clip path.
/// With `cloud` (the bootstrap's replicas), each replica's weights a small dot
/// (<circle class="replica">) and the legend says how many.
std::string WeightsTernarySvg(const pipeline::WeightUncertainty& u, const std::string& title,
                              const pipeline::WeightBootstrap* cloud = nullptr);

}  // namespace invoc::report

#endif  // INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_
