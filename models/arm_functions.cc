#include "models/arm_functions.h"

#include <stdexcept>

#include "models/dynamics.h"
#include "models/kinematics.h"

namespace invoc::models {

ArmFunctions::ArmFunctions(const ArmModel& model) : model_(model) {
  model_.Validate();
  const JointSymbols s = JointSymbols::Create(model_);
  fk_ = core::Function("fk", {s.q}, {AllPointPositions(model_, s.q)});
  id_ = core::Function("id", {s.q, s.qd, s.qdd}, {models::InverseDynamics(model_, s.q, s.qd, s.qdd)});
  core::ExprVector m;
  for (const auto& row : models::MassMatrix(model_, s.q)) m.insert(m.end(), row.begin(), row.end());
  mass_ = core::Function("mass", {s.q}, {m});
  bias_ = core::Function("bias", {s.q, s.qd}, {models::BiasTorques(model_, s.q, s.qd)});
}

void ArmFunctions::CheckLength(const std::vector<double>& v, const char* what) const {
  if (static_cast<int>(v.size()) != model_.dof())
    throw std::invalid_argument("expected " + std::to_string(model_.dof()) + " " + what +
                                " (model " + model_.name + "), got " + std::to_string(v.size()));
}

std::vector<double> ArmFunctions::PointPositions(const std::vector<double>& q) const {
  CheckLength(q, "joint angles");
  return fk_({q})[0];
}

std::vector<double> ArmFunctions::PointPosition(const std::string& point,
                                                const std::vector<double>& q) const {
  const int k = model_.PointIndex(point);
  if (k < 0) throw std::invalid_argument("model '" + model_.name + "' has no point '" + point + "'");
  const std::vector<double> all = PointPositions(q);
  return {all.begin() + 3 * k, all.begin() + 3 * k + 3};
}

std::vector<double> ArmFunctions::InverseDynamics(const std::vector<double>& q,
                                                  const std::vector<double>& qd,
                                                  const std::vector<double>& qdd) const {
  CheckLength(q, "joint angles");
  CheckLength(qd, "joint velocities");
  CheckLength(qdd, "joint accelerations");
  return id_({q, qd, qdd})[0];
}

std::vector<double> ArmFunctions::MassMatrix(const std::vector<double>& q) const {
  CheckLength(q, "joint angles");
  return mass_({q})[0];
}

std::vector<double> ArmFunctions::BiasTorques(const std::vector<double>& q,
                                              const std::vector<double>& qd) const {
  CheckLength(q, "joint angles");
  CheckLength(qd, "joint velocities");
  return bias_({q, qd})[0];
}

}  // namespace invoc::models
