// The parametric bootstrap of identified weights: the check of the linearised confidence region
// (pipeline/weight_uncertainty.h). R replicas of the identified motion, sampled at the
// recording's times with fresh Gaussian noise of the region's σ, each smoothed as the input
// says and identified again with the input's method from the same initial weights; the cloud's
// covariance next to the linearised one, along the region's own directions.
//
// Sequential, in-process: each replica builds its own identify problem (the recording is part of
// it), so R replicas cost R set-ups and R identifications. Never prints, never writes files.
#ifndef INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_
#define INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/identify.h"

namespace invoc::pipeline {

struct BootstrapOptions {
  int replicas = 100;
  std::uint64_t seed = 1;  ///< replica r draws from std::mt19937_64(seed + r)
};

struct WeightBootstrap {
  int replicas = 0;
  int converged = 0;                         ///< replicas whose identification converged
  std::vector<std::vector<double>> weights;  ///< per converged replica
  std::vector<double> mean;
  std::vector<std::vector<double>> covariance;  ///< k × k, of the converged replicas
  /// Per direction of the linearised region (IdentifyResult::weight_uncertainty.directions):
  /// the cloud's standard deviation along it, and its ratio to the linearised sd.
  std::vector<double> direction_sd;
  std::vector<double> sd_ratio;
  double total_s = 0.0;
};

/// The bootstrap around an identification `r` of `in` (r.weight_uncertainty must be ok: its σ
/// and directions are used). Throws std::invalid_argument when it is not.
WeightBootstrap BootstrapWeights(const IdentifyInput& in, const IdentifyResult& r,
                                 const BootstrapOptions& options);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_WEIGHT_BOOTSTRAP_H_
