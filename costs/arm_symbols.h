// The symbolic quantities of one node of a reaching problem, computed on demand and memoised, so
// a cost term asks for what it needs (the hand jerk, the torque rate) and nothing else is built.
//
// Node state s = (q, q̇, q̈[, F]), control u = (q⃛[, Ḟ]); F are the net forces of the muscle pairs
// (absent for a model without muscles).
#ifndef INVOC_COSTS_ARM_SYMBOLS_H_
#define INVOC_COSTS_ARM_SYMBOLS_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/derivative.h"
#include "models/arm_model.h"
#include "models/kinematics.h"

namespace invoc::costs {

using core::Expr;
using core::ExprVector;

class ArmSymbols {
 public:
  explicit ArmSymbols(const models::ArmModel& model);

  const models::ArmModel& model() const { return model_; }
  int dof() const { return static_cast<int>(joints_.q.size()); }
  int num_muscles() const { return static_cast<int>(forces_.size()); }

  const ExprVector& q() const { return joints_.q; }
  const ExprVector& qd() const { return joints_.qd; }
  const ExprVector& qdd() const { return joints_.qdd; }
  const ExprVector& qddd() const { return joints_.qddd; }
  const models::JointSymbols& joints() const { return joints_; }
  /// Muscle forces F (N) and their rates Ḟ (N/s); empty without muscles.
  const ExprVector& forces() const { return forces_; }
  /// The final time T (s) as a symbol, for a cost that is a function of T (the hyperbolic cost
  /// of time, costs/duration.cc): ReachingProblem makes it the free duration's variable
  /// (core::OcpSpec::final_time) or replaces it by the fixed duration.
  const Expr& final_time() const { return final_time_; }
  const ExprVector& force_rates() const { return force_rates_; }

  /// State s and control u of the node, in the transcription's order.
  ExprVector State() const;
  ExprVector Control() const;
  std::vector<std::string> StateNames() const;
  std::vector<std::string> ControlNames() const;

  /// Position and time derivatives of a named point (m, in the base frame). Throws
  /// std::invalid_argument naming the model's points for an unknown name.
  const models::PointMotion& Point(const std::string& name);
  /// τ = ID(q, q̇, q̈) (N m).
  const ExprVector& Torque();
  /// τ̇ (N m/s): with muscles d/dt (A(q) F) = A Ḟ + Ȧ F, which equals d/dt ID on the dynamics
  /// constraint A F = ID; without muscles ∂ID/∂(q, q̇, q̈) · (q̇, q̈, q⃛).
  const ExprVector& TorqueRate();
  /// Muscle torques A(q) F.
  const ExprVector& MuscleTorque();
  /// M(q), row-major.
  const std::vector<ExprVector>& MassMatrix();

 private:
  models::ArmModel model_;
  models::JointSymbols joints_;
  Expr final_time_ = Expr::Symbol("T_final_time");
  ExprVector forces_, force_rates_;
  std::map<std::string, models::PointMotion> points_;
  std::unique_ptr<ExprVector> torque_, torque_rate_, muscle_torque_;
  std::unique_ptr<std::vector<ExprVector>> mass_;
};

}  // namespace invoc::costs

#endif  // INVOC_COSTS_ARM_SYMBOLS_H_
