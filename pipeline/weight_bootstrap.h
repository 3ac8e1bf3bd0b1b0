// The parametric bootstrap of identified weights: the check of the linearised confidence region
// (pipeline/weight_uncertainty.h). R replicas of the identified motion, sampled at the
// recording's times with fresh Gaussian noise of the region's σ, each smoothed as the input
// says and identified again with the input's method from the same initial weights; the cloud's
// covariance next to the linearised one, along the region's own directions.
//
// The replicas are the runs of a sweep (solvers/sweep.h): `threads` forked worker processes, a
// journal that a later call resumes, Ctrl-C handled as a sweep handles it (the finished replicas
// kept, `interrupted`). Each replica builds its own identify problem (the recording is part of
// it), so R replicas cost R set-ups and R identifications, shared among the workers. Replica r
// draws its noise from its own generator (seed + r), so the cloud is the same for any number of
// workers. Never prints, never writes files but the journal; each finished replica is an OnRun
// event on the calling thread.
#ifndef INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_
#define INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/identify.h"
#include "pipeline/observer.h"

namespace invoc::pipeline {

// BootstrapOptions and WeightBootstrap are in pipeline/weight_uncertainty.h (IdentifyResult
// carries the bootstrap when IdentifyOptions::bootstrap asks for one).

/// The bootstrap around an identification `r` of `in` (r.weight_uncertainty must be ok: its σ
/// and directions are used). Throws std::invalid_argument when it is not.
/// Throws std::invalid_argument too for replicas < 2 or jobs < 1.
WeightBootstrap BootstrapWeights(const IdentifyInput& in, const IdentifyResult& r,
                                 const BootstrapOptions& options,
                                 Observer& observer = SilentObserver());

/// Warnings where the cloud contradicts the linearised region: fewer than 90 % of the replicas
/// converged, or a direction's bootstrap sd outside [0.5, 2] × the linearised one (beyond the
/// sampling error of an sd from R ≥ 20 draws, ±32 % at 2 standard errors, and the
/// linearisation's own 1.2× measured on synthetic data: docs/method.md).
std::vector<std::string> BootstrapWarnings(const WeightBootstrap& b, const WeightUncertainty& u);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_
