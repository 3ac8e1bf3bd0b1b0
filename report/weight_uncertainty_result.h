// result.json's `weight_uncertainty` object from a pipeline::WeightUncertainty
// (pipeline/weight_uncertainty.h; docs/method.md, "Confidence region of the weights").
#ifndef INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_
#define INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_

#include <nlohmann/json.hpp>

#include "pipeline/weight_uncertainty.h"

namespace invoc::report {

/// {status, noise{source, hand_mm, elbow_mm, dof}, confidence, covariance, half_width per term,
/// directions[{combination, direction, value, sd, half_width, rmsd_mm_per_unit_weight,
/// simplex_width, identifiable}], condition_number_mm, active_set, one_sided, warnings, ...};
/// {status: "failed", reason} when it could not be computed.
nlohmann::json WeightUncertaintyJson(const pipeline::WeightUncertainty& u);

}  // namespace invoc::report

#endif  // INVOC_REPORT_WEIGHT_UNCERTAINTY_RESULT_H_
