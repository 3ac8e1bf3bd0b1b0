// Synthetic recovery: forward solves with known weights, identified back from their hand paths
// by the KKT reformulation.
#include "costs/identify_problem.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "dsl/model_loader.h"
#include "solvers/bilevel_kkt.h"

namespace invoc::costs {
namespace {

ReachingSpec PlanarSpec(int n, const std::vector<double>& w) {
  // BENCHMARKS.md B1: planar-2link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s.
  ReachingSpec s;
  s.model = dsl::LoadModel("planar-2link");
  const auto& reg = CostRegistry::Builtin();
  const std::vector<std::string> names = {"hand_jerk", "joint_jerk", "torque_change"};
  for (std::size_t i = 0; i < names.size(); ++i)
    s.terms.push_back({names[i], reg.Defaults(names[i]), w[i], {}});
  s.start.q = {0.3, 1.9};
  s.goal.q = {0.9, 1.2};
  s.duration = 1.0;
  s.intervals = n;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return o;
}

Recording Record(ReachingProblem& p, const std::vector<double>& x) {
  const Motion m = p.Extract(x.data());
  Recording r;
  r.t = m.t;
  for (const auto& v : m.points.at("hand")) r.hand.push_back({v[0], v[1], v[2]});
  return r;
}

struct Identified {
  std::vector<double> w;
  double rmsd_mm;
  std::string status;
};

Identified Identify(const ReachingSpec& llp, const Recording& data, Distance d) {
  IdentifySpec spec;
  spec.llp = llp;
  for (auto& t : spec.llp.terms) t.weight = 1.0 / spec.llp.terms.size();
  spec.data = data;
  spec.distance = d;
  IdentifyProblem problem(spec);
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const std::vector<double>& x, const std::vector<double>& l) {
        return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, l));
      },
      Tight(), Tight());
  Identified out;
  out.status = result.upper.status;
  if (result.upper.x.empty()) return out;
  out.w = problem.Weights(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  out.rmsd_mm = problem.RmsdMm(problem.reaching().Extract(x.data()));
  std::printf("%s: w = (%.5f, %.5f, %.5f), RMSD %.4f mm, %d iterations, %.3f s\n",
              DistanceName(d), out.w[0], out.w[1], out.w[2], out.rmsd_mm,
              result.upper.iterations, result.upper.timing.total_s);
  return out;
}

TEST(IdentifyProblemTest, RecoversKnownWeightsOnTheDataGrid) {
  for (const std::vector<double>& w : {std::vector<double>{0.5, 0.3, 0.2},
                                       std::vector<double>{0.0, 1.0, 0.0}}) {
    ReachingProblem fwd(PlanarSpec(30, w));
    const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
    ASSERT_TRUE(r.solved()) << r.Summary();
    const Identified id = Identify(PlanarSpec(30, w), Record(fwd, r.x), Distance::kTime);
    ASSERT_EQ(id.status, "solved");
    // Same grid, same model, exact data: the weights are reproducible to the solver tolerance
    // (forward 1e-10) amplified by the conditioning of the cost gradients; 1e-3 is generous.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(id.w[i], w[i], 1e-3) << "weight " << i;
    EXPECT_LT(id.rmsd_mm, 1e-3);
  }
}

TEST(IdentifyProblemTest, PathDistanceReproducesTheRecordingOnAnotherGrid) {
  const std::vector<double> w = {0.5, 0.3, 0.2};
  ReachingProblem fwd(PlanarSpec(50, w));
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const Identified id = Identify(PlanarSpec(40, w), Record(fwd, r.x), Distance::kPath);
  ASSERT_EQ(id.status, "solved");
  // Off the data's grid the joint-jerk weight is well identified (BENCHMARKS.md B1-inverse:
  // 0.29997 at N = 50 from N = 50 data) while hand jerk and torque change trade off along
  // w₁ + w₃ ≈ 0.7 on this arm and motion.
  EXPECT_NEAR(id.w[1], w[1], 0.03);
  EXPECT_NEAR(id.w[0] + id.w[2], w[0] + w[2], 0.03);
  // The computed motion reproduces the recording to well below a millimetre.
  EXPECT_LT(id.rmsd_mm, 0.1);
}

}  // namespace
}  // namespace invoc::costs
