// The built-in identification methods, one file each (registered in method_registry.cc).
#ifndef INVOC_PIPELINE_METHODS_BUILTIN_METHODS_H_
#define INVOC_PIPELINE_METHODS_BUILTIN_METHODS_H_

#include "pipeline/method_registry.h"

namespace invoc::pipeline {

/// kkt (pipeline/methods/kkt_method.cc): the single-level reformulation — the lower level's
/// KKT conditions as constraints of one NLP over weights, motion and multipliers.
MethodInfo KktMethod();
/// nested / nested-gradient (pipeline/methods/nested_method.cc): NLopt over the weights around
/// a lower-level solve per evaluation (with the implicit-function hypergradient when
/// `use_gradient`).
MethodInfo NestedMethod(bool use_gradient);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_METHODS_BUILTIN_METHODS_H_
