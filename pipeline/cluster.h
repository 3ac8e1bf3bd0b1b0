// The clustering use case: the recorded motions of a tracking source grouped by DTW of their hand
// paths (problems/clustering.h: k-means with DBA barycentres, or k-medoids; k given or by
// silhouette), as in Fig. 5 of the paper, with one representative recording per cluster. Shared
// by `invoc cluster` and the kitchen pipeline (pipeline/kitchen_pipeline.h). Never prints, never
// writes files: report/cluster_result.h writes clusters.csv, distances.csv, cluster_<c>.csv,
// clusters.svg and result.json from the result.
#ifndef INVOC_PIPELINE_CLUSTER_H_
#define INVOC_PIPELINE_CLUSTER_H_

#include <chrono>
#include <string>
#include <vector>

#include "dsl/source_loader.h"
#include "models/recording.h"
#include "pipeline/observer.h"
#include "problems/clustering.h"
#include "problems/tracking_source.h"

namespace invoc::pipeline {

struct ClusterOptions {
  int threads = 0;  ///< > 0: threads of the DTW matrix instead of the file's cluster.threads
  /// Start of the whole job (loading included), for ClusterTiming.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// The wall-clock split of a clustering (s).
struct ClusterTiming {
  double total_s = 0.0;    ///< from ClusterOptions::started to the end of Cluster()
  double load_s = 0.0;     ///< from ClusterOptions::started to the start of Cluster()
  double matrix_s = 0.0;   ///< the pairwise DTW matrix
  double cluster_s = 0.0;  ///< the clustering and the representatives
};

struct ClusterResult {
  std::string status = "solved";  ///< a clustering has no solver to fail
  problems::ClusterOptions options;  ///< as used (the threads override applied)
  std::string k_chosen_by;           ///< "given" or "silhouette"
  /// The recorded motions, in the source's order (names and recordings).
  std::vector<problems::NamedRecording> motions;
  /// Labels, sizes, silhouette (per k when chosen), medoids, inertia and the DTW matrix.
  problems::ClusterResult clusters;
  /// Per cluster: the medoid's recording (k-medoids) or the DBA barycentre's (k-means),
  /// resampled at the file's representative rate.
  std::vector<models::Recording> representatives;
  ClusterTiming timing;
  std::vector<std::string> warnings;  ///< none today; also sent to Observer::OnWarning

  int k() const { return clusters.k; }
};

/// Clusters `motions` (the source of `spec`, problems::LoadTrackingSource) with the options of
/// `spec`. Events: OnStage("dtw", "N motions") before the matrix, OnStage("cluster", method)
/// before the clustering. Throws dsl::InputError "FILE: …" for fewer than 2 motions or a k above
/// their number, and at the file's window key for work above the budget (dsl::CheckClusterBudget)
/// — before any DTW runs.
ClusterResult Cluster(const dsl::ClusterFileSpec& spec,
                      std::vector<problems::NamedRecording> motions,
                      const ClusterOptions& options = {}, Observer& observer = SilentObserver());

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_CLUSTER_H_
