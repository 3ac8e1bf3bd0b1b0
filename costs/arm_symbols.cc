#include "costs/arm_symbols.h"

#include <stdexcept>

#include "models/dynamics.h"

namespace invoc::costs {

ArmSymbols::ArmSymbols(const models::ArmModel& model)
    : model_(model), joints_(models::JointSymbols::Create(model)) {
  for (const models::MusclePair& m : model_.muscles) {
    forces_.push_back(Expr::Symbol("F_" + m.name));
    force_rates_.push_back(Expr::Symbol("Fd_" + m.name));
  }
}

ExprVector ArmSymbols::State() const {
  ExprVector s = joints_.q;
  s.insert(s.end(), joints_.qd.begin(), joints_.qd.end());
  s.insert(s.end(), joints_.qdd.begin(), joints_.qdd.end());
  s.insert(s.end(), forces_.begin(), forces_.end());
  return s;
}

ExprVector ArmSymbols::Control() const {
  ExprVector u = joints_.qddd;
  u.insert(u.end(), force_rates_.begin(), force_rates_.end());
  return u;
}

std::vector<std::string> ArmSymbols::StateNames() const {
  std::vector<std::string> names;
  const auto joint_names = model_.ActiveJointNames();
  for (const char* prefix : {"q_", "qd_", "qdd_"})
    for (const auto& j : joint_names) names.push_back(prefix + j);
  for (const auto& m : model_.muscles) names.push_back("F_" + m.name);
  return names;
}

std::vector<std::string> ArmSymbols::ControlNames() const {
  std::vector<std::string> names;
  for (const auto& j : model_.ActiveJointNames()) names.push_back("qddd_" + j);
  for (const auto& m : model_.muscles) names.push_back("Fd_" + m.name);
  return names;
}

const models::PointMotion& ArmSymbols::Point(const std::string& name) {
  auto it = points_.find(name);
  if (it != points_.end()) return it->second;
  if (model_.PointIndex(name) < 0) {
    std::string known;
    for (const auto& p : model_.points) known += (known.empty() ? "" : ", ") + p.name;
    throw std::invalid_argument("model " + model_.name + " has no point '" + name +
                                "'; its points: " + known);
  }
  return points_.emplace(name, models::PointTimeDerivatives(model_, name, joints_)).first->second;
}

const ExprVector& ArmSymbols::Torque() {
  if (!torque_)
    torque_ = std::make_unique<ExprVector>(
        models::InverseDynamics(model_, joints_.q, joints_.qd, joints_.qdd));
  return *torque_;
}

const ExprVector& ArmSymbols::MuscleTorque() {
  if (!muscle_torque_)
    muscle_torque_ =
        std::make_unique<ExprVector>(models::MuscleTorques(model_, joints_.q, forces_));
  return *muscle_torque_;
}

const ExprVector& ArmSymbols::TorqueRate() {
  if (torque_rate_) return *torque_rate_;
  if (num_muscles() > 0) {
    // d/dt (A(q) F) = ∂(A F)/∂q · q̇ + A · Ḟ, i.e. the directional derivative of A(q) F along
    // (q̇, Ḟ) in the variables (q, F).
    ExprVector wrt = joints_.q, dir = joints_.qd;
    wrt.insert(wrt.end(), forces_.begin(), forces_.end());
    dir.insert(dir.end(), force_rates_.begin(), force_rates_.end());
    torque_rate_ = std::make_unique<ExprVector>(core::Directional(MuscleTorque(), wrt, dir));
  } else {
    torque_rate_ = std::make_unique<ExprVector>(models::TimeDerivative(Torque(), joints_));
  }
  return *torque_rate_;
}

const std::vector<ExprVector>& ArmSymbols::MassMatrix() {
  if (!mass_)
    mass_ = std::make_unique<std::vector<ExprVector>>(models::MassMatrix(model_, joints_.q));
  return *mass_;
}

}  // namespace invoc::costs
