// The cost of time: the registry's "duration" term, w ∫ 1 dt / T_ref = w T / T_ref, added to a
// forward problem's terms with its 'auto' reference — T_ref is then the spec's own duration T₀
// (the requested or the reference motion's), so that the term is w at T = T₀, on the scale of
// the other terms normalised at T₀ (docs/method.md). Shared by the transfer's free-duration
// solve (its time weight) and the minimum-time solve of pipeline/shortest_duration.h (w = 1).
#ifndef INVOC_FORMULATION_COST_OF_TIME_H_
#define INVOC_FORMULATION_COST_OF_TIME_H_

#include "formulation/reaching_problem.h"

namespace invoc::formulation {

/// Appends the cost of time with weight `weight` (≥ 0) to spec->terms, with the registry's
/// default options of "duration" and the 'auto' reference.
void AddCostOfTime(ReachingSpec* spec, double weight);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_COST_OF_TIME_H_
