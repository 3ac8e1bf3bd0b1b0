// The kitchen pipeline use case (docs/cli.md, `invoc pipeline`): tracking -> cluster -> identify
// per cluster in one call. The recorded motions of a pipeline file's tracking source are
// clustered by DTW of their hand paths (pipeline/cluster.h; k-medoids by default, so that each
// representative is a recorded motion), and the cost weights of each cluster identified with the
// file's problem — from all its members jointly (identify_from: members, the default;
// pipeline/joint_identify.h) or from its representative alone (medoid; pipeline/identify.h).
// With a ground truth (the ground_truth.json of `invoc synth`) each cluster is compared with its
// majority motion type's hidden weights.
//
// A cluster that cannot be identified (its representative out of reach, files of its own that
// cannot be written, …) is recorded with its status and message; the others go on. Never prints
// and never writes files: the caller writes each cluster's identify files from
// KitchenPipelineObserver::OnClusterIdentified, and report/kitchen_pipeline_result.h writes
// clusters.csv, summary.md and result.json.
#ifndef INVOC_PIPELINE_KITCHEN_PIPELINE_H_
#define INVOC_PIPELINE_KITCHEN_PIPELINE_H_

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "dsl/ground_truth.h"
#include "dsl/pipeline_loader.h"
#include "models/arm_model.h"
#include "pipeline/cluster.h"
#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "pipeline/joint_identify.h"
#include "pipeline/observer.h"
#include "problems/tracking_source.h"

namespace invoc::pipeline {

/// What the kitchen pipeline starts from: the pipeline file (its problem's limits applied), the
/// problem's model (checked against the problem), the ground truth (empty when the file names
/// none) and the recorded motions of the file's source.
struct KitchenPipelineInput {
  dsl::PipelineFileSpec spec;
  models::ArmModel model;
  dsl::GroundTruth truth;
  std::vector<problems::NamedRecording> motions;
};

/// The input of a pipeline file: dsl::LoadPipelineFile, the problem's model (dsl::LoadProblemModel,
/// checked against the problem), the ground truth where the file names one
/// (dsl::ReadGroundTruth) and the motions of the file's tracking source
/// (problems::LoadTrackingSource). Throws dsl::InputError or problems::DataError at the input
/// concerned. The one load path of `invoc pipeline` and the Python module.
KitchenPipelineInput LoadKitchenPipelineInput(const std::string& file);

struct KitchenPipelineOptions {
  int threads = 0;  ///< > 0: threads of the DTW matrix instead of the file's cluster.threads
  /// Start of the whole job (loading included), for the timings.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// One cluster's identification and its comparison with the ground truth.
struct KitchenCluster {
  int index = 0;
  std::string folder;          ///< "cluster_<c>": where its identify files belong
  int size = 0;
  /// "all M members (medoid NAME)", the medoid's name (k-medoids, medoid), or "DBA barycentre
  /// (medoid NAME)" (k-means, medoid).
  std::string representative;
  std::vector<std::string> members;
  std::vector<std::string> terms;  ///< empty when the cluster failed
  std::vector<double> weights;
  double rmsd_mm = 0.0;            ///< NaN when the cluster failed
  std::string status;              ///< the identification's status word, or invalid_problem /
                                   ///< internal_error for a cluster that failed
  std::string message;             ///< why it failed; "" otherwise
  bool converged = false;
  int iterations = 0;
  double time_s = 0.0;
  /// The majority motion type of the members (ground truth), "" without one.
  std::string type;
  int type_count = 0;              ///< members of that type
  /// The type's hidden weights per term of `terms` (when the type has weights and the cluster
  /// did not fail), and the L1 distance to them (hidden terms the problem lacks included).
  bool has_true_weights = false;
  std::vector<double> true_weights;
  double l1_error = 0.0;
  /// The weights' linearised region of the cluster's identification (the joint one for
  /// identify_from: members; the representative's for medoid), and with members each member
  /// recording's own region at the cluster's weights (names in `members` order of the joint
  /// identification: member_names).
  WeightUncertainty weight_uncertainty;
  std::vector<std::string> member_names;
  std::vector<WeightUncertainty> member_uncertainty;

  bool failed() const { return !message.empty(); }
};

/// A cluster's identification, as handed to the caller to write its files.
struct ClusterIdentification {
  const std::vector<IdentifyInput>* inputs = nullptr;  ///< one (medoid) or one per member
  const IdentifyResult* single = nullptr;              ///< identify_from: medoid
  const JointIdentifyResult* joint = nullptr;          ///< identify_from: members
};

struct KitchenPipelineResult {
  /// "solved" every cluster converged, "failed" every cluster failed, else "not_converged".
  std::string status;
  ClusterResult clustering;   ///< the clusters, their members and representatives
  std::vector<KitchenCluster> clusters;
  std::vector<std::string> terms;  ///< of the first cluster that has them
  bool all_converged = true;
  int failed_clusters = 0;
  int input_errors = 0;            ///< clusters whose problem was rejected as bad input
  double cluster_s = 0.0;          ///< from KitchenPipelineOptions::started to the clusters
  double total_s = 0.0;            ///< from KitchenPipelineOptions::started to the end
  std::vector<std::string> warnings;  ///< the identifications' (also sent to OnWarning)
};

/// An observer of the kitchen pipeline: the events of every observer, and three of its own.
class KitchenPipelineObserver : public Observer {
 public:
  /// The motions are clustered (before any identification).
  virtual void OnClustered(const ClusterResult& clustering, double cluster_s);
  /// Cluster `cluster` is identified (its summary fields set): a caller that keeps the
  /// cluster's identify files writes them here. An exception marks the cluster failed
  /// (internal_error, its text the message); the others go on.
  virtual void OnClusterIdentified(const KitchenCluster& cluster, const ClusterIdentification& id);
  /// Cluster `cluster` is done: identified, or failed (its message set).
  virtual void OnClusterDone(const KitchenCluster& cluster);
};

/// Runs the pipeline. Events: OnStage "dtw" and "cluster" (pipeline::Cluster), OnClustered,
/// per cluster OnIteration of its solves (false stops that solve) and OnWarning of its
/// warnings, OnClusterIdentified and OnClusterDone. Throws dsl::InputError for too few motions,
/// a k above their number and clustering work above the budget (before any DTW runs); solver
/// failures and clusters that cannot be identified are statuses.
KitchenPipelineResult RunKitchenPipeline(const KitchenPipelineInput& input,
                                         const KitchenPipelineOptions& options,
                                         KitchenPipelineObserver& observer);
KitchenPipelineResult RunKitchenPipeline(const KitchenPipelineInput& input,
                                         const KitchenPipelineOptions& options = {});

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_KITCHEN_PIPELINE_H_
