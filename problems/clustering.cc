#include "problems/clustering.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include "core/work_budget.h"
#include "problems/tum_kitchen.h"

namespace invoc::problems {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Renumbers labels 0 … k−1 in order of first appearance (so results compare across runs);
/// returns the old → new map through `order` (order[new] = old).
std::vector<int> Canonical(std::vector<int>* labels, int k) {
  std::vector<int> map(k, -1), order;
  for (int& l : *labels) {
    if (map[l] < 0) {
      map[l] = static_cast<int>(order.size());
      order.push_back(l);
    }
    l = map[l];
  }
  return order;
}

double SumToCentre(const std::vector<const Path3*>& members, const Path3& c,
                   const DtwOptions& o) {
  double s = 0.0;
  for (const Path3* m : members) s += Dtw(*m, c, o);
  return s;
}

struct KMeansRun {
  std::vector<int> labels;
  std::vector<Path3> centres;
  double inertia = kInf;
};

KMeansRun KMeansOnce(const std::vector<Path3>& paths, const DistanceMatrix& d, int k,
                     const ClusterOptions& o, std::mt19937_64& rng) {
  const int n = paths.size();
  // k-means++ seeding on the DTW matrix: the next seed is drawn with probability ∝ D(x)².
  std::vector<int> seeds = {static_cast<int>(rng() % n)};
  std::vector<double> near(n);
  for (int i = 0; i < n; ++i) near[i] = d(i, seeds[0]);
  while (static_cast<int>(seeds.size()) < k) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += near[i] * near[i];
    int pick = 0;
    if (total > 0) {
      double u = std::uniform_real_distribution<double>(0.0, total)(rng);
      for (pick = 0; pick < n - 1; ++pick) {
        u -= near[pick] * near[pick];
        if (u <= 0 && near[pick] > 0) break;
      }
    } else {
      while (std::count(seeds.begin(), seeds.end(), pick)) ++pick;
    }
    seeds.push_back(pick);
    for (int i = 0; i < n; ++i) near[i] = std::min(near[i], d(i, pick));
  }
  KMeansRun run;
  for (int s : seeds) run.centres.push_back(paths[s]);
  run.labels.assign(n, -1);
  std::vector<double> dist(n);
  for (int it = 0; it < o.max_iterations; ++it) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      const int c = NearestByDtw(paths[i], run.centres, o.dtw, &dist[i]);
      changed |= c != run.labels[i];
      run.labels[i] = c;
    }
    // An empty cluster takes the path farthest from its centre (from a cluster of ≥ 2).
    for (int c = 0; c < k; ++c) {
      if (std::count(run.labels.begin(), run.labels.end(), c)) continue;
      int far = -1;
      for (int i = 0; i < n; ++i) {
        if (std::count(run.labels.begin(), run.labels.end(), run.labels[i]) < 2) continue;
        if (far < 0 || dist[i] > dist[far]) far = i;
      }
      if (far < 0) break;
      run.labels[far] = c;
      run.centres[c] = paths[far];
      dist[far] = 0.0;
      changed = true;
    }
    if (!changed && it > 0) break;
    for (int c = 0; c < k; ++c) {
      std::vector<const Path3*> members;
      for (int i = 0; i < n; ++i)
        if (run.labels[i] == c) members.push_back(&paths[i]);
      if (members.empty()) continue;
      Path3 next = DbaBarycentre(members, run.centres[c], o.dba_iterations, o.dtw);
      if (SumToCentre(members, next, o.dtw) < SumToCentre(members, run.centres[c], o.dtw))
        run.centres[c] = std::move(next);
    }
  }
  run.inertia = 0.0;
  for (int i = 0; i < n; ++i) run.inertia += Dtw(paths[i], run.centres[run.labels[i]], o.dtw);
  return run;
}

/// PAM on the matrix: BUILD (greedy) then SWAP (best improving swap until none improves).
std::vector<int> Pam(const DistanceMatrix& d, int k, std::vector<int>* medoids_out) {
  const int n = d.n;
  std::vector<int> med;
  std::vector<double> near(n, kInf);
  auto cost_with = [&](int cand) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += std::min(near[i], d(i, cand));
    return s;
  };
  while (static_cast<int>(med.size()) < k) {
    int best = -1;
    double best_cost = kInf;
    for (int c = 0; c < n; ++c) {
      if (std::count(med.begin(), med.end(), c)) continue;
      const double cost = cost_with(c);
      if (cost < best_cost) best_cost = cost, best = c;
    }
    med.push_back(best);
    for (int i = 0; i < n; ++i) near[i] = std::min(near[i], d(i, best));
  }
  auto total = [&](const std::vector<int>& m) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      double b = kInf;
      for (int c : m) b = std::min(b, d(i, c));
      s += b;
    }
    return s;
  };
  double current = total(med);
  for (int pass = 0; pass < 100; ++pass) {
    double best = current;
    int bm = -1, bo = -1;
    for (int mi = 0; mi < k; ++mi)
      for (int o = 0; o < n; ++o) {
        if (std::count(med.begin(), med.end(), o)) continue;
        std::vector<int> trial = med;
        trial[mi] = o;
        const double t = total(trial);
        if (t < best - 1e-12 * std::abs(best)) best = t, bm = mi, bo = o;
      }
    if (bm < 0) break;
    med[bm] = bo;
    current = best;
  }
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    int b = 0;
    for (int c = 1; c < k; ++c)
      if (d(i, med[c]) < d(i, med[b])) b = c;
    labels[i] = b;
  }
  *medoids_out = med;
  return labels;
}

ClusterResult ClusterFixedK(const std::vector<Path3>& paths, const DistanceMatrix& d, int k,
                            const ClusterOptions& o) {
  const int n = paths.size();
  ClusterResult r;
  r.k = k;
  if (o.method == ClusterMethod::kKMedoids) {
    std::vector<int> med;
    r.labels = Pam(d, k, &med);
    const std::vector<int> order = Canonical(&r.labels, k);
    for (int c = 0; c < k; ++c) {
      r.medoids.push_back(med[order[c]]);
      r.centres.push_back(paths[med[order[c]]]);
    }
    for (int i = 0; i < n; ++i) r.inertia += d(i, r.medoids[r.labels[i]]);
  } else {
    std::mt19937_64 rng(o.seed);
    KMeansRun best;
    for (int restart = 0; restart < std::max(1, o.restarts); ++restart) {
      KMeansRun run = KMeansOnce(paths, d, k, o, rng);
      if (run.inertia < best.inertia) best = std::move(run);
    }
    r.labels = best.labels;
    const std::vector<int> order = Canonical(&r.labels, k);
    for (int c = 0; c < k; ++c) r.centres.push_back(best.centres[order[c]]);
    r.inertia = best.inertia;
    // Medoid of each cluster: the member with the least DTW sum to the other members.
    for (int c = 0; c < k; ++c) {
      int m = -1;
      double ms = kInf;
      for (int i = 0; i < n; ++i) {
        if (r.labels[i] != c) continue;
        double s = 0.0;
        for (int j = 0; j < n; ++j)
          if (r.labels[j] == c) s += d(i, j);
        if (s < ms) ms = s, m = i;
      }
      r.medoids.push_back(m);
    }
  }
  r.sizes.assign(k, 0);
  for (int l : r.labels) ++r.sizes[l];
  r.silhouette = Silhouette(d, r.labels);
  return r;
}

}  // namespace

ClusterMethod ParseClusterMethod(const std::string& name) {
  if (name == "kmeans") return ClusterMethod::kKMeans;
  if (name == "kmedoids") return ClusterMethod::kKMedoids;
  throw std::invalid_argument("unknown cluster method '" + name + "' (allowed: kmeans, kmedoids)");
}

const char* ClusterMethodName(ClusterMethod m) {
  return m == ClusterMethod::kKMeans ? "kmeans" : "kmedoids";
}

double Silhouette(const DistanceMatrix& d, const std::vector<int>& labels) {
  const int n = labels.size();
  const int k = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  if (k < 2) return 0.0;
  std::vector<int> size(k, 0);
  for (int l : labels) ++size[l];
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    if (size[labels[i]] < 2) continue;  // s(i) = 0 for a singleton
    std::vector<double> sum(k, 0.0);
    for (int j = 0; j < n; ++j)
      if (j != i) sum[labels[j]] += d(i, j);
    const double a = sum[labels[i]] / (size[labels[i]] - 1);
    double b = kInf;
    for (int c = 0; c < k; ++c)
      if (c != labels[i] && size[c] > 0) b = std::min(b, sum[c] / size[c]);
    const double m = std::max(a, b);
    total += m > 0 ? (b - a) / m : 0.0;
  }
  return total / n;
}

Path3 DbaBarycentre(const std::vector<const Path3*>& members_in, Path3 centre, int iterations,
                    const DtwOptions& options) {
  DtwOptions o = options;
  std::vector<Path3> normalized;
  std::vector<const Path3*> members = members_in;
  if (options.normalize_start) {
    o.normalize_start = false;
    for (const Path3* m : members_in) normalized.push_back(StartNormalized(*m));
    for (std::size_t i = 0; i < normalized.size(); ++i) members[i] = &normalized[i];
    centre = StartNormalized(centre);
  }
  if (centre.empty() || members.empty()) return centre;
  for (int it = 0; it < iterations; ++it) {
    std::vector<Point3> sum(centre.size(), Point3{0, 0, 0});
    std::vector<int> count(centre.size(), 0);
    for (const Path3* m : members)
      for (const auto& [i, j] : DtwAlignment(centre, *m, o)) {
        for (int a = 0; a < 3; ++a) sum[i][a] += (*m)[j][a];
        ++count[i];
      }
    for (std::size_t i = 0; i < centre.size(); ++i)
      if (count[i] > 0)
        for (int a = 0; a < 3; ++a) centre[i][a] = sum[i][a] / count[i];
  }
  return centre;
}

ClusterEstimate EstimateCluster(const std::vector<Path3>& paths, const ClusterOptions& o,
                                bool with_matrix) {
  ClusterEstimate e;
  const PairwiseEstimate matrix =
      with_matrix ? EstimatePairwiseDtw(paths, o.dtw) : PairwiseEstimate{};
  const double n = paths.size();
  std::size_t longest = 0;
  for (const Path3& p : paths) longest = std::max(longest, p.size());
  // One DTW (or warping path) between a path and a centre, at most. A centre is as long as the
  // path it started from, so a pair is two path lengths a ≥ b, in either order. The band is
  // widened to |a − b| (EffectiveWindow), so a short path against a long one costs far more than
  // two long ones under a window (5000 against 10000 samples at window 10: 5e7 cells, against
  // 2.1e5 for two of 10000). The longer first is the larger order, DtwCells(a, b) ≥
  // DtwCells(b, a), and a·min(b, 2·max(W, a − b) + 1) grows with a, so a pair is at most
  // DtwCells(longest, b) over the path lengths b. The warping path's memory likewise, with its two cost rows (m + 1 each)
  // at the longest length whichever path is second.
  double pair = 0.0, alignment_bytes = 0.0;
  for (const Path3& p : paths) {
    pair = std::max(pair, DtwCells(longest, p.size(), o.dtw.window));
    alignment_bytes =
        std::max(alignment_bytes, DtwAlignmentBytes(longest, p.size(), o.dtw.window) +
                                      16.0 * double(longest - p.size()));
  }
  // k values tried and the largest.
  const int n_int = static_cast<int>(std::min<std::size_t>(paths.size(), 1 << 30));
  const int lo = o.k > 0 ? o.k : std::max(2, o.k_min);
  const int hi = o.k > 0 ? o.k : std::max(lo, std::min(n_int - 1, o.k_max));
  const double ks = hi - lo + 1.0, k_sum = ks * (lo + hi) / 2.0;
  double rounds = 0.0;
  if (o.method == ClusterMethod::kKMeans) {
    // Per round: n assignments to each of k centres, and per DBA iteration one alignment of
    // each member plus the two DTW sums that accept or reject the update.
    const double per_round_k = n * pair;  // × (k + dba_iterations + 2)
    rounds = std::max(1, o.restarts) * double(std::max(0, o.max_iterations) + 1) * per_round_k *
             (k_sum + ks * (std::max(0, o.dba_iterations) + 2.0));
  } else {
    // PAM: BUILD k·n² look-ups, then ≤ 100 passes of k·n swaps of an n·k total.
    rounds = 101.0 * n * n * (k_sum * hi);
  }
  e.cells = matrix.cells + rounds + ks * n * n * hi;  // + silhouettes
  e.bytes = matrix.bytes + core::VectorBytes(n * n) +
            alignment_bytes +
            // the restarts' labels and centres (k paths of the longest length, twice)
            2.0 * hi * core::VectorBytes(double(longest), 24.0);
  e.what = "clustering " + std::to_string(paths.size()) + " motions of up to " +
           std::to_string(longest) + " samples (k " + std::to_string(lo) + ".." +
           std::to_string(hi) + ", window " +
           (o.dtw.window < 0 ? std::string("none") : std::to_string(o.dtw.window)) + ")";
  e.remedy = o.method == ClusterMethod::kKMeans
                 ? "set a DTW window, fewer restarts, max_iterations or dba_iterations, a "
                   "smaller k_range, or downsample the recordings"
                 : "set a DTW window, a smaller k_range, or cluster fewer motions";
  return e;
}

ClusterResult ClusterWithMatrix(const std::vector<Path3>& paths, const DistanceMatrix& d,
                                const ClusterOptions& o) {
  const int n = paths.size();
  {
    // The matrix is computed (and was checked by whoever computed it): only the clustering.
    const ClusterEstimate e = EstimateCluster(paths, o, /*with_matrix=*/false);
    core::CheckMemory(e.bytes, e.what, e.remedy);
    core::CheckWork(e.cells, e.what, e.remedy);
  }
  if (n < 2) throw std::invalid_argument("clustering needs at least 2 motions, got " +
                                         std::to_string(n));
  if (d.n != paths.size()) throw std::invalid_argument("distance matrix of the wrong size");
  if (o.k > n)
    throw std::invalid_argument("k = " + std::to_string(o.k) + " exceeds the " +
                                std::to_string(n) + " motions");
  ClusterResult best;
  if (o.k > 0) {
    best = ClusterFixedK(paths, d, o.k, o);
  } else {
    const int lo = std::max(2, o.k_min), hi = std::min(n - 1, o.k_max);
    if (lo > hi) {
      best = ClusterFixedK(paths, d, std::min(n, lo), o);
    } else {
      std::vector<std::pair<int, double>> by_k;
      for (int k = lo; k <= hi; ++k) {
        ClusterResult r = ClusterFixedK(paths, d, k, o);
        by_k.emplace_back(k, r.silhouette);
        if (best.k == 0 || r.silhouette > best.silhouette) best = std::move(r);
      }
      best.silhouette_by_k = by_k;
    }
  }
  best.distances = d;
  return best;
}

ClusterResult Cluster(const std::vector<Path3>& paths, const ClusterOptions& o) {
  return ClusterWithMatrix(paths, PairwiseDtw(paths, o.dtw, o.threads), o);
}

std::vector<models::Recording> Representatives(const ClusterResult& result,
                                              const std::vector<models::Recording>& recordings,
                                              const ClusterOptions& options, double rate) {
  std::vector<models::Recording> out;
  for (int c = 0; c < result.k; ++c) {
    if (options.method == ClusterMethod::kKMedoids) {
      out.push_back(recordings.at(result.medoids[c]));
      continue;
    }
    std::vector<int> members;
    for (std::size_t i = 0; i < result.labels.size(); ++i)
      if (result.labels[i] == c) members.push_back(i);
    Path3 centre = result.centres[c];
    const std::size_t len = centre.size();
    double duration = 0.0;
    Point3 start{0, 0, 0};
    bool elbow = true;
    for (int i : members) {
      const models::Recording& r = recordings.at(i);
      duration += r.t.back() - r.t.front();
      for (int a = 0; a < 3; ++a) start[a] += r.hand.front()[a] / members.size();
      elbow &= r.elbow.size() == r.hand.size();
    }
    duration /= members.size();
    models::Recording rep;
    std::vector<Point3> esum(len, Point3{0, 0, 0});
    std::vector<int> ecount(len, 0);
    if (elbow)
      for (int i : members) {
        const models::Recording& r = recordings[i];
        for (const auto& [ci, j] : DtwAlignment(result.centres[c], r.hand, options.dtw)) {
          for (int a = 0; a < 3; ++a) esum[ci][a] += r.elbow[j][a];
          ++ecount[ci];
        }
      }
    for (std::size_t i = 0; i < len; ++i) {
      rep.t.push_back(len > 1 ? duration * i / (len - 1) : 0.0);
      Point3 p = centre[i];
      if (options.dtw.normalize_start)
        for (int a = 0; a < 3; ++a) p[a] += start[a];
      rep.hand.push_back(p);
      if (elbow) {
        Point3 e = esum[i];
        for (int a = 0; a < 3; ++a) e[a] /= std::max(1, ecount[i]);
        rep.elbow.push_back(e);
      }
    }
    out.push_back(rate > 0 && len > 1 ? Resample(rep, rate) : rep);
  }
  return out;
}

}  // namespace invoc::problems
