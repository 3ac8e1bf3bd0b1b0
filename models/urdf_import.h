// URDF → ArmModel: the serial chain from a base link to a tip link of a robot description
// (liburdfdom). Each URDF joint on the chain becomes a Joint with T_pre = its <origin> and its
// <axis> (T_post = I), so F_i is the child link's frame; revolute and continuous joints are
// active, fixed joints become inactive joints held at 0. Each child link's <inertial> becomes a
// Body on that joint: COM = inertial origin, inertia rotated into the link frame (R I Rᵀ). The base
// link's own inertia is ignored (it does not move).
//
// Hostile input (docs/robustness.md): the text is first scanned by models/xml_prescan.h
// (iteratively, in linear time: size, nesting depth, element and attribute counts), then the
// robot's graph is checked on that scan — each link defined once, each joint's parent and child
// links defined, no link the child of two joints, no cycle, one root, a tree at most
// max_tree_depth deep, a chain of at most max_chain_joints joints (max_active_joints of them
// revolute or continuous), finite numbers of sane
// magnitude — so that urdfdom, which recurses per nesting level and per level of the tree,
// sees only small, shallow trees. Every
// error is a std::invalid_argument (an XmlError) whose message starts with "FILE:LINE:COL: "
// where the place is in the file, "FILE: " otherwise.
#ifndef INVOC_MODELS_URDF_IMPORT_H_
#define INVOC_MODELS_URDF_IMPORT_H_

#include <string>
#include <vector>

#include "models/arm_model.h"
#include "models/xml_prescan.h"

namespace invoc::models {

struct UrdfImportOptions {
  std::string base_link;
  std::string tip_link;
  /// Named points {name, link, position in the link frame}; empty: one point "hand" at the tip
  /// link's origin.
  struct PointSpec {
    std::string name, link;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  std::vector<PointSpec> points;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in the base link's frame
  std::string name;                          ///< model name; default: the URDF robot name
  /// Joints on the chain from base to tip, fixed ones included, and the active ones among them.
  /// Each costs symbolic work (kinematics and dynamics are expressions in all joints above a
  /// point), steeply: a transfer's set-up took 2 s and 160 MB for 8 revolute joints, 5 s and
  /// 300 MB for 12 (or for 8 among 32), 14 s and 1.1 GB for 16, more than 2 minutes and 4 GB for
  /// 32. Robot arms have 4-7 active joints, a humanoid's torso-to-hand chain about 10.
  int max_chain_joints = kMaxModelJoints;
  int max_active_joints = kMaxActiveJoints;
  /// Levels of the whole link tree below its root: urdfdom recurses once per level.
  int max_tree_depth = 1000;
  XmlLimits xml;  ///< bounds of the text itself
};

/// Parses URDF XML text; `label` names it in messages. Throws std::invalid_argument (XmlError)
/// for unparsable or over-limit XML, a robot that is not a tree, unknown links, a tip not below
/// the base, prismatic/floating/planar joints on the chain, or numbers that are not finite.
ArmModel ImportUrdf(const std::string& urdf_xml, const UrdfImportOptions& options,
                    const std::string& label = "URDF");
/// Reads and imports a URDF file (a regular file of at most options.xml.max_bytes).
ArmModel ImportUrdfFile(const std::string& path, const UrdfImportOptions& options);

}  // namespace invoc::models

#endif  // INVOC_MODELS_URDF_IMPORT_H_
