// The shortest duration an infeasible fixed-duration solve reports (pipeline/shortest_duration.h),
// on tests/data/failures/infeasible-reach.yaml: the slow planar arm (|q̇| ≤ 0.1 rad/s) asked to
// move its elbow 0.7 rad in 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pipeline/solve.h"
#include "solvers/solve_status.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

testing::LoadedProblem Load() {
  return testing::LoadForwardProblem(testing::SourcePath("tests/data/failures/infeasible-reach.yaml"));
}

TEST(ShortestDuration, AnInfeasibleSolveSaysHowLongTheMotionMustBe) {
  testing::LoadedProblem l = Load();
  const SolveResult r = Solve(l.spec, l.reaching);
  ASSERT_TRUE(r.status == solvers::status::kInfeasible ||
              r.status == solvers::status::kRestorationFailed) << r.status;
  ASSERT_TRUE(r.shortest_duration.has_value());
  const ShortestDuration& d = *r.shortest_duration;
  ASSERT_TRUE(d.found) << d.status;
  // No motion with |q̇_elbow| ≤ 0.1 rad/s covers 0.7 rad in less than 7 s (the continuous
  // bound); the grid's end nodes at rest cost a little more, well under 20 %.
  EXPECT_GE(d.seconds, 7.0);
  EXPECT_LE(d.seconds, 1.2 * 7.0);
  EXPECT_EQ(d.binding, "velocity of elbow");
  EXPECT_NE(d.sentence.find("the shortest motion within the limits takes"), std::string::npos);
  // The finding and the advice apart (the transfer's message takes the finding alone), and the
  // warning is the two joined, as it was one sentence before (the golden result.json files).
  EXPECT_EQ(d.finding.rfind("the shortest motion within the limits takes ", 0), 0u) << d.finding;
  EXPECT_NE(d.finding.find("velocity of elbow binds), the problem asks for 1 s"), std::string::npos)
      << d.finding;
  EXPECT_EQ(d.advice, "lengthen discretization.duration or free it (duration: {free: true})");
  EXPECT_EQ(d.sentence, d.finding + ": " + d.advice);
  bool warned = false;
  for (const std::string& w : r.warnings) warned = warned || w == d.sentence;
  EXPECT_TRUE(warned);

  // The answer is a duration that works, and is the shortest one: the same problem at a fixed
  // duration 1 % longer solves; 3 % shorter it is infeasible again.
  SolveOptions quiet;
  quiet.estimate_shortest_duration = false;
  l.reaching.duration = 1.01 * d.seconds;
  const SolveResult longer = Solve(l.spec, l.reaching, quiet);
  EXPECT_EQ(longer.status, solvers::status::kSolved) << longer.message;
  EXPECT_FALSE(longer.shortest_duration.has_value());
  l.reaching.duration = 0.97 * d.seconds;
  const SolveResult shorter = Solve(l.spec, l.reaching, quiet);
  EXPECT_TRUE(shorter.status == solvers::status::kInfeasible ||
              shorter.status == solvers::status::kRestorationFailed) << shorter.status;
}

TEST(ShortestDuration, AFreeDurationSolveReportsTheSolvedDuration) {
  testing::LoadedProblem l = Load();
  l.reaching.free_duration = true;
  l.reaching.duration_min = 1.0;
  l.reaching.duration_max = 20.0;
  const SolveResult r = Solve(l.spec, l.reaching);
  ASSERT_EQ(r.status, solvers::status::kSolved) << r.message;
  EXPECT_TRUE(r.duration_free);
  EXPECT_EQ(r.initial_duration, 1.0);
  // result.duration is the solution's T: the motion's last time, not the file's start value.
  EXPECT_NEAR(r.duration, r.motion.t.back(), 1e-12);
  // Joint jerk alone falls as T⁻⁵: the optimum is the longest duration allowed — reached to
  // within Ipopt's barrier, as the objective's slope there (∝ T⁻⁶, ~1e-7) is nearly flat.
  EXPECT_GT(r.duration, 19.0);
  EXPECT_LE(r.duration, 20.0 + 1e-6);
}

}  // namespace
}  // namespace invoc::pipeline
