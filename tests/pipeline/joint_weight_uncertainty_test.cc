// The region of a joint identification (pipeline/weight_uncertainty.h,
// AnalyzeJointWeightUncertainty): three planar reaches of one motion type (B1's start, T = 1 s,
// goals q = (0.9, 1.2) — B1's —, (1.0, 1.0) and (0.75, 1.45) rad; hidden weights hand jerk 0.5,
// joint jerk 0.3, torque change 0.2), recorded on the identification's own grid (N = 20) and compared at equal times, tracker
// noise 1 mm given. At those samples the compared reference is the recording itself (G = I), so
// recording j alone has the covariance σ² (J_TjᵀJ_Tj)⁻¹ and the joint estimate, whose
// objective weighs the recordings equally (equal grids), σ² (Σ_j J_TjᵀJ_Tj)⁻¹: the information
// matrices add — Cov_joint⁻¹ = Σ_j Cov_j⁻¹ on the simplex's tangent space, a property of
// independent measurements that the code does not compute as such (each single region is its
// own least squares) — and hence the joint region lies inside every single one. (Durations alone
// would not do: on this arm, without gravity, every term scales as T⁻⁵ and the reaches of one
// start and goal are the same path.)
#include "pipeline/weight_uncertainty.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <memory>

#include "tests/formulation/planar_b1.h"

namespace invoc::pipeline {
namespace {

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return o;
}

// Covariance (k × k, rank k − 1) on the tangent space {Σ δw = 0}: Bᵀ C B, B orthonormal.
Eigen::MatrixXd Tangent(const std::vector<std::vector<double>>& c) {
  const int k = static_cast<int>(c.size());
  Eigen::MatrixXd C(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) C(i, j) = c[i][j];
  const Eigen::MatrixXd Q = Eigen::VectorXd::Ones(k).householderQr().householderQ();
  const Eigen::MatrixXd B = Q.rightCols(k - 1);
  return B.transpose() * C * B;
}

TEST(JointWeightUncertainty, InformationOfTheRecordingsAdds) {
  const std::vector<std::string> terms = {"hand_jerk", "joint_jerk", "torque_change"};
  const std::vector<double> truth = {0.5, 0.3, 0.2};
  const std::vector<std::vector<double>> goals = {{0.9, 1.2}, {1.0, 1.0}, {0.75, 1.45}};
  std::vector<std::unique_ptr<formulation::IdentifyProblem>> problems;
  std::vector<models::Recording> recordings(3);
  std::vector<WeightUncertaintyMember> members;
  for (int j = 0; j < 3; ++j) {
    formulation::IdentifySpec spec;
    spec.llp = testing::PlanarB1Spec(terms, truth, 20);
    spec.llp.goal.q = goals[j];
    formulation::ReachingProblem forward(spec.llp);
    const solvers::SolveReport fwd =
        solvers::IpoptSolver(Tight()).Solve(forward.transcription().nlp());
    ASSERT_TRUE(fwd.solved()) << fwd.Summary();
    const formulation::Motion m = forward.Extract(fwd.x.data());
    recordings[j].t = m.t;
    for (const auto& v : m.points.at("hand")) recordings[j].hand.push_back({v[0], v[1], v[2]});
    spec.data = recordings[j];
    spec.distance = formulation::Distance::kTime;
    problems.push_back(std::make_unique<formulation::IdentifyProblem>(spec));
    WeightUncertaintyMember member;
    member.problem = problems.back().get();
    member.recording = &recordings[j];
    member.x = fwd.x;
    member.options.hand_noise_mm = 1.0;
    member.options.solver = Tight();
    members.push_back(member);
  }
  const JointWeightUncertainty ju = AnalyzeJointWeightUncertainty(members, truth);
  ASSERT_TRUE(ju.joint.ok) << ju.joint.error;
  ASSERT_EQ(ju.members.size(), 3u);
  const Eigen::MatrixXd joint = Tangent(ju.joint.covariance);
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(2, 2);
  for (int j = 0; j < 3; ++j) {
    const WeightUncertainty& u = ju.members[j];
    ASSERT_TRUE(u.ok) << u.error;
    EXPECT_EQ(u.noise_source, "file");
    const Eigen::MatrixXd single = Tangent(u.covariance);
    information += single.inverse();
    // Inside: Cov_j − Cov_joint is positive semi-definite, and strictly larger along the
    // weakest direction of the joint region.
    const Eigen::VectorXd gap = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(single - joint)
                                    .eigenvalues();
    EXPECT_GE(gap.minCoeff(), -1e-9 * single.norm()) << "recording " << j;
    EXPECT_LT(ju.joint.directions.back().sd, u.directions.back().sd) << "recording " << j;
    for (int i = 0; i < 3; ++i)
      EXPECT_LT(ju.joint.weight_half_width[i], u.weight_half_width[i]) << "recording " << j;
    std::printf("recording %d (goal %.2f, %.2f) alone: sd %.4f, %.4f; half widths %.4f %.4f "
                "%.4f\n",
                j, goals[j][0], goals[j][1], u.directions[0].sd, u.directions[1].sd,
                u.weight_half_width[0], u.weight_half_width[1], u.weight_half_width[2]);
  }
  std::printf("joint: sd %.4f, %.4f; half widths %.4f %.4f %.4f\n", ju.joint.directions[0].sd,
              ju.joint.directions[1].sd, ju.joint.weight_half_width[0],
              ju.joint.weight_half_width[1], ju.joint.weight_half_width[2]);
  // Information adds: the joint's inverse covariance is the sum of the singles' (to the
  // finite differences of J, ~1e-8 relative, and G = I up to the interpolation at the knots).
  const Eigen::MatrixXd joint_information = joint.inverse();
  EXPECT_LT((joint_information - information).norm(), 1e-6 * information.norm())
      << "joint information\n" << joint_information << "\nsum of the singles'\n" << information;
}

}  // namespace
}  // namespace invoc::pipeline
