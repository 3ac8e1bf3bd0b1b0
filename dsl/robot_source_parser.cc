#include "dsl/robot_source_parser.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "dsl/model_loader.h"
#include "dsl/problem_schema.h"
#include "models/urdf_import.h"
#include "core/work_budget.h"
#include "problems/path_checks.h"
#include "problems/robot_execution.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

Location Where(const YAML::Node& n) {
  if (!n.IsDefined() || n.Mark().line < 0) return {};
  return {n.Mark().line + 1, n.Mark().column + 1};
}

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  InputError Error(const YAML::Node& n, const std::string& m) const {
    return ErrorAt(file_, n, m);
  }
  double Number(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw Error(n, where + ": expected a number");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
      throw Error(n, where + ": expected a number, got '" + s + "'");
    return v;
  }
  double Positive(const YAML::Node& n, const std::string& where) const {
    const double v = Number(n, where);
    if (!(v > 0)) throw Error(n, where + ": must be positive");
    return v;
  }
  std::string String(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw Error(n, where + ": expected a string");
    return n.Scalar();
  }
  std::vector<double> Numbers(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence()) throw Error(n, where + ": expected a list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(Number(n[i], where + "[" + std::to_string(i) + "]"));
    return v;
  }
  Eigen::Vector3d Vector3(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence() || n.size() != 3)
      throw Error(n, where + ": expected a list of 3 numbers (m)");
    const auto v = Numbers(n, where);
    return {v[0], v[1], v[2]};
  }

 private:
  std::string file_;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

/// Applies identified weights (term → value, each with the node it came from) to the costs.
void ApplyWeights(const std::string& file, const std::string& value_file,
                  const std::string& label,
                  const std::vector<std::pair<std::string, YAML::Node>>& weights,
                  const YAML::Node& block, const costs::CostRegistry& registry,
                  std::vector<CostSpec>* costs) {
  const Reader r(value_file);
  std::vector<std::string> names;
  for (const auto& kv : weights) names.push_back(kv.first);
  for (CostSpec& c : *costs) {
    bool found = false;
    for (const auto& kv : weights) found = found || kv.first == c.name;
    if (!found)
      throw InputError(file, c.where.line, c.where.column,
                       "costs." + c.name + ": " + label + " has no weight for this term (its "
                       "terms: " + Join(names) + ")");
  }
  for (const auto& [name, node] : weights) {
    if (!registry.Find(name))
      throw ErrorAt(value_file, node, label + ": unknown cost term '" + name + "'" +
                                    DidYouMean(name, registry.Names()));
    const double w = r.Number(node, label + "." + name);
    if (w < 0) throw ErrorAt(value_file, node, label + "." + name + ": must be >= 0");
    CostSpec* target = nullptr;
    for (CostSpec& c : *costs)
      if (c.name == name) target = &c;
    if (!target) {
      CostSpec c;
      c.name = name;
      c.options = registry.Defaults(name);
      c.where = Where(block);
      costs->push_back(c);
      target = &costs->back();
    }
    target->weight = w;
  }
}

}  // namespace

RobotSourceSpec ParseRobotSource(const std::string& file, const std::string& directory,
                                 const std::string& kind, const YAML::Node& node,
                                 const costs::CostRegistry& registry,
                                 std::vector<CostSpec>* costs) {
  const Reader r(file);
  const std::string w = "source." + kind;
  CheckMapKeys(file, node, w, SectionKeys("source.robot"));
  auto path = [&](const std::string& p) {
    const fs::path q(p);
    return q.is_absolute() || directory.empty() ? p
                                                : (fs::path(directory) / q).lexically_normal()
                                                      .string();
  };
  RobotSourceSpec out;
  problems::RobotSourceOptions& o = out.options;
  o.kind = kind;
  out.where[""] = Where(node);
  // kind icub: the rotation is the model file's transfer.human_rotation, applied where the
  // robot is loaded (ResolveTransferTask) unless `rotation` is given here.

  if (const YAML::Node n = node["weights"]) {
    out.where["weights"] = Where(n);
    std::vector<std::pair<std::string, YAML::Node>> weights;
    YAML::Node wmap;
    if (n.IsScalar()) {
      out.weights_file = path(n.Scalar());
      if (!problems::IsRegularFile(out.weights_file))
        throw r.Error(n, w + ".weights: no such file '" + out.weights_file + "'");
      const YAML::Node json = LoadYamlFile(out.weights_file);
      wmap = json.IsMap() ? json["weights"] : YAML::Node();
      if (!wmap || !wmap.IsMap() || wmap.size() == 0)
        throw r.Error(n, w + ".weights: " + out.weights_file +
                             " has no 'weights' object (an identify result.json has one)");
      for (const auto& kv : wmap) weights.emplace_back(kv.first.as<std::string>(), kv.second);
      // Errors about a value name the result file; a listed term without a weight, the costs.
      ApplyWeights(file, out.weights_file, w + ".weights (" + out.weights_file + ")", weights, n,
                   registry, costs);
    } else if (n.IsMap()) {
      for (const auto& kv : n) weights.emplace_back(kv.first.as<std::string>(), kv.second);
      ApplyWeights(file, file, w + ".weights", weights, n, registry, costs);
    } else {
      throw r.Error(n, w + ".weights: expected an identify result.json path or a map term: "
                           "weight");
    }
  }
  if (const YAML::Node n = node["start_q"]) {
    o.start_q = r.Numbers(n, w + ".start_q");
    out.where["start_q"] = Where(n);
  }
  if (const YAML::Node n = node["start"]) {
    o.start = r.Vector3(n, w + ".start");
    out.where["start"] = Where(n);
  }
  if (const YAML::Node n = node["goal"]) {
    o.goal = r.Vector3(n, w + ".goal");
    out.where["goal"] = Where(n);
  }
  if (const YAML::Node h = node["human"]) {
    CheckMapKeys(file, h, w + ".human", SectionKeys("source.robot.human"));
    out.where["human"] = Where(h);
    problems::HumanReach reach;
    if (const YAML::Node f = h["file"]) {
      reach.file = path(r.String(f, w + ".human.file"));
      out.where["human.file"] = Where(f);
      if (!problems::IsRegularFile(reach.file))
        throw r.Error(f, w + ".human.file: no such file '" + reach.file + "'");
    }
    if (h["start"]) reach.start = r.Vector3(h["start"], w + ".human.start");
    if (h["goal"]) reach.goal = r.Vector3(h["goal"], w + ".human.goal");
    if (reach.file.empty() && (!reach.start || !reach.goal))
      throw r.Error(h, w + ".human: give a recording (file) or both start and goal");
    if (const YAML::Node d = h["duration"]) {
      // As discretization.duration: the transfer's duration search starts here, so it sets the
      // controller samples (checked against the budget by ResolveTransferTask).
      o.human_duration = r.Positive(d, w + ".human.duration");
      if (*o.human_duration > kMaxHumanDuration)
        throw r.Error(d, w + ".human.duration: at most " + Short(kMaxHumanDuration) + " s, got " +
                             d.Scalar());
      out.where["human.duration"] = Where(d);
    }
    if (h["reach"]) reach.reach = r.Positive(h["reach"], w + ".human.reach");
    if (h["model"]) {
      // As `model`: a path relative to this file's folder, else a shipped name; stored resolved.
      const std::string value = r.String(h["model"], w + ".human.model");
      try {
        out.human_model = ResolveModelPath(value, directory);
      } catch (const InputError& e) {
        throw r.Error(h["model"], w + ".human.model: " + e.message());
      }
    }
    o.human = reach;
  }
  if (o.goal && o.human)
    throw r.Error(node["goal"], w + ": give either goal (direct) or human (mapped), not both");
  if (!o.goal && !o.human)
    throw r.Error(node, w + ": missing the goal: give goal: [x, y, z] or a human reach (human:)");
  if (const YAML::Node n = node["scale"]) {
    out.where["scale"] = Where(n);
    if (!(n.IsScalar() && n.Scalar() == "auto")) o.scale = r.Positive(n, w + ".scale");
  }
  if (const YAML::Node n = node["offset"]) {
    out.where["offset"] = Where(n);
    if (!(n.IsScalar() && n.Scalar() == "auto")) o.offset = r.Vector3(n, w + ".offset");
  }
  if (const YAML::Node n = node["rotation"]) {
    out.where["rotation"] = Where(n);
    if (!n.IsSequence() || n.size() != 3)
      throw r.Error(n, w + ".rotation: expected 3 rows of 3 numbers");
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i) {
      if (!n[i].IsSequence() || n[i].size() != 3)
        throw r.Error(n[i], w + ".rotation: expected 3 rows of 3 numbers");
      const auto row = r.Numbers(n[i], w + ".rotation[" + std::to_string(i) + "]");
      for (int j = 0; j < 3; ++j) R(i, j) = row[j];
    }
    if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
      throw r.Error(n, w + ".rotation: not a rotation matrix (orthonormal, determinant +1)");
    o.rotation = R;
  }
  if (const YAML::Node n = node["point"]) {
    o.point = r.String(n, w + ".point");
    out.where["point"] = Where(n);
  }
  if (node["base_link"]) out.base_link = r.String(node["base_link"], w + ".base_link");
  if (node["tip_link"]) out.tip_link = r.String(node["tip_link"], w + ".tip_link");
  if (node["elbow_link"]) out.elbow_link = r.String(node["elbow_link"], w + ".elbow_link");
  return out;
}

TransferSpec ParseTransferBlock(const std::string& file, const YAML::Node& node) {
  const Reader r(file);
  CheckMapKeys(file, node, "transfer", SectionKeys("transfer"));
  TransferSpec t;
  t.where = Where(node);
  // Ranges (docs/dsl.md): the rate, the longest duration and the settling time set the number
  // of controller samples, (max_duration + settle) × rate, checked against the memory and work
  // budget below.
  auto at_most = [&](const char* key, double v, double hi, const char* unit) {
    if (v > hi)
      throw r.Error(node[key], std::string("transfer.") + key + ": at most " + Short(hi) + " " +
                                   unit + ", got " + node[key].Scalar());
    return v;
  };
  if (node["rate"]) t.rate = at_most("rate", r.Positive(node["rate"], "transfer.rate"), 10000, "Hz");
  if (node["kp"]) t.kp = r.Positive(node["kp"], "transfer.kp");
  if (node["duration_factor"])
    throw r.Error(node["duration_factor"],
                  "transfer.duration_factor: no longer used — the transfer solves once with the "
                  "limits as constraints and the duration free (transfer.duration: free) or "
                  "fixed; remove the key");
  if (node["duration"]) {
    if (!node["duration"].IsScalar() ||
        (node["duration"].Scalar() != "free" && node["duration"].Scalar() != "fixed"))
      throw r.Error(node["duration"], "transfer.duration: expected free or fixed");
    t.free_duration = node["duration"].Scalar() == "free";
  }
  // A number inside its schema range (dsl/problem_schema.cc), else the range's message.
  auto ranged = [&](const char* key) {
    const std::string path = std::string("transfer.") + key;
    const double v = r.Number(node[key], path);
    const SchemaRange& range = RangeOf(path);
    if (!range.Contains(v))
      throw ErrorAt(file, node[key], path + ": " + range.message, ErrorCode::kOutOfRange, path);
    return v;
  };
  if (node["time_weight"]) t.time_weight = ranged("time_weight");
  if (node["max_duration"])
    t.max_duration = at_most(
        "max_duration", r.Positive(node["max_duration"], "transfer.max_duration"), 3600, "s");
  if (node["velocity_margin"]) t.velocity_margin = ranged("velocity_margin");
  if (node["joint_margin"]) t.joint_margin = ranged("joint_margin");
  if (node["settle"]) {
    t.settle = r.Number(node["settle"], "transfer.settle");
    if (t.settle < 0) throw r.Error(node["settle"], "transfer.settle: must be >= 0 (s)");
    at_most("settle", t.settle, 3600, "s");
  }
  CheckTransferBudget(file, node, t, t.max_duration);
  return t;
}

std::string TransferBudgetExcess(const TransferSpec& t, double duration,
                                 const std::string& remedy) {
  const problems::ExecutionEstimate e =
      problems::EstimateExecution(duration, t.settle, t.rate, kNominalTransferJoints);
  const std::string what = "the transfer's execution (" + Short(e.executed_samples) +
                           " controller samples: " + Short(duration) + " s + settle " +
                           Short(t.settle) + " s at " + Short(t.rate) + " Hz)";
  const std::string excess = core::MemoryExcess(e.bytes, what, remedy);
  return excess.empty() ? core::WorkExcess(e.steps, what, remedy) : excess;
}

void CheckTransferBudget(const std::string& file, const YAML::Node& at, const TransferSpec& t,
                         double duration, const std::string& remedy) {
  const std::string excess = TransferBudgetExcess(
      t, duration,
      remedy.empty() ? "lower transfer.rate, transfer.settle or transfer.max_duration" : remedy);
  if (excess.empty()) return;
  // At the key that contributes most: the rate if given, else the settling time, else the
  // longest duration, else the block.
  YAML::Node key = at;
  if (at.IsMap())
    for (const char* k : {"max_duration", "settle", "rate"})
      if (at[k]) key.reset(at[k]);  // reset: Node's operator= would assign into `at`
  throw ErrorAt(file, key, excess);
}

bool IsUrdfPath(const std::string& path) { return fs::path(path).extension() == ".urdf"; }

models::ArmModel LoadUrdfRobot(const ProblemSpec& spec) {
  const RobotSourceSpec* robot =
      spec.source && spec.source->robot ? &*spec.source->robot : nullptr;
  // The chain: model.base_link/tip_link (model as a map), else source.robot's (the older form).
  const bool in_model = !spec.urdf_base_link.empty();
  if (!in_model && (!robot || robot->base_link.empty() || robot->tip_link.empty()))
    throw spec.ErrorAt(spec.model_where,
                       "model: a URDF robot needs its chain: model: {urdf: FILE, base_link: B, "
                       "tip_link: T} (or source.robot.base_link and source.robot.tip_link)");
  models::UrdfImportOptions o;
  o.base_link = in_model ? spec.urdf_base_link : robot->base_link;
  o.tip_link = in_model ? spec.urdf_tip_link : robot->tip_link;
  const std::string elbow = in_model ? spec.urdf_elbow_link : robot->elbow_link;
  o.points.push_back({"hand", o.tip_link, Eigen::Vector3d::Zero()});
  if (!elbow.empty()) o.points.push_back({"elbow", elbow, Eigen::Vector3d::Zero()});
  try {
    models::ArmModel m = models::ImportUrdfFile(spec.model_path, o);
    for (models::Joint& j : m.joints)  // no <limit velocity>: the iCub's assumed 50 deg/s
      if (j.active && !(j.velocity_limit > 0 && std::isfinite(j.velocity_limit)))
        j.velocity_limit = 50.0 * M_PI / 180.0;
    return m;
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(!in_model && robot->where.count("") ? robot->where.at("") : spec.model_where,
                       std::string("model: ") + e.what());
  }
}

models::ArmModel LoadHumanModel(const ProblemSpec& spec) {
  const std::string name =
      spec.source && spec.source->robot ? spec.source->robot->human_model : "human-arm";
  return LoadModel(name);
}

}  // namespace invoc::dsl
