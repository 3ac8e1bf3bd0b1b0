#include "dsl/model_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <Eigen/LU>
#include <yaml-cpp/yaml.h>

#include "dsl/scalar_expression.h"
#include "dsl/yaml_error.h"
#include "problems/path_checks.h"

#include "dsl/model_catalog.h"

#ifndef INVOC_MODEL_DIR
#define INVOC_MODEL_DIR "models/data"
#endif

namespace invoc::dsl {
namespace {

using models::ArmModel;

// Schema: allowed keys per map.
const std::vector<std::string> kTopKeys = {"name",   "description", "parameters", "gravity",
                                           "base",   "joints",      "bodies",     "points",
                                           "muscles",   "transfer"};
const std::vector<std::string> kTransferKeys = {"start_q", "human_rotation"};
const std::vector<std::string> kBaseKeys = {"position", "rotation", "rpy"};
const std::vector<std::string> kJointKeys = {"name",  "dh",    "axis",     "origin",
                                             "rpy",   "offset", "active",  "value",
                                             "lower", "upper",  "velocity", "torque"};
const std::vector<std::string> kDhKeys = {"a", "d", "alpha", "offset"};
const std::vector<std::string> kBodyKeys = {"name", "joint", "mass", "com", "inertia"};
const std::vector<std::string> kPointKeys = {"name", "joint", "position"};
const std::vector<std::string> kMusclesKeys = {"regularization", "pairs"};
const std::vector<std::string> kPairKeys = {"name", "role", "moment_arms"};

class ModelParser {
 public:
  ModelParser(std::string file, const ParameterOverrides& overrides)
      : file_(std::move(file)), overrides_(overrides) {}

  ArmModel Parse(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) throw InputError(file_, 0, 0, "empty model file");
    CheckMapKeys(file_, root, "the model file", kTopKeys);
    ArmModel m;
    m.source = file_;
    m.name = String(RequireKey(file_, root, "the model file", "name"), "name");
    ParseParameters(root["parameters"]);
    m.parameters = vars_;
    if (root["gravity"]) m.gravity = Vec3(root["gravity"], "gravity");
    if (root["base"]) m.base = ParseBase(root["base"]);
    const YAML::Node joints = RequireKey(file_, root, "the model file", "joints");
    if (!joints.IsSequence() || joints.size() == 0)
      throw ErrorAt(file_, joints, "joints: expected a non-empty list");
    // Bounded before any symbolic work: each joint costs steeply more (models/arm_model.h).
    if (joints.size() > static_cast<std::size_t>(models::kMaxModelJoints))
      throw ErrorAt(file_, joints, "joints: " + std::to_string(joints.size()) +
                                       " joints, more than " +
                                       std::to_string(models::kMaxModelJoints) +
                                       " (the symbolic kinematics and dynamics grow steeply "
                                       "with the joints; an arm has 4-7)");
    for (std::size_t i = 0; i < joints.size(); ++i)
      m.joints.push_back(ParseJoint(joints[i], "joints[" + std::to_string(i) + "]", m));
    if (m.dof() > models::kMaxActiveJoints)
      throw ErrorAt(file_, joints, "joints: " + std::to_string(m.dof()) +
                                       " active joints, more than " +
                                       std::to_string(models::kMaxActiveJoints) +
                                       " (the symbolic kinematics and dynamics grow steeply "
                                       "with the active joints; hold some with active: false)");
    std::vector<std::string> joint_names;
    for (const auto& j : m.joints) joint_names.push_back(j.name);
    if (const YAML::Node bodies = root["bodies"]) {
      if (!bodies.IsSequence()) throw ErrorAt(file_, bodies, "bodies: expected a list");
      for (std::size_t i = 0; i < bodies.size(); ++i)
        m.bodies.push_back(ParseBody(bodies[i], "bodies[" + std::to_string(i) + "]", m));
    }
    if (const YAML::Node points = root["points"]) {
      if (!points.IsSequence()) throw ErrorAt(file_, points, "points: expected a list");
      std::set<std::string> seen;
      for (std::size_t i = 0; i < points.size(); ++i) {
        m.points.push_back(ParsePoint(points[i], "points[" + std::to_string(i) + "]", m));
        if (!seen.insert(m.points.back().name).second)
          throw ErrorAt(file_, points[i]["name"], "duplicate point name '" + m.points.back().name + "'");
      }
    }
    if (const YAML::Node muscles = root["muscles"]) ParseMuscles(muscles, &m);
    if (const YAML::Node t = root["transfer"]) ParseTransfer(t, &m);
    try {
      m.Validate();  // invariants not tied to one node (should not fire after the checks above)
    } catch (const std::invalid_argument& e) {
      throw ErrorAt(file_, root, e.what());
    }
    return m;
  }

 private:
  // --- scalars -------------------------------------------------------------------------------
  double Number(const YAML::Node& n, const std::string& where) {
    if (!n.IsScalar()) throw ErrorAt(file_, n, where + ": expected a number");
    const std::string text = n.Scalar();
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    const bool plain = !text.empty() && end == text.c_str() + text.size();
    try {
      if (!plain) v = EvaluateScalarExpression(text, vars_);
    } catch (const ExpressionError& e) {
      YAML::Mark mark = n.Mark();
      // Point into the expression when it sits on one line (plain or quoted scalar).
      if (mark.line >= 0 && n.Tag() != "!") mark.column += e.column();
      throw ErrorAt(file_, mark, where + ": expected a number or an expression: " + e.what());
    }
    // nan, inf, 1e999, 1/0, sqrt(-1): a non-finite value would only surface as a NaN in the
    // solver's first evaluation, far from its cause.
    if (!std::isfinite(v))
      throw ErrorAt(file_, n, where + ": '" + text + "' is not a finite number");
    return v;
  }
  std::string String(const YAML::Node& n, const std::string& where) {
    if (!n.IsScalar()) throw ErrorAt(file_, n, where + ": expected a string");
    return n.Scalar();
  }
  bool Bool(const YAML::Node& n, const std::string& where) {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
      throw ErrorAt(file_, n, where + ": expected true or false");
    return b;
  }
  std::vector<double> List(const YAML::Node& n, const std::string& where, std::size_t size) {
    if (!n.IsSequence() || n.size() != size)
      throw ErrorAt(file_, n, where + ": expected a list of " + std::to_string(size) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < size; ++i)
      out.push_back(Number(n[i], where + "[" + std::to_string(i) + "]"));
    return out;
  }
  Eigen::Vector3d Vec3(const YAML::Node& n, const std::string& where) {
    const auto v = List(n, where, 3);
    return {v[0], v[1], v[2]};
  }

  // --- sections ------------------------------------------------------------------------------
  void ParseParameters(const YAML::Node& p) {
    std::vector<std::string> names;
    if (p) {
      if (!p.IsMap()) throw ErrorAt(file_, p, "parameters: expected a map of name: value");
      for (const auto& kv : p) {
        const std::string name = kv.first.as<std::string>();
        names.push_back(name);
        auto it = overrides_.find(name);
        vars_[name] = it != overrides_.end() ? it->second : Number(kv.second, "parameters." + name);
      }
    }
    for (const auto& [name, value] : overrides_) {
      (void)value;
      if (!vars_.count(name))
        throw ErrorAt(file_, p, "unknown parameter '" + name + "' (override) for this model" +
                                    DidYouMean(name, names));
    }
  }

  /// The robot-side defaults of a transfer onto this arm (models::ArmModel::TransferDefaults).
  void ParseTransfer(const YAML::Node& t, ArmModel* m) {
    CheckMapKeys(file_, t, "transfer", kTransferKeys);
    if (const YAML::Node q = t["start_q"]) {
      // One angle per active joint; whether it lies in the ranges the transfer checks
      // (problems::ResolveRobotTask, at source.robot.start_q), as for a posture the file gives.
      m->transfer.start_q = List(q, "transfer.start_q", static_cast<std::size_t>(m->dof()));
    }
    if (const YAML::Node r = t["human_rotation"]) {
      if (!r.IsSequence() || r.size() != 3)
        throw ErrorAt(file_, r, "transfer.human_rotation: expected 3 rows of 3 numbers");
      Eigen::Matrix3d R;
      for (int i = 0; i < 3; ++i) {
        const auto row = List(r[i], "transfer.human_rotation[" + std::to_string(i) + "]", 3);
        for (int j = 0; j < 3; ++j) R(i, j) = row[j];
      }
      if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
        throw ErrorAt(file_, r, "transfer.human_rotation: not a rotation matrix (orthonormal, "
                                "det +1)");
      m->transfer.has_human_rotation = true;
      m->transfer.human_rotation = R;
    }
  }

  models::RigidTransform ParseBase(const YAML::Node& b) {
    CheckMapKeys(file_, b, "base", kBaseKeys);
    models::RigidTransform t;
    if (b["position"]) t.translation = Vec3(b["position"], "base.position");
    if (b["rotation"] && b["rpy"]) throw ErrorAt(file_, b, "base: give either 'rotation' or 'rpy'");
    if (b["rpy"]) t.rotation = models::RigidTransform::FromXyzRpy({0, 0, 0}, Vec3(b["rpy"], "base.rpy")).rotation;
    if (const YAML::Node r = b["rotation"]) {
      if (!r.IsSequence() || r.size() != 3)
        throw ErrorAt(file_, r, "base.rotation: expected 3 rows of 3 numbers");
      for (int i = 0; i < 3; ++i) {
        const auto row = List(r[i], "base.rotation[" + std::to_string(i) + "]", 3);
        for (int j = 0; j < 3; ++j) t.rotation(i, j) = row[j];
      }
      const Eigen::Matrix3d& m = t.rotation;
      if ((m * m.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || m.determinant() < 0)
        throw ErrorAt(file_, r, "base.rotation: not a rotation matrix (orthonormal, det +1)");
    }
    return t;
  }

  models::Joint ParseJoint(const YAML::Node& n, const std::string& where, const ArmModel& m) {
    CheckMapKeys(file_, n, where, kJointKeys);
    models::Joint j;
    j.name = String(RequireKey(file_, n, where, "name"), where + ".name");
    if (m.JointIndex(j.name) >= 0) throw ErrorAt(file_, n["name"], "duplicate joint name '" + j.name + "'");
    const std::string w = where + " (" + j.name + ")";
    if (n["dh"]) {
      for (const char* k : {"axis", "origin", "rpy"})
        if (n[k]) throw ErrorAt(file_, n[k], w + ": '" + k + "' cannot be combined with 'dh'");
      const YAML::Node dh = n["dh"];
      CheckMapKeys(file_, dh, w + ".dh", kDhKeys);
      const double a = Number(RequireKey(file_, dh, w + ".dh", "a"), w + ".dh.a");
      const double d = Number(RequireKey(file_, dh, w + ".dh", "d"), w + ".dh.d");
      const double alpha = Number(RequireKey(file_, dh, w + ".dh", "alpha"), w + ".dh.alpha");
      if (dh["offset"]) j.offset = Number(dh["offset"], w + ".dh.offset");
      if (n["offset"]) throw ErrorAt(file_, n["offset"], w + ": give the DH offset inside 'dh'");
      j.post = models::RigidTransform::DhPost(a, d, alpha);
      j.from_dh = true;
    } else {
      const YAML::Node ax = n["axis"];
      if (!ax) throw ErrorAt(file_, n, w + ": missing 'axis' (or 'dh')");
      const Eigen::Vector3d axis = Vec3(ax, w + ".axis");
      if (!(axis.norm() > 1e-12)) throw ErrorAt(file_, ax, w + ".axis: zero joint axis");
      j.axis = axis.normalized();
      Eigen::Vector3d origin = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
      if (n["origin"]) origin = Vec3(n["origin"], w + ".origin");
      if (n["rpy"]) rpy = Vec3(n["rpy"], w + ".rpy");
      j.pre = models::RigidTransform::FromXyzRpy(origin, rpy);
      if (n["offset"]) j.offset = Number(n["offset"], w + ".offset");
    }
    if (n["active"]) j.active = Bool(n["active"], w + ".active");
    if (n["value"]) {
      if (j.active) throw ErrorAt(file_, n["value"], w + ": 'value' is the angle of an inactive joint (active: false)");
      j.fixed_value = Number(n["value"], w + ".value");
    }
    if (n["lower"]) j.lower = Number(n["lower"], w + ".lower");
    if (n["upper"]) j.upper = Number(n["upper"], w + ".upper");
    if (j.lower > j.upper) throw ErrorAt(file_, n["lower"], w + ": lower limit above upper limit");
    if (n["velocity"]) {
      j.velocity_limit = Number(n["velocity"], w + ".velocity");
      if (!(j.velocity_limit > 0)) throw ErrorAt(file_, n["velocity"], w + ".velocity: must be positive");
    }
    if (n["torque"]) {
      j.torque_limit = Number(n["torque"], w + ".torque");
      if (!(j.torque_limit > 0)) throw ErrorAt(file_, n["torque"], w + ".torque: must be positive");
    }
    return j;
  }

  int JointRef(const YAML::Node& n, const std::string& where, const ArmModel& m, bool allow_base) {
    const std::string name = String(n, where);
    if (allow_base && name == "base") return -1;
    const int k = m.JointIndex(name);
    if (k < 0) {
      std::vector<std::string> names;
      for (const auto& j : m.joints) names.push_back(j.name);
      if (allow_base) names.push_back("base");
      throw ErrorAt(file_, n, where + ": unknown joint '" + name + "'" + DidYouMean(name, names));
    }
    return k;
  }

  models::Body ParseBody(const YAML::Node& n, const std::string& where, const ArmModel& m) {
    CheckMapKeys(file_, n, where, kBodyKeys);
    models::Body b;
    b.name = String(RequireKey(file_, n, where, "name"), where + ".name");
    const std::string w = where + " (" + b.name + ")";
    b.joint = JointRef(RequireKey(file_, n, w, "joint"), w + ".joint", m, false);
    const YAML::Node mass = RequireKey(file_, n, w, "mass");
    b.mass = Number(mass, w + ".mass");
    if (!(b.mass > 0)) throw ErrorAt(file_, mass, w + ".mass: must be positive, got " + std::to_string(b.mass));
    b.com = Vec3(RequireKey(file_, n, w, "com"), w + ".com");
    const YAML::Node in = RequireKey(file_, n, w, "inertia");
    if (!in.IsSequence() || (in.size() != 6 && in.size() != 3))
      throw ErrorAt(file_, in, w + ".inertia: expected [Ixx, Ixy, Ixz, Iyy, Iyz, Izz] or principal [Ixx, Iyy, Izz] (kg m^2, about the COM)");
    const auto v = List(in, w + ".inertia", in.size());
    if (v.size() == 3) {
      b.inertia = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
    } else {
      b.inertia << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    }
    models::ArmModel probe;  // reuse the invariant check for positive semidefiniteness
    probe.name = m.name;
    probe.joints.push_back(models::Joint{});
    models::Body pb = b;
    pb.joint = 0;
    probe.bodies.push_back(pb);
    try {
      probe.Validate();
    } catch (const std::invalid_argument& e) {
      throw ErrorAt(file_, in, w + ".inertia: not a physical inertia (positive semidefinite, principal moments satisfying the triangle inequality)");
    }
    return b;
  }

  models::Point ParsePoint(const YAML::Node& n, const std::string& where, const ArmModel& m) {
    CheckMapKeys(file_, n, where, kPointKeys);
    models::Point p;
    p.name = String(RequireKey(file_, n, where, "name"), where + ".name");
    const std::string w = where + " (" + p.name + ")";
    p.joint = JointRef(RequireKey(file_, n, w, "joint"), w + ".joint", m, true);
    if (n["position"]) p.position = Vec3(n["position"], w + ".position");
    return p;
  }

  void ParseMuscles(const YAML::Node& n, ArmModel* m) {
    CheckMapKeys(file_, n, "muscles", kMusclesKeys);
    if (n["regularization"]) {
      m->muscle_regularization = Number(n["regularization"], "muscles.regularization");
      if (m->muscle_regularization < 0)
        throw ErrorAt(file_, n["regularization"], "muscles.regularization: must be non-negative");
    }
    const YAML::Node pairs = RequireKey(file_, n, "muscles", "pairs");
    if (!pairs.IsSequence()) throw ErrorAt(file_, pairs, "muscles.pairs: expected a list");
    const std::size_t dof = static_cast<std::size_t>(m->dof());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string where = "muscles.pairs[" + std::to_string(i) + "]";
      const YAML::Node p = pairs[i];
      CheckMapKeys(file_, p, where, kPairKeys);
      models::MusclePair mp;
      mp.name = String(RequireKey(file_, p, where, "name"), where + ".name");
      const std::string w = where + " (" + mp.name + ")";
      const YAML::Node arms = RequireKey(file_, p, w, "moment_arms");
      if (!arms.IsSequence())
        throw ErrorAt(file_, arms, w + ".moment_arms: expected a list, one entry per active joint");
      if (arms.size() != dof)
        throw ErrorAt(file_, arms, w + ".moment_arms: " + std::to_string(arms.size()) +
                                       " entries, expected " + std::to_string(dof) +
                                       " (one per active joint)");
      for (std::size_t k = 0; k < dof; ++k) {
        const std::string wk = w + ".moment_arms[" + std::to_string(k) + "]";
        std::vector<double> coeffs;
        if (arms[k].IsSequence()) {  // polynomial c0 + c1 q + c2 q² + ... in this joint's angle
          for (std::size_t c = 0; c < arms[k].size(); ++c)
            coeffs.push_back(Number(arms[k][c], wk + "[" + std::to_string(c) + "]"));
        } else {
          const double c0 = Number(arms[k], wk);
          if (c0 != 0.0) coeffs.push_back(c0);
        }
        mp.moment_arms.push_back(coeffs);
      }
      m->muscles.push_back(mp);
    }
  }

  std::string file_;
  const ParameterOverrides& overrides_;
  std::map<std::string, double> vars_;
};

}  // namespace

std::string ModelDirectory() {
  const std::vector<std::string> path = ModelSearchPath();
  return path.empty() ? std::string(INVOC_MODEL_DIR) : path.front();
}

bool IsModelPath(const std::string& value) {
  auto ends_with = [&](const std::string& suffix) {
    return value.size() >= suffix.size() &&
           value.compare(value.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return value.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".urdf");
}

std::string ResolveModelPath(const std::string& value, const std::string& base_dir) {
  namespace fs = std::filesystem;
  if (IsModelPath(value)) {
    fs::path p(value);
    if (p.is_relative() && !base_dir.empty()) p = (fs::path(base_dir) / p).lexically_normal();
    if (problems::IsRegularFile(p)) return p.string();
    throw InputError(value, 0, 0,
                     problems::PathExists(p) ? "'" + p.string() + "' is not a regular file"
                                             : "no such model file '" + p.string() + "'");
  }
  std::vector<std::string> names;
  for (const std::string& folder : ModelSearchPath()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  if (!value.empty() && std::find(names.begin(), names.end(), value) != names.end()) {
    const std::string file = FindModelFile(value);
    if (!file.empty()) return file;
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(value, 0, 0,
                   "unknown model '" + value + "'" + DidYouMean(value, names) +
                       " (shipped models: " + list +
                       "; a model file needs a '/' or a .yaml/.urdf suffix, e.g. ./" + value +
                       ".yaml)");
}

models::ArmModel ParseModel(const std::string& yaml_text, const std::string& file_label,
                            const ParameterOverrides& overrides) {
  return ModelParser(file_label, overrides).Parse(LoadYamlString(yaml_text, file_label));
}

const std::vector<std::string>& ModelFileKeys() { return kTopKeys; }

models::ArmModel LoadModelFile(const std::string& path, const ParameterOverrides& overrides) {
  return ParseModelFile(path, LoadYamlFile(path), overrides);
}

models::ArmModel ParseModelFile(const std::string& path, const YAML::Node& root,
                                const ParameterOverrides& overrides) {
  return ModelParser(path, overrides).Parse(root);
}

std::string OverrideCulprit(const std::string& path, const ParameterOverrides& overrides) {
  const YAML::Node root = LoadYamlFile(path);
  for (const auto& kv : overrides) {
    try {
      ParseModelFile(path, root, {{kv.first, kv.second}});
    } catch (const InputError&) {
      return kv.first;
    }
  }
  return std::string();
}

models::ArmModel LoadModel(const std::string& name_or_path, const ParameterOverrides& overrides) {
  return LoadModelFile(ResolveModelPath(name_or_path), overrides);
}

}  // namespace invoc::dsl
