// The synthesize use case: a synthetic set of kitchen-like demonstrations (problems/synthetic.h)
// from a synth file (docs/sources.md) — forward solves of the arm model with each motion type's
// hidden weights, placed in a kitchen frame as a tracker would record them. Never prints, never
// writes files: report/synth_result.h writes the set in the TUM Kitchen layout (poses.csv,
// labels.csv) with ground_truth.json.
#ifndef INVOC_PIPELINE_SYNTHESIZE_H_
#define INVOC_PIPELINE_SYNTHESIZE_H_

#include <chrono>
#include <string>
#include <vector>

#include "dsl/source_loader.h"
#include "pipeline/observer.h"
#include "problems/synthetic.h"

namespace invoc::pipeline {

struct SynthesizeOptions {
  /// Start of the whole job (loading included), for SynthesizeResult::total_s.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct SynthesizeResult {
  /// "solved" when every forward solve converged; otherwise the status word of the solve that
  /// did not (solvers/solve_status.h) — then `set` is empty: a set with a gap is no set.
  std::string status;
  std::string message;  ///< "" when solved; else which motion's solve failed and why
  problems::SyntheticSet set;
  int solves = 0;       ///< forward solves run
  double total_s = 0.0;  ///< from SynthesizeOptions::started to the end of Synthesize()
  std::vector<std::string> warnings;  ///< none today; also sent to Observer::OnWarning

  bool solved() const { return status == "solved"; }
};

/// Generates the set of `file` (dsl::LoadSynthFile). Events: OnRun after each forward solve
/// (detail "solve N: STATUS, I iterations, T s"), OnIteration per Ipopt iteration (false stops:
/// that solve ends "user_stop", the set is not made). Throws dsl::InputError "FILE: synthetic: …"
/// for a description the generator rejects, core::WorkBudgetError beyond the work budget.
SynthesizeResult Synthesize(const dsl::SynthFileSpec& file, const SynthesizeOptions& options = {},
                            Observer& observer = SilentObserver());

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SYNTHESIZE_H_
