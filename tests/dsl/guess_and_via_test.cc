// Initial guesses and warm starts (`initial_guess: FILE`, --warm-start; docs/dsl.md, "Initial
// guesses") and constraints at chosen times (`at`, `from`/`to`, the symbol t; "Via-points and
// windows"), issue 19:
//  - a warm start from the problem's own solution, written as `invoc solve` writes trajectory.csv
//    (report::TrajectoryCsv, 17 digits), starts at that solution: Ipopt stops within 3 iterations
//    at the same point to 1e-8, where the cold start needs many more;
//  - a bad guess file gives FILE:LINE:COL at the initial_guess key (missing file, another arm's
//    joints, a grid outside the file's times);
//  - a via-point holds on the solved motion to 1e-6 m by the model's forward kinematics of the
//    solved joints at that time (not the constraint's compiled function), and moves the path;
//  - a window constraint holds at the nodes inside the window only;
//  - the KKT NLP of an identification with a via-point and a window over an expression in t
//    passes the derivative checker (the node constraints' third derivatives).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "formulation/motion_limits.h"
#include "report/result_files.h"
#include "kkt_derivative_check.h"
#include "solvers/ipopt_solver.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

// B1 (docs/benchmarks.md) on a coarse grid, with the model's joint ranges and velocity limits as
// bounds (so that the warm start meets Ipopt's barrier).
std::string Reach(const std::string& extra, int n = 20) {
  return "model: planar-2link\n"
         "discretization: {intervals: " + std::to_string(n) + ", duration: 1.0}\n"
         "task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}\n"
         "regularization: 0\n"
         "costs:\n"
         "  hand_jerk: {weight: 0.5, reference: 25.0}\n"
         "  joint_jerk: {weight: 0.3, reference: 666.666666666666667}\n"
         "  torque_change: {weight: 0.2, reference: 11.9047619047619048}\n" + extra;
}

struct Loaded {
  ProblemSpec spec;
  formulation::ReachingSpec reaching;
};

Loaded Load(const std::string& yaml, const std::string& dir = ".", bool warm = false) {
  Loaded l;
  l.spec = ParseProblem(yaml, "test.yaml", dir);
  l.spec.warm_start = warm;
  models::ArmModel model = LoadProblemModel(l.spec);
  CheckAgainstModel(l.spec, model);
  l.reaching = MakeReachingSpec(l.spec, std::move(model));
  return l;
}

solvers::SolveReport SolveIt(const Loaded& l, formulation::ReachingProblem& p) {
  solvers::IpoptSolverOptions o = MakeSolverOptions(l.spec);
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return solvers::IpoptSolver(o).Solve(p.transcription().nlp());
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("invoc_guess_" + name + "_" +
                                                  std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// B2-minjerk (examples/reach-minjerk.yaml) on a coarse grid: the human arm to a hand goal, with
// its joint ranges and velocity limits as bounds; Ipopt needs many iterations from the
// minimum-jerk guess.
std::string HumanReach(const std::string& extra, int n = 20) {
  return "model: human-arm\n"
         "discretization: {intervals: " + std::to_string(n) + ", duration: 0.9}\n"
         "task: {start: {q: [0.3, 0.2, 0.0, 1.4, 0.0]}, goal: {hand: [0.40, -0.16, -0.05]}}\n"
         "costs: {hand_jerk: {weight: 1.0}}\n" + extra;
}

TEST(InitialGuess, WarmStartFromItsOwnSolutionConvergesAtOnceToTheSameSolution) {
  const Loaded cold = Load(HumanReach(""));
  formulation::ReachingProblem p(cold.reaching);
  const solvers::SolveReport r = SolveIt(cold, p);
  ASSERT_TRUE(r.solved()) << r.Summary();
  const fs::path dir = TempDir("warm");
  Write(dir / "trajectory.csv",
        report::TrajectoryCsv(p.Extract(r.x.data()), cold.reaching.model.ActiveJointNames()));
  // The result folder as --warm-start gives it (its trajectory.csv), with the warm settings.
  const Loaded warm = Load(HumanReach("initial_guess: " + dir.string() + "\n"), ".", true);
  ASSERT_TRUE(warm.reaching.initial_guess);
  formulation::ReachingProblem pw(warm.reaching);
  std::vector<double> x0(pw.transcription().nlp().num_variables());
  pw.transcription().nlp().InitialGuess(x0.data());
  // The nodes of the file are the grid's: every quantity trajectory.csv holds comes back to the
  // last bit; the force rates Ḟ, which it does not hold, are differences of F.
  const core::Transcription& tr = pw.transcription();
  const int n = warm.reaching.model.dof();
  const int m = static_cast<int>(warm.reaching.model.muscles.size());
  ASSERT_GT(m, 0);
  double start_gap = 0.0;
  for (int k = 0; k <= tr.intervals(); ++k)
    for (int i = 0; i < 4 * n + m; ++i)
      start_gap = std::max(start_gap, std::abs(x0[tr.NodeIndex(k, i)] - r.x[tr.NodeIndex(k, i)]));
  EXPECT_EQ(start_gap, 0.0);
  const solvers::SolveReport rw = SolveIt(warm, pw);
  ASSERT_TRUE(rw.solved()) << rw.Summary();
  std::printf("cold start %d iterations, warm start %d\n", r.iterations, rw.iterations);
  EXPECT_LE(rw.iterations, 3);
  EXPECT_GE(r.iterations, 10);
  double gap = 0.0;
  for (std::size_t i = 0; i < r.x.size(); ++i) gap = std::max(gap, std::abs(rw.x[i] - r.x[i]));
  EXPECT_LT(gap, 1e-8);
  // The same file as a plain guess (no warm settings) on a finer grid: interpolated, solved.
  const Loaded fine =
      Load(HumanReach("initial_guess: " + (dir / "trajectory.csv").string() + "\n", 30));
  formulation::ReachingProblem pf(fine.reaching);
  EXPECT_TRUE(SolveIt(fine, pf).solved());
  fs::remove_all(dir);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialGuess, BadFilesGiveTheKeysLocation) {
  const fs::path dir = TempDir("bad");
  // The key is on line 9 of Reach(): "initial_guess: " puts the value at column 16.
  std::string e = ErrorOf(Reach("initial_guess: " + (dir / "none.csv").string() + "\n"));
  EXPECT_NE(e.find("test.yaml:9:16: initial_guess: no file"), std::string::npos) << e;
  Write(dir / "other.csv", "t,q_hip,q_knee\n0,0,0\n1,1,1\n");
  e = ErrorOf(Reach("initial_guess: " + (dir / "other.csv").string() + "\n"));
  EXPECT_NE(e.find("test.yaml:9:16: initial_guess: "), std::string::npos) << e;
  EXPECT_NE(e.find("other.csv:1: column q_hip: the model has no joint 'hip'"), std::string::npos)
      << e;
  Write(dir / "short.csv", "t,q_shoulder,q_elbow\n0,0.3,1.9\n0.5,0.6,1.5\n");
  e = ErrorOf(Reach("initial_guess: " + (dir / "short.csv").string() + "\n"));
  EXPECT_NE(e.find("test.yaml:9:16: initial_guess: "), std::string::npos) << e;
  EXPECT_NE(e.find("its times cover [0, 0.5] s but the problem's grid runs over [0, 1] s"),
            std::string::npos) << e;
  Write(dir / "back.csv", "t,q_shoulder,q_elbow\n0,0.3,1.9\n0.5,0.6,1.5\n0.4,0.9,1.2\n");
  e = ErrorOf(Reach("initial_guess: " + (dir / "back.csv").string() + "\n"));
  EXPECT_NE(e.find("back.csv:4: column t: the times must increase"), std::string::npos) << e;
  fs::remove_all(dir);
}

// The hand at node k of a solution by forward kinematics of its joints.
std::vector<double> HandAt(const formulation::ReachingProblem& p, const std::vector<double>& x,
                           int k) {
  return p.arm().PointPosition("hand", p.Extract(x.data()).q[k]);
}

TEST(ViaPoint, HoldsOnTheSolvedMotionByForwardKinematics) {
  // At 40 % of T (node 8 of 20) the hand passes through (0.25, 0.45) m; the free motion's hand
  // is there about 5 cm away (checked below), so the constraint moves the path.
  const std::string via =
      "bounds:\n  expressions:\n"
      "    - {name: via, expression: '[hand.pos.x, hand.pos.y]', equal: [0.25, 0.45], at: 0.4}\n";
  const Loaded free = Load(Reach(""));
  formulation::ReachingProblem pf(free.reaching);
  const auto rf = SolveIt(free, pf);
  ASSERT_TRUE(rf.solved());
  const auto hf = HandAt(pf, rf.x, 8);
  EXPECT_GT(std::hypot(hf[0] - 0.25, hf[1] - 0.45), 0.02);
  const Loaded l = Load(Reach(via));
  formulation::ReachingProblem p(l.reaching);
  EXPECT_EQ(p.transcription().num_node_constraints(), 2);
  const auto r = SolveIt(l, p);
  ASSERT_TRUE(r.solved()) << r.Summary();
  const auto h = HandAt(p, r.x, 8);
  EXPECT_NEAR(h[0], 0.25, 1e-6);
  EXPECT_NEAR(h[1], 0.45, 1e-6);
  EXPECT_NEAR(p.Extract(r.x.data()).t[8], 0.4, 1e-12);
}

TEST(ViaPoint, AWindowHoldsInsideItOnly) {
  // hand.pos.y <= 0.40 m from 20 % to 60 % (nodes 4..12 of 20). The free motion's hand is above
  // 0.40 m at some node of the window and at some node after it; with the window, every node of
  // the window keeps it (to the solver's tolerance) and a node after it still does not.
  const std::string window =
      "bounds:\n  expressions:\n"
      "    - {name: low, expression: 'hand.pos.y', upper: 0.40, from: 0.2, to: 0.6}\n";
  const Loaded free = Load(Reach(""));
  formulation::ReachingProblem pf(free.reaching);
  const auto rf = SolveIt(free, pf);
  ASSERT_TRUE(rf.solved());
  // The highest hand y inside the window (nodes 4..12) and after it.
  const auto highest = [](const formulation::ReachingProblem& p, const std::vector<double>& x) {
    std::pair<double, double> y{-1.0, -1.0};
    for (int k = 0; k <= 20; ++k) {
      double& at = k > 12 ? y.second : y.first;
      if (k >= 4) at = std::max(at, HandAt(p, x, k)[1]);
    }
    return y;
  };
  const auto [free_in, free_after] = highest(pf, rf.x);
  ASSERT_GT(free_in, 0.41);
  ASSERT_GT(free_after, 0.41);
  const Loaded l = Load(Reach(window));
  formulation::ReachingProblem p(l.reaching);
  const auto r = SolveIt(l, p);
  ASSERT_TRUE(r.solved()) << r.Summary();
  const auto [in, after] = highest(p, r.x);
  EXPECT_LE(in, 0.40 + 1e-8);
  EXPECT_GT(after, 0.40 + 1e-3);
  // The limits report scans the window's nodes only: active there, broken nowhere.
  for (const formulation::LimitUse& u :
       formulation::CheckMotionLimits(p, r.x.data(), l.reaching).limits)
    if (u.kind == "expression") {
      EXPECT_EQ(u.violated_nodes, 0);
      EXPECT_GT(u.active_nodes, 0);
    }
}

TEST(ViaPoint, KktOfAViaPointAndATimedWindowPassesTheDerivativeCheck) {
  // A via-point (two node constraints at node 2 of 6), a window over an expression in t (nodes
  // 1..4), and a user term in t: the KKT NLP's Hessian holds their third derivatives.
  const std::string extra =
      "  timed: {expression: 'sqnorm(qdd) * (1 + t^2)', reference: 100}\n"
      "bounds:\n  joints: false\n  velocities: false\n  expressions:\n"
      "    - {expression: '[hand.pos.x, hand.pos.y]', equal: [0.3, 0.45], at: 0.4}\n"
      "    - {expression: 'hand.pos.y - 0.1 * t * norm(hand.vel)', upper: 0.5, from: 0.1, "
      "to: 0.7}\n";
  const Loaded l = Load(Reach(extra, 6));
  solvers::IpoptSolverOptions o = MakeSolverOptions(l.spec);
  o.ipopt["tol"] = "1e-10";
  ExpectKktDerivativesPass(l.reaching, o, 11, [](const core::Transcription& t) {
    EXPECT_EQ(t.num_node_constraints(), 3);
  });
}

TEST(ViaPoint, BadTimesAndSizesAreLocated) {
  std::string e = ErrorOf(Reach("bounds:\n  expressions:\n"
                                "    - {expression: 'hand.pos.x', equal: 0.3, at: 40}\n"));
  EXPECT_NE(e.find("test.yaml:11:50: bounds.expressions[0].at: a fraction of the duration"),
            std::string::npos) << e;
  e = ErrorOf(Reach("bounds:\n  expressions:\n"
                    "    - {expression: 'hand.pos', equal: [0.3, 0.4], at: 0.4}\n"));
  EXPECT_NE(e.find("test.yaml:11:7: bounds.expressions[0]: the expression has 3 components but "
                   "equal lists 2"), std::string::npos) << e;
  e = ErrorOf(Reach("bounds:\n  expressions:\n"
                    "    - {expression: 'hand.pos.x', upper: 0.3, from: 0.51, to: 0.52}\n"));
  EXPECT_NE(e.find("test.yaml:11:7: bounds.expressions[0]: the window"), std::string::npos) << e;
}

}  // namespace
}  // namespace invoc::dsl
