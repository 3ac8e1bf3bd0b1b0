// Dynamic time warping of 3-D paths (the paper's eq. (1)):
//
//   γ(0, 0) = 0,  γ(i, 0) = γ(0, j) = +∞ (i, j ≥ 1),
//   γ(i, j) = d(i, j) + min(γ(i−1, j), γ(i, j−1), γ(i−1, j−1)),   d(i, j) = ‖a_i − b_j‖₂,
//
// for paths a = (a_1 … a_n), b = (b_1 … b_m) of points in R³; the distance is γ(n, m) — the
// plain (not squared) Euclidean local cost, no final root. A Sakoe–Chiba band restricts the
// cells to |i − j| ≤ W' with W' = max(W, |n − m|): widened by the length difference so that
// (n, m) stays reachable.
//
// The DP runs over anti-diagonals s = i + j: the cells of one anti-diagonal depend only on the
// two before it, so the inner loop has no loop-carried dependency and vectorises (the two-row
// loop is bound by the latency of the add-min chain along j). Memory is three diagonals.
#ifndef INVOC_PROBLEMS_DTW_H_
#define INVOC_PROBLEMS_DTW_H_

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace invoc::problems {

/// A point in R³ (m) and a path of them.
using Point3 = std::array<double, 3>;
using Path3 = std::vector<Point3>;

struct DtwOptions {
  /// Sakoe–Chiba half-width W (samples); < 0: no band.
  int window = -1;
  /// Subtract each path's first point before comparing (compares shapes, not places).
  bool normalize_start = false;
};

/// γ(n, m) of the recurrence above. 0 for two empty paths, +∞ when exactly one is empty.
double Dtw(const Path3& a, const Path3& b, const DtwOptions& options = {});

/// As Dtw, but gives up and returns +∞ as soon as every warping path is known to cost more than
/// `cutoff` (the costs are non-negative, so γ never decreases along a path; every path meets
/// anti-diagonal s or s + 1). Returns the exact distance whenever it is ≤ cutoff.
double DtwBounded(const Path3& a, const Path3& b, const DtwOptions& options, double cutoff);

/// The band half-width W' actually used for lengths n and m (max(W, |n − m|); no band: the
/// larger length).
int EffectiveWindow(int window, std::size_t n, std::size_t m);

/// The LB_Keogh envelope of a path for a band W': for each index i of a query of length n, the
/// per-axis bounding box [lower_i, upper_i] of b_j over |i − j| ≤ W' (j clamped to 1…m).
struct Envelope {
  std::vector<Point3> lower, upper;
  int window = 0;          ///< W' the envelope was built for
  std::size_t length = 0;  ///< m, the path's length
};

/// The envelope of `b` for queries of length `query_length` under `options` (start
/// normalisation applied to b when asked).
Envelope MakeEnvelope(const Path3& b, std::size_t query_length, const DtwOptions& options = {});

/// LB_Keogh(a, b) = Σ_i dist(a_i, box_i): every warping path visits each row i at least once,
/// at a cell (i, j) inside the band whose cost ‖a_i − b_j‖ is at least the distance from a_i to
/// the bounding box of those b_j. Hence LbKeogh ≤ Dtw for the same options. `env` must have been
/// made for a.size() and the same options.
double LbKeogh(const Path3& a, const Envelope& env, const DtwOptions& options = {});

/// A symmetric n × n matrix of DTW distances, row-major, zero diagonal.
struct DistanceMatrix {
  std::size_t n = 0;
  std::vector<double> values;
  double operator()(std::size_t i, std::size_t j) const { return values[i * n + j]; }
};

/// The cells of one DTW run (work and, for the warping path, memory): n·min(m, 2W' + 1).
double DtwCells(std::size_t n, std::size_t m, int window);
/// Peak bytes of DtwAlignment for lengths n, m (its band of direction bytes, two cost rows and
/// copies of the paths); DtwAlignment checks it against core::MaxMemory() before allocating.
double DtwAlignmentBytes(std::size_t n, std::size_t m, int window);
/// "DTW of 300 x 280 samples (window 20)", for messages.
std::string DtwSizeText(std::size_t n, std::size_t m, int window);

/// The work of PairwiseDtw: Σ over pairs of DtwCells, and its peak memory (the matrix and the
/// per-thread scratch).
struct PairwiseEstimate {
  double cells = 0.0, bytes = 0.0;
};
PairwiseEstimate EstimatePairwiseDtw(const std::vector<Path3>& paths, const DtwOptions& options);

/// All pairwise distances (n(n−1)/2 DTW runs) on `threads` threads (≤ 0: all hardware
/// threads). Deterministic: each pair is computed once, by whichever thread takes its row.
/// core::WorkBudgetError (before any allocation) when the estimate exceeds the budget.
DistanceMatrix PairwiseDtw(const std::vector<Path3>& paths, const DtwOptions& options = {},
                           int threads = 0);

/// The nearest of `candidates` to `query` by DTW, skipping candidates whose LB_Keogh already
/// exceeds the best distance so far and abandoning DTW runs above it. Returns the index
/// (−1 for no candidates) and writes the distance.
int NearestByDtw(const Path3& query, const std::vector<Path3>& candidates,
                 const DtwOptions& options, double* distance, int* pruned = nullptr);

/// The optimal warping path of Dtw (same options): the cells (i, j), 0-based, from (0, 0) to
/// (n−1, m−1), each step one of (1, 0), (0, 1), (1, 1), for barycentre averaging; `distance`
/// receives γ(n, m). Empty for an empty path. Memory DtwAlignmentBytes: one direction byte per
/// cell of the band and two rows of costs (linear in the length for a window);
/// core::WorkBudgetError before allocating when it or DtwCells exceeds the budget.
std::vector<std::pair<int, int>> DtwAlignment(const Path3& a, const Path3& b,
                                              const DtwOptions& options = {},
                                              double* distance = nullptr);

/// Subtracts the first point from every point (empty paths unchanged).
Path3 StartNormalized(const Path3& path);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_DTW_H_
