// The robot problem source (`source: robot:` / `icub:`): where a transferred reach starts and
// ends on the robot, and the map that takes a human recording into the robot's workspace.
//
// A human reach (start p_H0, goal p_H1, in the human model's base frame H) is mapped into the
// robot's base frame B by a similarity without shear,
//
//   p_B = o + s · R_BH · p_H,
//
// with R_BH the rotation between the frames (identity by default; `icub:` defaults to
// diag(−1, −1, 1): the human-arm frame is x forward, y left, z up, the iCub root frame x backward,
// y right, z up), s the scale and o the offset. Defaults, as in the paper ("the human start and
// goal positions were scaled down to fit the robot"):
//
//   s = reach_robot / reach_human,      o = p_B(q_start) − s · R_BH · p_H0,
//
// i.e. the mapped human start is the hand position of the robot's start posture q_start, and the
// displacement start → goal keeps its direction and is scaled by the ratio of arm lengths. The
// reach of an arm is |p_elbow − c_shoulder| + |p_hand − p_elbow| (independent of q), c_shoulder the
// least-squares meeting point of the axes of the first three active joints (the centre of a
// spherical shoulder). Everything here is plain values; dsl/ parses the YAML into
// RobotSourceOptions, this file knows no YAML and no solver.
#ifndef INVOC_PROBLEMS_ROBOT_SOURCE_H_
#define INVOC_PROBLEMS_ROBOT_SOURCE_H_

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/arm_model.h"

namespace invoc::problems {

/// A human reach as the source gives it: a recording's hand path, or start and goal alone.
struct HumanReach {
  std::string file;                  ///< trajectory CSV (t, hand_x.. or x..), "" if not used
  std::vector<double> t;             ///< s (from the file; empty if it has no `t` column)
  std::vector<Eigen::Vector3d> path; ///< hand positions (m, frame H); from `file` or {start, goal}
  std::optional<Eigen::Vector3d> start, goal;  ///< given: override the path's first / last point
  double reach = 0.0;                ///< human arm reach (m); 0: the caller computes it
};

/// The robot source's options (docs/dsl.md, `source.robot`).
struct RobotSourceOptions {
  std::string kind = "robot";           ///< "robot" or "icub"
  std::vector<double> start_q;          ///< robot start posture (rad); empty: DefaultStartPosture
  std::optional<Eigen::Vector3d> start; ///< robot start hand position (m, B), direct
  std::optional<Eigen::Vector3d> goal;  ///< robot goal hand position (m, B), direct
  std::optional<HumanReach> human;      ///< mapped from a human reach when no direct goal
  std::optional<double> scale;          ///< s; nullopt: reach_robot / reach_human
  std::optional<Eigen::Vector3d> offset;  ///< o; nullopt: mapped start = p_B(start posture)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_BH
  std::optional<double> human_duration;  ///< s; from the recording's `t` when absent
  std::string point = "hand";            ///< the robot's end-effector point
};

/// A user error in the source, with the option it concerns (a key below `source.<kind>`:
/// "start_q", "start", "goal", "human", "human.file", "scale", ...), so that dsl/app can place it.
class RobotSourceError : public std::invalid_argument {
 public:
  RobotSourceError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// The resolved robot task: start posture, start and goal hand positions, the goal posture found
/// by inverse kinematics (within the joint limits), the map, and the human path in B.
struct RobotTask {
  std::vector<double> start_q, goal_q;   ///< rad
  Eigen::Vector3d start, goal;           ///< m, B (start = p_B(start_q))
  double scale = 1.0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  bool mapped = false;                   ///< true when start/goal came from a human reach
  double robot_reach = 0.0, human_reach = 0.0;  ///< m (0 where not computed)
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  ///< robot c_shoulder (m, B)
  std::vector<Eigen::Vector3d> human_path;        ///< human hand path (m, frame H), as recorded
  std::vector<Eigen::Vector3d> human_path_mapped; ///< the same mapped into B
  std::optional<double> human_duration;           ///< s
  double goal_ik_error = 0.0;                     ///< m, residual of the goal IK
};

/// c_shoulder of `model` at posture q (m, base frame): the point nearest, in least squares, to the
/// lines of the first min(3, dof) active joint axes. Throws std::invalid_argument for dof < 2.
Eigen::Vector3d ShoulderCentre(const models::ArmModel& model, const std::vector<double>& q);

/// The arm's reach |p_elbow − c_shoulder| + |p_hand − p_elbow| (m) at posture q (the zero of
/// the active joints clamped into their ranges when q is empty). Throws std::invalid_argument
/// when the model has no point `elbow` or `hand_point`.
double ArmReach(const models::ArmModel& model, const std::vector<double>& q = {},
                const std::string& hand_point = "hand");

/// A start posture for reaching: the model file's `transfer.start_q` where it has one (the iCub
/// arm's (−30°, 30°, 0°, 45°) of shoulder pitch, roll, yaw and elbow, the forearm in front of the
/// body), else the model's joint zero clamped into each range.
std::vector<double> DefaultStartPosture(const models::ArmModel& model);

/// Reads the hand path (and `t`, where present) of a trajectory CSV: a header row with
/// `hand_x,hand_y,hand_z` or `x,y,z`. RobotSourceError("human.file", "FILE:LINE: ...") for a
/// missing column, a bad value, or fewer than two rows.
void ReadHumanPath(const std::string& path, HumanReach* reach);

/// Resolves start, goal and the map against the robot `model` (whose joint ranges are the ones
/// the OCP will use). Checks that the start posture lies within the ranges and that the goal is
/// inside the workspace (|goal − c_shoulder| ≤ reach) and reachable within the joint ranges
/// (inverse kinematics seeded at the start posture, residual ≤ 0.1 mm, formulation/reaching_ik.h); each
/// failure is a RobotSourceError naming the option and, for the goal, the distance by which it is
/// missed. `human_reach` is used when the options' human reach is 0 and no scale is given.
RobotTask ResolveRobotTask(const models::ArmModel& model, const RobotSourceOptions& options,
                           double human_reach = 0.0);

/// `model` with each active joint's range shrunk by `margin` (rad) at both ends (ranges narrower
/// than 2·margin are left as they are).
models::ArmModel ShrinkJointRanges(const models::ArmModel& model, double margin);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_ROBOT_SOURCE_H_
