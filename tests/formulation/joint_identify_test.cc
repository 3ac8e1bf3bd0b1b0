// Joint identification from several recordings (formulation/joint_identify_problem.h, core/
// block_nlp_stack.h): the stack of lower levels is their block-diagonal union, and one weight
// vector is recovered from two exact recordings of different reaches with the same weights.
#include "formulation/joint_identify_problem.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dsl/model_loader.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

const std::vector<std::string> kTerms = {"hand_jerk", "joint_jerk", "torque_change"};

ReachingSpec Reach(const std::vector<double>& start, const std::vector<double>& goal, double T,
                   const std::vector<double>& w) {
  ReachingSpec s;
  s.model = dsl::LoadModel("human-arm");
  const auto& reg = costs::CostRegistry::Builtin();
  for (std::size_t i = 0; i < kTerms.size(); ++i)
    s.terms.push_back({kTerms[i], reg.Defaults(kTerms[i]), w[i], {}});
  s.start.q = start;
  s.goal.position = goal;
  s.duration = T;
  s.intervals = 15;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

solvers::IpoptSolverOptions Options() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 300;
  return o;
}

/// The exact hand path of the optimum of `spec` (its own grid).
Recording Record(const ReachingSpec& spec) {
  ReachingProblem p(spec);
  const auto r = solvers::IpoptSolver(Options()).Solve(p.transcription().nlp());
  EXPECT_TRUE(r.solved()) << r.Summary();
  const Motion m = p.Extract(r.x.data());
  Recording rec;
  rec.t = m.t;
  for (const auto& v : m.points.at("hand")) rec.hand.push_back({v[0], v[1], v[2]});
  return rec;
}

TEST(JointIdentify, StackIsTheBlockDiagonalUnion) {
  const std::vector<double> w = {0.5, 0.2, 0.3};
  ReachingProblem a(Reach({0.1, 0.1, 0.3, 1.6, 0.0}, {0.42, -0.05, -0.08}, 1.1, w));
  ReachingProblem b(Reach({0.3, 0.2, 0.0, 1.4, 0.0}, {0.30, -0.10, 0.30}, 1.0, w));
  core::BlockNlp& na = a.transcription().nlp();
  core::BlockNlp& nb = b.transcription().nlp();
  core::StackLayout layout;
  auto stack = core::StackBlockNlps({&na, &nb}, &layout);
  ASSERT_EQ(stack->num_variables(), na.num_variables() + nb.num_variables());
  ASSERT_EQ(stack->num_constraints(), na.num_constraints() + nb.num_constraints());
  EXPECT_EQ(layout.variable_offset[1], na.num_variables());
  EXPECT_EQ(stack->JacobianPattern().nnz(), na.JacobianPattern().nnz() + nb.JacobianPattern().nnz());
  EXPECT_EQ(stack->HessianPattern().nnz(), na.HessianPattern().nnz() + nb.HessianPattern().nnz());
  // Values: f = f_a + f_b and g = (g_a, g_b) at the stacked initial guesses.
  std::vector<double> xa(na.num_variables()), xb(nb.num_variables()), x(stack->num_variables());
  na.InitialGuess(xa.data());
  nb.InitialGuess(xb.data());
  stack->InitialGuess(x.data());
  for (std::size_t i = 0; i < xa.size(); ++i) ASSERT_EQ(x[i], xa[i]);
  for (std::size_t i = 0; i < xb.size(); ++i) ASSERT_EQ(x[xa.size() + i], xb[i]);
  EXPECT_NEAR(stack->Objective(x.data()), na.Objective(xa.data()) + nb.Objective(xb.data()),
              1e-12 * std::abs(na.Objective(xa.data())));
  std::vector<double> g(stack->num_constraints()), ga(na.num_constraints()),
      gb(nb.num_constraints());
  stack->Constraints(x.data(), g.data());
  na.Constraints(xa.data(), ga.data());
  nb.Constraints(xb.data(), gb.data());
  for (std::size_t r = 0; r < ga.size(); ++r) ASSERT_EQ(g[r], ga[r]);
  for (std::size_t r = 0; r < gb.size(); ++r) ASSERT_EQ(g[ga.size() + r], gb[r]);
}

// Two reaches (the identify_human_test reach and an upward one) recorded exactly on the grid they
// are identified on: the joint KKT problem has the true weights as an exact solution (D = 0), so
// they come back to the solver's tolerance (1e-3: measured ≈ 1e-5) and the RMSD is ≈ 0.
TEST(JointIdentify, RecoversOneWeightVectorFromTwoReaches) {
  const std::vector<double> w = {0.5, 0.2, 0.3};
  std::vector<IdentifySpec> members(2);
  const std::vector<ReachingSpec> reaches = {
      Reach({0.1, 0.1, 0.3, 1.6, 0.0}, {0.42, -0.05, -0.08}, 1.1, w),
      Reach({0.3, 0.2, 0.0, 1.4, 0.0}, {0.30, -0.10, 0.30}, 1.0, w)};
  for (int j = 0; j < 2; ++j) {
    members[j].llp = reaches[j];
    for (auto& t : members[j].llp.terms) t.weight = 1.0 / 3;
    members[j].data = Record(reaches[j]);
    members[j].distance = Distance::kPath;
  }
  JointIdentifyProblem problem(members);
  ASSERT_EQ(problem.size(), 2);
  const auto result = solvers::SolveBilevelKkt(
      problem.llp(),
      [&](const std::vector<double>& x, const std::vector<double>& l) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, l));
      },
      Options(), Options());
  ASSERT_TRUE(result.upper.solved()) << result.upper.Summary();
  const auto wh = problem.Weights(result.upper.x);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(wh[i], w[i], 1e-3) << kTerms[i];
  const auto x = problem.LlpSolution(result.upper.x);
  for (int j = 0; j < 2; ++j) {
    const auto xj = problem.MemberSolution(j, x);
    EXPECT_LT(problem.member(j).RmsdMm(problem.member(j).reaching().Extract(xj.data())), 0.05);
  }
}

TEST(JointIdentify, RejectsMembersWithOtherTerms) {
  std::vector<IdentifySpec> members(2);
  const ReachingSpec r = Reach({0.1, 0.1, 0.3, 1.6, 0.0}, {0.42, -0.05, -0.08}, 1.1, {1, 1, 1});
  for (auto& m : members) {
    m.llp = r;
    m.data = Record(r);
  }
  members[1].llp.terms.pop_back();
  EXPECT_THROW(JointIdentifyProblem{members}, std::invalid_argument);
}

}  // namespace
}  // namespace invoc::formulation
