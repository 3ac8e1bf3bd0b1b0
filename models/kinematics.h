// Symbolic forward kinematics of named points and their time derivatives.
//
// p_BP(q) is point P in the base frame B. Its time derivatives along a joint trajectory follow by
// the chain rule as functions of the node state: ṗ = ∂p/∂q · q̇, p̈ = ∂ṗ/∂(q, q̇) · (q̇, q̈),
// p⃛ = ∂p̈/∂(q, q̇, q̈) · (q̇, q̈, q⃛) (forward-mode directional derivatives, core/derivative.h).
#ifndef INVOC_MODELS_KINEMATICS_H_
#define INVOC_MODELS_KINEMATICS_H_

#include <string>

#include "core/derivative.h"
#include "models/arm_model.h"

namespace invoc::models {

using core::Expr;
using core::ExprVector;

/// Symbols for the node state of an arm with n active joints: q, q̇, q̈, q⃛ (named
/// "<prefix>q_<joint>", "<prefix>qd_<joint>", ...).
struct JointSymbols {
  ExprVector q, qd, qdd, qddd;
  static JointSymbols Create(const ArmModel& model, const std::string& prefix = "");
};

/// p_BP(q): position (m) of the named point in B; q are the active joint angles (rad).
/// Throws std::invalid_argument for an unknown point or a q of the wrong length.
ExprVector PointPosition(const ArmModel& model, const std::string& point, const ExprVector& q);

/// Positions of all named points, stacked [x0, y0, z0, x1, ...] in model.points order.
ExprVector AllPointPositions(const ArmModel& model, const ExprVector& q);

/// p_BP and its first three time derivatives (m, m/s, m/s², m/s³), each 3 expressions.
struct PointMotion {
  ExprVector position, velocity, acceleration, jerk;
};
PointMotion PointTimeDerivatives(const ArmModel& model, const std::string& point,
                                 const JointSymbols& s);

/// The k-th time derivative (k = 0…3) of any expressions f(q, q̇, q̈) along the node state:
/// d/dt f = ∂f/∂(q, q̇, q̈) · (q̇, q̈, q⃛). Used for p⃛ above and for τ̇ (torque change).
ExprVector TimeDerivative(const ExprVector& f, const JointSymbols& s);

}  // namespace invoc::models

#endif  // INVOC_MODELS_KINEMATICS_H_
