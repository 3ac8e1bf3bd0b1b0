// The identifiability report: projection on the constraints' null space, the simplex-restricted
// conditioning, and the pairwise warnings, on small matrices with known answers and on the
// planar arm (B1 of docs/benchmarks.md), whose weak direction is hand jerk against torque change.
#include "formulation/identifiability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "formulation/reaching_problem.h"
#include "dsl/model_loader.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

Eigen::SparseMatrix<double> RowsOfIdentity(int n, const std::vector<int>& rows) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t r = 0; r < rows.size(); ++r) t.emplace_back(static_cast<int>(r), rows[r], 1.0);
  Eigen::SparseMatrix<double> J(static_cast<int>(rows.size()), n);
  J.setFromTriplets(t.begin(), t.end());
  return J;
}

TEST(IdentifiabilityTest, ProjectsOutTheConstrainedDirections) {
  // J fixes x₀ and x₁: P keeps x₂, x₃. Column 0 lies in range(Jᵀ) entirely.
  Eigen::MatrixXd G(4, 3);
  G << 1, 5, 0,  //
      2, 6, 1,   //
      0, 1, 0,   //
      0, 0, 1;
  const auto rep = AnalyzeProjectedGradients(G, RowsOfIdentity(4, {0, 1}), {0.2, 0.3, 0.5},
                                             {"a", "b", "c"});
  EXPECT_EQ(rep.constraint_rank, 2);
  EXPECT_NEAR(rep.projected_norms[0], 0.0, 1e-14);
  EXPECT_NEAR(rep.projected_norms[1], 1.0, 1e-14);
  EXPECT_NEAR(rep.projected_norms[2], 1.0, 1e-14);
  EXPECT_NEAR(rep.gradient_norms[1], std::sqrt(62.0), 1e-12);
  ASSERT_EQ(rep.singular_values.size(), 3u);
  ASSERT_EQ(rep.simplex_singular_values.size(), 2u);
  EXPECT_NEAR(rep.cosines[1][2], 0.0, 1e-14);
  EXPECT_TRUE(rep.warnings.empty());
}

TEST(IdentifiabilityTest, WarnsAboutParallelProjectedGradients) {
  // Columns a and c agree in the null space (they differ only in the constrained x₀), b is
  // independent: a weight change from a to c moves nothing.
  Eigen::MatrixXd G(4, 3);
  G << 3, 0, -1,  //
      1, 0, 1,    //
      2, 1, 2,    //
      0, 1, 0;
  const auto rep = AnalyzeProjectedGradients(G, RowsOfIdentity(4, {0}), {0.4, 0.3, 0.3},
                                             {"a", "b", "c"});
  ASSERT_EQ(rep.indistinguishable.size(), 1u);
  EXPECT_EQ(rep.indistinguishable[0].a, 0);
  EXPECT_EQ(rep.indistinguishable[0].b, 2);
  EXPECT_NEAR(rep.indistinguishable[0].cos, 1.0, 1e-12);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("terms a and c cannot be told apart"), std::string::npos);
  // The weakest simplex direction is a against c, and it moves nothing.
  EXPECT_NEAR(rep.simplex_singular_values.back(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(rep.weak_direction[0]), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(rep.weak_direction[1], 0.0, 1e-12);
  EXPECT_NEAR(rep.weak_direction[0] + rep.weak_direction[2], 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(rep.condition_number) || rep.condition_number > 1e12);
}

TEST(IdentifiabilityTest, TwoTermsOnAnEdgeAreParallelByScaleInvarianceOnly) {
  // At an optimum with w = (0.5, 0.5): 0.5 P∇F_a + 0.5 P∇F_b = 0, so the projected gradients
  // are antiparallel — that is the scale invariance, not a defect. Moving weight between them
  // changes the motion (P G (e_a − e_b) ≠ 0): no warning.
  Eigen::MatrixXd G(3, 2);
  G << 1, 4,  //
      1, -1,  //
      2, -2;
  const auto rep = AnalyzeProjectedGradients(G, RowsOfIdentity(3, {0}), {0.5, 0.5}, {"a", "b"});
  EXPECT_NEAR(rep.cosines[0][1], -1.0, 1e-12);
  EXPECT_TRUE(rep.warnings.empty());
  EXPECT_NEAR(rep.singular_values.back(), 0.0, 1e-12);   // w* is the null vector of P G
  EXPECT_GT(rep.simplex_singular_values[0], 1.0);        // but not on the simplex
  EXPECT_DOUBLE_EQ(rep.condition_number, 1.0);
  // Both stationary alone (the motion is optimal for either term): cannot be told apart.
  Eigen::MatrixXd H(3, 2);
  H << 1, 4,  //
      1e-4, -1e-4,  //
      0, 0;
  const auto both = AnalyzeProjectedGradients(H, RowsOfIdentity(3, {0}), {0.5, 0.5}, {"a", "b"});
  EXPECT_EQ(both.warnings.size(), 1u);
}

TEST(IdentifiabilityTest, RejectsInconsistentSizes) {
  EXPECT_THROW(AnalyzeProjectedGradients(Eigen::MatrixXd::Zero(3, 2), RowsOfIdentity(4, {0}),
                                         {0.5, 0.5}, {"a", "b"}),
               std::invalid_argument);
}

TEST(IdentifiabilityTest, PlanarArmWeakDirectionIsHandJerkAgainstTorqueChange) {
  // B1: planar-2link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s, w = (0.5, 0.3, 0.2).
  ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& reg = costs::CostRegistry::Builtin();
  const std::vector<std::string> names = {"hand_jerk", "joint_jerk", "torque_change"};
  const std::vector<double> w = {0.5, 0.3, 0.2};
  for (std::size_t i = 0; i < names.size(); ++i)
    s.terms.push_back({names[i], reg.Defaults(names[i]), w[i], {}});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.intervals = 40;
  s.joint_bounds = s.velocity_bounds = false;
  ReachingProblem p(s);
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  const auto r = solvers::IpoptSolver(o).Solve(p.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  core::BlockNlp& llp = p.transcription().nlp();
  const auto rep = AnalyzeIdentifiability(llp, r.x, w, names);
  EXPECT_EQ(llp.weights(), w);  // restored
  EXPECT_EQ(rep.constraint_rank, rep.constraints);
  // Scale invariance: P G w* = −P∇R = O(ε), far below the columns.
  EXPECT_LT(rep.singular_values.back(), 1e-3 * rep.singular_values.front());
  // On the simplex the weights are determined (finite condition number), but hand jerk and
  // torque change trade off: the weak direction is theirs, joint jerk hardly takes part.
  EXPECT_TRUE(std::isfinite(rep.condition_number));
  EXPECT_GT(rep.condition_number, 2.0);  // measured 2.38 at N = 40
  ASSERT_EQ(rep.weak_direction.size(), 3u);
  EXPECT_LT(rep.weak_direction[0] * rep.weak_direction[2], 0.0);  // opposite signs
  EXPECT_LT(std::abs(rep.weak_direction[1]),
            std::min(std::abs(rep.weak_direction[0]), std::abs(rep.weak_direction[2])));
  std::printf("planar B1 N=40: singular values on the simplex %.4g %.4g, condition %.3g, weak "
              "direction (%.3f, %.3f, %.3f), cos(hj, tc) %.4f\n",
              rep.simplex_singular_values[0], rep.simplex_singular_values[1],
              rep.condition_number, rep.weak_direction[0], rep.weak_direction[1],
              rep.weak_direction[2], rep.cosines[0][2]);
}

}  // namespace
}  // namespace invoc::formulation
