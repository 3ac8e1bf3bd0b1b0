// Free end postures (identify.free_ends, issue 20): a recording whose true start and goal
// postures differ from the ones the problem states by 0.02–0.03 rad. With the ends fixed at the
// stated postures the KKT identification must explain the offset with other weights; with the
// ends free within 0.05 rad the upper level moves them and the weights come back. Also the KKT
// NLP's derivatives with the offsets, and the file key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "solvers/bilevel_kkt.h"
#include "tests/formulation/jittered_derivatives.h"
#include "tests/formulation/planar_b1.h"

namespace invoc::formulation {
namespace {

const std::vector<double> kTruth = {0.6, 0.3, 0.1};
// B1's stated postures and the true ones (offsets 0.02–0.03 rad, signs mixed).
const std::vector<double> kStart = {0.3, 1.9}, kGoal = {0.9, 1.2};
const std::vector<double> kStartOffset = {0.025, -0.02}, kGoalOffset = {-0.03, 0.02};
constexpr int kN = 24;

ReachingSpec Spec(const std::vector<double>& w, bool true_postures) {
  ReachingSpec s =
      invoc::testing::PlanarB1Spec({"hand_jerk", "joint_jerk", "torque_change"}, w, kN);
  if (true_postures) {
    for (int i = 0; i < 2; ++i) {
      s.start.q[i] += kStartOffset[i];
      s.goal.q[i] += kGoalOffset[i];
    }
  }
  return s;
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 1000;
  return o;
}

// The true weights' optimal motion between the true postures, on the identification's grid
// (noise-free: what is left after the fit is the model's, not the grid's).
const Recording& Data() {
  static const Recording r = [] {
    ReachingProblem fwd(Spec(kTruth, true));
    const auto res = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
    EXPECT_TRUE(res.solved()) << res.Summary();
    const Motion m = fwd.Extract(res.x.data());
    Recording out;
    out.t = m.t;
    for (const auto& v : m.points.at("hand")) out.hand.push_back({v[0], v[1], v[2]});
    return out;
  }();
  return r;
}

struct Identified {
  std::string status;
  std::vector<double> w, offsets;
  double rmsd_mm = 0.0;
  std::vector<double> q0, qN;  // end postures of the identified motion
};

Identified Identify(double tolerance) {
  IdentifySpec spec;
  spec.llp = Spec({1.0 / 3, 1.0 / 3, 1.0 / 3}, false);
  spec.data = Data();
  spec.distance = Distance::kTime;
  spec.free_ends_tolerance = tolerance;
  IdentifyProblem problem(spec);
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& lambda) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, lambda));
      },
      Tight(), Tight());
  Identified out;
  out.status = result.upper.status;
  if (result.upper.x.empty()) return out;
  out.w = problem.Weights(result.upper.x);
  out.offsets = problem.EndOffsets(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  const Motion m = problem.reaching().Extract(x.data());
  out.rmsd_mm = problem.RmsdMm(m);
  out.q0 = m.q.front();
  out.qN = m.q.back();
  // The lower level at the identified weights and end postures has this motion as its minimum.
  problem.SetEndPostures(result.upper.x);
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  llp.SetWeights(out.w);
  const auto re = solvers::IpoptSolver(Tight()).Solve(llp, {x, {}, {}, {}});
  EXPECT_TRUE(re.solved()) << re.Summary();
  double dq = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) dq = std::max(dq, std::abs(re.x[i] - x[i]));
  std::printf("tolerance %.2f: %s, w = (%.4f, %.4f, %.4f), RMSD %.4f mm, %d iterations, "
              "re-solve moves x by %.2e\n",
              tolerance, out.status.c_str(), out.w[0], out.w[1], out.w[2], out.rmsd_mm,
              result.upper.iterations, dq);
  if (tolerance > 0.0) {
    EXPECT_LT(dq, 1e-5);
  }
  return out;
}

double L1(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
  return s;
}

TEST(FreeEndsTest, FixedEndsMisidentifyFreeEndsRecoverTheWeightsAndPostures) {
  const Identified fixed = Identify(0.0);
  ASSERT_EQ(fixed.status, "solved");
  EXPECT_TRUE(fixed.offsets.empty());
  // The stated postures are kept exactly, so the fit must bend the path with the weights.
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(fixed.q0[i], kStart[i], 1e-8);
    EXPECT_NEAR(fixed.qN[i], kGoal[i], 1e-8);
  }
  const double fixed_l1 = L1(fixed.w, kTruth);

  const Identified free = Identify(0.05);
  ASSERT_EQ(free.status, "solved");
  // Noise-free data from the same model and grid: the truth (true weights, true postures, both
  // within the tolerance) fits exactly, so the weights come back to the KKT solve's accuracy;
  // 0.05 in L1 is the recovery tolerance of the other synthetic tests.
  EXPECT_LE(L1(free.w, kTruth), 0.05);
  EXPECT_LT(free.rmsd_mm, 0.05);
  // The fixed ends' misfit is real: more than twice the recovery tolerance, and a residual.
  EXPECT_GT(fixed_l1, 0.1);
  EXPECT_GT(fixed.rmsd_mm, 10.0 * free.rmsd_mm);
  // The offsets found are the true ones (1e-3 rad: a tenth of the smallest offset's distance
  // to the tolerance) and the identified motion starts and ends there.
  ASSERT_EQ(free.offsets.size(), 4u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(free.offsets[i], kStartOffset[i], 1e-3);
    EXPECT_NEAR(free.offsets[2 + i], kGoalOffset[i], 1e-3);
    EXPECT_NEAR(free.q0[i], kStart[i] + free.offsets[i], 1e-8);
    EXPECT_NEAR(free.qN[i], kGoal[i] + free.offsets[2 + i], 1e-8);
  }
}

TEST(FreeEndsTest, KktDerivativesWithFreeEndsAgreeWithFiniteDifferences) {
  // The KKT NLP of the time distance with the offsets δ in the start and goal rows, N = 8.
  IdentifySpec spec;
  spec.llp = Spec({1.0 / 3, 1.0 / 3, 1.0 / 3}, false);
  spec.llp.intervals = 8;
  spec.data = Data();
  spec.distance = Distance::kTime;
  spec.free_ends_tolerance = 0.05;
  IdentifyProblem problem(spec);
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  std::vector<double> x0(llp.num_variables());
  llp.InitialGuess(x0.data());
  auto kkt = problem.BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.1));
  ASSERT_EQ(problem.num_free_end_offsets(), 4);
  EXPECT_EQ(kkt->num_variables(), problem.layout().num_variables());
  const core::DerivativeCheckReport report = invoc::testing::CheckJitteredDerivatives(*kkt);
  EXPECT_TRUE(report.ok()) << report.Summary();
  // The offsets enter the start and goal rows with coefficient −1: the rows' Jacobian has them.
  std::vector<double> g0(kkt->num_constraints()), g1(kkt->num_constraints()), x(kkt->num_variables());
  kkt->InitialGuess(x.data());
  kkt->Constraints(x.data(), g0.data());
  const int first = problem.layout().num_variables() - 4;
  x[first] += 0.01;
  kkt->Constraints(x.data(), g1.data());
  int changed = 0;
  for (std::size_t r = 0; r < g0.size(); ++r)
    if (std::abs(g1[r] - g0[r]) > 0.0) {
      ++changed;
      EXPECT_NEAR(g1[r] - g0[r], -0.01, 1e-15) << kkt->ConstraintName(static_cast<int>(r));
    }
  EXPECT_EQ(changed, 1);
}

TEST(FreeEndsTest, FileKeyAndItsErrors) {
  const std::string head =
      "model: planar-2link\n"
      "task: { start: { q: [0.3, 1.9] }, goal: { q: [0.9, 1.2] } }\n"
      "discretization: { duration: 1.0 }\n"
      "costs: [joint_jerk, hand_jerk]\n";
  const dsl::ProblemSpec spec =
      dsl::ParseProblem(head + "identify: { free_ends: { tolerance: 0.05 } }\n", "t.yaml", ".");
  ASSERT_TRUE(spec.identify);
  EXPECT_DOUBLE_EQ(spec.identify->free_ends_tolerance, 0.05);
  const dsl::ProblemSpec off =
      dsl::ParseProblem(head + "identify: { free_ends: off }\n", "t.yaml", ".");
  EXPECT_DOUBLE_EQ(off.identify->free_ends_tolerance, 0.0);
  auto error = [&](const std::string& v) -> std::string {
    try {
      dsl::ParseProblem(head + "identify: { free_ends: " + v + " }\n", "t.yaml", ".");
    } catch (const dsl::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("{ tolerance: 0 }").find("t.yaml:5:37: identify.free_ends.tolerance: must be > 0"),
            std::string::npos)
      << error("{ tolerance: 0 }");
  EXPECT_NE(error("{ }").find("identify.free_ends: needs tolerance"), std::string::npos)
      << error("{ }");
  EXPECT_NE(error("{ tolerence: 0.1 }").find("did you mean 'tolerance'"), std::string::npos)
      << error("{ tolerence: 0.1 }");
  EXPECT_NE(error("yes").find("identify.free_ends: expected off or a map"), std::string::npos)
      << error("yes");
}

}  // namespace
}  // namespace invoc::formulation
