#include "problems/robot_source.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "models/inverse_kinematics.h"
#include "problems/trajectory_csv.h"

namespace invoc::problems {
namespace {

std::string Vec(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f)", p.x(), p.y(), p.z());
  return buf;
}

Eigen::Matrix3d AxisAngle(const Eigen::Vector3d& u, double theta) {
  return Eigen::AngleAxisd(theta, u.normalized()).toRotationMatrix();
}

/// Numeric forward kinematics: the frame F_i of every joint and the axis line (point, direction)
/// of every joint, in B (models/arm_model.h, "Frames").
struct Frames {
  std::vector<models::RigidTransform> frame;
  std::vector<Eigen::Vector3d> axis_point, axis_dir;
};

Frames ComputeFrames(const models::ArmModel& model, const std::vector<double>& q) {
  Frames f;
  models::RigidTransform parent = model.base;
  int a = 0;
  for (const models::Joint& j : model.joints) {
    const double qi = j.active ? q.at(a++) : j.fixed_value;
    const models::RigidTransform at = parent * j.pre;
    f.axis_point.push_back(at.translation);
    f.axis_dir.push_back((at.rotation * j.axis).normalized());
    models::RigidTransform rot;
    rot.rotation = AxisAngle(j.axis, qi + j.offset);
    parent = at * rot * j.post;
    f.frame.push_back(parent);
  }
  return f;
}

Eigen::Vector3d PointIn(const models::ArmModel& model, const Frames& f, const std::string& name) {
  const int i = model.PointIndex(name);
  if (i < 0) throw std::invalid_argument("model " + model.name + " has no point '" + name + "'");
  const models::Point& p = model.points[i];
  if (p.joint < 0) return model.base.rotation * p.position + model.base.translation;
  const models::RigidTransform& F = f.frame[p.joint];
  return F.rotation * p.position + F.translation;
}

std::vector<double> ClampedZero(const models::ArmModel& model) {
  std::vector<double> q(model.dof(), 0.0);
  const auto lo = model.LowerLimits(), hi = model.UpperLimits();
  for (int i = 0; i < model.dof(); ++i) q[i] = std::min(std::max(0.0, lo[i]), hi[i]);
  return q;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Eigen::Vector3d ShoulderCentre(const models::ArmModel& model, const std::vector<double>& q) {
  if (model.dof() < 2)
    throw std::invalid_argument("model " + model.name +
                                " has fewer than two active joints: no shoulder centre");
  const Frames f = ComputeFrames(model, q);
  const std::vector<int> active = model.ActiveJoints();
  // min_x Σᵢ |(I − dᵢdᵢᵀ)(x − oᵢ)|²  ⇔  (Σ Pᵢ) x = Σ Pᵢ oᵢ, Pᵢ = I − dᵢdᵢᵀ.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int k = 0; k < std::min(3, model.dof()); ++k) {
    const int j = active[k];
    const Eigen::Matrix3d P =
        Eigen::Matrix3d::Identity() - f.axis_dir[j] * f.axis_dir[j].transpose();
    A += P;
    b += P * f.axis_point[j];
  }
  // Parallel axes leave a line of solutions; the least-norm one is as good as any.
  return A.completeOrthogonalDecomposition().solve(b);
}

double ArmReach(const models::ArmModel& model, const std::vector<double>& q_in,
                const std::string& hand_point) {
  if (model.PointIndex("elbow") < 0 || model.PointIndex(hand_point) < 0)
    throw std::invalid_argument("model " + model.name + " needs points 'elbow' and '" +
                                hand_point + "' to compute its reach; give the scale instead");
  const std::vector<double> q = q_in.empty() ? ClampedZero(model) : q_in;
  const Frames f = ComputeFrames(model, q);
  const Eigen::Vector3d c = ShoulderCentre(model, q);
  const Eigen::Vector3d e = PointIn(model, f, "elbow"), h = PointIn(model, f, hand_point);
  return (e - c).norm() + (h - e).norm();
}

std::vector<double> DefaultStartPosture(const models::ArmModel& model) {
  // The model file's transfer.start_q (the iCub arm's: models/data/icub-arm.yaml), while it has
  // one angle per active joint (a file whose `active` flags were changed has not).
  if (!model.transfer.start_q.empty() &&
      static_cast<int>(model.transfer.start_q.size()) == model.dof())
    return model.transfer.start_q;
  return ClampedZero(model);
}

void ReadHumanPath(const std::string& path, HumanReach* reach) {
  // The human reach is a trajectory.csv (hand_x.. or x,y,z; t optional): the shared reader
  // locates every error as FILE:LINE; here it is placed at the source key it came from.
  Trajectory trajectory;
  try {
    trajectory = ReadTrajectoryCsv(path);
  } catch (const DataError& e) {
    throw RobotSourceError("human.file", e.what());
  }
  if (trajectory.hand.size() < 2)
    throw RobotSourceError("human.file", path + ": expected at least two rows of positions");
  reach->t = std::move(trajectory.t);
  reach->path.clear();
  for (const Point3& p : trajectory.hand) reach->path.emplace_back(p[0], p[1], p[2]);
}

RobotTask ResolveRobotTask(const models::ArmModel& model, const RobotSourceOptions& options,
                           double human_reach) {
  RobotTask task;
  const int n = model.dof();
  const auto lo = model.LowerLimits(), hi = model.UpperLimits();
  const auto names = model.ActiveJointNames();
  if (model.PointIndex(options.point) < 0)
    throw RobotSourceError("point", "model " + model.name + " has no point '" + options.point +
                                        "'");

  // Start posture.
  task.start_q = options.start_q.empty() ? DefaultStartPosture(model) : options.start_q;
  if (static_cast<int>(task.start_q.size()) != n) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
    throw RobotSourceError("start_q", "start_q: expected " + std::to_string(n) +
                                          " joint angles (model " + model.name + ": " + list +
                                          "), got " + std::to_string(task.start_q.size()));
  }
  const Frames f0 = ComputeFrames(model, task.start_q);
  task.shoulder = ShoulderCentre(model, task.start_q);
  try {
    task.robot_reach = ArmReach(model, task.start_q, options.point);
  } catch (const std::invalid_argument&) {
    task.robot_reach = 0.0;  // no elbow point: no workspace check, scale must be given
  }

  const models::InverseKinematics ik(model, {options.point});
  auto solve_ik = [&](const Eigen::Vector3d& target, const std::vector<double>& seed) {
    models::IkOptions o;
    o.initial_guess = seed;
    return ik.Solve({target}, o);
  };
  // Checks a hand position against the workspace and the joint ranges; returns the posture.
  auto reachable = [&](const Eigen::Vector3d& p, const std::string& key, const std::string& what,
                       const std::vector<double>& seed, double* error) {
    const double dist = (p - task.shoulder).norm();
    if (task.robot_reach > 0.0 && dist > task.robot_reach + 1e-9) {
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "%s: %s %s m is outside the workspace of %s: %.1f mm from the shoulder "
                    "centre %s m, beyond the arm's reach of %.1f mm",
                    key.c_str(), what.c_str(), Vec(p).c_str(), model.name.c_str(), 1e3 * dist,
                    Vec(task.shoulder).c_str(), 1e3 * task.robot_reach);
      throw RobotSourceError(key, buf);
    }
    const models::IkResult r = solve_ik(p, seed);
    // 0.1 mm, as formulation/reaching_ik.h: far above the IK's accuracy, below any tracking error.
    if (r.rms_error > 1e-4) {
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "%s: %s %s m is unreachable for %s within its joint limits (the closest "
                    "reachable point is %.1f mm away)",
                    key.c_str(), what.c_str(), Vec(p).c_str(), model.name.c_str(),
                    1e3 * r.rms_error);
      throw RobotSourceError(key, buf);
    }
    if (error) *error = r.rms_error;
    return r.q;
  };

  if (options.start && options.start_q.empty()) {
    // A start hand position without a posture: the posture by inverse kinematics.
    task.start_q = reachable(*options.start, "start", "start hand position",
                             DefaultStartPosture(model), nullptr);
  }
  for (int i = 0; i < n; ++i) {
    if (task.start_q[i] < lo[i] - 1e-12 || task.start_q[i] > hi[i] + 1e-12) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "start_q: joint %s at %.2f deg is outside its range [%.2f, %.2f] deg",
                    names[i].c_str(), task.start_q[i] * 180 / kPi, lo[i] * 180 / kPi,
                    hi[i] * 180 / kPi);
      throw RobotSourceError("start_q", buf);
    }
  }
  task.shoulder = ShoulderCentre(model, task.start_q);
  task.start = PointIn(model, ComputeFrames(model, task.start_q), options.point);
  (void)f0;
  if (options.start && !options.start_q.empty() && (task.start - *options.start).norm() > 1e-4) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "start: the hand of start_q is at %s m, %.1f mm from the given start; give one "
                  "of them",
                  Vec(task.start).c_str(), 1e3 * (task.start - *options.start).norm());
    throw RobotSourceError("start", buf);
  }

  task.rotation = options.rotation;
  task.human_duration = options.human_duration;
  if (options.goal) {
    task.goal = *options.goal;
  } else if (options.human) {
    HumanReach h = *options.human;
    if (!h.file.empty() && h.path.empty()) ReadHumanPath(h.file, &h);
    task.mapped = true;
    task.human_path = h.path;
    if (task.human_path.empty()) {
      if (!h.start || !h.goal)
        throw RobotSourceError("human", "human: give a recording (file) or both start and goal");
      task.human_path = {*h.start, *h.goal};
    }
    if (h.start) task.human_path.front() = *h.start;
    if (h.goal) task.human_path.back() = *h.goal;
    if (!task.human_duration && h.t.size() >= 2) task.human_duration = h.t.back() - h.t.front();
    const Eigen::Vector3d p0 = task.human_path.front(), p1 = task.human_path.back();
    task.human_reach = h.reach > 0.0 ? h.reach : human_reach;
    if (options.scale) {
      task.scale = *options.scale;
    } else {
      if (!(task.robot_reach > 0.0) || !(task.human_reach > 0.0))
        throw RobotSourceError("scale",
                               "scale: cannot derive the default scale (robot reach / human "
                               "reach) for these models; give `scale`");
      task.scale = task.robot_reach / task.human_reach;
    }
    task.offset = options.offset ? *options.offset : Eigen::Vector3d(task.start - task.scale * task.rotation * p0);
    for (const Eigen::Vector3d& p : task.human_path)
      task.human_path_mapped.push_back(task.offset + task.scale * task.rotation * p);
    task.goal = task.offset + task.scale * task.rotation * p1;
    if (options.offset) {
      const Eigen::Vector3d mapped_start = task.human_path_mapped.front();
      if ((mapped_start - task.start).norm() > 1e-4) {
        // An explicit offset moves the start: the robot starts where the map puts the human start.
        task.start_q = reachable(mapped_start, "offset", "mapped human start", task.start_q,
                                 nullptr);
        task.start = PointIn(model, ComputeFrames(model, task.start_q), options.point);
      }
    }
  } else {
    throw RobotSourceError("goal", "give the robot's goal (goal: [x, y, z]) or a human reach "
                                   "to map (human: ...)");
  }
  const std::string goal_key = options.goal ? "goal" : "human";
  const std::string what = options.goal ? "goal hand position" : "mapped human goal";
  task.goal_q = reachable(task.goal, goal_key, what, task.start_q, &task.goal_ik_error);
  return task;
}

models::ArmModel ShrinkJointRanges(const models::ArmModel& model, double margin) {
  models::ArmModel out = model;
  for (models::Joint& j : out.joints) {
    if (!j.active || !std::isfinite(j.lower) || !std::isfinite(j.upper)) continue;
    if (j.upper - j.lower <= 2 * margin) continue;
    j.lower += margin;
    j.upper -= margin;
  }
  return out;
}

}  // namespace invoc::problems
