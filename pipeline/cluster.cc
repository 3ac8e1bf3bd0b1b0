#include "pipeline/cluster.h"

#include <utility>

#include "dsl/input_error.h"

namespace invoc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

ClusterResult Cluster(const dsl::ClusterFileSpec& spec,
                      std::vector<problems::NamedRecording> motions,
                      const ClusterOptions& options, Observer& observer) {
  ClusterResult result;
  result.options = spec.cluster;
  problems::ClusterOptions& copts = result.options;
  if (options.threads > 0) copts.threads = options.threads;
  const std::size_t n = motions.size();
  if (n < 2)
    throw dsl::InputError(spec.file, 0, 0,
                          "the source has " + std::to_string(n) +
                              " recorded motion(s); clustering needs at least 2");
  if (copts.k > static_cast<int>(n))
    throw dsl::InputError(spec.file, 0, 0,
                          "k = " + std::to_string(copts.k) + " exceeds the " + std::to_string(n) +
                              " recorded motions");
  std::vector<problems::Path3> paths;
  std::vector<models::Recording> recordings;
  for (const auto& m : motions) {
    paths.push_back(m.recording.hand);
    recordings.push_back(m.recording);
  }
  const Clock::time_point t_load = Clock::now();
  // The work of the clustering, before any DTW runs (core/work_budget.h).
  dsl::ClusterFileSpec budget = spec;
  budget.cluster = copts;
  dsl::CheckClusterBudget(budget, paths);

  observer.OnStage("dtw", std::to_string(n) + " motions");
  problems::ClusterResult& r = result.clusters;
  {
    const problems::DistanceMatrix d = problems::PairwiseDtw(paths, copts.dtw, copts.threads);
    const Clock::time_point t_matrix = Clock::now();
    result.timing.matrix_s = Seconds(t_load, t_matrix);
    observer.OnStage("cluster", problems::ClusterMethodName(copts.method));
    r = problems::ClusterWithMatrix(paths, d, copts);
  }
  result.representatives =
      problems::Representatives(r, recordings, copts, spec.representative_rate);
  const Clock::time_point t_cluster = Clock::now();
  result.k_chosen_by = copts.k > 0 ? "given" : "silhouette";
  result.motions = std::move(motions);
  result.timing.load_s = Seconds(options.started, t_load);
  result.timing.cluster_s = Seconds(t_load, t_cluster) - result.timing.matrix_s;
  result.timing.total_s = Seconds(options.started, Clock::now());
  return result;
}

}  // namespace invoc::pipeline
