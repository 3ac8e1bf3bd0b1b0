// URDF → ArmModel: the serial chain from a base link to a tip link of a robot description
// (liburdfdom). Each URDF joint on the chain becomes a Joint with T_pre = its <origin> and its
// <axis> (T_post = I), so F_i is the child link's frame; revolute and continuous joints are
// active, fixed joints become inactive joints held at 0. Each child link's <inertial> becomes a
// Body on that joint: COM = inertial origin, inertia rotated into the link frame (R I Rᵀ). The base
// link's own inertia is ignored (it does not move).
#ifndef INVOC_MODELS_URDF_IMPORT_H_
#define INVOC_MODELS_URDF_IMPORT_H_

#include <string>
#include <vector>

#include "models/arm_model.h"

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
  std::string name;  ///< model name; default: the URDF robot name
};

/// Parses URDF XML text. Throws std::invalid_argument for unparsable XML, unknown links, a tip
/// not below the base, or prismatic/floating/planar joints on the chain.
ArmModel ImportUrdf(const std::string& urdf_xml, const UrdfImportOptions& options);
/// Reads and imports a URDF file.
ArmModel ImportUrdfFile(const std::string& path, const UrdfImportOptions& options);

}  // namespace invoc::models

#endif  // INVOC_MODELS_URDF_IMPORT_H_
