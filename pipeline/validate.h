// The validation of a file without building or solving anything (`invoc validate FILE`): its
// kind by its top-level keys, then that kind's loader — a problem file (schema, types,
// enumerations, cost terms and their options, Ipopt options, the model and its parameters,
// joint-angle counts, term options against the model, the postures inverse kinematics gives, a
// transfer file's robot task: dsl::ResolveTransferTask, a recording and its plausibility), a
// model file, or a cluster, pipeline or synthetic-set file with the files it names. Never
// prints.
#ifndef INVOC_PIPELINE_VALIDATE_H_
#define INVOC_PIPELINE_VALIDATE_H_

#include <string>
#include <vector>

namespace invoc::pipeline {

struct ValidateResult {
  /// "problem", "model", "pipeline", "synth" or "cluster". The kind of a YAML file by its
  /// top-level keys: a problem file whenever a key only problem files have is present (task,
  /// costs, discretization, identify, ...), or a key no kind knows that is close to one
  /// ("cost" for "costs"), so that a problem file's typo gets the problem schema's "did you
  /// mean"; else "pipeline" (`problem`), "synth" (`subjects` or `motions`), "cluster"
  /// (`source`), "model" (`joints`); else "problem", whose loader says what is missing.
  std::string kind;
  std::string model_name;  ///< kind "model": the model's name, joints and muscle pairs
  int model_joints = 0;
  int model_muscle_pairs = 0;
  /// kind "problem" (not a transfer file): the numbers against the model's scales and the
  /// recording's (dsl/plausibility.h), as solve and identify report them in their results.
  std::vector<std::string> warnings;
};

/// Throws dsl::InputError (FILE:LINE:COL) or problems::DataError (an identify file's
/// recording) for the first thing wrong.
ValidateResult Validate(const std::string& file);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_VALIDATE_H_
