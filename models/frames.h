// Internal to models/: symbolic joint rotations and frame poses on Eigen matrices of Expr.
// Included only by .cc files (Eigen on Expr is heavy to compile).
#ifndef INVOC_MODELS_FRAMES_H_
#define INVOC_MODELS_FRAMES_H_

#include <vector>

#include "core/derivative.h"
#include "core/expr_eigen.h"
#include "models/arm_model.h"

namespace invoc::models::internal {

using core::Expr;
using core::ExprVector;
using core::Matrix3e;
using core::Vector3e;

/// Pose of a frame in B: x_B = R · x_F + p.
struct SymbolicPose {
  Matrix3e R;
  Vector3e p;
};

Matrix3e ToExpr(const Eigen::Matrix3d& m);
Vector3e ToExpr(const Eigen::Vector3d& v);

/// Rotation by θ about the constant unit axis u (Rodrigues): R = cθ I + sθ [u]× + (1 − cθ) u uᵀ,
/// with exact entries for coordinate axes (so that DH rows fold to the textbook matrices).
Matrix3e AxisRotation(const Eigen::Vector3d& u, const Expr& theta);

/// θ_i = q_i + offset_i for all joints: active joints take the entries of q in order, inactive
/// ones their fixed value. Throws std::invalid_argument if q.size() != model.dof().
ExprVector JointAngles(const ArmModel& model, const ExprVector& q);

/// Poses of every joint frame F_i in B (same order as model.joints).
std::vector<SymbolicPose> FramePoses(const ArmModel& model, const ExprVector& q);

}  // namespace invoc::models::internal

#endif  // INVOC_MODELS_FRAMES_H_
