// Clustering of recorded motions by DTW (Fig. 5 of the paper: reaching motions of a kitchen
// task grouped by their hand paths):
//
//  - k-means with DTW barycentre averaging (DBA, Petitjean et al. 2011): each centre is a path;
//    assignment is to the nearest centre by DTW (with LB_Keogh pruning), and a centre is
//    updated by aligning every member to it and averaging the points aligned to each of its
//    samples, c_i ← mean{ x_j : (i, j) on the warping path of x }. The mean is the minimiser
//    of the squared local cost; with the plain Euclidean cost it is DBA's usual surrogate and
//    the DTW sum to the members is checked to decrease (otherwise the update is rejected).
//  - k-medoids (PAM: BUILD then SWAP, Kaufman & Rousseeuw) on the pairwise DTW matrix, the
//    alternative when barycentres are not wanted: the centres are recorded motions.
//
// k is given, or chosen in [k_min, k_max] by the mean silhouette
//   s(i) = (b_i − a_i) / max(a_i, b_i),  a_i = mean DTW to its own cluster, b_i = the least mean
//   DTW to another cluster (s = 0 for a singleton),
// on the DTW matrix. Everything is deterministic for a seed (k-means++ seeding from it).
#ifndef INVOC_PROBLEMS_CLUSTERING_H_
#define INVOC_PROBLEMS_CLUSTERING_H_

#include <cstdint>
#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "problems/dtw.h"

namespace invoc::problems {

enum class ClusterMethod { kKMeans, kKMedoids };
ClusterMethod ParseClusterMethod(const std::string& name);  ///< kmeans | kmedoids
const char* ClusterMethodName(ClusterMethod m);

struct ClusterOptions {
  ClusterMethod method = ClusterMethod::kKMeans;
  int k = 0;      ///< > 0: fixed; 0: the best silhouette over [k_min, k_max]
  int k_min = 2;
  int k_max = 8;  ///< clipped to n − 1
  DtwOptions dtw;
  std::uint64_t seed = 1;
  int restarts = 4;         ///< k-means: best of this many seedings (least DTW inertia)
  int max_iterations = 30;  ///< k-means: assignment / update rounds
  int dba_iterations = 3;   ///< DBA refinements per update
  int threads = 0;          ///< pairwise matrix; ≤ 0: all cores
};

struct ClusterResult {
  int k = 0;
  std::vector<int> labels;  ///< cluster of each input path, 0 … k−1, ordered by first member
  std::vector<int> sizes;
  double silhouette = 0.0;
  std::vector<std::pair<int, double>> silhouette_by_k;  ///< when k was chosen
  std::vector<int> medoids;    ///< per cluster: the member with the least DTW sum to the others
  std::vector<Path3> centres;  ///< per cluster: DBA barycentre (k-means) or the medoid's path
  double inertia = 0.0;        ///< Σ_i DTW(path_i, centre of its cluster)
  DistanceMatrix distances;
};

/// The work of Cluster (the matrix included) on `paths`: an upper bound on its DTW cells
/// (restarts × max_iterations rounds of assignment and DBA for every k tried, PAM's swaps as
/// distance look-ups) and on its peak memory (the matrix twice — the caller's and the result's
/// copy — and the largest warping path of DBA).
struct ClusterEstimate {
  double cells = 0.0, bytes = 0.0;
  std::string what;    ///< "clustering 40 motions of up to 300 samples (k 2..8, ...)"
  std::string remedy;  ///< the keys that shrink it
};
/// `with_matrix` false leaves the matrix's DTW cells and scratch out (for a matrix already
/// computed, as ClusterWithMatrix has).
ClusterEstimate EstimateCluster(const std::vector<Path3>& paths, const ClusterOptions& options,
                                bool with_matrix = true);

/// Clusters `paths` (needs n ≥ 2; k ≤ n). std::invalid_argument for bad sizes;
/// core::WorkBudgetError (before the work starts) when EstimateCluster exceeds the budget.
ClusterResult Cluster(const std::vector<Path3>& paths, const ClusterOptions& options = {});

/// Same with a precomputed matrix of the same paths (saves the O(n²) DTW runs).
ClusterResult ClusterWithMatrix(const std::vector<Path3>& paths, const DistanceMatrix& d,
                                const ClusterOptions& options);

/// Mean silhouette of a labelling on a distance matrix (0 when there is one cluster).
double Silhouette(const DistanceMatrix& d, const std::vector<int>& labels);

/// DBA: refines `centre` towards the DTW barycentre of `members` (`iterations` rounds).
Path3 DbaBarycentre(const std::vector<const Path3*>& members, Path3 centre, int iterations,
                    const DtwOptions& options);

/// The representative recording of each cluster: k-medoids — the medoid's recording;
/// k-means — the DBA barycentre of the members' hand paths (elbow averaged along the same
/// alignments where all members have one), timed uniformly over the members' mean duration
/// and resampled at `rate` Hz.
std::vector<models::Recording> Representatives(const ClusterResult& result,
                                              const std::vector<models::Recording>& recordings,
                                              const ClusterOptions& options, double rate);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_CLUSTERING_H_
