// The sparsity report against Ipopt's own counts (forward and KKT problems, with a fixed
// variable), against BlockNlp's assembled patterns, and its symbolic factorisations against
// matrices whose fill is known.
#include "solvers/sparsity_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "dsl/model_loader.h"
#include "solvers/ipopt_solver.h"

namespace invoc::solvers {
namespace {

formulation::ReachingSpec PlanarSpec(int n, core::Scheme scheme) {
  // B1 (docs/benchmarks.md): planar-2link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s.
  formulation::ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& reg = costs::CostRegistry::Builtin();
  const std::vector<std::string> names = {"hand_jerk", "joint_jerk", "torque_change"};
  const std::vector<double> w = {0.5, 0.3, 0.2};
  for (std::size_t i = 0; i < names.size(); ++i)
    s.terms.push_back({names[i], reg.Defaults(names[i]), w[i], {}});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.duration = 1.0;
  s.intervals = n;
  s.scheme = scheme;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

/// What Ipopt prints about the problem it was given.
struct IpoptCounts {
  long variables = -1, equality_jacobian = -1, inequality_jacobian = -1, hessian = -1;
};

long After(const std::string& text, const std::string& prefix) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return -1;
  const auto colon = text.find(':', at);
  return std::stol(text.substr(colon + 1));
}

/// Runs Ipopt for no iteration with its log (print level 5) to a file and reads the counts.
IpoptCounts CountsFromIpopt(core::Nlp& nlp, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("invoc_sparsity_" + std::to_string(::getpid()) + "_" + name + ".log"))
          .string();
  std::remove(path.c_str());
  IpoptSolverOptions o;
  o.log_file = path;
  o.ipopt["file_print_level"] = "5";
  o.max_iter = 0;
  IpoptSolver(o).Solve(nlp);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  IpoptCounts c;
  c.variables = After(text, "Total number of variables");
  c.equality_jacobian = After(text, "Number of nonzeros in equality constraint Jacobian");
  c.inequality_jacobian = After(text, "Number of nonzeros in inequality constraint Jacobian");
  c.hessian = After(text, "Number of nonzeros in Lagrangian Hessian");
  return c;
}

void ExpectConsistent(const SparsityReport& r, const core::BlockNlp& nlp) {
  // The union of the blocks is the pattern BlockNlp::Finalize assembled.
  EXPECT_EQ(r.jacobian, nlp.JacobianPattern());
  EXPECT_EQ(r.hessian, nlp.HessianPattern());
  long jac_own = 0, hess_own = 0;
  for (const BlockSparsity& b : r.blocks) {
    jac_own += b.jacobian_own;
    hess_own += b.hessian_own;
    EXPECT_LE(b.jacobian_own, b.jacobian_touched);
    EXPECT_LE(b.jacobian_touched, b.jacobian_local);
  }
  EXPECT_EQ(jac_own, r.jacobian_nnz);
  EXPECT_EQ(hess_own, r.hessian_nnz);
  long regions = 0;
  for (const RegionCount& c : r.jacobian_regions) regions += c.nnz;
  EXPECT_EQ(regions, r.jacobian_nnz);
}

void ExpectIpoptAgrees(const SparsityReport& r, core::Nlp& nlp, const std::string& name) {
  const IpoptCounts c = CountsFromIpopt(nlp, name);
  ASSERT_GE(c.variables, 0) << "no Ipopt log for " << name;
  EXPECT_EQ(c.variables, r.variables - r.fixed_variables) << name;
  EXPECT_EQ(c.equality_jacobian, r.ipopt_equality_jacobian_nnz) << name;
  EXPECT_EQ(c.inequality_jacobian, r.ipopt_inequality_jacobian_nnz) << name;
  EXPECT_EQ(c.hessian, r.ipopt_hessian_nnz) << name;
  std::printf("%s: J %ld (Ipopt %ld), H %ld (Ipopt %ld), %d fixed\n", name.c_str(),
              r.jacobian_nnz, c.equality_jacobian + c.inequality_jacobian, r.hessian_nnz,
              c.hessian, r.fixed_variables);
}

class SparsityAgainstIpopt : public ::testing::TestWithParam<core::Scheme> {};

TEST_P(SparsityAgainstIpopt, ForwardAndKktCountsEqualIpopts) {
  const core::Scheme scheme = GetParam();
  const std::string tag = core::SchemeName(scheme);
  // The recording: the forward problem's own initial guess (the counts do not depend on data).
  formulation::ReachingProblem fwd(PlanarSpec(20, scheme));
  core::BlockNlp& llp = fwd.transcription().nlp();
  const SparsityReport rf = AnalyzeSparsity(llp, "forward");
  ExpectConsistent(rf, llp);
  ExpectIpoptAgrees(rf, llp, "forward_" + tag);
  // B1 at N = 50 is the anchor's 408 / 312 / 1212 / 1836 (trapezoidal); here N = 20.
  if (scheme == core::Scheme::kTrapezoidal) {
    EXPECT_EQ(rf.variables, 8 * 21);
    EXPECT_EQ(rf.constraints, 6 * 20 + 6 + 6);
  }

  std::vector<double> x0(llp.num_variables());
  llp.InitialGuess(x0.data());
  const formulation::Motion m = fwd.Extract(x0.data());
  for (const formulation::Distance d : {formulation::Distance::kTime, formulation::Distance::kPath}) {
    formulation::IdentifySpec spec;
    spec.llp = PlanarSpec(20, scheme);
    spec.data.t = m.t;
    for (const auto& v : m.points.at("hand")) spec.data.hand.push_back({v[0], v[1], v[2]});
    spec.distance = d;
    formulation::IdentifyProblem problem(spec);
    core::BlockNlp& l = problem.reaching().transcription().nlp();
    auto kkt = problem.BuildKkt(x0, std::vector<double>(l.num_constraints(), 0.0));
    const SparsityReport rk = AnalyzeSparsity(*kkt, "kkt", &problem.layout());
    ExpectConsistent(rk, *kkt);
    // The path distance fixes S_0 = 0 by its bounds: Ipopt removes that variable.
    EXPECT_EQ(rk.fixed_variables, d == formulation::Distance::kPath ? 1 : 0);
    ExpectIpoptAgrees(rk, *kkt, std::string("kkt_") + formulation::DistanceName(d) + "_" + tag);
    // Stationarity rows × x hold the lower-level Lagrangian Hessian, both triangles.
    long stat_x = 0;
    for (const RegionCount& c : rk.jacobian_regions)
      if (c.rows == "stationarity" && c.cols == "x") stat_x = c.nnz;
    EXPECT_EQ(stat_x, 2 * rf.hessian_nnz - [&] {
      long diag = 0;
      for (const auto& e : rf.hessian.entries()) diag += e.row == e.col;
      return diag;
    }());
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, SparsityAgainstIpopt,
                         ::testing::Values(core::Scheme::kTrapezoidal,
                                           core::Scheme::kHermiteSimpson),
                         [](const auto& info) {
                           return info.param == core::Scheme::kTrapezoidal ? "trapezoidal"
                                                                           : "hermite_simpson";
                         });

/// An arrow matrix: diagonal plus one dense row and column at `hub`.
core::Sparsity Arrow(int n, int hub) {
  std::vector<core::Sparsity::Entry> e;
  for (int i = 0; i < n; ++i) {
    e.push_back({i, i});
    if (i != hub) e.push_back({std::max(i, hub), std::min(i, hub)});
  }
  return core::Sparsity(n, n, e);
}

const OrderingStats& Get(const std::vector<OrderingStats>& v, const std::string& name) {
  for (const auto& o : v)
    if (o.ordering == name) return o;
  throw std::runtime_error("no ordering " + name);
}

TEST(AnalyzeOrderings, ArrowMatrixFill) {
  const int n = 12;
  // Hub last: eliminating in natural order creates no fill.
  const auto last = AnalyzeOrderings(Arrow(n, n - 1));
  EXPECT_EQ(Get(last, "natural").nnz_l, 2 * n - 1);
  EXPECT_EQ(Get(last, "natural").fill, 0);
  // Hub first: natural order fills L completely; AMD moves the hub last and avoids it.
  const auto first = AnalyzeOrderings(Arrow(n, 0));
  EXPECT_EQ(Get(first, "natural").nnz_l, n * (n + 1) / 2);
  for (const char* o : {"amd", "colamd", "symamd", "metis"}) {
    const OrderingStats& s = Get(first, o);
    ASSERT_TRUE(s.available) << o << ": " << s.note;
    EXPECT_GE(s.nnz_l, 2 * n - 1) << o;  // L holds at least the matrix's own lower triangle
    if (std::string(o) != "colamd" && std::string(o) != "metis") {
      EXPECT_EQ(s.fill, 0) << o;
    }
    EXPECT_GT(s.flops, 0.0) << o;
  }
}

TEST(AugmentedSystem, EqualityAndInequalityRowsAndFixedVariables) {
  // 3 variables (x1 fixed), rows: g0 = x0 + x2 (equality), g1 = x0 x1 (inequality).
  const core::Sparsity jac(2, 3, {{0, 0}, {0, 2}, {1, 0}, {1, 1}});
  const core::Sparsity hess(3, 3, {{1, 0}});
  const AugmentedSystem a = AugmentedSystemOf(jac, hess, {false, true, false}, {true, false});
  // Free x0, x2; one slack; one equality row; one inequality row.
  EXPECT_EQ(a.free_variables, 2);
  EXPECT_EQ(a.slacks, 1);
  EXPECT_EQ(a.dimension, 5);
  // 5 diagonal + (eq row: x0, x2) + (ineq row: x0, slack); the Hessian entry touches x1 (fixed).
  EXPECT_EQ(a.nnz_lower, 5 + 2 + 2);
}

}  // namespace
}  // namespace invoc::solvers
