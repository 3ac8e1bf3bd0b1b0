#include "pipeline/sweep_plan.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/work_budget.h"

namespace invoc::pipeline {

SweepPlan PlanSweep(const IdentifyInput& input, solvers::SweepInit init, int inits,
                    std::uint64_t seed) {
  const std::string excess = core::MemoryExcess(
      core::NestedVectorBytes(inits, input.spec.costs.size()) + 1024.0 * inits,
      "--inits " + std::to_string(inits) + " (the runs' starts and results)",
      "give fewer --inits");
  if (!excess.empty()) throw std::invalid_argument(excess);
  SweepPlan plan;
  plan.init = init;
  plan.inits = inits;
  plan.seed = seed;
  plan.starts =
      solvers::SweepStarts(init, static_cast<int>(input.spec.costs.size()), inits, seed);
  return plan;
}

std::string SweepIdentity(const IdentifyInput& input, const SweepPlan& plan) {
  nlohmann::json id;
  id["problem_file"] = core::Fnv1a64HexOfFile(input.spec.file);
  id["model_file"] = core::Fnv1a64HexOfFile(input.spec.model_path);
  if (input.spec.source) {
    const dsl::SourceSpec& source = *input.spec.source;
    id["recording_file"] = core::Fnv1a64HexOfFile(source.file);
    // The labels segment a TUM Kitchen poses file (segmentation: labels) and name its reaches
    // (source.tracking.segment): another labels.csv is another recording. Its path as the
    // loader joins it (problems/tum_kitchen.cc); "" when absent or unreadable, so that a labels
    // file that appears later differs too.
    if (source.format == "tum-kitchen")
      id["labels_file"] = core::Fnv1a64HexOfFile(
          std::filesystem::path(source.file).parent_path() / source.tum.labels_file);
  }
  id["inits"] = plan.inits;
  id["init"] = solvers::SweepInitName(plan.init);
  id["seed"] = plan.seed;
  id["method"] = input.identify.method;
  id["max_iter"] = input.spec.solver.max_iter;
  id["max_wall_time"] = input.spec.solver.max_wall_time;
  id["max_evaluations"] = input.identify.max_evaluations;
  id["max_time"] = input.identify.max_time;
  return id.dump();
}

}  // namespace invoc::pipeline
