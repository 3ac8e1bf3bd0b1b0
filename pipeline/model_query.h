// What `invoc model NAME|FILE` computes on: the model with --param overrides, and joint values
// given as text (the model of `invoc list symbols FILE` is dsl::ModelOfFile, dsl/file_kind.h).
// The printing (summary, points, torques) is the command's.
#ifndef INVOC_PIPELINE_MODEL_QUERY_H_
#define INVOC_PIPELINE_MODEL_QUERY_H_

#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "models/arm_model.h"

namespace invoc::pipeline {

/// "NAME=VALUE" overrides (--param); std::invalid_argument "--param: expected NAME=VALUE, got
/// 'X'" or "--param X: value is not a number".
dsl::ParameterOverrides ParseParameterOverrides(const std::vector<std::string>& parameters);

/// The model `name` (a shipped name or a file: dsl::ResolveModelPath) with the overrides.
/// dsl::InputError for errors of the file itself; an error that only the overrides cause (a
/// negative mass) is std::invalid_argument naming the --param, not a line of the model file the
/// user did not write.
models::ArmModel LoadModelWithOverrides(const std::string& name,
                                        const dsl::ParameterOverrides& overrides);

/// "0.1,0.2,-0.3" → numbers; exactly `n` of them (the model's active joints, named in the
/// message) or std::invalid_argument "WHAT: …".
std::vector<double> ParseJointValues(const std::string& text, const char* what, int n,
                                     const models::ArmModel& model);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_MODEL_QUERY_H_
