// What a sweep is before it runs: its starts (the initial weight vectors on the simplex,
// solvers::SweepStarts) and its identity — what its journal's header must name for --resume to
// continue it (solvers::SweepOptions::identity). `invoc sweep` plans, opens the journal with the
// identity and runs pipeline::Sweep (pipeline/sweep.h) from the starts.
#ifndef INVOC_PIPELINE_SWEEP_PLAN_H_
#define INVOC_PIPELINE_SWEEP_PLAN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/identify_input.h"
#include "solvers/sweep.h"

namespace invoc::pipeline {

struct SweepPlan {
  solvers::SweepInit init = solvers::SweepInit::kRandom;
  int inits = 0;           ///< runs asked for (grid: the starts may be fewer)
  std::uint64_t seed = 1;  ///< of the random starts (run i's start depends on the seed and i)
  std::vector<std::vector<double>> starts;
};

/// The starts of `inits` runs over the input's weights. --inits sizes the starts and one result
/// record (~1 KiB) per run: checked against the memory budget (core/work_budget.h) before any
/// allocation; std::invalid_argument with the excess and "give fewer --inits" above it.
SweepPlan PlanSweep(const IdentifyInput& input, solvers::SweepInit init, int inits,
                    std::uint64_t seed);

/// The journal header's identity of a sweep, a JSON object: what determines its runs besides
/// their starts — the content (FNV-1a 64) of every file the problem reads (the problem file,
/// the model file, the recording; a TUM Kitchen source's labels file too, which segments the
/// poses into reaches: `labels_file`) and the options that change a run's result (inits, init,
/// seed, method, the solver's and the method's limits). Not the workers or the progress
/// options, which do not. The input's limits are those the runs use (command-line overrides
/// applied).
std::string SweepIdentity(const IdentifyInput& input, const SweepPlan& plan);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SWEEP_PLAN_H_
