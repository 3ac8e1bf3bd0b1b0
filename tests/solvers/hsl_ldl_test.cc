// The MA27-compatible LDLᵀ plug-in (solvers/hsl_ldl, docs/linear_solvers.md).
//
// 1. Its entry points, loaded with dlopen/dlsym from the built libhsl.so as Ipopt's loader does,
//    on KKT matrices [H, Jᵀ; J, −δ_c I] (definite, indefinite H, δ_c = 0 and > 0, sparse, with
//    duplicate entries) against a dense eigen-decomposition (Eigen's SelfAdjointEigenSolver):
//    the number of negative eigenvalues, and the solve's residual; singular ones (a zero row,
//    a dependent constraint row with δ_c = 0) must be reported singular (INFO(1) = 3).
// 2. Ipopt itself with linear_solver ma27 through the plug-in (CTest puts its folder on
//    LD_LIBRARY_PATH, where Ipopt's loader looks for libhsl.so) on Hock–Schittkowski problems,
//    against MUMPS: the same solution, iteration counts printed.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "solvers/ipopt_solver.h"
#include "solvers/zoo/hs_problems.h"

namespace invoc::solvers {
namespace {

using Ma27id = void (*)(int*, double*);
using Ma27ad = void (*)(int*, int*, const int*, const int*, int*, int*, int*, int*, int*, int*,
                        int*, double*, int*, double*);
using Ma27bd = void (*)(int*, int*, const int*, const int*, double*, int*, int*, int*, int*, int*,
                        int*, int*, int*, double*, int*);
using Ma27cd = void (*)(int*, double*, int*, int*, int*, double*, int*, double*, int*, int*,
                        int*, double*);
using Mc19ad = void (*)(int*, int*, double*, int*, int*, float*, float*, float*);

struct Plugin {
  void* handle = nullptr;
  Ma27id id = nullptr;
  Ma27ad ad = nullptr;
  Ma27bd bd = nullptr;
  Ma27cd cd = nullptr;
  Mc19ad mc19 = nullptr;
};

const Plugin& Load() {
  static const Plugin p = [] {
    Plugin q;
    q.handle = dlopen(INVOC_HSL_LDL_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!q.handle) return q;
    q.id = reinterpret_cast<Ma27id>(dlsym(q.handle, "ma27id_"));
    q.ad = reinterpret_cast<Ma27ad>(dlsym(q.handle, "ma27ad_"));
    q.bd = reinterpret_cast<Ma27bd>(dlsym(q.handle, "ma27bd_"));
    q.cd = reinterpret_cast<Ma27cd>(dlsym(q.handle, "ma27cd_"));
    q.mc19 = reinterpret_cast<Mc19ad>(dlsym(q.handle, "mc19ad_"));
    return q;
  }();
  return p;
}

/// What one factorisation and solve through the entry points, called as Ipopt's
/// Ma27TSolverInterface calls them, returned.
struct Outcome {
  int iflag = 0, rank = 0, negative = 0, perturbed = 0;
  double residual = 0.0;  ///< ‖Kx − b‖∞ / (‖K‖∞‖x‖∞ + ‖b‖∞)
};

/// Factorises the dense symmetric K from its lower triangle (exact zeros skipped except the
/// diagonal, which Ipopt always lists; entries above `split` given as two triplets that sum to
/// it, as Ipopt's triplets may) and solves K x = b for a fixed b.
Outcome Factorise(const Eigen::MatrixXd& K, double split = 0.5) {
  const Plugin& p = Load();
  int n = static_cast<int>(K.rows());
  std::vector<int> irn, jcn;
  std::vector<double> val;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      if (K(i, j) == 0.0 && i != j) continue;
      if (std::abs(K(i, j)) > split) {
        irn.push_back(i + 1), jcn.push_back(j + 1), val.push_back(0.25 * K(i, j));
        irn.push_back(j + 1), jcn.push_back(i + 1), val.push_back(0.75 * K(i, j));  // upper
      } else {
        irn.push_back(i + 1), jcn.push_back(j + 1), val.push_back(K(i, j));
      }
    }
  int nz = static_cast<int>(val.size());
  int icntl[30];
  double cntl[5];
  p.id(icntl, cntl);
  // MA27AD as Ipopt calls it.
  int liw = 2 * nz + 3 * n + 1, iflag = 0, nsteps = 0, info[20];
  std::vector<int> iw(liw), ikeep(3 * n), iw1(2 * n);
  double ops = 0.0;
  p.ad(&n, &nz, irn.data(), jcn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps,
       &iflag, icntl, cntl, info, &ops);
  EXPECT_EQ(info[0], 0);
  // Ipopt allocates the recommended sizes times its factors (5 by default); here exactly them.
  int la = std::max(nz, info[4]);
  liw = info[5];
  std::vector<double> a(la);
  iw.assign(liw, 0);
  std::copy(val.begin(), val.end(), a.begin());
  int maxfrt = 0;
  p.bd(&n, &nz, irn.data(), jcn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps,
       &maxfrt, iw1.data(), icntl, cntl, info);
  Outcome o;
  o.iflag = info[0];
  o.rank = info[1];
  o.negative = info[14];
  o.perturbed = info[15];
  if (o.iflag != 0) return o;
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = std::sin(1.0 + i);
  Eigen::VectorXd x = b;
  std::vector<double> w(maxfrt);
  std::vector<int> iw1c(nsteps);
  p.cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, x.data(), iw1c.data(), &nsteps,
       icntl, cntl);
  const double scale =
      K.cwiseAbs().rowwise().sum().maxCoeff() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff();
  o.residual = (K * x - b).cwiseAbs().maxCoeff() / scale;
  return o;
}

/// Eigenvalues of K below −tol·‖K‖₂ and within ±tol·‖K‖₂.
struct Inertia {
  int negative = 0, zero = 0;
};
Inertia DenseInertia(const Eigen::MatrixXd& K, double tol = 1e-10) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::EigenvaluesOnly);
  const double norm = es.eigenvalues().cwiseAbs().maxCoeff();
  Inertia in;
  for (int i = 0; i < K.rows(); ++i) {
    if (es.eigenvalues()(i) < -tol * norm) ++in.negative;
    else if (es.eigenvalues()(i) <= tol * norm) ++in.zero;
  }
  return in;
}

/// [H, Jᵀ; J, −δ_c I] with H = B Bᵀ + shift·I (B banded n × n, so H is sparse; shift < 0 makes
/// H indefinite) and J m × n sparse (density 0.3) plus a diagonal that gives it full row rank.
Eigen::MatrixXd Kkt(int n, int m, double shift, double delta_c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), coin(0.0, 1.0);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 1); j <= i; ++j) B(i, j) = u(rng);
  Eigen::MatrixXd H = B * B.transpose() + shift * Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j)
      if (coin(rng) < 0.3) J(i, j) = u(rng);
    J(i, (3 * i) % n) += 2.0;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = H;
  K.bottomLeftCorner(m, n) = J;
  K.topRightCorner(n, m) = J.transpose();
  K.bottomRightCorner(m, m) = -delta_c * Eigen::MatrixXd::Identity(m, m);
  return K;
}

TEST(HslLdlPlugin, LoadsWithTheSymbolsIpoptsLoaderTakes) {
  const Plugin& p = Load();
  ASSERT_NE(p.handle, nullptr) << dlerror();
  EXPECT_NE(p.id, nullptr);
  EXPECT_NE(p.ad, nullptr);
  EXPECT_NE(p.bd, nullptr);
  EXPECT_NE(p.cd, nullptr);
  EXPECT_NE(p.mc19, nullptr);
}

// MC19AD's scaling, as Ipopt applies it (both triangles in, factor exp((R+C)/2) per index):
// Ruiz's symmetric equilibration makes every row's largest scaled entry 1 (the log of a row
// maximum halves per sweep: after 40 sweeps a spread of e^±30 is below 1e-10); R and C are
// single precision, |log d| ≤ 15 here, so exp((R+C)/2) is exact to ~15·6e-8 ≈ 1e-6 and a row
// maximum (d_i·d_j) to ~2e-6: tolerance 1e-5. The KKT matrix's entries span 1e-6 … 1e6.
TEST(HslLdlPlugin, Mc19ScalingEquilibratesRows) {
  ASSERT_NE(Load().mc19, nullptr);
  Eigen::MatrixXd K = Kkt(30, 10, 0.5, 0.0, 4);
  for (int i = 0; i < 40; ++i) {
    const double s = std::pow(10.0, (i % 7) - 3);
    K.row(i) *= s;
    K.col(i) *= s;
  }
  int n = 40;
  std::vector<int> irn, jcn;
  std::vector<double> val;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (K(i, j) != 0.0) irn.push_back(i + 1), jcn.push_back(j + 1), val.push_back(K(i, j));
  int nz = static_cast<int>(val.size());
  std::vector<float> r(n), c(n), w(5 * n);
  Load().mc19(&n, &nz, val.data(), irn.data(), jcn.data(), r.data(), c.data(), w.data());
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d(i) = std::exp((static_cast<double>(r[i]) + c[i]) / 2);
  const Eigen::MatrixXd S = d.asDiagonal() * K * d.asDiagonal();
  for (int i = 0; i < n; ++i) EXPECT_NEAR(S.row(i).cwiseAbs().maxCoeff(), 1.0, 1e-5) << i;
}

// Nonsingular KKT matrices: the inertia is the dense eigen-decomposition's, and the solve
// reaches round-off (residual ≤ 1e-13 relative: a backward-stable solve gives O(n·ε) ≈ 1e-14;
// the factor 10 covers the static perturbation's refinement when it does not fully converge).
TEST(HslLdlPlugin, InertiaOfNonsingularKktMatricesEqualsTheEigenDecomposition) {
  ASSERT_NE(Load().handle, nullptr);
  struct Case {
    int n, m;
    double shift, delta_c;
  };
  // shift 0.5: H positive definite; −0.3 and −1.0: H indefinite (the expected inertia then
  // comes from the eigen-decomposition alone). δ_c = 0 makes the (2,2) block zero: pivots on
  // constraint rows eliminated before their variables are exactly zero and perturbed.
  const Case cases[] = {{10, 4, 0.5, 0.0},  {30, 12, 0.5, 0.0},  {30, 12, -0.3, 0.0},
                        {40, 25, -1.0, 0.0}, {40, 25, 0.5, 1e-8}, {60, 20, -0.3, 1e-6},
                        {20, 20, 0.5, 0.0},  {50, 10, 2.0, 0.0}};
  int perturbed_total = 0;
  for (const Case& c : cases)
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Eigen::MatrixXd K = Kkt(c.n, c.m, c.shift, c.delta_c, seed);
      const Inertia expected = DenseInertia(K);
      ASSERT_EQ(expected.zero, 0) << "the case is meant to be nonsingular";
      const Outcome o = Factorise(K);
      SCOPED_TRACE("n " + std::to_string(c.n) + " m " + std::to_string(c.m) + " shift " +
                   std::to_string(c.shift) + " seed " + std::to_string(seed));
      EXPECT_EQ(o.iflag, 0);
      EXPECT_EQ(o.negative, expected.negative);
      EXPECT_LE(o.residual, 1e-13);
      perturbed_total += o.perturbed;
    }
  std::printf("perturbed pivots over the 40 matrices: %d\n", perturbed_total);
}

TEST(HslLdlPlugin, PositiveDefiniteHasNoNegativePivots) {
  Eigen::MatrixXd K = Kkt(25, 1, 0.5, 0.0, 3).topLeftCorner(25, 25);
  const Outcome o = Factorise(K);
  EXPECT_EQ(o.iflag, 0);
  EXPECT_EQ(o.negative, 0);
  EXPECT_EQ(o.perturbed, 0);
  EXPECT_LE(o.residual, 1e-14);
}

// Singular KKT matrices must not come back with an inertia: Ipopt counts on INFO(1) = 3 (or
// −5) to raise δ_c and δ_x.
TEST(HslLdlPlugin, SingularKktMatricesAreReportedSingular) {
  {  // a variable that appears nowhere: a zero row and column (rank n + m − 1)
    Eigen::MatrixXd K = Kkt(20, 8, 0.5, 0.0, 7);
    K.row(5).setZero();
    K.col(5).setZero();
    ASSERT_EQ(DenseInertia(K).zero, 1);
    const Outcome o = Factorise(K);
    EXPECT_EQ(o.iflag, 3);
    EXPECT_EQ(o.rank, 27);
  }
  {  // a constraint row that repeats another (J rank deficient, δ_c = 0)
    Eigen::MatrixXd K = Kkt(20, 8, 0.5, 0.0, 9);
    K.row(20 + 7) = K.row(20 + 2);
    K.col(20 + 7) = K.col(20 + 2);
    ASSERT_EQ(DenseInertia(K).zero, 1);
    const Outcome o = Factorise(K);
    EXPECT_EQ(o.iflag, 3) << "negative " << o.negative << " perturbed " << o.perturbed;
  }
}

// Ipopt through the plug-in: linear_solver ma27 must be available (libhsl.so on the loader's
// path, LD_LIBRARY_PATH from CTest) and reach MUMPS's solution. Ipopt stops at a scaled KKT
// error below tol = 1e-8; both runs then sit within ~1e-8 of the same non-degenerate minimum,
// so 1e-6 (the zoo tests' tolerance) bounds their distance.
TEST(HslLdlPlugin, IpoptWithMa27ReachesMumpsSolution) {
  const std::vector<std::string> available = IpoptLinearSolvers();
  ASSERT_NE(std::find(available.begin(), available.end(), "ma27"), available.end())
      << "libhsl.so not found by Ipopt's loader: run with LD_LIBRARY_PATH=<build>/solvers/hsl_ldl";
  for (const char* name : {"hs071", "hs035", "hs040", "hs076", "rosenbrock"}) {
    // MUMPS; ma27 (the plug-in) as Ipopt sets it up; ma27 with MC19 scaling in every solve
    // (linear_scaling_on_demand no), the path Ipopt takes on demand.
    SolveReport r[3];
    for (int s = 0; s < 3; ++s) {
      zoo::ZooProblem p = zoo::HockSchittkowskiProblem(name);
      core::SymbolicNlp nlp(p.spec);
      IpoptSolverOptions o;
      o.ipopt["linear_solver"] = s == 0 ? "mumps" : "ma27";
      if (s == 2) o.ipopt["linear_scaling_on_demand"] = "no";
      r[s] = IpoptSolver(o).Solve(nlp);
    }
    std::printf("%-10s iterations: mumps %d, ma27 (plug-in) %d, with mc19 scaling %d\n", name,
                r[0].iterations, r[1].iterations, r[2].iterations);
    ASSERT_TRUE(r[0].solved()) << name;
    for (int s = 1; s < 3; ++s) {
      ASSERT_TRUE(r[s].solved()) << name << ": " << r[s].status << " " << r[s].message;
      for (size_t i = 0; i < r[0].x.size(); ++i)
        EXPECT_NEAR(r[s].x[i], r[0].x[i], 1e-6) << name;
    }
  }
}

}  // namespace
}  // namespace invoc::solvers
