// A YAML file of any of invoc's kinds — problem, model, pipeline, synthetic set, cluster —
// read once, its kind told by its top-level keys, and loaded by that kind's loader: what
// `invoc validate FILE` and `invoc list symbols FILE` need from a file they do not know the
// kind of, without YAML leaving dsl/.
#ifndef INVOC_DSL_FILE_KIND_H_
#define INVOC_DSL_FILE_KIND_H_

#include <optional>
#include <string>

#include "dsl/problem_spec.h"
#include "models/arm_model.h"

namespace invoc::dsl {

struct FileOfAnyKind {
  /// "problem", "model", "pipeline", "synth" or "cluster". A problem file whenever a key only
  /// problem files have is present (task, costs, discretization, identify, ...), or a key no
  /// kind knows that is close to one ("cost" for "costs"), so that a problem file's typo gets
  /// the problem schema's "did you mean"; else "pipeline" (`problem`), "synth" (`subjects` or
  /// `motions`), "cluster" (`source`), "model" (`joints`); else "problem", whose loader says
  /// what is missing.
  std::string kind;
  std::optional<models::ArmModel> model;  ///< kind "model"
  std::optional<ProblemSpec> problem;     ///< kind "problem"
};

/// Reads `file` once and loads it by its kind; a pipeline, synthetic-set or cluster file is
/// checked whole by its loader (with the files it names) and only its kind returned. Throws
/// InputError (FILE:LINE:COL) for the first thing wrong.
FileOfAnyKind LoadFileOfAnyKind(const std::string& file);

/// The model of `invoc list symbols FILE`: a problem file's (a .yaml/.yml whose root has
/// `costs`; its model with its parameter overrides), else LoadModel of a model's name or
/// file. InputError for a file that cannot be read or loaded.
models::ArmModel ModelOfFile(const std::string& file);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_FILE_KIND_H_
