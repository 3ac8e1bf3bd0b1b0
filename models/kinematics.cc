#include "models/kinematics.h"

#include <stdexcept>

#include "models/frames.h"

namespace invoc::models {

JointSymbols JointSymbols::Create(const ArmModel& model, const std::string& prefix) {
  JointSymbols s;
  for (const std::string& n : model.ActiveJointNames()) {
    s.q.push_back(Expr::Symbol(prefix + "q_" + n));
    s.qd.push_back(Expr::Symbol(prefix + "qd_" + n));
    s.qdd.push_back(Expr::Symbol(prefix + "qdd_" + n));
    s.qddd.push_back(Expr::Symbol(prefix + "qddd_" + n));
  }
  return s;
}

namespace {
ExprVector PositionOf(const Point& pt, const ArmModel& model,
                      const std::vector<internal::SymbolicPose>& poses) {
  internal::Vector3e p;
  if (pt.joint < 0) {
    p = internal::ToExpr(pt.position);
  } else {
    const internal::SymbolicPose& f = poses[static_cast<std::size_t>(pt.joint)];
    p = f.R * internal::ToExpr(pt.position) + f.p;
  }
  (void)model;
  return {p(0), p(1), p(2)};
}
}  // namespace

ExprVector PointPosition(const ArmModel& model, const std::string& point, const ExprVector& q) {
  const int k = model.PointIndex(point);
  if (k < 0) throw std::invalid_argument("model '" + model.name + "' has no point '" + point + "'");
  return PositionOf(model.points[static_cast<std::size_t>(k)], model,
                    internal::FramePoses(model, q));
}

ExprVector AllPointPositions(const ArmModel& model, const ExprVector& q) {
  const auto poses = internal::FramePoses(model, q);
  ExprVector out;
  for (const Point& pt : model.points)
    for (const Expr& e : PositionOf(pt, model, poses)) out.push_back(e);
  return out;
}

ExprVector TimeDerivative(const ExprVector& f, const JointSymbols& s) {
  ExprVector wrt = s.q, v = s.qd;
  wrt.insert(wrt.end(), s.qd.begin(), s.qd.end());
  v.insert(v.end(), s.qdd.begin(), s.qdd.end());
  wrt.insert(wrt.end(), s.qdd.begin(), s.qdd.end());
  v.insert(v.end(), s.qddd.begin(), s.qddd.end());
  return core::Directional(f, wrt, v);
}

PointMotion PointTimeDerivatives(const ArmModel& model, const std::string& point,
                                 const JointSymbols& s) {
  PointMotion m;
  m.position = PointPosition(model, point, s.q);
  m.velocity = TimeDerivative(m.position, s);
  m.acceleration = TimeDerivative(m.velocity, s);
  m.jerk = TimeDerivative(m.acceleration, s);
  return m;
}

}  // namespace invoc::models
