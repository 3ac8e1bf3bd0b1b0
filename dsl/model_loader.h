// Model files (YAML) → models::ArmModel. The schema is documented in models/data/*.yaml and
// docs/dsl.md; every numeric field may be an arithmetic expression over the file's `parameters`
// (dsl/scalar_expression.h). The file is validated before anything is built: every error is a
// dsl::InputError "FILE:LINE:COL: message".
#ifndef INVOC_DSL_MODEL_LOADER_H_
#define INVOC_DSL_MODEL_LOADER_H_

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "models/arm_model.h"

namespace invoc::dsl {

/// Parameter overrides (name → value, SI units), applied before the file's expressions are
/// evaluated, e.g. {{"body_mass", 75}} or a segment length. An unknown name is an InputError.
using ParameterOverrides = std::map<std::string, double>;

/// The first folder of the model search path (dsl/model_catalog.h ModelSearchPath: the
/// environment's INVOC_MODEL_PATH and INVOC_MODEL_DIR, an installation's share/invoc/models,
/// the build's models/data).
std::string ModelDirectory();

/// Whether a model value names a file: it contains a '/' or ends in ".yaml" or ".urdf"
/// (docs/dsl.md). Anything else is the name of a shipped model — never a file of that name in
/// the current folder, which would otherwise replace the shipped model unnoticed.
bool IsModelPath(const std::string& value);

/// The file a model value names. A path (IsModelPath) is taken relative to `base_dir` (the
/// folder of the file that names it; "" for the current folder, as for a command-line
/// argument) unless absolute, and must be a regular file; a name must be a shipped model,
/// NAME.yaml in the first folder of the model search path that has it. Throws InputError (file = the value, no line) otherwise:
/// "no such model file 'dir/x.yaml'", or "unknown model 'human-amr'; did you mean 'human-arm'?
/// (shipped models: ...; a model file needs a '/' or a .yaml/.urdf suffix)".
std::string ResolveModelPath(const std::string& value, const std::string& base_dir = "");

/// The top-level keys of a model file.
const std::vector<std::string>& ModelFileKeys();

/// Reads and validates a model file.
models::ArmModel LoadModelFile(const std::string& path, const ParameterOverrides& overrides = {});

/// LoadModelFile of a file already read (`root`, as LoadYamlFile gave it for `path`).
models::ArmModel ParseModelFile(const std::string& path, const YAML::Node& root,
                                const ParameterOverrides& overrides = {});

/// Which override makes the model file at `path` invalid, when the file is valid without them
/// and invalid with all of them: the first (in name order) that does so alone, "" when none
/// does alone (only a combination). Lets a caller report the error at the override the user
/// wrote (problem file `parameters`, `invoc model --param`) rather than in the model file.
std::string OverrideCulprit(const std::string& path, const ParameterOverrides& overrides);

/// ResolveModelPath + LoadModelFile.
models::ArmModel LoadModel(const std::string& name_or_path,
                           const ParameterOverrides& overrides = {});

/// Parses model YAML text; errors name `file_label`.
models::ArmModel ParseModel(const std::string& yaml_text, const std::string& file_label,
                            const ParameterOverrides& overrides = {});

}  // namespace invoc::dsl

#endif  // INVOC_DSL_MODEL_LOADER_H_
