// The transfer in one solve (issue 20): the kitchen example's three motions and
// examples/transfer-icub.yaml with the robot's limits as constraints and the duration free.
//
// Independent reasons for the expected values:
// - "at most as long as today's": the durations the duration search of 71e21a6 accepted
//   (cupboard 2.6855 s, table 0.9 s, drawer 1.25 s, transfer-icub 1.25 s: `invoc transfer` of
//   that commit's binary; the issue names the cupboard's 2.69 s). Each is a duration at which a
//   motion within the limits exists; with the time weight 5 the free optimum lies at or below
//   the shortest feasible T when T₀ is infeasible, and at or below T₀ when no limit binds
//   (docs/transfer.md, item 5).
// - the tightest velocity within 1 % of its limit: where a limit binds the node bounds are the
//   limits × (1 − 0.005) and the samples between nodes, at 100 Hz, meet them to within the
//   Hermite output's small overshoot — so the sampled peak lies in [0.99, 1.0] of the limit.
// - every limit holds on the sampled reference and on the executed motion: checked here
//   against the model's own joint ranges and velocity limits, sample by sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "models/arm_functions.h"
#include "pipeline/transfer.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

TransferInput Load(const std::string& file) {
  return LoadTransferInput(dsl::LoadProblemFile(testing::SourcePath(file)));
}

// Every sample of s within the model's ranges and velocity limits (a rounding's slack).
void ExpectWithinLimits(const problems::SampledTrajectory& s, const models::ArmModel& model,
                        const std::string& what) {
  const auto lower = model.LowerLimits(), upper = model.UpperLimits();
  const auto active = model.ActiveJoints();
  for (std::size_t j = 0; j < s.q.size(); ++j)
    for (int i = 0; i < model.dof(); ++i) {
      const double v = model.joints[active[i]].velocity_limit;
      ASSERT_GE(s.q[j][i], lower[i] - 1e-9) << what << " sample " << j << " joint " << i;
      ASSERT_LE(s.q[j][i], upper[i] + 1e-9) << what << " sample " << j << " joint " << i;
      ASSERT_LE(std::abs(s.qd[j][i]), v * (1 + 1e-9)) << what << " sample " << j << " joint " << i;
    }
}

TEST(TransferLimits, KitchenMotionsInOneSolveAtTheirVelocityLimits) {
  const struct {
    const char* file;
    double old_duration;  // s, accepted by the duration search of 71e21a6
  } cases[] = {{"examples/kitchen-transfer/cupboard.yaml", 2.6855},
               {"examples/kitchen-transfer/table.yaml", 0.9},
               {"examples/kitchen-transfer/drawer.yaml", 1.25},
               {"examples/transfer-icub.yaml", 1.25}};
  for (const auto& c : cases) {
    const TransferInput input = Load(c.file);
    const TransferResult r = Transfer(input, {}, SilentObserver());
    ASSERT_EQ(r.status, "solved") << c.file << ": " << r.message;
    EXPECT_TRUE(r.ok()) << c.file;
    EXPECT_EQ(r.search.rounds.size(), 1u) << c.file;  // one solve
    EXPECT_TRUE(r.free_duration);
    const double T = r.search.duration;
    std::printf("%s: T = %.4f s (was %.4f s), binding %s %s at %.4f\n", c.file, T,
                c.old_duration, r.binding.kind.c_str(), r.binding.joint.c_str(),
                r.binding.ratio);
    EXPECT_LE(T, c.old_duration) << c.file;
    EXPECT_NEAR(r.motion.t.back(), T, 1e-12);
    // A velocity limit binds in all four (the search of 71e21a6 met one at T₀ in each but the
    // table, where it reached 0.95 at 0.9 s and the cost of time now shortens the motion).
    EXPECT_EQ(r.binding.kind, "velocity") << c.file;
    EXPECT_GE(r.binding.ratio, 0.99) << c.file;
    EXPECT_LE(r.binding.ratio, 1.0) << c.file;
    EXPECT_EQ(r.duration_bound, "") << c.file;  // T inside its bounds: the limit set it
    const models::ArmModel model = dsl::LoadProblemModel(input.spec);
    ExpectWithinLimits(r.reference, model, std::string(c.file) + " reference");
    ExpectWithinLimits(r.executed, model, std::string(c.file) + " executed");
    EXPECT_LT(r.planned_goal_error, 1e-3) << c.file;
  }
}

TEST(TransferLimits, AFixedDurationTooShortNamesTheLimit) {
  // The cupboard reach needs ~1.53 s within the shoulder's velocity limit; fixed at 0.6 s no
  // motion within the limits exists (the mean speed of the shoulder alone would exceed it).
  const TransferInput input = Load("examples/kitchen-transfer/cupboard.yaml");
  TransferOptions options;
  options.fixed_duration = 0.6;
  TransferResult r = Transfer(input, options, SilentObserver());
  EXPECT_FALSE(r.free_duration);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status, "solved");
  std::printf("%s: %s\n", r.status.c_str(), r.message.c_str());
  EXPECT_NE(r.message.find("no motion within the limits"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("velocity limit"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("free the duration"), std::string::npos) << r.message;
  // And how long it must at least be (pipeline/shortest_duration.h): no rest-to-rest motion of
  // joint i is shorter than |Δqᵢ|/vᵢ, and the free-duration transfer's own 1.53 s is feasible,
  // so the minimum-time solve's answer lies between the two.
  const std::string said = "the shortest motion within the limits takes ";
  const std::size_t at = r.message.find(said);
  ASSERT_NE(at, std::string::npos) << r.message;
  const double shortest = std::stod(r.message.substr(at + said.size()));
  double bound = 0.0;
  for (std::size_t i = 0; i < r.velocity_limits.size(); ++i)
    bound = std::max(bound, std::abs(r.motion.q.back()[i] - r.motion.q.front()[i]) /
                                r.velocity_limits[i]);
  EXPECT_GE(shortest, bound * (1 - 5e-3));  // printed with 3 significant digits
  EXPECT_LE(shortest, 1.54);
}

TEST(TransferLimits, AHiddenStartAndGoalFinishInOneSolve) {
  // Not a shipped task: the iCub from (-10, 20, 10, 30) deg to the hand position of the posture
  // (-75, 60, 40, 95) deg, with a human duration of 0.6 s. Any rest-to-rest motion of joint i
  // lasts at least |Δqᵢ|/vᵢ (it cannot move faster than its limit on average); shoulder pitch's
  // 65 deg at 50 deg/s need 1.3 s, so 0.6 s is infeasible and the old search would have grown
  // T by rounds (the 0.6 -> 0.75 -> 0.94 -> ... s) — here one solve must find T.
  const double deg = M_PI / 180.0;
  const std::vector<double> start = {-10 * deg, 20 * deg, 10 * deg, 30 * deg};
  const std::vector<double> far = {-75 * deg, 60 * deg, 40 * deg, 95 * deg};
  const models::ArmModel icub = dsl::LoadModel("icub-arm");
  const std::vector<double> goal = models::ArmFunctions(icub).PointPosition("hand", far);
  char yaml[1024];
  std::snprintf(yaml, sizeof yaml,
                "model: icub-arm\n"
                "discretization: { intervals: 30, duration: 0.6 }\n"
                "costs: { hand_jerk: { weight: 0.7 }, joint_jerk: { weight: 0.3 } }\n"
                "source:\n"
                "  icub:\n"
                "    start_q: [%.9f, %.9f, %.9f, %.9f]\n"
                "    goal: [%.9f, %.9f, %.9f]\n"
                "solver: { ipopt: { tol: 1.0e-8 } }\n",
                start[0], start[1], start[2], start[3], goal[0], goal[1], goal[2]);
  const TransferInput input = LoadTransferInput(dsl::ParseProblem(yaml, "hidden.yaml", "."));

  const TransferResult r = Transfer(input, {}, SilentObserver());
  ASSERT_EQ(r.status, "solved") << r.message;
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.search.rounds.size(), 1u);  // one Ipopt solve
  EXPECT_TRUE(r.free_duration);
  const double T = r.search.duration;
  // The lower bound max |Δqᵢ|/vᵢ of the motion found (its own end posture: the goal is a hand
  // position, the posture the solve's choice).
  double bound = 0.0;
  const auto active = icub.ActiveJoints();
  for (int i = 0; i < icub.dof(); ++i)
    bound = std::max(bound, std::abs(r.motion.q.back()[i] - r.motion.q.front()[i]) /
                                icub.joints[active[i]].velocity_limit);
  std::printf("hidden goal: T = %.4f s (lower bound %.4f s), binding %s %s at %.4f, %d "
              "iterations\n",
              T, bound, r.binding.kind.c_str(), r.binding.joint.c_str(), r.binding.ratio,
              r.search.report.iterations);
  EXPECT_GT(bound, 0.6);  // the human duration is infeasible
  EXPECT_GE(T, bound);
  EXPECT_EQ(r.duration_bound, "");  // T inside its bounds: a limit set it
  // The tightest limit within 1 % (a velocity limit, or a position or torque limit, reported).
  EXPECT_FALSE(r.binding.kind.empty());
  EXPECT_GE(r.binding.ratio, 0.99) << r.binding.kind << " " << r.binding.joint;
  EXPECT_LE(r.binding.ratio, 1.0) << r.binding.kind << " " << r.binding.joint;
  ExpectWithinLimits(r.reference, icub, "hidden reference");
  ExpectWithinLimits(r.executed, icub, "hidden executed");
  EXPECT_LT(r.planned_goal_error, 1e-3);

  // Fixed at the human 0.6 s no motion within the limits exists: said, naming the limit.
  TransferOptions fixed;
  fixed.fixed_duration = 0.6;
  const TransferResult f = Transfer(input, fixed, SilentObserver());
  EXPECT_FALSE(f.ok());
  EXPECT_NE(f.message.find("no motion within the limits"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace invoc::pipeline
