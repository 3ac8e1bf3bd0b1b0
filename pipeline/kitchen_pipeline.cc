#include "pipeline/kitchen_pipeline.h"

#include <cmath>
#include <memory>
#include <utility>

#include "dsl/problem_loader.h"
#include "dsl/input_error.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// A cluster's identification passes its iterations (a stop request included) and its
/// warnings — named by the cluster — on to the pipeline's observer; its stage lines are its
/// own (the single identify's header) and stay behind.
class ClusterRelay : public Observer {
 public:
  ClusterRelay(Observer& to, std::string prefix, std::vector<std::string>* warnings)
      : to_(to), prefix_(std::move(prefix)), warnings_(warnings) {}
  bool OnIteration(const solvers::IterationInfo& info) override { return to_.OnIteration(info); }
  void OnWarning(const std::string& text) override {
    warnings_->push_back(prefix_ + text);
    to_.OnWarning(prefix_ + text);
  }

 private:
  Observer& to_;
  std::string prefix_;
  std::vector<std::string>* warnings_;
};

/// The type of each motion from the ground truth: by segment name, else by order.
std::vector<std::string> MotionTypes(const KitchenPipelineInput& input) {
  const auto& motions = input.motions;
  std::vector<std::string> type_of(motions.size());
  if (input.spec.ground_truth.empty()) return type_of;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const auto it = input.truth.type_of.find(motions[i].name);
    if (it != input.truth.type_of.end())
      type_of[i] = it->second;
    else if (input.truth.segment_types.size() == motions.size())
      type_of[i] = input.truth.segment_types[i];
  }
  return type_of;
}

/// What cluster c is identified from, in words (result.json, summary.md, the terminal).
std::string RepresentativeText(const ClusterResult& cl, int c, bool joint) {
  const problems::ClusterResult& r = cl.clusters;
  const std::string& medoid = cl.motions[r.medoids[c]].name;
  if (joint) return "all " + std::to_string(r.sizes[c]) + " members (medoid " + medoid + ")";
  if (cl.options.method == problems::ClusterMethod::kKMedoids) return medoid;
  return "DBA barycentre (medoid " + medoid + ")";
}

/// The members' majority type and, when it has hidden weights and the cluster was identified,
/// their comparison with the identified ones.
void CompareWithTruth(const dsl::GroundTruth& truth, const std::vector<std::string>& type_of,
                      const std::vector<int>& labels, KitchenCluster* k) {
  std::map<std::string, int> votes;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == k->index && !type_of[i].empty()) ++votes[type_of[i]];
  if (votes.empty()) return;
  for (const auto& [t, n] : votes)
    if (n > k->type_count) k->type = t, k->type_count = n;
  const auto tw = truth.weights.find(k->type);
  if (tw == truth.weights.end() || k->failed()) return;
  k->has_true_weights = true;
  double l1 = 0.0;
  for (std::size_t i = 0; i < k->terms.size(); ++i) {
    const auto it = tw->second.find(k->terms[i]);
    const double h = it == tw->second.end() ? 0.0 : it->second;
    k->true_weights.push_back(h);
    l1 += std::abs(k->weights[i] - h);
  }
  for (const auto& [term, h] : tw->second) {  // hidden terms the problem does not have
    bool present = false;
    for (const std::string& t : k->terms) present = present || t == term;
    if (!present) l1 += std::abs(h);
  }
  k->l1_error = l1;
}

/// Identifies cluster c (single or joint) and hands the identification to the observer; fills
/// the summary fields of `k`. Throws what the identification or the observer throws.
void IdentifyCluster(const KitchenPipelineInput& input, const ClusterResult& cl, bool joint,
                     KitchenCluster* k, KitchenPipelineObserver& observer,
                     std::vector<std::string>* warnings) {
  const dsl::PipelineFileSpec& spec = input.spec;
  const problems::ClusterResult& r = cl.clusters;
  const int c = k->index;
  const Clock::time_point started = Clock::now();
  ClusterRelay relay(observer, k->folder + ": ", warnings);
  std::vector<IdentifyInput> inputs;
  ClusterIdentification id;
  id.inputs = &inputs;
  if (joint) {
    // From all members at once, each with its own recording (smoothed, start and goal by
    // inverse kinematics); the medoid's motion is the one drawn.
    JointIdentifyOptions options;
    options.file = spec.file + " " + k->folder;
    options.started = started;
    for (std::size_t i = 0; i < cl.motions.size(); ++i) {
      if (r.labels[i] != c) continue;
      if (static_cast<int>(i) == r.medoids[c])
        options.representative = static_cast<int>(options.names.size());
      inputs.push_back(MakeIdentifyInput(spec.problem, input.model, problems::Trajectory{},
                                         cl.motions[i].recording));
      options.names.push_back(cl.motions[i].name);
    }
    const JointIdentifyResult result = JointIdentify(inputs, options, relay);
    k->terms = result.terms;
    k->weights = result.weights;
    k->rmsd_mm = result.rmsd_mm;
    k->status = result.report.status;
    k->converged = result.converged;
    k->iterations = result.report.iterations;
    k->weight_uncertainty = result.weight_uncertainty;
    for (const JointMember& member : result.members) {
      k->member_names.push_back(member.name);
      k->member_uncertainty.push_back(member.weight_uncertainty);
    }
    id.joint = &result;
    observer.OnClusterIdentified(*k, id);
    k->time_s = Seconds(started, Clock::now());
  } else {
    IdentifyOptions options;
    options.file = spec.file + " " + k->folder;
    options.recording_name = k->representative;
    options.started = started;
    inputs.push_back(MakeIdentifyInput(spec.problem, input.model, problems::Trajectory{},
                                       cl.representatives[c]));
    const IdentifyResult result = Identify(inputs.front(), options, relay);
    k->terms = result.terms;
    k->weights = result.weights;
    k->rmsd_mm = result.rmsd_mm;
    k->status = result.report.status;
    k->converged = result.converged;
    k->iterations = result.report.iterations;
    k->time_s = result.timing.total_s;
    k->weight_uncertainty = result.weight_uncertainty;
    id.single = &result;
    observer.OnClusterIdentified(*k, id);
  }
}

}  // namespace

KitchenPipelineInput LoadKitchenPipelineInput(const std::string& file) {
  KitchenPipelineInput input;
  input.spec = dsl::LoadPipelineFile(file);
  input.model = dsl::LoadProblemModel(input.spec.problem);
  dsl::CheckAgainstModel(input.spec.problem, input.model);
  if (!input.spec.ground_truth.empty()) input.truth = dsl::ReadGroundTruth(input.spec.ground_truth);
  input.motions = problems::LoadTrackingSource(input.spec.cluster.tracking);
  return input;
}

void KitchenPipelineObserver::OnClustered(const ClusterResult&, double) {}
void KitchenPipelineObserver::OnClusterIdentified(const KitchenCluster&,
                                                  const ClusterIdentification&) {}
void KitchenPipelineObserver::OnClusterDone(const KitchenCluster&) {}

KitchenPipelineResult RunKitchenPipeline(const KitchenPipelineInput& input,
                                         const KitchenPipelineOptions& options,
                                         KitchenPipelineObserver& observer) {
  const dsl::PipelineFileSpec& spec = input.spec;
  KitchenPipelineResult result;
  ClusterOptions cluster_options;
  cluster_options.threads = options.threads;
  cluster_options.started = options.started;
  result.clustering = Cluster(spec.cluster, input.motions, cluster_options, observer);
  const ClusterResult& cl = result.clustering;
  result.cluster_s = Seconds(options.started, Clock::now());
  observer.OnClustered(cl, result.cluster_s);

  const std::vector<std::string> type_of = MotionTypes(input);
  // identify_from: members — every cluster from all its members at once (a KKT NLP with one
  // lower-level block per member): the noise of M recordings averages where one medoid's does
  // not (docs/method.md, "Noisy recordings"); medoid — from the representative alone.
  const bool joint = spec.identify_from == "members";
  for (int c = 0; c < cl.k(); ++c) {
    KitchenCluster k;
    k.index = c;
    k.folder = "cluster_" + std::to_string(c);
    k.size = cl.clusters.sizes[c];
    k.representative = RepresentativeText(cl, c, joint);
    for (std::size_t i = 0; i < cl.motions.size(); ++i)
      if (cl.clusters.labels[i] == c) k.members.push_back(cl.motions[i].name);
    // A cluster that cannot be identified is recorded with its status and message; the
    // others go on.
    try {
      IdentifyCluster(input, cl, joint, &k, observer, &result.warnings);
    } catch (const dsl::InputError& e) {
      k.message = e.what();
      k.status = solvers::status::kInvalidProblem;
    } catch (const std::exception& e) {
      k.message = e.what();
      k.status = solvers::status::kInternalError;
    }
    if (k.failed()) {
      ++result.failed_clusters;
      result.input_errors += k.status == solvers::status::kInvalidProblem;
      k.terms.clear();
      k.weights.clear();
      k.rmsd_mm = std::nan("");
      k.converged = false;
      k.iterations = 0;
      k.time_s = 0.0;
    }
    if (result.terms.empty()) result.terms = k.terms;
    result.all_converged = result.all_converged && k.converged;
    CompareWithTruth(input.truth, type_of, cl.clusters.labels, &k);
    observer.OnClusterDone(k);
    result.clusters.push_back(std::move(k));
  }
  result.status = result.all_converged                  ? "solved"
                  : result.failed_clusters == cl.k() ? "failed"
                                                        : "not_converged";
  result.total_s = Seconds(options.started, Clock::now());
  return result;
}

KitchenPipelineResult RunKitchenPipeline(const KitchenPipelineInput& input,
                                         const KitchenPipelineOptions& options) {
  KitchenPipelineObserver silent;
  return RunKitchenPipeline(input, options, silent);
}

}  // namespace invoc::pipeline
