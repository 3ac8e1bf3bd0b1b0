// The cases of `invoc sparsity --vary KEY=V1,V2,…` (pipeline/sparsity.h): which intervals and
// schemes the sparsity report tabulates.
#ifndef INVOC_PIPELINE_SPARSITY_CASES_H_
#define INVOC_PIPELINE_SPARSITY_CASES_H_

#include <string>
#include <vector>

#include "pipeline/sparsity.h"

namespace invoc::pipeline {

/// The cases: the cartesian product of the --vary values (`intervals=25,50`, `scheme=…`; each
/// key's last --vary wins), the file's own `intervals` and `scheme` where a key is absent;
/// scheme-major order. Throws std::invalid_argument for a bad --vary (no '=', no values, an
/// unknown key, an interval count that is not an integer ≥ 1, an unknown scheme).
std::vector<SparsityCase> SparsityCasesFromVary(const std::vector<std::string>& vary,
                                                int intervals, core::Scheme scheme);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SPARSITY_CASES_H_
