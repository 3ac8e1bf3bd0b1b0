#include "models/urdf_import.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace invoc::models {
namespace {

/// Lengths (m), angles (rad), masses (kg), inertias (kg m²) and joint ranges beyond this are
/// not a robot arm's (a length in µm read as m, or junk); squares of them stay far from overflow.
constexpr double kMaxMagnitude = 1e6;

std::string Place(const XmlElement& e) {
  return std::to_string(e.line) + ":" + std::to_string(e.column);
}

[[noreturn]] void FailAt(const std::string& label, const XmlElement& e, const std::string& m) {
  throw XmlError(label, e.line, e.column, m);
}

[[noreturn]] void Fail(const std::string& label, const std::string& m) {
  throw XmlError(label, 0, 0, m);
}

/// Checks attribute `attr` of `e` (if present): `count` whitespace-separated numbers, finite,
/// of magnitude ≤ kMaxMagnitude unless `bounded` is false. Returns them (empty when absent).
std::vector<double> CheckNumbers(const std::string& label, const XmlElement& e, const char* attr,
                                 std::size_t count, bool bounded = true) {
  const std::string* text = e.Attribute(attr);
  if (!text) return {};
  const std::string what = "<" + e.name + "> " + attr + ": ";
  std::vector<double> v;
  for (std::size_t i = 0; i < text->size();) {
    const char* s = text->data();
    while (i < text->size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < text->size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j == i) break;
    const std::string token = text->substr(i, j - i);
    double x = 0;
    const std::from_chars_result r = std::from_chars(s + i + (s[i] == '+' ? 1 : 0), s + j, x);
    if (r.ptr != s + j || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
      FailAt(label, e, what + "expected a number, got " + QuoteForMessage(token));
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(x))
      FailAt(label, e, what + QuoteForMessage(token) + " is not a finite number");
    if (bounded && !(std::abs(x) <= kMaxMagnitude))
      FailAt(label, e, what + QuoteForMessage(token) + " is beyond ±1e6: not a robot arm's size");
    v.push_back(x);
    i = j;
  }
  if (v.size() != count)
    FailAt(label, e,
           what + "expected " + std::to_string(count) + " number" + (count == 1 ? "" : "s") +
               ", got " + std::to_string(v.size()));
  return v;
}

/// A joint or link name that can be a CSV column (q_<joint>) and a JSON key as it is.
bool IsPlainName(const std::string& name) {
  if (name.empty() || name.size() > 128) return false;
  for (const char c : name)
    if (c < 0x20 || c > 0x7E || c == ',' || c == '"' || c == '\\') return false;
  return true;
}

/// The robot as scanned: what urdfdom is about to build, checked first.
struct ScannedJoint {
  int element = -1, parent = -1, child = -1, axis = -1, limit = -1;  // element indices
  std::string name, type, parent_link, child_link;
};
struct ScannedLink {
  int element = -1, mass = -1;  // element indices
  int parent_joint = -1;        // index into joints
};
struct ScannedRobot {
  int element = -1;
  std::string name;
  std::vector<ScannedLink> links;
  std::vector<ScannedJoint> joints;
  std::unordered_map<std::string, int> link_index, joint_index;
};

ScannedRobot ScanRobot(const XmlDocument& doc, const std::string& label) {
  const std::vector<XmlElement>& el = doc.elements;
  ScannedRobot r;
  for (std::size_t i = 0; i < el.size() && r.element < 0; ++i)
    if (el[i].depth == 0 && el[i].name == "robot") r.element = static_cast<int>(i);
  if (r.element < 0) FailAt(label, el.front(), "no <robot> element (not a URDF file?)");
  if (const std::string* n = el[r.element].Attribute("name")) r.name = *n;
  // Elements come parent first, so one pass sees each link and joint before its children.
  std::vector<int> link_of(el.size(), -1), joint_of(el.size(), -1);
  for (std::size_t i = 0; i < el.size(); ++i) {
    const XmlElement& e = el[i];
    const int p = e.parent;
    if (p < 0) continue;
    if (p == r.element && (e.name == "link" || e.name == "joint")) {
      const std::string* name = e.Attribute("name");
      if (!name || name->empty()) FailAt(label, e, "<" + e.name + "> without a name");
      const bool is_link = e.name == "link";
      auto& index = is_link ? r.link_index : r.joint_index;
      const int k = static_cast<int>(is_link ? r.links.size() : r.joints.size());
      const auto [it, fresh] = index.emplace(*name, k);
      if (!fresh) {
        const int first = is_link ? r.links[it->second].element : r.joints[it->second].element;
        FailAt(label, e,
               e.name + " " + QuoteForMessage(*name) + " defined twice (first at " +
                   Place(el[first]) + ")");
      }
      if (is_link) {
        r.links.push_back({static_cast<int>(i)});
        link_of[i] = k;
      } else {
        ScannedJoint j;
        j.element = static_cast<int>(i);
        j.name = *name;
        if (const std::string* t = e.Attribute("type")) j.type = *t;
        r.joints.push_back(j);
        joint_of[i] = k;
      }
      continue;
    }
    const int pp = el[p].parent;
    if (joint_of[p] >= 0) {
      ScannedJoint& j = r.joints[joint_of[p]];
      if (e.name == "origin") {
        CheckNumbers(label, e, "xyz", 3);
        CheckNumbers(label, e, "rpy", 3);
      } else if (e.name == "axis") {
        CheckNumbers(label, e, "xyz", 3);
        if (j.axis < 0) j.axis = static_cast<int>(i);
      } else if (e.name == "limit") {
        CheckNumbers(label, e, "lower", 1);
        CheckNumbers(label, e, "upper", 1);
        CheckNumbers(label, e, "effort", 1, false);  // huge values mean "no limit"
        CheckNumbers(label, e, "velocity", 1, false);
        if (j.limit < 0) j.limit = static_cast<int>(i);
      } else if (e.name == "parent" || e.name == "child") {
        // urdfdom reads the first <parent> and the first <child>.
        int& slot = e.name == "parent" ? j.parent : j.child;
        if (slot >= 0) continue;
        const std::string* link = e.Attribute("link");
        if (!link || link->empty())
          FailAt(
              label, e,
              "<" + e.name + "> of joint " + QuoteForMessage(j.name) + " without a link=\"...\"");
        slot = static_cast<int>(i);
        (e.name == "parent" ? j.parent_link : j.child_link) = *link;
      }
    } else if (pp >= 0 && link_of[pp] >= 0 &&
               (el[p].name == "inertial" || el[p].name == "visual" || el[p].name == "collision")) {
      if (e.name == "origin") {
        CheckNumbers(label, e, "xyz", 3);
        CheckNumbers(label, e, "rpy", 3);
      } else if (el[p].name == "inertial" && e.name == "mass") {
        CheckNumbers(label, e, "value", 1);
        ScannedLink& l = r.links[link_of[pp]];
        if (l.mass < 0) l.mass = static_cast<int>(i);
      } else if (el[p].name == "inertial" && e.name == "inertia") {
        for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
          CheckNumbers(label, e, a, 1);
      }
    }
  }
  return r;
}

/// Every joint joins two defined links, each link has at most one parent joint, there is no
/// cycle, one root and no link deeper than `max_depth` below it: the robot is a tree that
/// urdfdom can hold (it recurses once per level of the tree: a 25 000-link chain overflows a
/// 1 MiB stack). Linear in links + joints.
void CheckTree(const XmlDocument& doc, const std::string& label, int max_depth, ScannedRobot* r) {
  const std::vector<XmlElement>& el = doc.elements;
  if (r->links.empty()) FailAt(label, el[r->element], "the robot has no <link>");
  for (std::size_t k = 0; k < r->joints.size(); ++k) {
    const ScannedJoint& j = r->joints[k];
    const XmlElement& je = el[j.element];
    const std::string jn = "joint " + QuoteForMessage(j.name);
    if (j.parent < 0) FailAt(label, je, jn + " has no <parent link=\"...\"/>");
    if (j.child < 0) FailAt(label, je, jn + " has no <child link=\"...\"/>");
    if (!r->link_index.count(j.parent_link))
      FailAt(label, el[j.parent],
             jn + ": no <link name=" + QuoteForMessage(j.parent_link) + "> in the robot");
    if (!r->link_index.count(j.child_link))
      FailAt(label, el[j.child],
             jn + ": no <link name=" + QuoteForMessage(j.child_link) + "> in the robot");
    if (j.parent_link == j.child_link)
      FailAt(label, je,
             jn + " joins link " + QuoteForMessage(j.child_link) + " to itself (a cycle)");
    ScannedLink& child = r->links[r->link_index.at(j.child_link)];
    if (child.parent_joint >= 0) {
      const ScannedJoint& other = r->joints[child.parent_joint];
      FailAt(label, je,
             "link " + QuoteForMessage(j.child_link) + " is the child of joint " +
                 QuoteForMessage(other.name) + " (at " + Place(el[other.element]) + ") and of " +
                 jn + ": in a URDF each link has one parent");
    }
    child.parent_joint = static_cast<int>(k);
  }
  // Each link's parent is unique now: walk up from every link, marking the links on the current
  // walk (1) and those known to reach the root (2, with their depth); meeting a 1 is a cycle.
  std::vector<char> state(r->links.size(), 0);
  std::vector<int> depth(r->links.size(), 0);
  std::vector<int> walk;
  int root = -1;
  for (std::size_t start = 0; start < r->links.size(); ++start) {
    walk.clear();
    int cur = static_cast<int>(start);
    while (state[cur] == 0) {
      state[cur] = 1;
      walk.push_back(cur);
      const int pj = r->links[cur].parent_joint;
      if (pj < 0) {
        if (root >= 0)
          FailAt(label, el[r->links[cur].element],
                 "links " + QuoteForMessage(*el[r->links[root].element].Attribute("name")) +
                     " (at " + Place(el[r->links[root].element]) + ") and " +
                     QuoteForMessage(*el[r->links[cur].element].Attribute("name")) +
                     " both have no parent joint: a URDF has one root link");
        root = cur;
        break;
      }
      cur = r->link_index.at(r->joints[pj].parent_link);
    }
    if (state[cur] == 1 && r->links[cur].parent_joint >= 0) {
      // cur is its own ancestor: name the joints of the cycle (a few of them).
      std::string names;
      int n = 0, at = cur;
      do {
        const ScannedJoint& j = r->joints[r->links[at].parent_joint];
        if (n < 6) names += (n ? " <- " : "") + QuoteForMessage(j.name);
        ++n;
        at = r->link_index.at(j.parent_link);
      } while (at != cur);
      if (n > 6) names += " <- …";
      FailAt(label, el[r->joints[r->links[cur].parent_joint].element],
             "the joints " + names + " form a cycle (" + std::to_string(n) + " joints; link " +
                 QuoteForMessage(*el[r->links[cur].element].Attribute("name")) +
                 " is its own ancestor): a URDF is a tree");
    }
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      const ScannedLink& l = r->links[*it];
      depth[*it] = l.parent_joint < 0
                       ? 0
                       : depth[r->link_index.at(r->joints[l.parent_joint].parent_link)] + 1;
      state[*it] = 2;
      if (depth[*it] > max_depth)
        FailAt(label, el[l.element],
               "link " + QuoteForMessage(*el[l.element].Attribute("name")) + " is more than " +
                   std::to_string(max_depth) +
                   " joints below the root link (a robot's tree is a few dozen deep)");
    }
  }
}

/// The joints from base to tip (indices into r.joints), checked for what the import needs.
std::vector<int> Chain(const XmlDocument& doc, const std::string& label, const ScannedRobot& r,
                       const UrdfImportOptions& o) {
  const std::vector<XmlElement>& el = doc.elements;
  auto link = [&](const std::string& name, const char* role) {
    const auto it = r.link_index.find(name);
    if (it != r.link_index.end()) return it->second;
    std::string some;
    for (std::size_t k = 0; k < r.links.size() && k < 8; ++k)
      some += (k ? ", " : "") + *el[r.links[k].element].Attribute("name");
    if (r.links.size() > 8) some += ", …";
    Fail(label, std::string(role) + " " + QuoteForMessage(name) + ": no such link in robot " +
                    QuoteForMessage(r.name) + " (links: " + some + ")");
  };
  const int base = link(o.base_link, "base link"), tip = link(o.tip_link, "tip link");
  if (base == tip)
    Fail(label, "base link and tip link are the same link " + QuoteForMessage(o.base_link) +
                    ": the chain has no joints");
  std::vector<int> chain;
  for (int cur = tip; cur != base;) {
    const int pj = r.links[cur].parent_joint;
    if (pj < 0)
      FailAt(label, el[r.links[tip].element],
             "link " + QuoteForMessage(o.tip_link) + " is not below link " +
                 QuoteForMessage(o.base_link) + " (going up from it ends at the root link " +
                 QuoteForMessage(*el[r.links[cur].element].Attribute("name")) + ")");
    if (static_cast<int>(chain.size()) >= o.max_chain_joints)
      FailAt(label, el[r.links[tip].element],
             "the chain from " + QuoteForMessage(o.base_link) + " to " +
                 QuoteForMessage(o.tip_link) + " has more than " +
                 std::to_string(o.max_chain_joints) +
                 " joints (each costs symbolic work; a robot arm has fewer than 20)");
    chain.push_back(pj);
    cur = r.link_index.at(r.joints[pj].parent_link);  // CheckTree: no cycle, this ends
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const ScannedJoint& j = r.joints[*it];
    const XmlElement& je = el[j.element];
    const std::string jn = "joint " + QuoteForMessage(j.name);
    for (const std::string* name : {&j.name, &j.child_link})
      if (!IsPlainName(*name))
        FailAt(label, *name == j.name ? je : el[r.links[r.link_index.at(j.child_link)].element],
               "the name " + QuoteForMessage(*name) +
                   " on the chain: names become CSV columns and JSON keys, so at most 128 "
                   "printable ASCII characters without ',', '\"' or '\\'");
    if (j.type != "revolute" && j.type != "continuous" && j.type != "fixed")
      FailAt(label, je,
             jn + " is " +
                 (j.type.empty() ? "without a type" : "of type " + QuoteForMessage(j.type)) +
                 ": the chain can hold revolute, continuous and fixed joints only");
    if (j.type != "fixed" && j.axis >= 0) {
      const std::vector<double> a = CheckNumbers(label, el[j.axis], "xyz", 3);
      if (!a.empty() && !(std::hypot(a[0], a[1], a[2]) > 1e-12))
        FailAt(label, el[j.axis], jn + " has a zero axis");
    }
    if (j.type == "revolute" && j.limit >= 0) {
      const std::vector<double> lo = CheckNumbers(label, el[j.limit], "lower", 1),
                                hi = CheckNumbers(label, el[j.limit], "upper", 1);
      if (!lo.empty() && !hi.empty() && lo[0] > hi[0])
        FailAt(label, el[j.limit], jn + ": lower limit above the upper limit");
    }
    const ScannedLink& child = r.links[r.link_index.at(j.child_link)];
    if (child.mass >= 0) {
      const std::vector<double> m = CheckNumbers(label, el[child.mass], "value", 1);
      if (!m.empty() && m[0] < 0)
        FailAt(label, el[child.mass], "link " + QuoteForMessage(j.child_link) + ": negative mass");
    }
  }
  int active = 0;
  for (int k : chain) active += r.joints[k].type != "fixed";
  if (active == 0)
    Fail(label, "the chain from " + QuoteForMessage(o.base_link) + " to " +
                    QuoteForMessage(o.tip_link) + " has no revolute or continuous joint");
  if (active > o.max_active_joints)
    FailAt(label, el[r.links[tip].element],
           "the chain from " + QuoteForMessage(o.base_link) + " to " + QuoteForMessage(o.tip_link) +
               " has " + std::to_string(active) + " revolute or continuous joints, more than " +
               std::to_string(o.max_active_joints) +
               " (the symbolic set-up grows steeply with them; a robot arm has 4-10)");
  std::reverse(chain.begin(), chain.end());
  return chain;
}

/// urdfdom reports through console_bridge (to stderr by default): collected here instead, so
/// that its reason ends up in the one message the user sees.
class CollectLog : public console_bridge::OutputHandler {
 public:
  explicit CollectLog(std::string* out) : out_(out) { console_bridge::useOutputHandler(this); }
  ~CollectLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && out_->size() < 2000)
      *out_ += (out_->empty() ? "" : "; ") + text;
  }

 private:
  std::string* out_;
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& label) {
  static std::mutex mutex;  // the output handler is process-wide
  std::string log;
  urdf::ModelInterfaceSharedPtr robot;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    CollectLog collect(&log);
    try {
      robot = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      log += (log.empty() ? "" : "; ") + std::string(e.what());
      robot.reset();
    }
  }
  if (!robot)
    Fail(label, "urdfdom could not read the robot description" +
                    (log.empty() ? std::string() : ": " + log.substr(0, 1000)));
  return robot;
}

Eigen::Matrix3d ToMatrix(const urdf::Rotation& r) {
  const double x = r.x, y = r.y, z = r.z, w = r.w;
  Eigen::Matrix3d m;
  m << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
      2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   //
      2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  return m;
}

RigidTransform ToTransform(const urdf::Pose& p) {
  return {ToMatrix(p.rotation), Eigen::Vector3d(p.position.x, p.position.y, p.position.z)};
}

}  // namespace

ArmModel ImportUrdf(const std::string& urdf_xml, const UrdfImportOptions& options,
                    const std::string& label) {
  const XmlDocument doc = ScanXml(urdf_xml, label, options.xml);
  ScannedRobot scanned = ScanRobot(doc, label);
  CheckTree(doc, label, options.max_tree_depth, &scanned);
  const std::vector<int> scanned_chain = Chain(doc, label, scanned, options);

  const urdf::ModelInterfaceSharedPtr robot = ParseWithUrdfdom(urdf_xml, label);
  // The chain as urdfdom read it, joint by joint as the scan found it (the two read the same
  // text; a difference would be a bug in the scan, reported rather than walked).
  std::vector<urdf::JointConstSharedPtr> chain;
  for (int k : scanned_chain) {
    const ScannedJoint& sj = scanned.joints[k];
    urdf::JointConstSharedPtr j = robot->getJoint(sj.name);
    if (!j || j->parent_link_name != sj.parent_link || j->child_link_name != sj.child_link ||
        !robot->getLink(j->child_link_name))
      FailAt(label, doc.elements[sj.element],
             "joint " + QuoteForMessage(sj.name) + ": urdfdom reads it differently");
    chain.push_back(j);
  }

  ArmModel m;
  m.name = options.name.empty() ? robot->getName() : options.name;
  m.gravity = options.gravity;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const urdf::JointConstSharedPtr& uj = chain[k];
    const XmlElement& where = doc.elements[scanned.joints[scanned_chain[k]].element];
    Joint j;
    j.name = uj->name;
    j.pre = ToTransform(uj->parent_to_joint_origin_transform);
    switch (uj->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: {
        const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!(axis.norm() > 1e-12))
          FailAt(label, where, "joint " + QuoteForMessage(uj->name) + " has a zero axis");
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
        FailAt(label, where,
               "joint " + QuoteForMessage(uj->name) + " is not revolute, continuous or fixed");
    }
    m.joints.push_back(j);
    const urdf::LinkConstSharedPtr child = robot->getLink(uj->child_link_name);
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
    Fail(label, "point link " + QuoteForMessage(link_name) + " is not on the chain from " +
                    QuoteForMessage(options.base_link) + " to " +
                    QuoteForMessage(options.tip_link));
  };
  if (options.points.empty()) {
    m.points.push_back({"hand", frame_of(options.tip_link), Eigen::Vector3d::Zero()});
  } else {
    for (const auto& p : options.points) m.points.push_back({p.name, frame_of(p.link), p.position});
  }
  try {
    m.Validate();
  } catch (const std::invalid_argument& e) {
    Fail(label, e.what());
  }
  return m;
}

ArmModel ImportUrdfFile(const std::string& path, const UrdfImportOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::no_such_file_or_directory || (!ec && !fs::exists(st)))
    Fail(path, "no such file");
  if (ec) Fail(path, "cannot read the file (" + ec.message() + ")");
  // Not a FIFO (open would block), a device (/dev/zero never ends) or a folder.
  if (!fs::is_regular_file(st)) Fail(path, "not a regular file (a URDF is a text file)");
  const std::uintmax_t size = fs::file_size(path, ec);
  const std::size_t max = options.xml.max_bytes;
  if (!ec && size > max)
    Fail(path, std::to_string(size) + " bytes; URDF files are limited to " + FormatSize(max));
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot read the file");
  std::string text;
  char buf[1 << 16];
  while (text.size() <= max && in.read(buf, sizeof buf).gcount() > 0)  // bounded if it grows
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  ArmModel m = ImportUrdf(text, options, path);
  m.source = path;
  return m;
}

}  // namespace invoc::models
