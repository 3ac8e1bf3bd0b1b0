#include "models/urdf_import.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace invoc::models {
namespace {

Eigen::Matrix3d ToMatrix(const urdf::Rotation& r) {
  const double x = r.x, y = r.y, z = r.z, w = r.w;
  Eigen::Matrix3d m;
  m << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
      2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),  //
      2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  return m;
}

RigidTransform ToTransform(const urdf::Pose& p) {
  return {ToMatrix(p.rotation), Eigen::Vector3d(p.position.x, p.position.y, p.position.z)};
}

}  // namespace

ArmModel ImportUrdf(const std::string& urdf_xml, const UrdfImportOptions& options) {
  const urdf::ModelInterfaceSharedPtr robot = urdf::parseURDF(urdf_xml);
  if (!robot) throw std::invalid_argument("URDF: could not parse the robot description");
  auto link = [&](const std::string& n) {
    urdf::LinkConstSharedPtr l = robot->getLink(n);
    if (!l) throw std::invalid_argument("URDF: no link '" + n + "' in robot '" + robot->getName() + "'");
    return l;
  };
  link(options.base_link);
  // Walk up from the tip to the base.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = link(options.tip_link); l->name != options.base_link;) {
    if (!l->parent_joint)
      throw std::invalid_argument("URDF: link '" + options.tip_link + "' is not below link '" +
                                  options.base_link + "'");
    chain.push_back(l->parent_joint);
    l = link(l->parent_joint->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());
  if (chain.empty()) throw std::invalid_argument("URDF: the chain from base to tip has no joints");

  ArmModel m;
  m.name = options.name.empty() ? robot->getName() : options.name;
  m.gravity = options.gravity;
  for (const auto& uj : chain) {
    Joint j;
    j.name = uj->name;
    j.pre = ToTransform(uj->parent_to_joint_origin_transform);
    switch (uj->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: {
        const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!(axis.norm() > 1e-12))
          throw std::invalid_argument("URDF: joint '" + uj->name + "' has a zero axis");
        j.axis = axis.normalized();
        if (uj->type == urdf::Joint::REVOLUTE && uj->limits) {
          j.lower = uj->limits->lower;
          j.upper = uj->limits->upper;
        }
        if (uj->limits && uj->limits->velocity > 0) j.velocity_limit = uj->limits->velocity;
        if (uj->limits && uj->limits->effort > 0) j.torque_limit = uj->limits->effort;
        break;
      }
      case urdf::Joint::FIXED:
        j.active = false;
        j.lower = j.upper = 0.0;
        break;
      default:
        throw std::invalid_argument("URDF: joint '" + uj->name +
                                    "' is not revolute, continuous or fixed");
    }
    m.joints.push_back(j);
    const urdf::LinkConstSharedPtr child = link(uj->child_link_name);
    if (child->inertial && child->inertial->mass > 0) {
      const urdf::Inertial& in = *child->inertial;
      Body b;
      b.name = child->name;
      b.joint = static_cast<int>(m.joints.size()) - 1;
      b.mass = in.mass;
      const RigidTransform t = ToTransform(in.origin);
      b.com = t.translation;
      Eigen::Matrix3d i;
      i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      b.inertia = t.rotation * i * t.rotation.transpose();
      m.bodies.push_back(b);
    }
  }
  auto frame_of = [&](const std::string& link_name) {
    if (link_name == options.base_link) return -1;
    for (std::size_t k = 0; k < chain.size(); ++k)
      if (chain[k]->child_link_name == link_name) return static_cast<int>(k);
    throw std::invalid_argument("URDF: point link '" + link_name + "' is not on the chain");
  };
  if (options.points.empty()) {
    m.points.push_back({"hand", frame_of(options.tip_link), Eigen::Vector3d::Zero()});
  } else {
    for (const auto& p : options.points) m.points.push_back({p.name, frame_of(p.link), p.position});
  }
  m.Validate();
  return m;
}

ArmModel ImportUrdfFile(const std::string& path, const UrdfImportOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("URDF: cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  ArmModel m = ImportUrdf(ss.str(), options);
  m.source = path;
  return m;
}

}  // namespace invoc::models
