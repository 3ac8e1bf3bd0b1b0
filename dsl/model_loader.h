// Model files (YAML) → models::ArmModel. The schema is documented in models/data/*.yaml and
// docs/dsl.md; every numeric field may be an arithmetic expression over the file's `parameters`
// (dsl/scalar_expression.h). The file is validated before anything is built: every error is a
// dsl::InputError "FILE:LINE:COL: message".
#ifndef INVOC_DSL_MODEL_LOADER_H_
#define INVOC_DSL_MODEL_LOADER_H_

#include <map>
#include <string>

#include "models/arm_model.h"

namespace invoc::dsl {

/// Parameter overrides (name → value, SI units), applied before the file's expressions are
/// evaluated, e.g. {{"body_mass", 75}} or a segment length. An unknown name is an InputError.
using ParameterOverrides = std::map<std::string, double>;

/// The directory of the shipped model files (models/data), overridable with the environment
/// variable INVOC_MODEL_DIR.
std::string ModelDirectory();

/// A path as given if such a file exists, else `ModelDirectory()/NAME.yaml` for a shipped model
/// name. Throws InputError "unknown model 'x'; did you mean 'human-arm'?" otherwise.
std::string ResolveModelPath(const std::string& name_or_path);

/// Reads and validates a model file.
models::ArmModel LoadModelFile(const std::string& path, const ParameterOverrides& overrides = {});

/// ResolveModelPath + LoadModelFile.
models::ArmModel LoadModel(const std::string& name_or_path,
                           const ParameterOverrides& overrides = {});

/// Parses model YAML text; errors name `file_label`.
models::ArmModel ParseModel(const std::string& yaml_text, const std::string& file_label,
                            const ParameterOverrides& overrides = {});

}  // namespace invoc::dsl

#endif  // INVOC_DSL_MODEL_LOADER_H_
