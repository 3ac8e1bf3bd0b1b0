#include "models/arm_model.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace invoc::models {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

void Fail(const std::string& model, const std::string& msg) {
  throw std::invalid_argument("model '" + model + "': " + msg);
}

bool IsRotation(const Eigen::Matrix3d& r) {
  return (r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
         std::abs(r.determinant() - 1.0) < 1e-9;
}

std::string Limit(double v, double scale) {
  if (!std::isfinite(v)) return "-";  // no limit
  std::ostringstream os;
  os << std::setprecision(6) << v * scale;
  return os.str();
}
}  // namespace

RigidTransform RigidTransform::DhPost(double a, double d, double alpha) {
  RigidTransform t;
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  t.rotation << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
  t.translation << a, 0, d;
  return t;
}

RigidTransform RigidTransform::FromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  auto rx = [](double a) {
    Eigen::Matrix3d r;
    r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return r;
  };
  auto ry = [](double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return r;
  };
  auto rz = [](double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return r;
  };
  return {rz(rpy.z()) * ry(rpy.y()) * rx(rpy.x()), xyz};
}

int ArmModel::dof() const {
  int n = 0;
  for (const Joint& j : joints) n += j.active ? 1 : 0;
  return n;
}

std::vector<int> ArmModel::ActiveJoints() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[i].active) out.push_back(i);
  return out;
}

std::vector<std::string> ArmModel::ActiveJointNames() const {
  std::vector<std::string> out;
  for (int i : ActiveJoints()) out.push_back(joints[i].name);
  return out;
}

int ArmModel::JointIndex(const std::string& n) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[i].name == n) return i;
  return -1;
}

int ArmModel::PointIndex(const std::string& n) const {
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (points[i].name == n) return i;
  return -1;
}

std::vector<double> ArmModel::LowerLimits() const {
  std::vector<double> out;
  for (int i : ActiveJoints()) out.push_back(joints[i].lower);
  return out;
}

std::vector<double> ArmModel::UpperLimits() const {
  std::vector<double> out;
  for (int i : ActiveJoints()) out.push_back(joints[i].upper);
  return out;
}

double ArmModel::TotalMass() const {
  double m = 0.0;
  for (const Body& b : bodies) m += b.mass;
  return m;
}

void ArmModel::Validate() const {
  if (joints.empty()) Fail(name, "has no joints");
  if (!IsRotation(base.rotation)) Fail(name, "base rotation is not a rotation matrix");
  std::set<std::string> names;
  for (const Joint& j : joints) {
    if (!names.insert(j.name).second) Fail(name, "duplicate joint name '" + j.name + "'");
    if (std::abs(j.axis.norm() - 1.0) > 1e-12) Fail(name, "joint '" + j.name + "': axis not unit");
    if (!IsRotation(j.pre.rotation) || !IsRotation(j.post.rotation))
      Fail(name, "joint '" + j.name + "': origin rotation is not a rotation matrix");
    if (j.lower > j.upper) Fail(name, "joint '" + j.name + "': lower limit above upper limit");
    if (j.velocity_limit <= 0 || j.torque_limit <= 0)
      Fail(name, "joint '" + j.name + "': velocity and torque limits must be positive");
  }
  const int nj = static_cast<int>(joints.size());
  for (const Body& b : bodies) {
    if (b.joint < 0 || b.joint >= nj) Fail(name, "body '" + b.name + "': joint index out of range");
    if (!(b.mass > 0)) Fail(name, "body '" + b.name + "': mass must be positive");
    if ((b.inertia - b.inertia.transpose()).norm() > 1e-12 * (1 + b.inertia.norm()))
      Fail(name, "body '" + b.name + "': inertia not symmetric");
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia).eigenvalues();
    const double tol = 1e-12 * (1 + ev.cwiseAbs().maxCoeff());
    if (ev.minCoeff() < -tol) Fail(name, "body '" + b.name + "': inertia not positive semidefinite");
    // Principal moments of a physical body satisfy the triangle inequality.
    if (ev(0) + ev(1) < ev(2) - tol)
      Fail(name, "body '" + b.name + "': principal inertias violate the triangle inequality");
  }
  std::set<std::string> point_names;
  for (const Point& p : points) {
    if (!point_names.insert(p.name).second) Fail(name, "duplicate point name '" + p.name + "'");
    if (p.joint < -1 || p.joint >= nj) Fail(name, "point '" + p.name + "': joint out of range");
  }
  const std::size_t n = static_cast<std::size_t>(dof());
  for (const MusclePair& m : muscles)
    if (m.moment_arms.size() != n)
      Fail(name, "muscle pair '" + m.name + "': " + std::to_string(m.moment_arms.size()) +
                     " moment-arm entries, expected " + std::to_string(n) + " (one per active joint)");
  if (muscle_regularization < 0) Fail(name, "muscle regularization must be non-negative");
}

std::string ArmModel::Summary() const {
  std::ostringstream os;
  os << "model " << name;
  if (!source.empty()) os << " (" << source << ")";
  os << "\n" << dof() << " active joints of " << joints.size() << ", total mass "
     << TotalMass() << " kg, gravity [" << gravity.transpose() << "] m/s^2\n";
  os << "joints (range deg, velocity deg/s, torque N m):\n";
  for (const Joint& j : joints) {
    os << "  " << std::left << std::setw(22) << j.name << std::right
       << (j.from_dh ? " dh  " : " axis")
       << (j.active ? "  active" : "  fixed at " + Limit(j.fixed_value, kRadToDeg) + " deg")
       << "  [" << Limit(j.lower, kRadToDeg) << ", " << Limit(j.upper, kRadToDeg) << "]"
       << "  v " << Limit(j.velocity_limit, kRadToDeg) << "  tau " << Limit(j.torque_limit, 1)
       << "\n";
  }
  os << "bodies (mass kg, com m in its joint's frame):\n";
  for (const Body& b : bodies)
    os << "  " << std::left << std::setw(22) << b.name << std::right << " on "
       << joints[b.joint].name << "  m " << b.mass << "  com [" << b.com.transpose() << "]\n";
  os << "points:\n";
  for (const Point& p : points)
    os << "  " << std::left << std::setw(22) << p.name << std::right << " on "
       << (p.joint < 0 ? std::string("base") : joints[p.joint].name) << "  at ["
       << p.position.transpose() << "]\n";
  if (!muscles.empty()) {
    os << "muscle pairs: " << muscles.size() << " (regularization " << muscle_regularization
       << ")\n";
    for (const MusclePair& m : muscles) os << "  " << m.name << "\n";
  }
  if (!parameters.empty()) {
    os << "parameters:\n";
    for (const auto& [k, v] : parameters) os << "  " << k << " = " << v << "\n";
  }
  return os.str();
}

}  // namespace invoc::models
