// Solver failures are values (issue 9): every way a solve can end — an iteration,
// CPU-time or wall-clock limit, local infeasibility, NaN at the start or at a trial point, an
// exception in an evaluation or in the progress callback — returns a SolveReport with a word of
// the status vocabulary and the last point Ipopt had, and nothing escapes as a crash. The NLPs
// are genuine symbolic ones (core::SymbolicNlp), small enough that each outcome is certain.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/nlp.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"
#include "solvers/zoo/hs_problems.h"
#include "test_nlps.h"

namespace invoc::solvers {
namespace {

using core::Expr;
using core::ExprVector;

// Rosenbrock from (−1.2, 1): Ipopt needs about 20 iterations, so 3 stop it half-way.
TEST(SolverFailure, IterationLimitReturnsTheLastIterateNotTheStart) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions options;
  options.max_iter = 3;
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, status::kMaximumIterations);
  EXPECT_FALSE(r.converged());
  ASSERT_TRUE(r.last_iterate);
  ASSERT_EQ(r.x.size(), 2u);
  // Three Newton-type steps move the point by O(0.1); 1e-3 is far below that and far above
  // round-off, so equality with the start would mean the start was returned.
  EXPECT_GT(std::hypot(r.x[0] + 1.2, r.x[1] - 1.0), 1e-3);
  // The reported objective is f at the returned point: it is the iterate, not some other point.
  EXPECT_NEAR(r.objective, nlp.Objective(r.x.data()), 1e-12 * (1 + std::abs(r.objective)));
  EXPECT_LT(r.objective, 24.2);  // f(−1.2, 1) = 24.2: Ipopt's line search only decreases it here
}

TEST(SolverFailure, CpuAndWallClockLimitsAreStatuses) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions cpu;
  cpu.max_cpu_time = 1e-9;  // below the cost of one iteration on any machine
  SolveReport r = IpoptSolver(cpu).Solve(nlp);
  EXPECT_EQ(r.status, status::kMaximumCpuTime) << r.message;
  EXPECT_EQ(r.x.size(), 2u);

  IpoptSolverOptions wall;
  wall.max_wall_time = 1e-9;  // checked once per iteration, from iteration 0 on
  r = IpoptSolver(wall).Solve(nlp);
  EXPECT_EQ(r.status, status::kMaximumTime) << r.message;
  EXPECT_TRUE(r.last_iterate);
  EXPECT_EQ(r.x.size(), 2u);
  EXPECT_NE(r.message.find("wall-clock"), std::string::npos);
}

// x² + y² ≤ 1 and x + y ≥ 3 have no common point (the disc reaches x + y = √2 at most).
TEST(SolverFailure, ContradictoryConstraintsAreInfeasibleWithAPoint) {
  const ExprVector x = Expr::Symbols("x", 2);
  core::SymbolicNlpSpec spec;
  spec.x = x;
  spec.x0 = {0.1, 0.2};
  spec.objective = x[0] + 2.0 * x[1];
  spec.constraints = {x[0] * x[0] + x[1] * x[1], x[0] + x[1]};
  spec.g_lower = {-core::kInf, 3.0};
  spec.g_upper = {1.0, core::kInf};
  core::SymbolicNlp nlp(spec);
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_TRUE(r.status == status::kInfeasible || r.status == status::kRestorationFailed)
      << r.status;
  EXPECT_TRUE(r.last_iterate);
  // The least violation of the two is (3 − √2)/2 ≈ 0.79 (both violated by the same amount at
  // best); 0.5 leaves room for where Ipopt stops.
  EXPECT_GT(r.constraint_violation, 0.5);
}

// log(x) at x₀ = −1 is NaN: Ipopt cannot start.
TEST(SolverFailure, NanAtTheStartingPointIsInvalidNumber) {
  const ExprVector x = Expr::Symbols("x", 1);
  core::SymbolicNlpSpec spec;
  spec.x = x;
  spec.x0 = {-1.0};
  spec.objective = core::square(x[0] - 2.0) - core::log(x[0]);
  core::SymbolicNlp nlp(spec);
  ASSERT_TRUE(std::isnan(nlp.Objective(spec.x0.data())));
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_EQ(r.status, status::kInvalidNumber) << r.message;
  ASSERT_EQ(r.x.size(), 1u);
  EXPECT_EQ(r.x[0], -1.0);  // the start is all there is
}

// f(x) = x − log x, minimum at x = 1. From x₀ = 3 the Newton step x − x² = −6 lands at −3, where
// log is NaN: Ipopt must reject that trial point and cut the step, and still converge.
class NanRecorder : public testing::WrappedNlp {
 public:
  using WrappedNlp::WrappedNlp;
  double Objective(const double* x) override {
    const double f = WrappedNlp::Objective(x);
    nan_seen = nan_seen || std::isnan(f);
    return f;
  }
  bool nan_seen = false;
};

TEST(SolverFailure, NanAtATrialPointCutsTheStep) {
  const ExprVector x = Expr::Symbols("x", 1);
  core::SymbolicNlpSpec spec;
  spec.x = x;
  spec.x0 = {3.0};
  spec.objective = x[0] - core::log(x[0]);
  core::SymbolicNlp inner(spec);
  NanRecorder nlp(&inner);
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_TRUE(nlp.nan_seen) << "the test no longer reaches a NaN trial point";
  EXPECT_EQ(r.status, status::kSolved) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);  // Ipopt's tol 1e-8 on f' = 1 − 1/x gives |x − 1| ≲ 1e-8
}

TEST(SolverFailure, AnExceptionInAnEvaluationIsAStatusNotACrash) {
  core::SymbolicNlp inner(zoo::HockSchittkowskiProblem("hs071").spec);
  testing::WrappedNlp nlp(&inner);
  int calls = 0;
  nlp.corrupt_gradient = [&calls](const double*, double*) {
    if (++calls == 4) throw std::runtime_error("model evaluation failed: singular arm");
  };
  const SolveReport r = IpoptSolver().Solve(nlp);
  EXPECT_EQ(r.status, status::kEvaluationError);
  EXPECT_NE(r.message.find("singular arm"), std::string::npos) << r.message;
  EXPECT_EQ(r.x.size(), 4u);
}

TEST(SolverFailure, AnExceptionInTheProgressCallbackIsAStatusNotACrash) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("hs071").spec);
  IpoptSolverOptions options;
  options.progress = [](const IterationInfo& it) {
    if (it.iteration == 2) throw std::runtime_error("cannot print");
    return true;
  };
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, status::kEvaluationError);
  EXPECT_NE(r.message.find("progress callback: cannot print"), std::string::npos) << r.message;
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(r.last_iterate);
}

TEST(SolverFailure, AnInvalidOptionStillReturnsTheStartingPoint) {
  core::SymbolicNlp nlp(zoo::HockSchittkowskiProblem("rosenbrock").spec);
  IpoptSolverOptions options;
  options.ipopt["tol"] = "small";
  const SolveReport r = IpoptSolver(options).Solve(nlp);
  EXPECT_EQ(r.status, status::kInvalidOption);
  EXPECT_FALSE(r.last_iterate);
  ASSERT_EQ(r.x.size(), 2u);
  EXPECT_EQ(r.x[0], -1.2);
}

// Every code either library can return maps into the vocabulary, and docs/formats.md lists it.
TEST(StatusVocabulary, MapsEveryIpoptAndNloptCodeAndIsDocumented) {
  // Ipopt 3.11's ApplicationReturnStatus values (IpReturnCodes_inc.h).
  for (int code : {0, 1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -10, -11, -12, -13, -100, -101, -102,
                   -199, 42}) {
    std::string message;
    const std::string word = IpoptStatusWord(code, &message);
    EXPECT_TRUE(IsStatusWord(word)) << code << " -> " << word;
    EXPECT_FALSE(message.empty()) << code;
  }
  EXPECT_EQ(IpoptStatusWord(0), status::kSolved);
  EXPECT_EQ(IpoptStatusWord(1), status::kAcceptable);
  EXPECT_EQ(IpoptStatusWord(-2), status::kRestorationFailed);
  // nlopt_result: −5 … −1 failures, 1 … 6 successes and limits.
  for (int code : {-5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 99}) {
    const std::string word = NloptStatusWord(code);
    EXPECT_TRUE(IsStatusWord(word)) << code << " -> " << word;
  }
  EXPECT_EQ(NloptStatusWord(5), status::kMaximumEvaluations);
  EXPECT_EQ(NloptStatusWord(6), status::kMaximumTime);
  EXPECT_TRUE(Converged("acceptable"));
  EXPECT_FALSE(Converged("maximum_iterations"));

  std::ifstream in(std::string(INVOC_SOURCE_DIR) + "/docs/formats.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  ASSERT_FALSE(doc.empty());
  for (const auto& [word, meaning] : StatusVocabulary())
    EXPECT_NE(doc.find("`" + word + "`"), std::string::npos) << word << " is not in formats.md";
}

}  // namespace
}  // namespace invoc::solvers
