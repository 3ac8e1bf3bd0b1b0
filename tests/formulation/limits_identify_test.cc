// Limits in the lower level (core/kkt.h's MPCC, formulation/motion_limits.h): a planar reach
// whose true motion runs into an elbow velocity limit is identified back with the limit in the
// lower level (the KKT NLP with Scholtes' relaxation homotopy) and without it (the paper's
// unbounded lower level), on a coarser grid than the data. With the limit the weights come back;
// without it they do not, and the identified motion breaks the limit — the reason the limits
// must be in the lower level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/derivative_check.h"
#include "core/kkt.h"
#include "dsl/model_loader.h"
#include "formulation/identify_problem.h"
#include "formulation/motion_limits.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/bilevel_nested.h"
#include "tests/formulation/jittered_derivatives.h"
#include "tests/formulation/planar_b1.h"

namespace invoc::formulation {
namespace {

const std::vector<double> kTruth = {0.6, 0.3, 0.1};

ReachingSpec Planar(int n, const std::vector<double>& w, double elbow_limit) {
  // B1 (docs/benchmarks.md) with the elbow's speed limited (+inf: not).
  ReachingSpec s =
      invoc::testing::PlanarB1Spec({"hand_jerk", "joint_jerk", "torque_change"}, w, n);
  s.velocity_bounds = std::isfinite(elbow_limit);
  s.limits.velocity = {core::kInf, elbow_limit};
  return s;
}

solvers::IpoptSolverOptions Tight() {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  o.max_iter = 1000;
  return o;
}

// The KKT NLP of `problem` with its relaxation homotopy (solvers::SolveBilevelMpcc).
solvers::BilevelKktResult SolveKkt(IdentifyProblem& problem) {
  return solvers::SolveBilevelMpcc(
      problem.reaching().transcription().nlp(),
      [&](const solvers::SolveReport& r) {
        return problem.BuildKkt(r.x, r.lambda, r.z_lower, r.z_upper);
      },
      problem.layout(), Tight(), Tight());
}

// nested or nested-gradient on the same problem from its weights (NLopt's defaults).
solvers::NestedResult SolveNested(IdentifyProblem& problem, bool gradient) {
  solvers::NestedOptions o;
  o.use_gradient = gradient;
  o.inner = Tight();
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  const std::vector<double> start = llp.weights();  // a copy: SolveNested sets llp's weights
  return solvers::SolveNested(
      llp,
      [&](const std::vector<double>& x, std::vector<double>* g) { return problem.Distance(x, g); },
      start, o);
}

Recording Record(const ReachingProblem& p, const std::vector<double>& x) {
  const Motion m = p.Extract(x.data());
  Recording r;
  r.t = m.t;
  for (const auto& v : m.points.at("hand")) r.hand.push_back({v[0], v[1], v[2]});
  return r;
}

double PeakElbowSpeed(const ReachingProblem& p, const std::vector<double>& x) {
  double peak = 0.0;
  for (const auto& z : p.transcription().Nodes(x.data())) peak = std::max(peak, std::abs(z[3]));
  return peak;
}

struct Case {
  double limit = 0.0;  // rad/s, 80 % of the unconstrained peak: active in the true motion
  Recording data;
};

// The recording: the true weights' optimal motion under the elbow limit at N = 60.
const Case& TheCase() {
  static const Case c = [] {
    Case out;
    ReachingProblem free(Planar(60, kTruth, core::kInf));
    const auto r0 = solvers::IpoptSolver(Tight()).Solve(free.transcription().nlp());
    EXPECT_TRUE(r0.solved()) << r0.Summary();
    out.limit = 0.8 * PeakElbowSpeed(free, r0.x);
    ReachingProblem fwd(Planar(60, kTruth, out.limit));
    const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
    EXPECT_TRUE(r.solved()) << r.Summary();
    EXPECT_NEAR(PeakElbowSpeed(fwd, r.x), out.limit, 1e-6 * out.limit);  // active
    out.data = Record(fwd, r.x);
    std::printf("elbow limit %.4f rad/s (unconstrained peak %.4f)\n", out.limit,
                out.limit / 0.8);
    return out;
  }();
  return c;
}

struct Identified {
  std::vector<double> w;
  double rmsd_mm = 0.0;
  std::string status;
  LimitCheck limits;
  core::ComplementarityState mpcc;
  solvers::MpccStationarity stationarity;
  double max_nu_inactive = 0.0, max_gamma_strict = 0.0;  // should vanish (see below)
  double max_multiplier = 0.0;
  double final_tau = -1.0;
};

Identified IdentifyKkt(int n, bool with_limit) {
  const Case& c = TheCase();
  IdentifySpec spec;
  spec.llp = Planar(n, {1.0 / 3, 1.0 / 3, 1.0 / 3}, c.limit);
  spec.data = c.data;
  spec.distance = Distance::kTime;
  spec.lower_level_limits = with_limit;
  IdentifyProblem problem(spec);
  const auto result = SolveKkt(problem);
  const std::shared_ptr<core::BlockNlp>& kkt = result.kkt;
  Identified out;
  out.status = result.upper.status;
  out.final_tau = result.final_tau;
  if (result.upper.x.empty()) return out;
  out.w = problem.Weights(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  out.rmsd_mm = problem.RmsdMm(problem.reaching().Extract(x.data()));
  out.limits = CheckMotionLimits(problem.reaching(), x.data(), spec.llp);
  out.mpcc = core::InspectComplementarity(*kkt, problem.layout(), result.upper.x.data(), 1e-6,
                                          1e-8);
  if (with_limit) {
    out.stationarity =
        solvers::MpccStationarityAt(*kkt, problem.layout(), result.upper, out.mpcc);
    // Off the biactive set MPCC stationarity demands ν = 0 where H > 0 and γ = 0 where G > 0.
    // At τ = 1e-9 pairs with both G and H near √τ ≈ 3e-5 cannot be told apart from biactive
    // ones, so the check takes the pairs with H (or G) above 1e-3, far from √τ.
    const solvers::MpccStationarity& st = out.stationarity;
    double scale = 0.0;
    for (std::size_t i = 0; i < st.g.size(); ++i) {
      scale = std::max({scale, std::abs(st.gamma[i]), std::abs(st.nu[i])});
      if (st.h[i] > 1e-3) out.max_nu_inactive = std::max(out.max_nu_inactive, std::abs(st.nu[i]));
      if (st.g[i] > 1e-3)
        out.max_gamma_strict = std::max(out.max_gamma_strict, std::abs(st.gamma[i]));
    }
    std::printf("MPCC multipliers: largest %.3e; |nu| on inactive pairs <= %.3e, |gamma| on "
                "strictly active pairs <= %.3e; %s\n",
                scale, out.max_nu_inactive, out.max_gamma_strict,
                out.stationarity.Describe().c_str());
    out.max_multiplier = scale;
  }
  for (const auto& st : result.steps)
    std::printf("  tau %.0e: %s, %d iterations, %.3f s\n", st.tau, st.status.c_str(),
                st.iterations, st.total_s);
  std::printf("limit %s: w = (%.4f, %.4f, %.4f), RMSD %.4f mm, %s, %d iterations in %zu "
              "steps, %.3f s, active pairs %d, biactive %d\n",
              with_limit ? "in the lower level" : "dropped", out.w[0], out.w[1], out.w[2],
              out.rmsd_mm, out.status.c_str(), result.upper.iterations, result.steps.size(),
              result.upper.timing.total_s, out.mpcc.active, out.mpcc.biactive);
  return out;
}

double L1(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
  return s;
}

const LimitUse* Elbow(const LimitCheck& c) {
  for (const LimitUse& u : c.limits)
    if (u.kind == "velocity" && u.name == "elbow") return &u;
  return nullptr;
}

TEST(LimitsIdentifyTest, KktWithTheLimitRecoversTheWeightsOnACoarserGrid) {
  const Identified id = IdentifyKkt(40, true);
  ASSERT_EQ(id.status, "solved");
  // Noise-free data from the same model: what is left is the grid's error — the limit is kept
  // at the nodes only, and N = 40 nodes sample the N = 60 plateau differently (measured L1:
  // 0 at N = 60, 0.027 at N = 40, 0.076 at N = 30, 0.16 at N = 20).
  EXPECT_LE(L1(id.w, kTruth), 0.05);
  EXPECT_LT(id.rmsd_mm, 0.5);
  // The limit binds in the identified motion, is kept, and is not broken.
  const LimitUse* elbow = Elbow(id.limits);
  ASSERT_NE(elbow, nullptr);
  EXPECT_TRUE(elbow->in_lower_level);
  EXPECT_GT(elbow->active_nodes, 0);
  EXPECT_EQ(elbow->violated_nodes, 0);
  EXPECT_TRUE(id.limits.warnings.empty());
  // The homotopy ended at its last relaxation with every product below it.
  EXPECT_EQ(id.final_tau, solvers::MpccHomotopy{}.schedule.back());
  // Ipopt meets μ·gap ≤ τ to its constraint tolerance (tol 1e-10 on the scaled problem; the
  // products come out within 1e-8 of τ).
  EXPECT_LE(id.mpcc.max_product, 1e-7);
  EXPECT_GT(id.mpcc.active, 0);
  // No biactive pair: S-stationary by definition. The MPCC multiplier estimates obey what
  // MPCC stationarity demands off the biactive set, ν = 0 where H > 0 and γ = 0 where G > 0
  // (Scheel, Scholtes 2000), up to the relaxation's own error: γ = z_G − ηH and ν = κ − ηG
  // carry ητ/G and ητ/H, which vanish only as τ → 0. For G or H above 1e-3 at τ = 1e-9 that
  // is three orders under the largest multiplier (measured: 1.4e-4 and 1.3e-6 of it), so a
  // zero and a sign are told apart.
  EXPECT_EQ(id.mpcc.biactive, 0);
  EXPECT_EQ(id.stationarity.type, "S");
  EXPECT_LE(id.max_nu_inactive, 1e-3 * id.max_multiplier);
  EXPECT_LE(id.max_gamma_strict, 1e-3 * id.max_multiplier);
  EXPECT_GT(id.max_multiplier, 0.1);  // the active limit's multiplier: far from zero
}

TEST(LimitsIdentifyTest, StationarityTypesFollowTheSignsOfTheBiactiveMultipliers) {
  // The definitions (Scheel, Scholtes 2000) on hand-set (γ, ν) of biactive pairs.
  EXPECT_EQ(solvers::ClassifyBiactive({}, {}, 1e-6), "S");
  EXPECT_EQ(solvers::ClassifyBiactive({1.0, 0.0}, {2.0, 3.0}, 1e-6), "S");
  EXPECT_EQ(solvers::ClassifyBiactive({-1.0}, {0.0}, 1e-6), "M");      // one zero
  EXPECT_EQ(solvers::ClassifyBiactive({-1.0, 1.0}, {1e-9, 1.0}, 1e-6), "M");  // 1e-9 is 0
  EXPECT_EQ(solvers::ClassifyBiactive({-1.0}, {-2.0}, 1e-6), "C");     // product > 0
  EXPECT_EQ(solvers::ClassifyBiactive({-1.0}, {2.0}, 1e-6), "weak");   // product < 0
  EXPECT_EQ(solvers::ClassifyBiactive({1.0, -1.0}, {1.0, 2.0}, 1e-6), "weak");
}

TEST(LimitsIdentifyTest, WithoutTheLimitTheWeightsAreWrongAndTheMotionBreaksIt) {
  const Identified id = IdentifyKkt(40, false);
  ASSERT_EQ(id.status, "solved");
  // The unbounded lower level cannot produce the plateau of the elbow speed: it fits other
  // weights. 0.2 in L1 is four times the recovery tolerance above.
  EXPECT_GT(L1(id.w, kTruth), 0.2);
  const LimitUse* elbow = Elbow(id.limits);
  ASSERT_NE(elbow, nullptr);
  EXPECT_FALSE(elbow->in_lower_level);
  EXPECT_GT(elbow->violated_nodes, 0);
  ASSERT_FALSE(id.limits.warnings.empty());
  EXPECT_NE(id.limits.warnings[0].find("elbow exceeds its velocity limit"), std::string::npos)
      << id.limits.warnings[0];
}

// B2 (docs/benchmarks.md): the human arm's reach, T = 1.1 s, weights 0.25, 0.45, 0.30.
ReachingSpec HumanArm(int n, const std::vector<double>& w) {
  ReachingSpec s;
  s.model = dsl::LoadModel("human-arm");
  const auto& reg = costs::CostRegistry::Builtin();
  const std::vector<std::string> names = {"hand_jerk", "joint_jerk", "torque_change"};
  for (std::size_t i = 0; i < names.size(); ++i)
    s.terms.push_back({names[i], reg.Defaults(names[i]), w[i], {}});
  s.start.q = {0.1, 0.1, 0.3, 1.6, 0.0};
  s.goal.position = {0.42, -0.05, -0.08};
  s.duration = 1.1;
  s.intervals = n;
  s.joint_bounds = s.velocity_bounds = false;
  return s;
}

// nested and nested-gradient on the problem kkt solved (from the same start, 1/3 each): the
// same recovery, the same weights as kkt's `w_kkt` (the same bilevel problem, solved to
// Ipopt's 1e-10 and NLopt's xtol 1e-8: 1e-3 in L1 leaves room for the flat valley of D),
// and a motion that keeps every limit.
void ExpectNestedAgree(IdentifyProblem& problem, const ReachingSpec& llp,
                       const std::vector<double>& w_kkt, const std::vector<double>& truth) {
  for (const bool gradient : {false, true}) {
    problem.reaching().SetWeights(std::vector<double>(truth.size(), 1.0 / truth.size()));
    const solvers::NestedResult r = SolveNested(problem, gradient);
    std::printf("  %s: %s, w = (%.4f, %.4f, %.4f), %d evaluations, %.2f s; gradient at the "
                "result %s%s%s\n",
                gradient ? "nested-gradient" : "nested", r.status.c_str(), r.weights[0],
                r.weights[1], r.weights[2], r.evaluations, r.total_s,
                r.gradient_at_result.c_str(), r.fallback_check.empty() ? "" : ", fallback ",
                r.fallback_check.c_str());
    EXPECT_EQ(r.status, "solved") << r.message;
    EXPECT_EQ(r.inner_failures, 0);
    EXPECT_LE(L1(r.weights, truth), 0.05);
    EXPECT_LE(L1(r.weights, w_kkt), 1e-3);
    EXPECT_EQ(CheckMotionLimits(problem.reaching(), r.inner.x.data(), llp).num_violated(), 0);
    if (gradient && r.gradient_at_result != "two-sided") {
      EXPECT_EQ(r.fallback_check, "no descent");
    }
  }
}

TEST(LimitsIdentifyTest, HumanArmWithAnActiveTorqueLimit) {
  const std::vector<double> truth = {0.25, 0.45, 0.30};
  // The joint whose torque peaks furthest above its static torques at start and goal (those
  // hold the arm against gravity and cannot be reduced) gets a limit that cuts 30 % of that
  // excess; the recording is the optimum under it (N = 40).
  ReachingProblem free(HumanArm(40, truth));
  const auto r0 = solvers::IpoptSolver(Tight()).Solve(free.transcription().nlp());
  ASSERT_TRUE(r0.solved()) << r0.Summary();
  const Motion m0 = free.Extract(r0.x.data());
  int joint = 0;
  double best = 0.0, limit = 0.0;
  for (std::size_t i = 0; i < m0.tau.front().size(); ++i) {
    double peak = 0.0;
    for (const auto& tau : m0.tau) peak = std::max(peak, std::abs(tau[i]));
    const double rest = std::max(std::abs(m0.tau.front()[i]), std::abs(m0.tau.back()[i]));
    if (peak - rest > best) {
      best = peak - rest;
      joint = static_cast<int>(i);
      limit = rest + 0.7 * (peak - rest);
    }
  }
  ReachingSpec limited = HumanArm(40, truth);
  limited.limits.torques = true;
  limited.limits.torque.assign(limited.model.dof(), core::kInf);
  limited.limits.torque[joint] = limit;
  ReachingProblem fwd(limited);
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  std::printf("human arm: joint %d torque limited to %.3f N m\n", joint, limit);
  const Recording data = Record(fwd, r.x);
  for (const bool kept : {true, false}) {
  IdentifySpec spec;
  spec.llp = limited;
  spec.llp.intervals = 30;
  for (auto& t : spec.llp.terms) t.weight = 1.0 / 3;
  spec.data = data;
  spec.distance = Distance::kTime;
  spec.lower_level_limits = kept;
  IdentifyProblem problem(spec);
  const auto result = SolveKkt(problem);
  ASSERT_EQ(result.upper.status, "solved") << result.upper.message;
  const auto w = problem.Weights(result.upper.x);
  const auto x = problem.LlpSolution(result.upper.x);
  const LimitCheck check = CheckMotionLimits(problem.reaching(), x.data(), spec.llp);
  int active = 0;
  for (const LimitUse& u : check.limits)
    if (u.kind == "torque" && u.active_nodes > 0) ++active;
  std::printf("human arm, torque limit %s: w = (%.4f, %.4f, %.4f), %d iterations\n",
              kept ? "kept" : "dropped", w[0], w[1], w[2], result.upper.iterations);
  if (kept) {
    EXPECT_LE(L1(w, truth), 0.05);
    EXPECT_EQ(active, 1);
    EXPECT_EQ(check.num_violated(), 0);
    ExpectNestedAgree(problem, spec.llp, w, truth);
  } else {
    EXPECT_GT(L1(w, truth), 0.1);
    EXPECT_EQ(check.num_violated(), 1);
  }
  }
}

TEST(LimitsIdentifyTest, HumanArmReachEndingAtAJointRangeLimit) {
  // B2's reach ends at a hand position, so the end posture is free in the arm's redundancy.
  // The joint that moves furthest (and keeps the goal in reach) gets a range end 10 % of its travel short of its unconstrained end angle:
  // the reach must end at that limit, in another posture — the reach "up into the cupboard"
  // with a joint at the end of its range.
  const std::vector<double> truth = {0.25, 0.45, 0.30};
  ReachingProblem free(HumanArm(40, truth));
  const auto r0 = solvers::IpoptSolver(Tight()).Solve(free.transcription().nlp());
  ASSERT_TRUE(r0.solved()) << r0.Summary();
  const Motion m0 = free.Extract(r0.x.data());
  // Joints by how far they move; the first whose cut range still reaches the goal.
  std::vector<int> order(m0.q.front().size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto move = [&](int i) { return std::abs(m0.q.back()[i] - m0.q.front()[i]); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return move(a) > move(b); });
  ReachingSpec limited;
  int joint = -1;
  for (int i : order) {
    const double q0 = m0.q.front()[i], q1 = m0.q.back()[i];
    ReachingSpec candidate = HumanArm(40, truth);
    models::Joint& j = candidate.model.joints[candidate.model.ActiveJoints()[i]];
    (q1 > q0 ? j.upper : j.lower) = q1 - 0.1 * (q1 - q0);
    candidate.joint_bounds = true;
    try {
      ResolveReachPostures(candidate);
    } catch (const std::invalid_argument&) {
      continue;  // the goal is out of reach with this joint's range cut
    }
    limited = candidate;
    joint = i;
    std::printf("human arm: joint %d moves %.4f -> %.4f rad; range end at %.4f\n", i, q0, q1,
                q1 - 0.1 * (q1 - q0));
    break;
  }
  ASSERT_GE(joint, 0) << "no joint's range can be cut with the goal still in reach";
  limited.joint_bounds = true;
  ReachingProblem fwd(limited);
  const auto r = solvers::IpoptSolver(Tight()).Solve(fwd.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const Recording data = Record(fwd, r.x);
  for (const bool kept : {true, false}) {
    IdentifySpec spec;
    spec.llp = limited;
    spec.llp.intervals = 30;
    for (auto& t : spec.llp.terms) t.weight = 1.0 / 3;
    spec.data = data;
    spec.distance = Distance::kTime;
    spec.lower_level_limits = kept;
    IdentifyProblem problem(spec);
    const auto result = SolveKkt(problem);
    ASSERT_EQ(result.upper.status, "solved") << result.upper.message;
    const auto w = problem.Weights(result.upper.x);
    const auto x = problem.LlpSolution(result.upper.x);
    const LimitCheck check = CheckMotionLimits(problem.reaching(), x.data(), spec.llp);
    int active = 0;
    for (const LimitUse& u : check.limits)
      if (u.kind == "range" && u.active_nodes > 0) ++active;
    std::printf("human arm, range %s: w = (%.4f, %.4f, %.4f), %d iterations, %d ranges at a "
                "limit, %d violated\n",
                kept ? "kept" : "dropped", w[0], w[1], w[2], result.upper.iterations, active,
                check.num_violated());
    if (kept) {
      EXPECT_LE(L1(w, truth), 0.05);
      EXPECT_GE(active, 1);
      EXPECT_EQ(check.num_violated(), 0);
      ExpectNestedAgree(problem, spec.llp, w, truth);
    } else {
      // Without the range the motion leaves it (measured: L1 0.07, the weights less wrong
      // than for a speed limit: the end posture changes, the path much less).
      EXPECT_EQ(check.num_violated(), 1);
    }
  }
}

TEST(LimitsIdentifyTest, MpccDerivativesAgreeWithFiniteDifferences) {
  // The KKT NLP with bound multipliers, sign bounds and relaxed products, at a perturbed point:
  // every Jacobian and Hessian entry (including the complementarity products' bilinear terms)
  // against central differences (core/derivative_check.h explains the 1e-6 tolerance).
  const Case& c = TheCase();
  IdentifySpec spec;
  spec.llp = Planar(8, {1.0 / 3, 1.0 / 3, 1.0 / 3}, c.limit);
  spec.llp.joint_bounds = true;
  spec.llp.limits.torques = true;
  spec.llp.limits.torque = {50.0, 30.0};
  spec.llp.limits.acceleration = {40.0, 40.0};
  spec.llp.limits.planes.push_back({"hand", {0.0, 1.0, 0.0}, -1.0});
  spec.data = c.data;
  // The time distance: the path distance's arc-length variables, jittered off their chords,
  // make the objective 1e5 mm² and its round-off the largest error, unrelated to the MPCC.
  spec.distance = Distance::kTime;
  spec.lower_level_limits = true;
  IdentifyProblem problem(spec);
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  std::vector<double> x0(llp.num_variables());
  llp.InitialGuess(x0.data());
  auto kkt = problem.BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.1),
                              std::vector<double>(llp.num_variables(), 0.2),
                              std::vector<double>(llp.num_variables(), 0.3));
  const core::KktLayout& layout = problem.layout();
  // Pairs per node: 2 torque rows per joint and 1 plane row; 2 bounds for the elbow's velocity
  // and 2 per joint for the accelerations (planar-2link declares no joint ranges).
  const int nodes = 9;
  EXPECT_EQ(layout.num_complementarity(), nodes * (4 + 1) + nodes * (2 + 4));
  const core::DerivativeCheckReport report = invoc::testing::CheckJitteredDerivatives(*kkt);
  EXPECT_TRUE(report.ok()) << report.Summary();
}

}  // namespace
}  // namespace invoc::formulation
