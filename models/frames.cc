#include "models/frames.h"

#include <stdexcept>
#include <string>

namespace invoc::models::internal {

Matrix3e ToExpr(const Eigen::Matrix3d& m) {
  Matrix3e out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = Expr(m(r, c));
  return out;
}

Vector3e ToExpr(const Eigen::Vector3d& v) { return Vector3e(Expr(v(0)), Expr(v(1)), Expr(v(2))); }

Matrix3e AxisRotation(const Eigen::Vector3d& u, const Expr& theta) {
  const Expr c = core::cos(theta), s = core::sin(theta);
  const Expr one_minus_c = 1.0 - c;
  Eigen::Matrix3d k;
  k << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  const Eigen::Matrix3d uu = u * u.transpose();
  Matrix3e r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j && uu(i, j) == 1.0) {
        r(i, j) = Expr(1.0);  // the rotation axis itself
        continue;
      }
      Expr e = (i == j) ? c : Expr(0.0);
      if (uu(i, j) != 0.0) e = e + uu(i, j) * one_minus_c;
      if (k(i, j) != 0.0) e = e + k(i, j) * s;
      r(i, j) = e;
    }
  return r;
}

ExprVector JointAngles(const ArmModel& model, const ExprVector& q) {
  if (static_cast<int>(q.size()) != model.dof())
    throw std::invalid_argument("model '" + model.name + "': expected " +
                                std::to_string(model.dof()) + " joint angles, got " +
                                std::to_string(q.size()));
  ExprVector theta;
  std::size_t k = 0;
  for (const Joint& j : model.joints) {
    const Expr qi = j.active ? q[k++] : Expr(j.fixed_value);
    theta.push_back(j.offset == 0.0 ? qi : qi + j.offset);
  }
  return theta;
}

std::vector<SymbolicPose> FramePoses(const ArmModel& model, const ExprVector& q) {
  const ExprVector theta = JointAngles(model, q);
  std::vector<SymbolicPose> poses;
  Matrix3e r = ToExpr(model.base.rotation);
  Vector3e p = ToExpr(model.base.translation);
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& j = model.joints[i];
    // F_i = F_{i-1} · T_pre · Rot(u, θ) · T_post
    p = p + r * ToExpr(j.pre.translation);
    r = r * ToExpr(j.pre.rotation);
    r = r * AxisRotation(j.axis, theta[i]);
    p = p + r * ToExpr(j.post.translation);
    r = r * ToExpr(j.post.rotation);
    poses.push_back({r, p});
  }
  return poses;
}

}  // namespace invoc::models::internal
