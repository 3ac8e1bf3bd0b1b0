// The arm model: a serial chain of revolute joints with rigid bodies, named points, muscle pairs
// and limits. A plain value (numbers only); models/kinematics.h and models/dynamics.h build the
// symbolic quantities from it, dsl/model_loader.h reads it from YAML, models/urdf_import.h from URDF.
//
// Frames. B is the model's base frame. Joint i connects frame F_{i-1} (F_{-1} = B after the
// constant base transform T_base) to frame F_i:
//
//   F_i = F_{i-1} · T_pre_i · Rot(u_i, θ_i) · T_post_i,   θ_i = q_i + offset_i,
//
// with constant rigid transforms T_pre (the joint's origin in the parent frame) and T_post, and the
// unit axis u_i expressed in the frame F_{i-1}·T_pre_i. A standard DH row (a, d, α, offset) is
// T_pre = I, u = z, T_post = Trans_z(d) Trans_x(a) Rot_x(α), i.e. H = Rz(θ) Tz(d) Tx(a) Rx(α);
// an axis + origin joint (URDF style) is T_pre = origin, T_post = I. Bodies and points are
// attached to some F_i with constant coordinates in it.
#ifndef INVOC_MODELS_ARM_MODEL_H_
#define INVOC_MODELS_ARM_MODEL_H_

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace invoc::models {

/// A constant rigid transform: x_parent = rotation · x_child + translation.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  RigidTransform operator*(const RigidTransform& o) const {
    return {rotation * o.rotation, rotation * o.translation + translation};
  }
  /// Standard DH link transform without the joint rotation: Trans_z(d) Trans_x(a) Rot_x(α).
  static RigidTransform DhPost(double a, double d, double alpha);
  /// Roll-pitch-yaw (URDF convention): R = Rz(yaw) Ry(pitch) Rx(roll).
  static RigidTransform FromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
};

/// The most joints, and active joints, a model may have — a model file's as a URDF's chain. Each
/// costs symbolic work, steeply (kinematics and dynamics are expressions in all joints above a
/// point): a transfer's set-up took 2 s and 160 MB for 8 active joints, 5 s and 300 MB for 12,
/// 14 s and 1.1 GB for 16, more than 2 minutes and 4 GB for 32 (docs/robustness.md, "URDF
/// robots"). Arms have 4-7 active joints, a humanoid's torso-to-hand chain about 10.
inline constexpr int kMaxModelJoints = 32;
inline constexpr int kMaxActiveJoints = 12;

/// A revolute joint. An inactive joint is held at `fixed_value` (rad) and has no coordinate.
/// The value of an absent joint limit: infinity, the core's (core::kInf) — not Ipopt's 1e19.
inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

struct Joint {
  std::string name;
  RigidTransform pre;                                  ///< T_pre: joint origin in F_{i-1}
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< u, unit, in F_{i-1}·T_pre
  RigidTransform post;                                 ///< T_post (DH: Tz(d) Tx(a) Rx(α))
  double offset = 0.0;                                 ///< θ = q + offset (rad)
  bool active = true;
  double fixed_value = 0.0;                            ///< q of an inactive joint (rad)
  // No limit is ±infinity (kNoLimit, as every bound in the core); only solvers/ translates it
  // to Ipopt's ±1e19 convention.
  double lower = -kNoLimit, upper = kNoLimit;          ///< range of q (rad)
  double velocity_limit = kNoLimit;                    ///< |q̇| bound (rad/s)
  double torque_limit = kNoLimit;                      ///< |τ| bound (N m)
  /// True when the row came from DH parameters (for the summary only).
  bool from_dh = false;
};

/// A rigid body attached to frame F_joint: mass m (kg), centre of mass c (m, in F_joint) and the
/// inertia tensor I_c (kg m²) about c with axes parallel to F_joint.
struct Body {
  std::string name;
  int joint = 0;  ///< index into ArmModel::joints
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// A named point fixed in frame F_joint (joint = −1: the base frame B).
struct Point {
  std::string name;
  int joint = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in F_joint
};

/// One antagonistic muscle pair with a signed net force F (N). Its moment arm about active joint
/// k is the polynomial r_k(q_k) = Σ_p coefficients[k][p] q_k^p (m); a constant arm has one
/// coefficient, an absent one none. τ = A(q) F with A(k, j) = r_k of pair j.
struct MusclePair {
  std::string name;
  std::vector<std::vector<double>> moment_arms;  ///< one row per active joint
};

/// A serial arm. `parameters` are the named values the model file was evaluated with (for
/// reporting; changing them here changes nothing — reload with overrides instead).
struct ArmModel {
  std::string name;
  std::string source;  ///< file it came from, if any
  RigidTransform base;  ///< T_base: F_{-1} in B
  std::vector<Joint> joints;
  std::vector<Body> bodies;
  std::vector<Point> points;
  std::vector<MusclePair> muscles;
  /// ε of ε‖F‖², as the model file declares it: printed in the summary; the solves take ε from
  /// the problem file's `regularization` (docs/models.md, "muscles").
  double muscle_regularization = 0.0;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in B (m/s²)
  std::map<std::string, double> parameters;
  /// The model file's `transfer:` block (docs/models.md): what a transfer onto this arm as a
  /// robot assumes where the transfer file does not say. `start_q`: the start posture (rad,
  /// active joints; empty: the joint zero clamped into the ranges). `human_rotation`: R_BH from
  /// the human-arm frame to this base frame, the rotation of `source: icub:` (identity: none).
  struct TransferDefaults {
    std::vector<double> start_q;
    bool has_human_rotation = false;
    Eigen::Matrix3d human_rotation = Eigen::Matrix3d::Identity();
  } transfer;

  /// Number of active joints (the length of q).
  int dof() const;
  /// Indices into `joints` of the active joints, in order.
  std::vector<int> ActiveJoints() const;
  /// Names of the active joints.
  std::vector<std::string> ActiveJointNames() const;
  /// Index of a joint / point by name, or −1.
  int JointIndex(const std::string& name) const;
  int PointIndex(const std::string& name) const;
  /// Lower and upper bounds of q (active joints).
  std::vector<double> LowerLimits() const;
  std::vector<double> UpperLimits() const;
  /// Total mass (kg).
  double TotalMass() const;

  /// Checks the invariants the algorithms rely on (unit axes, orthonormal rotations, positive
  /// masses, symmetric positive semidefinite inertias, indices in range, moment-arm rows of dof()
  /// entries, unique names). Throws std::invalid_argument naming the offending item.
  void Validate() const;

  /// Human-readable summary (joints, limits, masses, points, muscles).
  std::string Summary() const;
};

}  // namespace invoc::models

#endif  // INVOC_MODELS_ARM_MODEL_H_
