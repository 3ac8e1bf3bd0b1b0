#include "models/dynamics.h"

#include <stdexcept>
#include <string>

#include "models/frames.h"

namespace invoc::models {
namespace {
using core::Expr;
using core::ExprVector;
using internal::Matrix3e;
using internal::ToExpr;
using internal::Vector3e;

/// The bodies of one joint frame lumped into one: mass m, COM c and inertia I_c about c, both in
/// the moving frame M_i = F_{i-1}·T_pre·Rot (F_i = M_i·T_post). Parallel-axis theorem:
/// I_c = Σ_b R I_b Rᵀ + m_b (‖d_b‖² 1 − d_b d_bᵀ), d_b = c_b − c.
struct LumpedBody {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

std::vector<LumpedBody> LumpBodies(const ArmModel& model) {
  std::vector<LumpedBody> out(model.joints.size());
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const RigidTransform& post = model.joints[i].post;
    LumpedBody& l = out[i];
    for (const Body& b : model.bodies)
      if (b.joint == static_cast<int>(i)) {
        l.mass += b.mass;
        l.com += b.mass * (post.rotation * b.com + post.translation);
      }
    if (l.mass == 0.0) continue;
    l.com /= l.mass;
    for (const Body& b : model.bodies)
      if (b.joint == static_cast<int>(i)) {
        const Eigen::Vector3d d = post.rotation * b.com + post.translation - l.com;
        l.inertia += post.rotation * b.inertia * post.rotation.transpose() +
                     b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
  }
  return out;
}

void CheckSize(const ArmModel& model, const ExprVector& v, const char* what) {
  if (static_cast<int>(v.size()) != model.dof())
    throw std::invalid_argument("model '" + model.name + "': expected " +
                                std::to_string(model.dof()) + " entries of " + what + ", got " +
                                std::to_string(v.size()));
}

/// a × b (written out: Eigen's cross lives in Eigen/Geometry, not needed otherwise).
Vector3e Cross(const Vector3e& a, const Vector3e& b) {
  return Vector3e(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}
}  // namespace

ExprVector InverseDynamics(const ArmModel& model, const ExprVector& q, const ExprVector& qd,
                           const ExprVector& qdd, bool with_gravity) {
  CheckSize(model, qd, "qd");
  CheckSize(model, qdd, "qdd");
  const ExprVector theta = internal::JointAngles(model, q);
  const std::vector<LumpedBody> lumped = LumpBodies(model);
  const std::size_t n = model.joints.size();

  // Relative transform of M_i in M_{i-1}: rotation R_i = C_i Rot(u_i, θ_i), origin p_i, where
  // C_i, p_i come from T_post_{i-1} · T_pre_i (T_post_{-1} = T_base).
  std::vector<Matrix3e> rot(n);
  std::vector<Vector3e> org(n), axis(n);
  std::vector<Expr> qdi(n, Expr(0.0)), qddi(n, Expr(0.0));
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = model.joints[i];
    const RigidTransform c = (i == 0 ? model.base : model.joints[i - 1].post) * j.pre;
    rot[i] = ToExpr(c.rotation) * internal::AxisRotation(j.axis, theta[i]);
    org[i] = ToExpr(c.translation);
    axis[i] = ToExpr(j.axis);
    if (j.active) {
      qdi[i] = qd[k];
      qddi[i] = qdd[k];
      ++k;
    }
  }

  // Outward pass: angular velocity ω, angular acceleration ω̇ and origin acceleration a of each
  // M_i, in M_i. The base is at rest; gravity enters as a fictitious base acceleration −g.
  Vector3e w = Vector3e::Constant(Expr(0.0)), dw = w;
  Vector3e a = with_gravity ? Vector3e(ToExpr(Eigen::Vector3d(-model.gravity))) : w;
  std::vector<Vector3e> force(n), torque(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3e rt = rot[i].transpose();
    const Vector3e w_parent = rt * w;
    const Vector3e a_i = rt * (a + Cross(dw, org[i]) + Cross(w, Cross(w, org[i])));
    const Vector3e w_i = w_parent + axis[i] * qdi[i];
    const Vector3e dw_i = rt * dw + Cross(w_parent, axis[i] * qdi[i]) + axis[i] * qddi[i];
    w = w_i;
    dw = dw_i;
    a = a_i;
    const LumpedBody& b = lumped[i];
    if (b.mass == 0.0) {
      force[i] = Vector3e::Constant(Expr(0.0));
      torque[i] = force[i];
      continue;
    }
    const Vector3e c = ToExpr(b.com);
    const Matrix3e inertia = ToExpr(b.inertia);
    // F = m a_c, N = I_c ω̇ + ω × I_c ω (Newton and Euler about the COM).
    force[i] = b.mass * (a_i + Cross(dw_i, c) + Cross(w_i, Cross(w_i, c)));
    torque[i] = inertia * dw_i + Cross(w_i, inertia * w_i);
    // Moment of F about the frame origin, added here so the inward pass works about origins.
    torque[i] = torque[i] + Cross(c, force[i]);
  }

  // Inward pass: f_i = F_i + R_{i+1} f_{i+1}, n_i = N_i + R_{i+1} n_{i+1} + p_{i+1} × R_{i+1} f_{i+1};
  // τ_i = u_i · n_i.
  ExprVector tau;
  Vector3e f = Vector3e::Constant(Expr(0.0)), nn = f;
  std::vector<Expr> tau_all(n);
  for (std::size_t ii = n; ii-- > 0;) {
    Vector3e f_i = force[ii], n_i = torque[ii];
    if (ii + 1 < n) {
      const Vector3e rf = rot[ii + 1] * f;
      f_i = f_i + rf;
      n_i = n_i + rot[ii + 1] * nn + Cross(org[ii + 1], rf);
    }
    f = f_i;
    nn = n_i;
    tau_all[ii] = axis[ii].dot(n_i);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (model.joints[i].active) tau.push_back(tau_all[i]);
  return tau;
}

std::vector<ExprVector> MassMatrix(const ArmModel& model, const ExprVector& q) {
  const auto poses = internal::FramePoses(model, q);
  const int dof = model.dof();
  const std::size_t n = model.joints.size();
  // z_j: axis of joint j in B (the rotation about u leaves u fixed, so z = R_{F_{j-1}} R_pre u).
  std::vector<Vector3e> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = model.joints[i];
    const Matrix3e r_parent =
        i == 0 ? Matrix3e(ToExpr(model.base.rotation)) : Matrix3e(poses[i - 1].R);
    z[i] = r_parent * ToExpr(Eigen::Vector3d(j.pre.rotation * j.axis));
  }
  std::vector<ExprVector> out(dof, ExprVector(static_cast<std::size_t>(dof), Expr(0.0)));
  for (const Body& b : model.bodies) {
    const internal::SymbolicPose& f = poses[static_cast<std::size_t>(b.joint)];
    const Vector3e c = f.R * ToExpr(b.com) + f.p;  // COM in B
    const auto jv = core::Jacobian({c(0), c(1), c(2)}, q);  // J_v: 3 × dof
    std::vector<Vector3e> jw(dof, Vector3e::Constant(Expr(0.0)));  // columns of J_ω
    int col = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!model.joints[i].active) continue;
      if (static_cast<int>(i) <= b.joint) jw[col] = z[i];
      ++col;
    }
    const Matrix3e inertia_b = f.R * ToExpr(b.inertia) * f.R.transpose();  // I_c in B axes
    std::vector<Vector3e> ijw(dof);
    for (int k = 0; k < dof; ++k) ijw[k] = inertia_b * jw[k];
    for (int r = 0; r < dof; ++r)
      for (int s = 0; s < dof; ++s) {
        Expr lin(0.0);
        for (int a = 0; a < 3; ++a) lin = lin + jv[a][r] * jv[a][s];
        out[r][s] = out[r][s] + b.mass * lin + jw[r].dot(ijw[s]);
      }
  }
  return out;
}

ExprVector BiasTorques(const ArmModel& model, const ExprVector& q, const ExprVector& qd) {
  return InverseDynamics(model, q, qd, ExprVector(static_cast<std::size_t>(model.dof()), Expr(0.0)));
}

std::vector<ExprVector> MomentArmMatrix(const ArmModel& model, const ExprVector& q) {
  CheckSize(model, q, "q");
  const std::size_t dof = q.size();
  std::vector<ExprVector> a(dof, ExprVector(model.muscles.size(), Expr(0.0)));
  for (std::size_t j = 0; j < model.muscles.size(); ++j) {
    const MusclePair& m = model.muscles[j];
    for (std::size_t k = 0; k < dof && k < m.moment_arms.size(); ++k) {
      // Horner: r(q) = c0 + q (c1 + q (c2 + ...)).
      Expr r(0.0);
      const auto& c = m.moment_arms[k];
      for (std::size_t p = c.size(); p-- > 0;) r = r * q[k] + c[p];
      a[k][j] = r;
    }
  }
  return a;
}

ExprVector MuscleTorques(const ArmModel& model, const ExprVector& q, const ExprVector& forces) {
  if (forces.size() != model.muscles.size())
    throw std::invalid_argument("model '" + model.name + "': expected " +
                                std::to_string(model.muscles.size()) + " muscle forces, got " +
                                std::to_string(forces.size()));
  const auto a = MomentArmMatrix(model, q);
  ExprVector tau;
  for (const ExprVector& row : a) {
    Expr t(0.0);
    for (std::size_t j = 0; j < row.size(); ++j) t = t + row[j] * forces[j];
    tau.push_back(t);
  }
  return tau;
}

}  // namespace invoc::models
