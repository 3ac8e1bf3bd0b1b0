// libhsl.so for Debian's Ipopt 3.11: MA27's four Fortran entry points (MA27ID, MA27AD, MA27BD,
// MA27CD) over a sparse LDLᵀ built on SuiteSparse (docs/linear_solvers.md).
//
// Ipopt 3.11's linear-solver loader (contrib/LinearSolverLoader) dlopen()s "libhsl.so" (plain
// name: LD_LIBRARY_PATH, then ld.so.cache and the system directories) the first time
// linear_solver=ma27 needs it and takes ma27id/ma27ad/ma27bd/ma27cd with dlsym (as written, then
// lower-case with "_", …). Ma27TSolverInterface calls them as follows, and this file relies on
// nothing else:
//   MA27ID(ICNTL, CNTL) once;
//   MA27AD(N, NZ, IRN, ICN, IW, LIW, IKEEP, IW1, NSTEPS, IFLAG, ICNTL, CNTL, INFO, OPS) once per
//     structure; Ipopt keeps IKEEP (3N) and NSTEPS, then allocates LA ≥ INFO(5) doubles and
//     LIW ≥ INFO(6) integers (times ma27_la_init_factor / ma27_liw_init_factor, 5 by default);
//   per matrix: it writes the NZ values into A(1:NZ) and calls MA27BD(N, NZ, IRN, ICN, A, LA, IW,
//     LIW, IKEEP, NSTEPS, MAXFRT, IW1(2N), ICNTL, CNTL, INFO), reading INFO(1) (0 ok; 3 or −5
//     singular; −3/−4 workspace too small, INFO(2) the size needed: it reallocates both and calls
//     again), INFO(15) (negative eigenvalues) and MAXFRT;
//   per right-hand side: MA27CD(N, A, LA, IW, LIW, W(MAXFRT), MAXFRT, RHS, IW1(NSTEPS), NSTEPS,
//     ICNTL, CNTL), the solution overwriting RHS. MA27CD has no status argument.
// With linear_solver=ma27 Ipopt's default linear_system_scaling is mc19, applied on demand (when
// a solve's quality is poor, TSymLinearSolver::IncreaseQuality switches it on); the loader's
// MC19AD stub ends the process ("HSL routine MC19AD not found") if the library lacks it. So
// MC19AD(N, NZ, A, IRN, ICN, R, C, W) is provided too, as a symmetric equilibration: Ipopt
// scales row and column i by exp((R(i) + C(i))/2), and R = C = log d with d from Ruiz's
// iteration d_i ← d_i / sqrt(max_j |d_i a_ij d_j|) (40 sweeps: the log of each scaled row
// maximum halves per sweep, so entries spanning 1e±12 end within double round-off of 1). It is
// not HSL MC19's Curtis–Reid least-squares scaling.
//
// So the whole factor lives in Ipopt's arrays A and IW (no state in this library):
//   IKEEP = [P (AMD order) | Parent (elimination tree) | Lnz (column counts)], from MA27AD;
//   A     = [the NZ input values, kept | L's off-diagonal values | D];
//   IW    = [header | P | Lp | L's row indices | the NZ (row, column) pairs, 0-based].
//
// Numerics. AMD (amd_order) orders the pattern of K + Kᵀ; LDL's ldl_symbolic gives the
// elimination tree and column counts of PKPᵀ; the numeric factorisation is LDL's up-looking
// algorithm (that of ldl_numeric) with one change, because LDLᵀ without pivoting meets zero
// pivots on a saddle-point matrix K = [W+Σ+δ_x I, Jᵀ; J, −δ_c I] (a constraint row eliminated
// before its variables has pivot −δ_c, often 0): static pivoting. With τ_k = 10⁻⁸·max_j |K_kj|
// (the largest entry of row k of K; 10⁻⁸·max|K| for an empty row) a pivot |d_k| < τ_k is
// replaced by ±τ_k (the sign of d_k; + for d_k = 0: in exact arithmetic the sign does not
// change the inertia when K is τ-far from singular, and on B2-inverse "+" keeps Ipopt, in most
// runs, at MUMPS's 6 iterations where "− when K_kk = 0" took 10, docs/linear_solvers.md). In exact
// arithmetic the result is the exact LDLᵀ of K + Δ, Δ diagonal (in the permuted order) with
// |Δ_kk| ≤ 2τ_k, so the inertia returned (INFO(15) = #{d_k < 0}) is K's whenever every
// eigenvalue of K exceeds max|Δ| in magnitude (Weyl); MA27CD then removes the perturbation by
// iterative refinement against K itself (kept in A and IW). A perturbed pivot whose whole
// column of the Schur complement is below τ_k as well (|L_ik·d_k| ≤ τ_k for every i, i.e.
// |L_ik| ≤ 1) certifies a numerically zero row and column of the Schur complement: K is
// singular to that precision, and MA27BD says so (INFO(1) = 3, INFO(2) = the rank), which makes
// Ipopt raise δ_c and δ_x. Near-singular K whose zero eigenvalue is not isolated in one pivot
// is left to Ipopt's own residual test (PDFullSpaceSolver), as with any solver.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

extern "C" {
#include <suitesparse/amd.h>
#include <suitesparse/ldl.h>
}

namespace {

using ipfint = int;

constexpr ipfint kMagic = 0x4C444C54;  // "LDLT": marks IW as this library's factor
constexpr int kHeader = 5;             // magic, n, nz, lnz, number of perturbed pivots
constexpr double kStaticPivot = 1e-8;  // τ_k = kStaticPivot · max_j |K_kj|
constexpr int kRefinementSteps = 5;
constexpr int kEquilibrationSweeps = 40;

/// The full symmetric pattern (both triangles, entries out of 1..n dropped) as CSC, with, for
/// every stored entry, the index of the input triplet it comes from.
struct FullPattern {
  std::vector<ipfint> Ap, Ai, src;
};

FullPattern BuildFullPattern(ipfint n, ipfint nz, const ipfint* irn, const ipfint* icn,
                             ipfint* out_of_range) {
  FullPattern f;
  f.Ap.assign(n + 1, 0);
  *out_of_range = 0;
  auto valid = [&](ipfint e) {
    return irn[e] >= 1 && irn[e] <= n && icn[e] >= 1 && icn[e] <= n;
  };
  for (ipfint e = 0; e < nz; ++e) {
    if (!valid(e)) {
      ++*out_of_range;
      continue;
    }
    ++f.Ap[icn[e]];
    if (irn[e] != icn[e]) ++f.Ap[irn[e]];
  }
  for (ipfint j = 0; j < n; ++j) f.Ap[j + 1] += f.Ap[j];
  f.Ai.resize(f.Ap[n]);
  f.src.resize(f.Ap[n]);
  std::vector<ipfint> next(f.Ap.begin(), f.Ap.end() - 1);
  for (ipfint e = 0; e < nz; ++e) {
    if (!valid(e)) continue;
    const ipfint i = irn[e] - 1, j = icn[e] - 1;
    f.Ai[next[j]] = i;
    f.src[next[j]++] = e;
    if (i != j) {
      f.Ai[next[i]] = j;
      f.src[next[i]++] = e;
    }
  }
  return f;
}

/// Sizes MA27AD promises and MA27BD checks.
ipfint RealsNeeded(ipfint n, ipfint nz, ipfint lnz) { return nz + lnz + n; }
ipfint IntegersNeeded(ipfint n, ipfint nz, ipfint lnz) {
  return kHeader + n + (n + 1) + lnz + 2 * nz;
}

}  // namespace

extern "C" {

/// MA27ID: default controls. Only ICNTL(1:2) (message units, unused here) and CNTL(1) (the
/// threshold-pivoting tolerance, which this factorisation does not use) are given values.
void ma27id_(ipfint* icntl, double* cntl) {
  for (int i = 0; i < 30; ++i) icntl[i] = 0;
  icntl[0] = 6;
  icntl[1] = 6;
  icntl[2] = 0;
  cntl[0] = 0.1;
  cntl[1] = 1.0;
  cntl[2] = 0.0;
}

/// MA27AD: ordering and symbolic factorisation. IW and IW1 are not used (Ipopt reallocates IW
/// before MA27BD); the analysis is returned in IKEEP, NSTEPS = 1 and INFO(5:6).
void ma27ad_(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, ipfint* /*iw*/,
             ipfint* /*liw*/, ipfint* ikeep, ipfint* /*iw1*/, ipfint* nsteps, ipfint* /*iflag*/,
             ipfint* /*icntl*/, double* /*cntl*/, ipfint* info, double* ops) {
  for (int i = 0; i < 20; ++i) info[i] = 0;
  *ops = 0.0;
  *nsteps = 1;
  const ipfint n = *N, nz = *NZ;
  if (n < 1) {
    info[0] = -1;
    info[1] = n;
    return;
  }
  if (nz < 0) {
    info[0] = -2;
    info[1] = nz;
    return;
  }
  ipfint dropped = 0;
  FullPattern f = BuildFullPattern(n, nz, irn, icn, &dropped);
  ipfint* P = ikeep;
  ipfint* Parent = ikeep + n;
  ipfint* Lnz = ikeep + 2 * n;
  double amd_info[AMD_INFO];
  const int rc = amd_order(n, f.Ap.data(), f.Ai.data(), P, nullptr, amd_info);
  if (rc != AMD_OK && rc != AMD_OK_BUT_JUMBLED) {
    info[0] = -1;  // cannot happen for a valid pattern; reported as MA27's "N out of range"
    info[1] = rc;
    return;
  }
  std::vector<ipfint> Lp(n + 1), Flag(n), Pinv(n);
  ldl_symbolic(n, f.Ap.data(), f.Ai.data(), Lp.data(), Parent, Lnz, Flag.data(), P, Pinv.data());
  const ipfint lnz = Lp[n];
  double flops = 0.0;
  for (ipfint k = 0; k < n; ++k) flops += static_cast<double>(Lnz[k]) * (Lnz[k] + 2);
  *ops = flops;
  if (dropped > 0) {
    info[0] = 1;  // MA27: entries out of range are ignored, with this warning
    info[1] = dropped;
  }
  info[2] = info[4] = RealsNeeded(n, nz, lnz);     // NRLTOT, NRLNEC
  info[3] = info[5] = IntegersNeeded(n, nz, lnz);  // NIRTOT, NIRNEC
  info[6] = lnz + n;                               // NRLADU: reals of the factors
  info[7] = lnz + 2 * n + 1;                       // NIRADU
}

/// MA27BD: numeric factorisation PKPᵀ = L D Lᵀ with static pivoting (file comment).
void ma27bd_(ipfint* N, ipfint* NZ, const ipfint* irn, const ipfint* icn, double* A, ipfint* LA,
             ipfint* IW, ipfint* LIW, ipfint* ikeep, ipfint* /*nsteps*/, ipfint* maxfrt,
             ipfint* /*iw1*/, ipfint* /*icntl*/, double* /*cntl*/, ipfint* info) {
  for (int i = 0; i < 20; ++i) info[i] = 0;
  const ipfint n = *N, nz = *NZ;
  if (n < 1 || nz < 0) {
    info[0] = n < 1 ? -1 : -2;
    info[1] = n < 1 ? n : nz;
    return;
  }
  const ipfint* P = ikeep;
  const ipfint* Parent = ikeep + n;
  const ipfint* LnzTotal = ikeep + 2 * n;
  std::vector<ipfint> Lp(n + 1, 0);
  for (ipfint k = 0; k < n; ++k) Lp[k + 1] = Lp[k] + LnzTotal[k];
  const ipfint lnz = Lp[n];
  const ipfint need_iw = IntegersNeeded(n, nz, lnz), need_a = RealsNeeded(n, nz, lnz);
  if (*LIW < need_iw) {
    info[0] = -3;
    info[1] = need_iw;
    return;
  }
  if (*LA < need_a) {
    info[0] = -4;
    info[1] = need_a;
    return;
  }
  ipfint dropped = 0;
  const FullPattern f = BuildFullPattern(n, nz, irn, icn, &dropped);
  std::vector<double> Ax(f.Ai.size());
  for (size_t p = 0; p < Ax.size(); ++p) Ax[p] = A[f.src[p]];

  // τ_k from the rows of K (unpermuted index j = P[k]).
  double amax = 0.0;
  std::vector<double> rowmax(n, 0.0);
  for (ipfint j = 0; j < n; ++j)
    for (ipfint p = f.Ap[j]; p < f.Ap[j + 1]; ++p)
      rowmax[j] = std::max(rowmax[j], std::abs(Ax[p]));
  for (ipfint j = 0; j < n; ++j) amax = std::max(amax, rowmax[j]);
  if (!std::isfinite(amax)) {
    info[0] = -5;  // non-finite entries: "singular", Ipopt then perturbs or gives up
    return;
  }
  const double floor = amax > 0.0 ? kStaticPivot * amax : std::numeric_limits<double>::min();

  // Layout of the outputs.
  ipfint* header = IW;
  ipfint* Pout = IW + kHeader;
  ipfint* Lpout = Pout + n;
  ipfint* Li = Lpout + (n + 1);
  ipfint* trip = Li + lnz;
  double* Lx = A + nz;
  double* D = Lx + lnz;
  std::copy(P, P + n, Pout);
  std::copy(Lp.begin(), Lp.end(), Lpout);
  for (ipfint e = 0; e < nz; ++e) {
    const bool ok = irn[e] >= 1 && irn[e] <= n && icn[e] >= 1 && icn[e] <= n;
    trip[e] = ok ? irn[e] - 1 : -1;  // −1: an ignored entry
    trip[nz + e] = ok ? icn[e] - 1 : -1;
  }

  // LDL's up-looking factorisation (ldl_numeric), row k of L and d_k at step k, with the
  // pivot test after d_k is complete.
  std::vector<ipfint> Pinv(n), Flag(n), Pattern(n), Lnz(n, 0);
  std::vector<double> Y(n, 0.0), tau(n);
  std::vector<char> perturbed(n, 0);
  for (ipfint k = 0; k < n; ++k) Pinv[P[k]] = k;
  for (ipfint k = 0; k < n; ++k) {
    Y[k] = 0.0;
    ipfint top = n;
    Flag[k] = k;
    const ipfint kk = P[k];
    for (ipfint p = f.Ap[kk]; p < f.Ap[kk + 1]; ++p) {
      ipfint i = Pinv[f.Ai[p]];
      if (i > k) continue;
      Y[i] += Ax[p];
      ipfint len = 0;
      for (; Flag[i] != k; i = Parent[i]) {
        Pattern[len++] = i;
        Flag[i] = k;
      }
      while (len > 0) Pattern[--top] = Pattern[--len];
    }
    D[k] = Y[k];
    Y[k] = 0.0;
    for (; top < n; ++top) {
      const ipfint i = Pattern[top];
      const double yi = Y[i];
      Y[i] = 0.0;
      const ipfint p2 = Lp[i] + Lnz[i];
      for (ipfint p = Lp[i]; p < p2; ++p) Y[Li[p]] -= Lx[p] * yi;
      const double l_ki = yi / D[i];
      D[k] -= l_ki * yi;
      Li[p2] = k;
      Lx[p2] = l_ki;
      ++Lnz[i];
    }
    tau[k] = rowmax[kk] > 0.0 ? kStaticPivot * rowmax[kk] : floor;
    if (!std::isfinite(D[k])) {
      info[0] = -5;
      info[1] = k + 1;
      return;
    }
    if (std::abs(D[k]) < tau[k]) {
      D[k] = D[k] >= 0.0 ? tau[k] : -tau[k];
      perturbed[k] = 1;
    }
  }

  ipfint negative = 0, n_perturbed = 0, zero_columns = 0;
  for (ipfint k = 0; k < n; ++k) {
    if (D[k] < 0.0) ++negative;
    if (!perturbed[k]) continue;
    ++n_perturbed;
    // Column k of the Schur complement when k was eliminated: L(i,k)·d_k, |d_k| = τ_k.
    double lmax = 0.0;
    for (ipfint p = Lp[k]; p < Lp[k + 1]; ++p) lmax = std::max(lmax, std::abs(Lx[p]));
    if (lmax <= 1.0) ++zero_columns;
  }
  header[0] = kMagic;
  header[1] = n;
  header[2] = nz;
  header[3] = lnz;
  header[4] = n_perturbed;
  *maxfrt = 3 * n;  // MA27CD's W: solution, residual, correction
  info[8] = lnz + n;        // NRLBDU: reals holding the factors
  info[9] = lnz + 2 * n + 1;  // NIRBDU
  info[14] = negative;       // NEIG
  info[15] = n_perturbed;    // (MA27: unused) perturbed pivots, for tests and benchmarks
  if (zero_columns > 0) {
    info[0] = 3;  // rank deficient
    info[1] = n - zero_columns;
  } else if (dropped > 0) {
    info[0] = 1;
    info[1] = dropped;
  }
}

/// MA27CD: solve K x = b with the factors of MA27BD, then iterative refinement against K
/// (kept as the NZ triplets) until the residual stops decreasing or reaches round-off.
void ma27cd_(ipfint* N, double* A, ipfint* /*LA*/, ipfint* IW, ipfint* /*LIW*/, double* W,
             ipfint* /*maxfrt*/, double* rhs, ipfint* /*iw1*/, ipfint* /*nsteps*/,
             ipfint* /*icntl*/, double* /*cntl*/) {
  const ipfint n = *N;
  if (IW[0] != kMagic || IW[1] != n) return;  // not a factor of MA27BD: RHS left as it is
  const ipfint nz = IW[2], lnz = IW[3];
  ipfint* P = IW + kHeader;
  ipfint* Lp = P + n;
  ipfint* Li = Lp + (n + 1);
  const ipfint* ti = Li + lnz;
  const ipfint* tj = ti + nz;
  const double* Kx = A;
  double* Lx = A + nz;
  double* D = Lx + lnz;
  double* x = W;
  double* r = W + n;
  double* y = W + 2 * n;

  auto solve = [&](double* b, double* out) {  // out = (PᵀLDLᵀP)⁻¹ b
    ldl_perm(n, y, b, P);
    ldl_lsolve(n, y, Lp, Li, Lx);
    ldl_dsolve(n, y, D);
    ldl_ltsolve(n, y, Lp, Li, Lx);
    ldl_permt(n, out, y, P);
  };
  // r = b − K x and its ∞-norm; scale = ‖|K||x|‖∞ + ‖b‖∞ for the round-off test.
  auto residual = [&](double* scale) {
    std::copy(rhs, rhs + n, r);
    std::vector<double> ax(n, 0.0);
    for (ipfint e = 0; e < nz; ++e) {
      const ipfint i = ti[e], j = tj[e];
      if (i < 0) continue;
      r[i] -= Kx[e] * x[j];
      ax[i] += std::abs(Kx[e] * x[j]);
      if (i != j) {
        r[j] -= Kx[e] * x[i];
        ax[j] += std::abs(Kx[e] * x[i]);
      }
    }
    double rn = 0.0, s = 0.0, bn = 0.0;
    for (ipfint i = 0; i < n; ++i) {
      rn = std::max(rn, std::abs(r[i]));
      s = std::max(s, ax[i]);
      bn = std::max(bn, std::abs(rhs[i]));
    }
    *scale = s + bn;
    return rn;
  };

  solve(rhs, x);
  double scale = 0.0;
  double rn = residual(&scale);
  const double eps = std::numeric_limits<double>::epsilon();
  std::vector<double> best(x, x + n);
  double best_rn = rn;
  for (int step = 0; step < kRefinementSteps && rn > 4 * eps * scale; ++step) {
    solve(r, r);  // r ← K̃⁻¹ r, in place (ldl_perm reads r before ldl_permt writes it)
    for (ipfint i = 0; i < n; ++i) x[i] += r[i];
    rn = residual(&scale);
    if (rn < best_rn) {
      best_rn = rn;
      std::copy(x, x + n, best.begin());
    } else {
      break;  // stagnation: keep the best iterate
    }
  }
  std::copy(best.begin(), best.end(), rhs);
}

/// MC19AD: scaling factors, here a symmetric ∞-norm equilibration (file comment). Ipopt passes
/// both triangles; R, C and W are single precision (W, 5N, is not used).
void mc19ad_(ipfint* N, ipfint* NZ, double* A, ipfint* irn, ipfint* icn, float* R, float* C,
             float* /*W*/) {
  const ipfint n = *N, nz = *NZ;
  std::vector<double> d(std::max<ipfint>(n, 0), 1.0), rowmax(d.size());
  for (int sweep = 0; sweep < kEquilibrationSweeps; ++sweep) {
    std::fill(rowmax.begin(), rowmax.end(), 0.0);
    for (ipfint e = 0; e < nz; ++e) {
      const ipfint i = irn[e] - 1, j = icn[e] - 1;
      if (i < 0 || i >= n || j < 0 || j >= n) continue;
      const double v = std::abs(d[i] * A[e] * d[j]);
      rowmax[i] = std::max(rowmax[i], v);
      rowmax[j] = std::max(rowmax[j], v);
    }
    for (ipfint i = 0; i < n; ++i)
      if (rowmax[i] > 0.0 && std::isfinite(rowmax[i])) d[i] /= std::sqrt(rowmax[i]);
  }
  for (ipfint i = 0; i < n; ++i) R[i] = C[i] = static_cast<float>(std::log(d[i]));
}

}  // extern "C"
