// User-defined cost terms and constraints as expressions (dsl/node_expression.h, issue 19):
//  - an expression equal to a built-in term (hand jerk, torque change) compiles to the same
//    objective, gradient, optimum and identified weights (1e-10): sqnorm(hand.jerk) and
//    sqnorm(taud) are, by the definition of those terms in costs/, the same functions;
//  - the KKT NLP of an identification with user terms and an expression constraint passes the
//    derivative checker, i.e. the user terms' third derivatives are right (the KKT Hessian holds
//    ∇³ℓ · λ);
//  - a path inequality written as an expression holds on the solved motion and is active;
//  - hostile expressions give located errors.
#include "dsl/node_expression.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "core/derivative_check.h"
#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "formulation/motion_limits.h"
#include "kkt_derivative_check.h"
#include "models/arm_functions.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"

namespace invoc::dsl {
namespace {

// B1 (docs/benchmarks.md): planar 2-link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s, the
// benchmark's fixed references, no regularisation, coarse grid N = 20.
std::string B1(const std::string& costs, const std::string& bounds = "", int n = 20) {
  return "model: planar-2link\n"
         "discretization: {intervals: " + std::to_string(n) + ", duration: 1.0}\n"
         "task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}\n"
         "regularization: 0\n"
         "costs:\n" + costs +
         "bounds:\n  joints: false\n  velocities: false\n" + bounds;
}

const char* const kBuiltin =
    "  hand_jerk: {weight: 0.6, reference: 25.0}\n"
    "  joint_jerk: {weight: 0.3, reference: 666.666666666666667}\n"
    "  torque_change: {weight: 0.1, reference: 11.9047619047619048}\n";
const char* const kUser =
    "  my_hand_jerk: {expression: \"sqnorm(hand.jerk)\", weight: 0.6, reference: 25.0}\n"
    "  joint_jerk: {weight: 0.3, reference: 666.666666666666667}\n"
    "  my_torque_change: {expression: 'sqnorm(taud)', weight: 0.1, "
    "reference: 11.9047619047619048}\n";

formulation::ReachingSpec Load(const std::string& yaml) {
  ProblemSpec spec = ParseProblem(yaml, "test.yaml", ".");
  models::ArmModel model = LoadProblemModel(spec);
  CheckAgainstModel(spec, model);
  return MakeReachingSpec(spec, std::move(model));
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 500;
  return o;
}

double MaxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(NodeExpression, UserTermsEqualToBuiltinGiveTheSameObjectiveGradientAndOptimum) {
  formulation::ReachingProblem builtin(Load(B1(kBuiltin)));
  formulation::ReachingProblem user(Load(B1(kUser)));
  core::BlockNlp& a = builtin.transcription().nlp();
  core::BlockNlp& b = user.transcription().nlp();
  ASSERT_EQ(a.num_variables(), b.num_variables());
  EXPECT_NEAR(builtin.references()[2], user.references()[2], 0.0);
  // At a point off the optimum (the initial guess, jittered).
  std::vector<double> x(a.num_variables());
  a.InitialGuess(x.data());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (double& v : x) v += jitter(rng);
  const double fa = a.Objective(x.data()), fb = b.Objective(x.data());
  EXPECT_LE(std::abs(fa - fb), 1e-10 * std::max(1.0, std::abs(fa))) << fa << " vs " << fb;
  std::vector<double> ga(x.size()), gb(x.size());
  a.ObjectiveGradient(x.data(), ga.data());
  b.ObjectiveGradient(x.data(), gb.data());
  double gscale = 1.0;
  for (double g : ga) gscale = std::max(gscale, std::abs(g));
  EXPECT_LE(MaxAbsDiff(ga, gb), 1e-10 * gscale);
  // The optima.
  const auto ra = solvers::IpoptSolver(Tight()).Solve(a);
  const auto rb = solvers::IpoptSolver(Tight()).Solve(b);
  ASSERT_TRUE(ra.solved()) << ra.Summary();
  ASSERT_TRUE(rb.solved()) << rb.Summary();
  EXPECT_LE(std::abs(ra.objective - rb.objective), 1e-10);
  EXPECT_LE(MaxAbsDiff(ra.x, rb.x), 1e-10);
}

// The KKT identification of a recording of B1's optimum at weights (0.6, 0.3, 0.1), from equal
// initial weights, with the given candidate terms.
std::vector<double> IdentifyKkt(const std::string& costs, const models::Recording& data) {
  formulation::IdentifySpec spec;
  spec.llp = Load(B1(costs));
  for (auto& t : spec.llp.terms) t.weight = 1.0 / static_cast<double>(spec.llp.terms.size());
  spec.data = data;
  spec.distance = formulation::Distance::kTime;
  formulation::IdentifyProblem problem(spec);
  std::shared_ptr<core::BlockNlp> kkt;
  const auto result = solvers::SolveBilevelKkt(
      problem.reaching().transcription().nlp(),
      [&](const solvers::SolveReport& lower) {
        kkt = problem.BuildKkt(lower.x, lower.lambda, lower.z_lower, lower.z_upper);
        return std::static_pointer_cast<core::Nlp>(kkt);
      },
      Tight(), Tight(), solvers::MpccHomotopy{});
  EXPECT_FALSE(result.upper.x.empty()) << result.upper.status;
  if (result.upper.x.empty()) return {};
  return problem.Weights(result.upper.x);
}

/// The hand of B1's optimum with `costs` as a recording (empty if the solve fails).
models::Recording RecordingOfOptimum(const std::string& costs) {
  formulation::ReachingProblem truth(Load(B1(costs)));
  const auto r = solvers::IpoptSolver(Tight()).Solve(truth.transcription().nlp());
  EXPECT_TRUE(r.solved()) << r.Summary();
  models::Recording data;
  if (!r.solved()) return data;
  const formulation::Motion m = truth.Extract(r.x.data());
  data.t = m.t;
  for (const auto& p : m.points.at("hand")) data.hand.push_back({p[0], p[1], p[2]});
  return data;
}

TEST(NodeExpression, UserTermsIdentifyTheSameWeightsAsTheBuiltinOnes) {
  const models::Recording data = RecordingOfOptimum(kBuiltin);
  ASSERT_FALSE(data.t.empty());
  const auto wa = IdentifyKkt(kBuiltin, data);
  const auto wb = IdentifyKkt(kUser, data);
  ASSERT_EQ(wa.size(), 3u);
  ASSERT_EQ(wb.size(), 3u);
  EXPECT_LE(MaxAbsDiff(wa, wb), 1e-10);
  // Same grid, exact data: the truth comes back (examples/identify-planar.yaml: ~1e-5).
  EXPECT_NEAR(wb[0], 0.6, 1e-3);
  EXPECT_NEAR(wb[1], 0.3, 1e-3);
  EXPECT_NEAR(wb[2], 0.1, 1e-3);
}

// ---- Terms at a time (`at`, docs/dsl.md "Terms at a time") ----------------------------------

// B1 with its discretization replaced (scheme, duration) and its goal given.
std::string B1With(const std::string& costs, const std::string& discretization,
                   const std::string& goal = "{q: [0.9, 1.2]}", int n = 20) {
  std::string yaml = B1(costs, "", n);
  const std::string old = "discretization: {intervals: " + std::to_string(n) + ", duration: 1.0}";
  yaml.replace(yaml.find(old), old.size(),
               "discretization: {intervals: " + std::to_string(n) + ", " + discretization + "}");
  const std::string old_goal = "goal: {q: [0.9, 1.2]}";
  yaml.replace(yaml.find(old_goal), old_goal.size(), "goal: " + goal);
  return yaml;
}

TEST(NodeExpression, ATermAtATimeIsTheValueThereWhereTheIntegratedOneIsTheIntegral) {
  // On a constant c the integrated term is c T (every scheme's quadrature weights sum to T, with
  // a free T too) and the term at a time is c; q.elbow at 0 and at 1 are the start and goal
  // angles 1.9 and 1.2, which the initial guess meets exactly. References 1; with 'auto' each
  // term's reference is its own value on the reference motion, so both normalise to 1.
  const std::string costs =
      "  c_int: {expression: '3', reference: 1}\n"
      "  c_at: {expression: '3', at: 0.5, reference: 1}\n"
      "  q_end: {expression: 'q.elbow', at: 1, reference: 1}\n"
      "  q_start: {expression: 'q.elbow', at: 0, reference: 1}\n"
      "  c_int_auto: {expression: '3'}\n"
      "  c_at_auto: {expression: '3', at: 0.3}\n";
  for (const char* discretization :
       {"duration: 1.5", "duration: 1.5, scheme: hermite-simpson", "duration: 1.5, scheme: euler",
        "duration: {free: true, min: 1.0, max: 2.0, initial: 1.5}"}) {
    formulation::ReachingProblem p(Load(B1With(costs, discretization, "{q: [0.9, 1.2]}", 10)));
    std::vector<double> x(p.transcription().nlp().num_variables());
    p.transcription().nlp().InitialGuess(x.data());
    const std::vector<double> v = p.NormalizedTermValues(x.data());
    ASSERT_EQ(v.size(), 6u);
    EXPECT_NEAR(v[0], 3.0 * 1.5, 1e-12) << discretization;
    EXPECT_NEAR(v[1], 3.0, 1e-15) << discretization;
    EXPECT_NEAR(v[2], 1.2, 1e-12) << discretization;
    EXPECT_NEAR(v[3], 1.9, 1e-12) << discretization;
    EXPECT_NEAR(v[4], 1.0, 1e-12) << discretization;
    EXPECT_NEAR(v[5], 1.0, 1e-15) << discretization;
    EXPECT_NEAR(p.references()[4], 4.5, 1e-12);
    EXPECT_NEAR(p.references()[5], 3.0, 1e-15);
  }
  // `at` is a fraction in [0, 1], located like a via-point's.
  try {
    Load(B1("  mine: {expression: 'q.elbow', at: 1.5}\n"));
    ADD_FAILURE() << "at: 1.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:6:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("costs.mine.at"), std::string::npos) << e.what();
  }
}

TEST(NodeExpression, KktOfTermsAtATimePassesTheDerivativeCheck) {
  // Non-polynomial terms at node 3 and at the goal node of 6, in the trapezoidal and the
  // Hermite-Simpson scheme (a point term has no midpoint): the KKT NLP's Hessian holds their
  // third derivatives.
  const std::string costs =
      "  torque_change: {}\n"
      "  near: {expression: 'sqnorm(hand.pos - [0.1, 0.5, 0]) + sqnorm(hand.vel) * t^2', "
      "at: 0.5, reference: 0.01}\n"
      "  bent: {expression: 'exp(q.elbow / 2) * sin(q.shoulder) * (1 + qd.elbow^2 t^2)', at: 1}\n";
  for (const char* scheme : {"trapezoidal", "hermite-simpson"})
    ExpectKktDerivativesPass(
        Load(B1With(costs, std::string("duration: 1.0, scheme: ") + scheme, "{q: [0.9, 1.2]}", 6)),
        Tight(), 5);
}

TEST(NodeExpression, ATermAtTheFinalTimeDrivesTheHandToItsTarget) {
  // The goal fixes the elbow's position only (q.shoulder = 0.9 at rest): the final elbow angle,
  // hence the hand, is free. A term at the final time, the squared distance of the hand to the
  // point forward kinematics gives for q = (0.9, 1.2), with reference 1e-8 m^2, brings it there
  // (w d^2 / 1e-8 against costs of order 1 leaves d far below 1e-6 m):
  // checked by forward kinematics of the solved final joints, and against the solve without it.
  const models::ArmModel model = LoadModel("planar-2link");
  const models::ArmFunctions fk(model);
  const std::vector<double> points = fk.PointPositions({0.9, 1.2});  // 3 per named point
  auto point = [&](const std::vector<double>& all, const char* name) {
    const int i = model.PointIndex(name);
    return std::vector<double>(all.begin() + 3 * i, all.begin() + 3 * i + 3);
  };
  const std::vector<double> hand = point(points, "hand"), elbow = point(points, "elbow");
  auto list = [](const std::vector<double>& v) {
    std::ostringstream os;
    os.precision(17);
    os << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
    return os.str();
  };
  const std::string goal = "{position: " + list(elbow) + ", point: elbow}";
  const std::string target = "sqnorm(hand.pos - " + list(hand) + ")";
  auto final_hand_error = [&](const std::string& costs) {
    formulation::ReachingProblem p(Load(B1With(costs, "duration: 1.0", goal)));
    const auto r = solvers::IpoptSolver(Tight()).Solve(p.transcription().nlp());
    EXPECT_TRUE(r.solved()) << r.Summary();
    const formulation::Motion m = p.Extract(r.x.data());
    const std::vector<double> at_end = point(fk.PointPositions(m.q.back()), "hand");
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) d2 += (at_end[a] - hand[a]) * (at_end[a] - hand[a]);
    return std::sqrt(d2);
  };
  const double free_error = final_hand_error(kBuiltin);
  const double driven = final_hand_error(std::string(kBuiltin) + "  reach: {expression: '" +
                                         target + "', at: 1, weight: 1, reference: 1.0e-8}\n");
  std::printf("final hand error: %.3g m free, %.3g m with the term at the final time\n",
              free_error, driven);
  EXPECT_GT(free_error, 0.01);  // without the term the hand ends elsewhere
  EXPECT_LT(driven, 1e-6) << "free " << free_error;  // measured 9e-9 m
}

TEST(NodeExpression, ATermAtATimeJoinsTheCandidateSetOfAnIdentification) {
  // A soft via-point (the hand near (0.25, 0.45) m at 40 %, reference 1 cm^2) with hand jerk at
  // weights (0.7, 0.3): the recording of that optimum gives the weights back.
  const std::string costs =
      "  hand_jerk: {weight: 0.7, reference: 25.0}\n"
      "  via: {expression: 'sqnorm([hand.pos.x - 0.25, hand.pos.y - 0.45])', at: 0.4, "
      "weight: 0.3, reference: 1.0e-4}\n";
  const models::Recording data = RecordingOfOptimum(costs);
  ASSERT_FALSE(data.t.empty());
  const auto w = IdentifyKkt(costs, data);
  ASSERT_EQ(w.size(), 2u);
  std::printf("identified weights %.9f %.9f (truth 0.7 0.3)\n", w[0], w[1]);
  // Same grid, exact data: measured to 1e-9.
  EXPECT_NEAR(w[0], 0.7, 1e-6);
  EXPECT_NEAR(w[1], 0.3, 1e-6);
}

TEST(NodeExpression, KktOfUserTermsAndConstraintsPassesTheDerivativeCheck) {
  // Non-polynomial user terms (sqrt, exp, smooth_max, cross, a division) and an expression
  // constraint: the KKT NLP's Hessian holds their third derivatives contracted with the
  // multipliers; the checker compares it with differences of the exact gradient and Jacobian.
  const std::string costs =
      "  wrist: {expression: \"sqrt(1 + qd.elbow^4) * exp(0.1 * q.shoulder) + "
      "smooth_max(qdd.elbow, -qdd.shoulder, 0.1)^2 * t^2\"}\n"
      "  spin: {expression: \"sqnorm(cross(hand.vel, hand.acc)) / (2 + cos(q.elbow))\"}\n"
      "  torque_change: {}\n";
  const std::string bounds =
      "  expressions:\n"
      "    - {expression: \"hand.pos.y * (1 + 0.1 * norm(hand.vel + [0.1, 0, 0]))\", "
      "lower: -2}\n";
  ExpectKktDerivativesPass(Load(B1(costs, bounds, 6)), Tight(), 7,
                           [](const core::Transcription& t) {
                             EXPECT_EQ(t.num_path_inequalities(), 1);
                           });
}

TEST(NodeExpression, TableEdgeExampleKeepsTheHandOutOfTheTable) {
  // examples/dsl/table-edge.yaml: smooth_max(x - 0.06, y - 0.50, eps = 0.002) >= 0. Since
  // smooth_max(a, b) <= max(a, b) + eps/2, the exact max(x - 0.06, y - 0.50) >= -1 mm at every
  // node, checked on the hand positions from the solved joint angles through the model's forward
  // kinematics (not the constraint's compiled function). Without the constraint the same reach
  // cuts 15 mm into the corner: the constraint must bind.
  const std::string file = std::string(INVOC_SOURCE_DIR) + "/examples/dsl/table-edge.yaml";
  ProblemSpec spec = LoadProblemFile(file);
  models::ArmModel model = LoadProblemModel(spec);
  CheckAgainstModel(spec, model);
  formulation::ReachingSpec reaching = MakeReachingSpec(spec, model);
  auto deepest = [](const formulation::ReachingProblem& p, const std::vector<double>& x) {
    double worst = 1e9;
    for (const auto& q : p.Extract(x.data()).q) {
      const auto h = p.arm().PointPosition("hand", q);
      worst = std::min(worst, std::max(h[0] - 0.06, h[1] - 0.50));
    }
    return worst;
  };
  formulation::ReachingProblem p(reaching);
  const auto r = solvers::IpoptSolver(Tight()).Solve(p.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const double kept = deepest(p, r.x);
  EXPECT_GE(kept, -0.001 - 1e-8);
  EXPECT_LE(kept, 0.001);  // active: the path touches the rounded corner
  // The limits report (formulation/motion_limits.h) names the constraint, active, not broken.
  auto use_of = [](const formulation::LimitCheck& check) {
    for (const formulation::LimitUse& u : check.limits)
      if (u.kind == "expression") return u;
    ADD_FAILURE() << "no expression limit in the check";
    return formulation::LimitUse{};
  };
  const formulation::LimitUse used =
      use_of(formulation::CheckMotionLimits(p, r.x.data(), reaching));
  EXPECT_EQ(used.name, "out of the table >= lower");
  EXPECT_TRUE(used.in_lower_level);
  EXPECT_GT(used.active_nodes, 0);
  EXPECT_EQ(used.violated_nodes, 0);
  const formulation::ReachingSpec with_table = reaching;
  reaching.limits.expressions.clear();
  formulation::ReachingProblem free(reaching);
  const auto r0 = solvers::IpoptSolver(Tight()).Solve(free.transcription().nlp());
  ASSERT_TRUE(r0.solved());
  EXPECT_LT(deepest(free, r0.x), -0.01);  // 15 mm into the table at N = 30
  // Checked against the file's limits, the free motion breaks the constraint, and it is said.
  const formulation::LimitCheck broken =
      formulation::CheckMotionLimits(free, r0.x.data(), with_table);
  const formulation::LimitUse crossed = use_of(broken);
  EXPECT_FALSE(crossed.in_lower_level);
  EXPECT_GT(crossed.violated_nodes, 0);
  ASSERT_FALSE(broken.warnings.empty());
  EXPECT_NE(broken.warnings.back().find("out of the table: below its lower bound 0"),
            std::string::npos) << broken.warnings.back();
}

// The InputError of a problem whose only term is `expression`, or "" if it loads.
std::string ErrorOf(const std::string& expression) {
  const std::string yaml = B1("  mine: {expression: \"" + expression + "\"}\n");
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NodeExpression, ErrorsPointIntoTheExpression) {
  // Line 6 of B1(): "  mine: {expression: \"...": the text starts at column 23.
  std::string e = ErrorOf("qd.elbow^2 + qdd_elbow");
  EXPECT_NE(e.find("test.yaml:6:36: costs.mine.expression: "), std::string::npos) << e;
  EXPECT_NE(e.find("unknown symbol 'qdd_elbow'; did you mean 'qdd.elbow'?"), std::string::npos)
      << e;
  e = ErrorOf("hand.pos");
  EXPECT_NE(e.find("a vector of 3 components"), std::string::npos) << e;
  e = ErrorOf("hand.pos + q");
  EXPECT_NE(e.find(":6:32: "), std::string::npos) << e;
  EXPECT_NE(e.find("'+' of a vector of 3 and a vector of 2"), std::string::npos) << e;
  e = ErrorOf("q.elbow / (1 - 1)");
  EXPECT_NE(e.find("division by zero"), std::string::npos) << e;
  e = ErrorOf("dot(hand.pos)");
  EXPECT_NE(e.find("dot takes 2 arguments, got 1"), std::string::npos) << e;
  e = ErrorOf("smooth_max(q.elbow, 0, q.shoulder)");
  EXPECT_NE(e.find("eps must be a positive constant"), std::string::npos) << e;
  e = ErrorOf(std::string(300, '(') + "q.elbow" + std::string(300, ')'));
  EXPECT_NE(e.find("nested deeper than 200 levels"), std::string::npos) << e;
  std::string longer;
  for (int i = 0; i < 3000; ++i) longer += "q.elbow + ";
  e = ErrorOf(longer + "0");
  EXPECT_NE(e.find("longer than 20000 characters"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf("(q.elbow^2 + 30 deg * qd[1] * t) * sum(hand.pos)"), "");
  // A built-in name is not a user term's.
  try {
    Load(B1("  hand_jerk: {expression: \"q.elbow^2\"}\n"));
    ADD_FAILURE() << "a user term named hand_jerk was accepted";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("is a built-in term"), std::string::npos) << ex.what();
  }
  // Constraints: located the same way.
  try {
    Load(B1(kBuiltin, "  expressions:\n    - {expression: \"hand.pos.w\", lower: 0}\n"));
    ADD_FAILURE() << "hand.pos.w was accepted";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("test.yaml:13:21: "), std::string::npos) << ex.what();
  }
}

TEST(NodeExpression, UnitsAreCheckedWhereKnown) {
  // Unit-consistent expressions load: a bare number takes its partner's unit (0.3 and
  // "0.3 sin(...)" as lengths), products and quotients combine dimensions (m/s · s = m), sqrt
  // halves them (√(m²) = m), atan2 gives rad, a model parameter (l1: no unit) silences the check,
  // and a cost term may have any unit (N m · rad/s).
  for (const char* good :
       {"hand.pos.z - 0.3 * sin(q.elbow) + 0.1", "hand.vel.x * t + hand.pos.x - hand.acc.y * t^2",
        "sqrt(sqnorm(hand.pos)) + norm(hand.pos) - hand.pos.x",
        "atan2(hand.pos.y, hand.pos.x) + q.elbow - 30 deg", "hand.pos.x + l1 * q.elbow",
        "tau.elbow * qd.elbow", "dot(hand.vel, hand.pos) * t + sqnorm(hand.pos)",
        "smooth_max(hand.pos.x, hand.vel.y * t, 0.01) + hand.pos.y",
        "cross(hand.pos, hand.vel)[2] * t + hand.pos.x^2", "exp(q.elbow / q.shoulder) * q.elbow",
        "(qd.elbow * t)^3 + q.elbow^3", "taud.elbow * t + tau.shoulder"})
    EXPECT_EQ(ErrorOf(good), "") << good;
  // Each kind of mismatch: located at its operator or argument (the text starts at column 23
  // of line 6), naming both sides with their units.
  struct Case {
    const char* expression;
    const char* where;
    const char* message;
  };
  for (const Case& c : std::vector<Case>{
           {"hand.pos.z + q.elbow", ":6:34: ", "unit mismatch: hand.pos.z (m) + q.elbow (rad)"},
           {"sqnorm(hand.pos - hand.vel)", ":6:39: ",
            "unit mismatch: hand.pos[0] (m) - hand.vel[0] (m/s)"},
           {"tau.elbow - qd.elbow", ":6:33: ", "unit mismatch: tau.elbow (N m) - qd.elbow (rad/s)"},
           {"hand.pos.z + sin(q.elbow)", ":6:34: ",
            "unit mismatch: hand.pos.z (m) + sin(q.elbow) (dimensionless)"},
           {"sqrt(sqnorm(hand.pos)) + q.elbow", ":6:46: ",
            "unit mismatch: sqrt(sqnorm(hand.pos)) (m) + q.elbow (rad)"},
           {"dot(hand.pos, hand.vel) + sqnorm(hand.pos)", ":6:47: ",
            "unit mismatch: dot(hand.pos, hand.vel) (m^2/s) + sqnorm(hand.pos) (m^2)"},
           {"qdd.elbow * t^2 + q.elbow / t", ":6:39: ",
            "unit mismatch: qdd.elbow * t^2 (rad) + q.elbow / t (rad/s)"},
           {"sin(hand.pos.x)", ":6:27: ",
            "unit mismatch: sin of hand.pos.x (m); its argument must be dimensionless or in rad"},
           {"q.elbow^t", ":6:31: ", "the exponent t is in s (an exponent must be dimensionless)"},
           {"hand.pos.x^(q.elbow / q.shoulder)", ":6:34: ",
            "unit mismatch: hand.pos.x (m) to the power (q.elbow / q.shoulder), which is not a "
            "constant"},
           {"norm([hand.pos.x, q.elbow])", ":6:28: ",
            "unit mismatch in norm: the components of [hand.pos.x, q.elbow] differ (m, rad at "
            "[1])"},
           {"atan2(hand.pos.y, q.elbow)", ":6:41: ",
            "unit mismatch: hand.pos.y (m) vs q.elbow (rad)"},
           {"smooth_max(hand.pos.x, t, 0.01)", ":6:46: ", "unit mismatch: hand.pos.x (m) vs t (s)"},
           {"cross(hand.pos, hand.vel)[0] + q.elbow", ":6:52: ",
            "(m^2/s) + q.elbow (rad)"},
       }) {
    const std::string e = ErrorOf(c.expression);
    EXPECT_NE(e.find(std::string("test.yaml") + c.where + "costs.mine.expression: "),
              std::string::npos)
        << c.expression << ": " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.expression << ": " << e;
  }
  // In a constraint too (line 13, the text from column 21); a bound against a number is fine.
  try {
    Load(B1(kBuiltin, "  expressions:\n    - {expression: \"hand.pos.y - t\", lower: 0}\n"));
    ADD_FAILURE() << "hand.pos.y - t was accepted";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("test.yaml:13:32: "), std::string::npos) << ex.what();
    EXPECT_NE(std::string(ex.what()).find("unit mismatch: hand.pos.y (m) - t (s)"),
              std::string::npos) << ex.what();
  }
}

TEST(NodeExpression, DivisionByZeroAtSomeNodesEndsWithASolverStatus) {
  // 1 / (q.elbow - 1.55) is infinite where the elbow passes 1.55 rad (between its 1.9 and 1.2):
  // not known before the solve; the solve must end, with a status, not hang or crash.
  formulation::ReachingProblem p(Load(B1("  joint_jerk: {}\n  pole: {expression: "
                                         "\"1 / (q.elbow - 1.55)^2\"}\n")));
  solvers::IpoptSolverOptions o = Tight();
  o.max_iter = 200;
  const auto r = solvers::IpoptSolver(o).Solve(p.transcription().nlp());
  EXPECT_FALSE(r.status.empty());
}

TEST(NodeExpression, ListNodeSymbolsNamesEverySymbolTheCompilerResolves) {
  const models::ArmModel model = LoadModel("planar-2link");
  costs::ArmSymbols arm(model);
  const auto symbols = ListNodeSymbols(model);
  EXPECT_GT(symbols.size(), 20u);
  for (const NodeSymbolInfo& s : symbols) {
    const std::string text = s.size == 1 ? s.name : "sum(" + s.name + ")";
    EXPECT_NO_THROW(CompileNodeExpression(text, arm)) << s.name;
  }
}

}  // namespace
}  // namespace invoc::dsl
