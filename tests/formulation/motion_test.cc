// ReachingProblem::Extract's full motion (issue 18) against values computed another way:
// - torques against the Lagrangian form τ = M q̈ + Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q + ∂V/∂q, with M from the
//   body Jacobians (ArmFunctions::MassMatrix, not the Newton–Euler recursion Extract uses), its
//   derivatives by central differences, and V = −Σ m_b gᵀ c_b(q) from the forward kinematics of
//   each body's centre of mass (added to the model as named points);
// - with muscles, τ = A(q) F with A built here from the moment-arm polynomials;
// - q̇, q̈, q⃛ against the trapezoidal rule's finite differences of q, q̇, q̈ (the collocation the
//   solve satisfied to its tolerance), point velocities against a directional central difference
//   of the point positions along q̇ and against central differences of the hand path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "formulation/reaching_problem.h"
#include "models/arm_functions.h"
#include "solvers/ipopt_solver.h"

namespace invoc::formulation {
namespace {

using Vec = std::vector<double>;

ReachingSpec HumanSpec(const std::string& term) {
  ReachingSpec s;
  s.model = dsl::LoadModel("human-arm");
  s.terms = {{term, costs::CostRegistry::Builtin().Defaults(term), 1.0, {}}};
  s.start.q = {0.3, 0.2, 0.0, 1.4, 0.0};
  s.goal.position = {0.40, -0.16, -0.05};
  s.duration = 0.9;
  s.intervals = 40;
  s.scheme = core::Scheme::kTrapezoidal;
  return s;
}

struct Solved {
  std::unique_ptr<ReachingProblem> problem;
  Motion motion;
};

Solved SolveSpec(const ReachingSpec& spec) {
  Solved out;
  out.problem = std::make_unique<ReachingProblem>(spec);
  solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-10";
  opts.ipopt["constr_viol_tol"] = "1e-12";
  opts.max_iter = 500;
  const auto r = solvers::IpoptSolver(opts).Solve(out.problem->transcription().nlp());
  EXPECT_EQ(r.status, "solved") << r.message;
  out.motion = out.problem->Extract(r.x.data());
  return out;
}

Vec Axpy(const Vec& a, double s, const Vec& d) {
  Vec r = a;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] += s * d[i];
  return r;
}

/// τ by Lagrange's equations (header comment), derivatives by central differences with step h.
Vec LagrangeTorques(const models::ArmFunctions& arm, const models::ArmFunctions& coms,
                    const models::ArmModel& model, const Vec& q, const Vec& qd, const Vec& qdd) {
  const int n = static_cast<int>(q.size());
  const double h = 1e-6;
  const auto kinetic2 = [&](const Vec& qq) {  // q̇ᵀ M(qq) q̇
    const Vec m = arm.MassMatrix(qq);
    double e = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) e += qd[i] * m[i * n + j] * qd[j];
    return e;
  };
  const auto potential = [&](const Vec& qq) {  // V = −Σ m_b gᵀ c_b
    const Vec c = coms.PointPositions(qq);
    double v = 0.0;
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      for (int a = 0; a < 3; ++a) v -= model.bodies[b].mass * model.gravity[a] * c[3 * b + a];
    return v;
  };
  const Vec m = arm.MassMatrix(q);
  const Vec m_plus = arm.MassMatrix(Axpy(q, h, qd)), m_minus = arm.MassMatrix(Axpy(q, -h, qd));
  Vec tau(n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      tau[i] += m[i * n + j] * qdd[j] + (m_plus[i * n + j] - m_minus[i * n + j]) / (2 * h) * qd[j];
    Vec e(n, 0.0);
    e[i] = 1.0;
    tau[i] -= 0.5 * (kinetic2(Axpy(q, h, e)) - kinetic2(Axpy(q, -h, e))) / (2 * h);
    tau[i] += (potential(Axpy(q, h, e)) - potential(Axpy(q, -h, e))) / (2 * h);
  }
  return tau;
}

/// The model with each body's centre of mass as a named point (in body order, alone).
models::ArmModel ComModel(const models::ArmModel& model) {
  models::ArmModel m = model;
  m.points.clear();
  for (const auto& b : model.bodies) m.points.push_back({"com_" + b.name, b.joint, b.com});
  return m;
}

double MaxAbs(const std::vector<Vec>& rows) {
  double m = 0.0;
  for (const auto& r : rows)
    for (double v : r) m = std::max(m, std::abs(v));
  return m;
}

TEST(MotionTest, TorquesAreTheLagrangianDynamicsAndTheMuscleTorques) {
  const Solved s = SolveSpec(HumanSpec("torque_change"));
  const Motion& m = s.motion;
  const auto& model = s.problem->spec().model;
  const int n = model.dof();
  ASSERT_EQ(m.tau.size(), m.t.size());
  ASSERT_EQ(m.muscle_names.size(), model.muscles.size());
  ASSERT_EQ(m.forces.size(), m.t.size());
  const models::ArmFunctions arm(model), coms(ComModel(model));
  const double scale = MaxAbs(m.tau);
  ASSERT_GT(scale, 0.1);  // gravity alone holds the arm with torques of order 1 N m
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    const Vec lagrange = LagrangeTorques(arm, coms, model, m.q[k], m.qd[k], m.qdd[k]);
    // A(k, j) = Σ_p c[k][p] q_k^p, τ_m = A F.
    Vec muscle(n, 0.0);
    for (std::size_t j = 0; j < model.muscles.size(); ++j)
      for (int i = 0; i < n; ++i) {
        double r = 0.0, power = 1.0;
        for (double c : model.muscles[j].moment_arms[i]) r += c * power, power *= m.q[k][i];
        muscle[i] += r * m.forces[k][j];
      }
    for (int i = 0; i < n; ++i) {
      // Central differences with h = 1e-6 of functions of size ~1: truncation ~1e-12, round-off
      // ~1e-16/1e-6 × |M|, |V| ≈ 1e-10 each, far below 1e-7 N m.
      EXPECT_NEAR(m.tau[k][i], lagrange[i], 1e-7) << "node " << k << " joint " << i;
      // The path constraint A F = ID holds to Ipopt's constraint tolerance (1e-12 requested,
      // scaled); 1e-8 N m against torques of order 1 N m.
      EXPECT_NEAR(m.tau[k][i], muscle[i], 1e-8) << "node " << k << " joint " << i;
    }
  }
}

TEST(MotionTest, DerivativesFollowTheTrapezoidalRuleAndPointVelocitiesTheKinematics) {
  const Solved s = SolveSpec(HumanSpec("hand_jerk"));
  const Motion& m = s.motion;
  const std::size_t nodes = m.t.size();
  ASSERT_EQ(m.qd.size(), nodes);
  ASSERT_EQ(m.qdd.size(), nodes);
  ASSERT_EQ(m.qddd.size(), nodes);
  const int n = static_cast<int>(m.q[0].size());
  // The trapezoidal collocation x_{k+1} − x_k = h/2 (ẋ_k + ẋ_{k+1}) for x = q, q̇, q̈ holds to the
  // solver's constraint tolerance (1e-12), so the difference quotients match to ~1e-12/h.
  const std::vector<const std::vector<Vec>*> chain = {&m.q, &m.qd, &m.qdd, &m.qddd};
  for (std::size_t d = 0; d + 1 < chain.size(); ++d) {
    const double scale = std::max(1.0, MaxAbs(*chain[d + 1]));
    for (std::size_t k = 0; k + 1 < nodes; ++k) {
      const double h = m.t[k + 1] - m.t[k];
      for (int i = 0; i < n; ++i) {
        const double quotient = ((*chain[d])[k + 1][i] - (*chain[d])[k][i]) / h;
        const double mean = 0.5 * ((*chain[d + 1])[k][i] + (*chain[d + 1])[k + 1][i]);
        EXPECT_NEAR(quotient, mean, 1e-8 * scale) << "derivative " << d + 1 << " node " << k;
      }
    }
  }
  // ṗ = J(q) q̇ against (p(q + δq̇) − p(q − δq̇)) / 2δ, δ = 1e-6 s: truncation ~δ² |p⃛|, round-off
  // ~1e-16/1e-6: 1e-8 m/s.
  const models::ArmFunctions arm(s.problem->spec().model);
  for (const char* point : {"hand", "elbow"}) {
    const auto& v = m.point_velocities.at(point);
    ASSERT_EQ(v.size(), nodes);
    for (std::size_t k = 0; k < nodes; ++k) {
      const Vec plus = arm.PointPosition(point, Axpy(m.q[k], 1e-6, m.qd[k]));
      const Vec minus = arm.PointPosition(point, Axpy(m.q[k], -1e-6, m.qd[k]));
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(v[k][a], (plus[a] - minus[a]) / 2e-6, 1e-8) << point << " node " << k;
    }
  }
  // Along the path: central differences of the hand positions, error ≈ h²/6 |p⃛|. With the
  // minimum-jerk profile's |p⃛| ≤ 60 D/T³ (D the reach distance) and h = T/40, that is
  // ≤ 10 D/(T · 1600) = 0.00625 D/T, under 0.5 % of the peak speed 1.875 D/T.
  const auto& hand = m.points.at("hand");
  const auto& hv = m.point_velocities.at("hand");
  double peak = 0.0;
  for (const auto& v : hv) peak = std::max(peak, std::hypot(v[0], v[1], v[2]));
  for (std::size_t k = 1; k + 1 < nodes; ++k)
    for (int a = 0; a < 3; ++a) {
      const double fd = (hand[k + 1][a] - hand[k - 1][a]) / (m.t[k + 1] - m.t[k - 1]);
      EXPECT_NEAR(hv[k][a], fd, 0.005 * peak) << "node " << k;
    }
}

TEST(MotionTest, AModelWithoutMusclesHasNoForceColumns) {
  ReachingSpec spec;
  spec.model = dsl::LoadModel("planar-2link");
  spec.terms = {{"joint_jerk", costs::CostRegistry::Builtin().Defaults("joint_jerk"), 1.0, {}}};
  spec.start.q = {0.3, 1.2};
  spec.goal.q = {1.0, 0.6};
  spec.intervals = 20;
  const Solved s = SolveSpec(spec);
  EXPECT_TRUE(s.motion.forces.empty());
  EXPECT_TRUE(s.motion.muscle_names.empty());
  EXPECT_EQ(s.motion.tau.size(), s.motion.t.size());
}

}  // namespace
}  // namespace invoc::formulation
