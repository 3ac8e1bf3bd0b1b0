// Symbolic rigid-body dynamics of an ArmModel:
//
//   τ = ID(q, q̇, q̈) = M(q) q̈ + b(q, q̇),   b = C(q, q̇) q̇ + g(q),
//
// all over the active joints (inactive joints are rigid at their fixed value), and muscle torques
// τ_m = A(q) F. ID is the recursive Newton–Euler algorithm (Craig's formulation, outward velocity /
// acceleration pass and inward force pass in the moving joint frames); M comes independently from
// the body Jacobians, M = Σ_b m_b J_vbᵀ J_vb + J_ωbᵀ I_b J_ωb (all in B), so that ID = M q̈ + b is a
// real cross-check.
#ifndef INVOC_MODELS_DYNAMICS_H_
#define INVOC_MODELS_DYNAMICS_H_

#include <vector>

#include "core/derivative.h"
#include "models/arm_model.h"

namespace invoc::models {

/// Joint torques (N m) τ = ID(q, q̇, q̈), one per active joint, with the model's gravity.
/// `with_gravity = false` drops g(q) (used for M and C alone).
core::ExprVector InverseDynamics(const ArmModel& model, const core::ExprVector& q,
                                 const core::ExprVector& qd, const core::ExprVector& qdd,
                                 bool with_gravity = true);

/// Joint-space mass matrix M(q) (kg m²), row-major dof × dof, from the body Jacobians.
std::vector<core::ExprVector> MassMatrix(const ArmModel& model, const core::ExprVector& q);

/// Bias torques b(q, q̇) = C(q, q̇) q̇ + g(q) = ID(q, q̇, 0).
core::ExprVector BiasTorques(const ArmModel& model, const core::ExprVector& q,
                             const core::ExprVector& qd);

/// Moment-arm matrix A(q) (m): dof rows, one column per muscle pair.
std::vector<core::ExprVector> MomentArmMatrix(const ArmModel& model, const core::ExprVector& q);

/// Muscle torques τ_m = A(q) F (N m); F has one signed net force (N) per muscle pair.
core::ExprVector MuscleTorques(const ArmModel& model, const core::ExprVector& q,
                               const core::ExprVector& forces);

}  // namespace invoc::models

#endif  // INVOC_MODELS_DYNAMICS_H_
