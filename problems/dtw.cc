#include "problems/dtw.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "core/work_budget.h"

namespace invoc::problems {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Multiversioned kernel: the anti-diagonal loop is compiled for AVX-512, AVX2 and baseline
// x86-64, and the loader picks the best the CPU has (GCC ifunc). Elsewhere one plain version.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define INVOC_DTW_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define INVOC_DTW_CLONES
#endif

/// One anti-diagonal s of the DP: cells i ∈ [lo, hi], j = s − i.
///   cur[i] = ‖a_i − b_j‖ + min(prev[i−1], prev[i], prev2[i−1])
/// with prev = diagonal s−1 (γ(i−1, j) at i−1, γ(i, j−1) at i) and prev2 = diagonal s−2
/// (γ(i−1, j−1) at i−1). `a*` are 1-based (index 0 unused); `b*` hold b reversed, so that
/// b_j = b*[m − j] = b*[off + i] with off = m − s runs forwards with i: every access is
/// contiguous and the iterations are independent.
INVOC_DTW_CLONES
void Diagonal(const double* __restrict ax, const double* __restrict ay,
              const double* __restrict az, const double* __restrict bx,
              const double* __restrict by, const double* __restrict bz, long off, long lo,
              long hi, const double* __restrict prev, const double* __restrict prev2,
              double* __restrict cur) {
  for (long i = lo; i <= hi; ++i) {
    const double dx = ax[i] - bx[off + i];
    const double dy = ay[i] - by[off + i];
    const double dz = az[i] - bz[off + i];
    const double up = prev[i - 1], left = prev[i], diag = prev2[i - 1];
    double best = up < left ? up : left;
    best = best < diag ? best : diag;
    cur[i] = std::sqrt(dx * dx + dy * dy + dz * dz) + best;
  }
}

double MinOf(const double* v, long lo, long hi) {
  double m = kInf;
  for (long i = lo; i <= hi; ++i) m = v[i] < m ? v[i] : m;
  return m;
}

/// Per-thread scratch: the two paths in structure-of-arrays form and three diagonals.
struct Scratch {
  std::vector<double> ax, ay, az, bx, by, bz, d0, d1, d2;
};

double DtwKernel(const Path3& a, const Path3& b, const DtwOptions& options, double cutoff,
                 Scratch* s) {
  const long n = static_cast<long>(a.size()), m = static_cast<long>(b.size());
  if (n == 0 && m == 0) return 0.0;
  if (n == 0 || m == 0) return kInf;
  const long w = EffectiveWindow(options.window, a.size(), b.size());
  const Point3 a0 = options.normalize_start ? a.front() : Point3{0, 0, 0};
  const Point3 b0 = options.normalize_start ? b.front() : Point3{0, 0, 0};
  s->ax.resize(n + 1);
  s->ay.resize(n + 1);
  s->az.resize(n + 1);
  for (long i = 0; i < n; ++i) {
    s->ax[i + 1] = a[i][0] - a0[0];
    s->ay[i + 1] = a[i][1] - a0[1];
    s->az[i + 1] = a[i][2] - a0[2];
  }
  s->bx.resize(m);
  s->by.resize(m);
  s->bz.resize(m);
  for (long k = 0; k < m; ++k) {  // reversed: b*[k] = b_{m−k} (1-based)
    s->bx[k] = b[m - 1 - k][0] - b0[0];
    s->by[k] = b[m - 1 - k][1] - b0[1];
    s->bz[k] = b[m - 1 - k][2] - b0[2];
  }
  s->d0.assign(n + 2, kInf);
  s->d1.assign(n + 2, kInf);
  s->d2.assign(n + 2, kInf);
  double* prev2 = s->d0.data();  // diagonal 0: γ(0, 0) = 0
  double* prev = s->d1.data();   // diagonal 1: boundary cells only
  double* cur = s->d2.data();
  prev2[0] = 0.0;
  const bool bounded = cutoff < kInf;
  double prev_min = kInf;
  for (long d = 2; d <= n + m; ++d) {
    // Cells of diagonal d inside the matrix (1 ≤ i ≤ n, 1 ≤ j = d − i ≤ m) and the band
    // |i − j| = |2i − d| ≤ w.
    long lo = std::max(1L, d - m), hi = std::min(n, d - 1);
    if (d - w > 2) lo = std::max(lo, (d - w + 1) / 2);
    hi = std::min(hi, (d + w) / 2);
    Diagonal(s->ax.data(), s->ay.data(), s->az.data(), s->bx.data(), s->by.data(),
             s->bz.data(), m - d, lo, hi, prev, prev2, cur);
    // The cells just outside [lo, hi] are boundary or out-of-band cells (+∞); the next two
    // diagonals read no further than these (lo never decreases, hi grows by at most one).
    cur[lo - 1] = kInf;
    cur[hi + 1] = kInf;
    if (bounded) {
      const double cur_min = MinOf(cur, lo, hi);
      if (cur_min > cutoff && prev_min > cutoff) return kInf;
      prev_min = cur_min;
    }
    double* t = prev2;
    prev2 = prev;
    prev = cur;
    cur = t;
  }
  return prev[n];
}

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

int EffectiveWindow(int window, std::size_t n, std::size_t m) {
  const long diff = std::labs(static_cast<long>(n) - static_cast<long>(m));
  if (window < 0) return static_cast<int>(std::max(n, m));
  return static_cast<int>(std::max<long>(window, diff));
}

Path3 StartNormalized(const Path3& path) {
  Path3 out = path;
  if (path.empty()) return out;
  for (Point3& p : out)
    for (int k = 0; k < 3; ++k) p[k] -= path.front()[k];
  return out;
}

double Dtw(const Path3& a, const Path3& b, const DtwOptions& options) {
  // Compared first, the message built only on failure: Dtw is the inner call of the k-means and
  // DBA loops, where two strings per call would cost as much as a short DTW.
  const double cells = DtwCells(a.size(), b.size(), options.window);
  if (!(cells <= core::MaxWork()))
    core::CheckWork(cells, DtwSizeText(a.size(), b.size(), options.window),
                    "set a DTW window or downsample the recordings");
  return DtwKernel(a, b, options, kInf, &ThreadScratch());
}

double DtwBounded(const Path3& a, const Path3& b, const DtwOptions& options, double cutoff) {
  return DtwKernel(a, b, options, cutoff, &ThreadScratch());
}

Envelope MakeEnvelope(const Path3& b_in, std::size_t query_length, const DtwOptions& options) {
  const Path3 b = options.normalize_start ? StartNormalized(b_in) : b_in;
  Envelope env;
  env.length = b.size();
  env.window = EffectiveWindow(options.window, query_length, b.size());
  env.lower.resize(query_length);
  env.upper.resize(query_length);
  if (b.empty()) return env;
  const long m = static_cast<long>(b.size()), w = env.window;
  // Sliding-window minimum and maximum (monotone deques, Lemire 2006): the window of row i
  // (0-based) is j ∈ [i − w, i + w] ∩ [0, m − 1]; both ends move forwards with i.
  for (int axis = 0; axis < 3; ++axis) {
    std::deque<long> lo_q, hi_q;
    long next = 0;
    for (long i = 0; i < static_cast<long>(query_length); ++i) {
      const long first = std::max(0L, i - w), last = std::min(m - 1, i + w);
      for (; next <= last; ++next) {
        while (!lo_q.empty() && b[lo_q.back()][axis] >= b[next][axis]) lo_q.pop_back();
        lo_q.push_back(next);
        while (!hi_q.empty() && b[hi_q.back()][axis] <= b[next][axis]) hi_q.pop_back();
        hi_q.push_back(next);
      }
      while (!lo_q.empty() && lo_q.front() < first) lo_q.pop_front();
      while (!hi_q.empty() && hi_q.front() < first) hi_q.pop_front();
      if (first > last || lo_q.empty()) {
        // Row i has no cell in the band (cannot happen for w ≥ |n − m|): an empty box.
        env.lower[i][axis] = kInf;
        env.upper[i][axis] = -kInf;
        continue;
      }
      env.lower[i][axis] = b[lo_q.front()][axis];
      env.upper[i][axis] = b[hi_q.front()][axis];
    }
  }
  return env;
}

double LbKeogh(const Path3& a_in, const Envelope& env, const DtwOptions& options) {
  if (env.lower.size() != a_in.size())
    throw std::invalid_argument("LbKeogh: envelope made for length " +
                                std::to_string(env.lower.size()) + ", query has " +
                                std::to_string(a_in.size()));
  if (a_in.empty()) return env.length == 0 ? 0.0 : kInf;
  if (env.length == 0) return kInf;
  const Point3 a0 = options.normalize_start ? a_in.front() : Point3{0, 0, 0};
  double sum = 0.0;
  for (std::size_t i = 0; i < a_in.size(); ++i) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double v = a_in[i][k] - a0[k];
      const double e = v > env.upper[i][k] ? v - env.upper[i][k]
                       : v < env.lower[i][k] ? env.lower[i][k] - v
                                             : 0.0;
      d2 += e * e;
    }
    sum += std::sqrt(d2);
  }
  return sum;
}

PairwiseEstimate EstimatePairwiseDtw(const std::vector<Path3>& paths, const DtwOptions& options) {
  PairwiseEstimate e;
  const double n = paths.size();
  double longest = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    longest = std::max<double>(longest, paths[i].size());
    for (std::size_t j = i + 1; j < paths.size(); ++j)
      e.cells += DtwCells(paths[i].size(), paths[j].size(), options.window);
  }
  // The matrix, and per thread the kernel's scratch: both paths as six coordinate arrays and
  // three anti-diagonals (at most 9 arrays of the longest length).
  e.bytes = core::VectorBytes(n * n) + 9 * core::VectorBytes(longest + 2) *
                                           std::max(1u, std::thread::hardware_concurrency());
  return e;
}

DistanceMatrix PairwiseDtw(const std::vector<Path3>& paths, const DtwOptions& options,
                           int threads) {
  const PairwiseEstimate e = EstimatePairwiseDtw(paths, options);
  const std::string what = "the DTW matrix of " + std::to_string(paths.size()) + " motions";
  core::CheckMemory(e.bytes, what, "cluster fewer motions");
  core::CheckWork(e.cells, what, "set a DTW window (window:) or downsample the recordings");
  DistanceMatrix out;
  out.n = paths.size();
  out.values.assign(core::CheckedMul(out.n, out.n, "DTW matrix"), 0.0);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(threads, std::max<std::size_t>(out.n, 1)));
  // Rows are handed out one at a time (row i holds the pairs (i, j > i), so early rows are the
  // long ones and later rows fill the gaps); each cell is written by exactly one thread. The
  // total was checked above, so the pairs call the kernel directly (each pair is within it).
  std::atomic<std::size_t> next_row{0};
  auto work = [&] {
    Scratch& scratch = ThreadScratch();
    for (std::size_t i = next_row++; i < out.n; i = next_row++)
      for (std::size_t j = i + 1; j < out.n; ++j) {
        const double d = DtwKernel(paths[i], paths[j], options, kInf, &scratch);
        out.values[i * out.n + j] = d;
        out.values[j * out.n + i] = d;
      }
  };
  if (threads == 1) {
    work();
    return out;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  return out;
}

int NearestByDtw(const Path3& query, const std::vector<Path3>& candidates,
                 const DtwOptions& options, double* distance, int* pruned) {
  std::vector<double> bound(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c)
    bound[c] = LbKeogh(query, MakeEnvelope(candidates[c], query.size(), options), options);
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return bound[x] < bound[y]; });
  int best = -1, skipped = 0;
  double best_d = kInf;
  for (std::size_t c : order) {
    if (bound[c] > best_d) {
      ++skipped;
      continue;
    }
    // Exact whenever it is ≤ best_d; ties keep the candidate with the smaller bound.
    const double d = DtwBounded(query, candidates[c], options, best_d);
    if (best < 0 || d < best_d) {
      best_d = d;
      best = static_cast<int>(c);
    }
  }
  if (distance) *distance = best_d;
  if (pruned) *pruned = skipped;
  return best;
}

double DtwCells(std::size_t n, std::size_t m, int window) {
  if (n == 0 || m == 0) return 0.0;
  const double w = EffectiveWindow(window, n, m);
  return double(n) * std::min(double(m), 2.0 * w + 1.0);
}

double DtwAlignmentBytes(std::size_t n, std::size_t m, int window) {
  if (n == 0 || m == 0) return 0.0;
  // The direction bytes of the band, two cost rows, the copies of both paths (start-normalised
  // or not) and the path itself (at most n + m − 1 cells of two ints, with push_back's 2×).
  return core::VectorBytes(DtwCells(n, m, window), 1.0) + 2 * core::VectorBytes(double(m) + 1) +
         core::VectorBytes(double(n) + m, 24.0) + core::VectorBytes(double(n) + m, 16.0);
}

std::string DtwSizeText(std::size_t n, std::size_t m, int window) {
  return "DTW of " + std::to_string(n) + " x " + std::to_string(m) + " samples" +
         (window < 0 ? std::string(" (no window)")
                     : " (window " + std::to_string(EffectiveWindow(window, n, m)) + ")");
}

// The warping path needs the argmin of every cell it may pass through, so some O(band) memory
// per row is unavoidable for a one-pass backtrack. Kept here: the Sakoe–Chiba band of the
// options, one direction byte per band cell (the choice the backtrack makes, taken during the
// forward pass from the same three values) and two rows of costs. Memory n·min(m, 2W'+1)
// bytes: linear in the length for a window W, n·m bytes (an eighth of the former full matrix of
// doubles) without one. Hirschberg's divide and conquer would reach O(n + m) without a window
// but doubles the time and breaks ties along a different order; this form reproduces the
// full-matrix path and distance bit for bit (same sums, same comparisons) and the budget check
// below tells a user beyond the limit to set `window`.
std::vector<std::pair<int, int>> DtwAlignment(const Path3& a_in, const Path3& b_in,
                                              const DtwOptions& options, double* distance) {
  const long n = a_in.size(), m = b_in.size();
  if (n == 0 || m == 0) {
    if (distance) *distance = (n == 0 && m == 0) ? 0.0 : kInf;
    return {};
  }
  // As in Dtw: the message only on failure (DBA aligns every member in every iteration).
  const double bytes = DtwAlignmentBytes(n, m, options.window);
  const double cells = DtwCells(n, m, options.window);
  if (!(bytes <= core::MaxMemory()) || !(cells <= core::MaxWork())) {
    const std::string what = "the warping path of a " + DtwSizeText(n, m, options.window);
    const std::string remedy = "set a smaller DTW window (window:) or downsample the recordings";
    core::CheckMemory(bytes, what, remedy);
    core::CheckWork(cells, what, remedy);
  }
  const Path3 a = options.normalize_start ? StartNormalized(a_in) : a_in;
  const Path3 b = options.normalize_start ? StartNormalized(b_in) : b_in;
  const long w = EffectiveWindow(options.window, a.size(), b.size());
  const long width = std::min<long>(m, 2 * w + 1);
  // Row i (1-based) holds the cells j ∈ [lo(i), hi(i)]; its directions start at i·width.
  auto lo_of = [&](long i) { return std::max(1L, i - w); };
  auto hi_of = [&](long i) { return std::min(m, i + w); };
  enum : unsigned char { kDiag = 0, kUp = 1, kLeft = 2 };
  std::vector<unsigned char> dir(core::CheckedMul(n, width, "DTW alignment"));
  // prev = row i − 1, cur = row i; only [lo − 1, hi + 1] of a row is ever read by the next one
  // (lo never decreases, hi grows by at most one), and those ends are set to +∞ below.
  std::vector<double> prev(m + 1, kInf), cur(m + 1, kInf);
  prev[0] = 0.0;
  for (long i = 1; i <= n; ++i) {
    const long lo = lo_of(i), hi = hi_of(i);
    unsigned char* row = dir.data() + (i - 1) * width - lo;
    cur[lo - 1] = kInf;
    for (long j = lo; j <= hi; ++j) {
      const double dx = a[i - 1][0] - b[j - 1][0], dy = a[i - 1][1] - b[j - 1][1],
                   dz = a[i - 1][2] - b[j - 1][2];
      const double d = prev[j - 1], u = prev[j], l = cur[j - 1];
      cur[j] = std::sqrt(dx * dx + dy * dy + dz * dz) + std::min({u, l, d});
      row[j] = (d <= u && d <= l) ? kDiag : (u <= l ? kUp : kLeft);
    }
    if (hi + 1 <= m) cur[hi + 1] = kInf;
    std::swap(prev, cur);
  }
  if (distance) *distance = prev[m];
  std::vector<std::pair<int, int>> path;
  long i = n, j = m;
  while (i > 0 && j > 0) {
    path.emplace_back(i - 1, j - 1);
    const unsigned char step = dir[(i - 1) * width + (j - lo_of(i))];
    if (step == kDiag) {
      --i, --j;
    } else if (step == kUp) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace invoc::problems
