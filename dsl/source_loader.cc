#include "dsl/source_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/model_loader.h"
#include "dsl/problem_loader.h"
#include "dsl/yaml_error.h"
#include "dsl/yaml_guard.h"
#include "dsl/source_registry.h"
#include "dsl/yaml_reader.h"
#include "core/work_budget.h"
#include "problems/path_checks.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

/// Ranges of the clustering keys (docs/sources.md): k beyond 1000 clusters is no longer a
/// grouping; a window beyond the 10^6 rows of a CSV file is no band; threads beyond 256 only
/// add stacks.
constexpr int kMaxClusters = 1000;
constexpr int kMaxWindow = 1000000;
constexpr int kMaxThreads = 256;

void ParseClusterOptions(NodeReader& r, const YAML::Node& c, const std::string& where,
                         problems::ClusterOptions* o, double* rate, bool allow_tracking) {
  std::vector<std::string> keys = {"k",      "k_range",        "method",   "window",
                                   "seed",   "normalize_start", "restarts", "max_iterations",
                                   "dba_iterations", "threads", "representative_rate"};
  if (allow_tracking) keys.push_back("tracking");
  r.Keys(c, where, keys);
  if (c["k"]) {
    if (c["k"].IsScalar() && c["k"].Scalar() == "auto") {
      o->k = 0;
    } else {
      o->k = r.Integer(c["k"], where + ".k");
      if (o->k < 1) throw ErrorAt(r.file(), c["k"], where + ".k: must be >= 1 or 'auto'");
      if (o->k > kMaxClusters)
        throw ErrorAt(r.file(), c["k"], where + ".k: must be in 1.." +
                                            std::to_string(kMaxClusters) + " or 'auto'");
    }
  }
  if (c["k_range"]) {
    r.Numbers(c["k_range"], where + ".k_range", 2);  // a list of two numbers
    o->k_min = r.Integer(c["k_range"][0], where + ".k_range[0]");
    o->k_max = r.Integer(c["k_range"][1], where + ".k_range[1]");
    if (o->k_min < 2 || o->k_max < o->k_min || o->k_max > kMaxClusters)
      throw ErrorAt(r.file(), c["k_range"],
                    where + ".k_range: expected [min, max] with 2 <= min <= max <= " +
                        std::to_string(kMaxClusters));
  }
  if (c["method"])
    o->method = problems::ParseClusterMethod(
        r.Enum(c["method"], where + ".method", {"kmeans", "kmedoids"}));
  // The band bounds the DTW work (and DBA's memory): -1 is no band.
  if (c["window"]) o->dtw.window = r.IntegerIn(c["window"], where + ".window", -1, kMaxWindow);
  if (c["normalize_start"])
    o->dtw.normalize_start = r.Bool(c["normalize_start"], where + ".normalize_start");
  if (c["seed"]) o->seed = r.Seed(c["seed"], where + ".seed");
  if (c["restarts"]) o->restarts = r.IntegerIn(c["restarts"], where + ".restarts", 1, 1000);
  if (c["max_iterations"])
    o->max_iterations = r.IntegerIn(c["max_iterations"], where + ".max_iterations", 1, 10000);
  if (c["dba_iterations"])
    o->dba_iterations = r.IntegerIn(c["dba_iterations"], where + ".dba_iterations", 0, 1000);
  if (c["threads"]) o->threads = r.IntegerIn(c["threads"], where + ".threads", 0, kMaxThreads);
  if (c["representative_rate"])
    *rate = r.PositiveUpTo(c["representative_rate"], where + ".representative_rate", 10000, "Hz");
}

}  // namespace

problems::TrackingSourceOptions ParseTrackingSource(const std::string& file,
                                                    const std::string& directory,
                                                    const YAML::Node& t) {
  NodeReader r(file, directory);
  const std::string w = "source.tracking";
  r.Keys(t, w,
         {"format", "file", "files", "folder", "columns", "length_unit", "time_unit", "rate",
          "joints", "heading", "segmentation", "label", "label_column", "speed", "min_duration",
          "shoulder_origin", "rest_window"});
  problems::TrackingSourceOptions o;
  // The same names as the identify file's source.tracking (docs/dsl.md): format csv (with an
  // optional column map) or tum-kitchen; length_unit, time_unit, rate.
  const std::vector<std::string> formats = {"csv", "tum-kitchen"};
  std::string format = t["folder"] ? "tum-kitchen" : "csv";
  if (t["format"]) format = r.Enum(t["format"], w + ".format", formats);
  auto time_scale = [&](const YAML::Node& n) {
    return r.Enum(n, w + ".time_unit", {"s", "ms"}) == "ms" ? 1e-3 : 1.0;
  };
  auto length_scale = [&](const YAML::Node& n) {
    return problems::LengthScale(r.Enum(n, w + ".length_unit", {"m", "cm", "mm"}));
  };
  if (format == "tum-kitchen") {
    o.format = problems::TrackingFormat::kTumKitchen;
    problems::TumKitchenOptions& k = o.tum;
    if (t["folder"] && t["file"])
      throw ErrorAt(file, t["file"], w + ": give folder or file (its poses.csv), not both");
    if (t["file"]) {  // the poses file; labels.csv next to it
      const std::string poses = r.Path(t["file"], w + ".file", false);
      o.folder = fs::path(poses).parent_path().string();
      k.poses_file = fs::path(poses).filename().string();
    } else {
      const YAML::Node f = RequireKey(file, t, w, "folder");
      o.folder = r.Path(f, w + ".folder", true);
      if (!problems::IsRegularFile(fs::path(o.folder) / "poses.csv"))
        throw ErrorAt(file, f, w + ".folder: no poses.csv in '" + f.Scalar() + "'");
    }
    ParseTumKitchenKeys(r, t, w, &k);
    return o;
  }
  o.format = t["columns"] ? problems::TrackingFormat::kColumns
                          : problems::TrackingFormat::kTrajectoryCsv;
  if (t["file"] && t["files"]) throw ErrorAt(file, t["files"], w + ": give file or files, not both");
  if (t["file"]) {
    o.files.push_back(r.Path(t["file"], w + ".file", false));
  } else {
    const YAML::Node fs_node = RequireKey(file, t, w, "files");
    if (!fs_node.IsSequence() || fs_node.size() == 0)
      throw ErrorAt(file, fs_node, w + ".files: expected a list of CSV files");
    for (std::size_t i = 0; i < fs_node.size(); ++i)
      o.files.push_back(r.Path(fs_node[i], w + ".files[" + std::to_string(i) + "]", false));
  }
  if (t["rate"]) o.rate = r.NonNegativeUpTo(t["rate"], w + ".rate", 100000, "Hz");
  if (o.format == problems::TrackingFormat::kColumns) {
    const YAML::Node c = RequireKey(file, t, w, "columns");
    r.Keys(c, w + ".columns", {"time", "hand", "elbow", "delimiter"});
    auto triple = [&](const YAML::Node& n, const std::string& where) {
      if (!n.IsSequence() || n.size() != 3)
        throw ErrorAt(file, n, where + ": expected three column names [x, y, z]");
      return std::array<std::string, 3>{r.String(n[0], where), r.String(n[1], where),
                                        r.String(n[2], where)};
    };
    o.columns.hand = triple(RequireKey(file, c, w + ".columns", "hand"), w + ".columns.hand");
    if (c["elbow"]) o.columns.elbow = triple(c["elbow"], w + ".columns.elbow");
    if (c["time"]) o.columns.time = r.String(c["time"], w + ".columns.time");
    if (c["delimiter"]) {
      const std::string d = r.String(c["delimiter"], w + ".columns.delimiter");
      if (d.size() != 1) throw ErrorAt(file, c["delimiter"], w + ".columns.delimiter: one character");
      o.columns.delimiter = d[0];
    }
    if (t["length_unit"]) o.columns.length_scale = length_scale(t["length_unit"]);
    if (t["time_unit"]) o.columns.time_scale = time_scale(t["time_unit"]);
  } else {
    for (const char* k : {"length_unit", "time_unit", "joints", "heading", "segmentation", "label",
                          "label_column", "speed", "min_duration", "shoulder_origin",
                          "rest_window"})
      if (t[k])
        throw ErrorAt(file, t[k], w + "." + k + ": only with a column map or format tum-kitchen");
  }
  return o;
}

ClusterFileSpec ParseClusterFile(const std::string& text, const std::string& label,
                                 const std::string& directory,
                                 const std::vector<std::string>& extra_keys) {
  const YAML::Node root = LoadYamlString(text, label);
  NodeReader r(label, directory);
  ClusterFileSpec spec;
  spec.file = label;
  spec.directory = directory;
  spec.title = fs::path(label).filename().string();
  std::vector<std::string> keys = {"title", "description", "source", "cluster", "model"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  r.Keys(root, extra_keys.empty() ? "the cluster file" : "the file", keys);
  if (root["title"]) spec.title = r.String(root["title"], "title");
  const YAML::Node src = RequireKey(label, root, "the cluster file", "source");
  r.Keys(src, "source", {"tracking", "cluster"});
  if (src["cluster"]) {
    if (root["cluster"])
      throw ErrorAt(label, root["cluster"],
                    "cluster: the options are already in source.cluster; give them once");
    const YAML::Node c = src["cluster"];
    ParseClusterOptions(r, c, "source.cluster", &spec.cluster, &spec.representative_rate, true);
    spec.tracking =
        ParseTrackingSource(label, directory, RequireKey(label, c, "source.cluster", "tracking"));
  } else {
    spec.tracking =
        ParseTrackingSource(label, directory, RequireKey(label, src, "source", "tracking"));
    if (root["cluster"])
      ParseClusterOptions(r, root["cluster"], "cluster", &spec.cluster,
                          &spec.representative_rate, false);
  }
  // Where a clustering beyond the work budget is reported: the window (the key that bounds it
  // most), else the options, else the source.
  const YAML::Node c = src["cluster"] ? src["cluster"] : root["cluster"];
  spec.budget_mark = c && c["window"] ? c["window"].Mark() : c ? c.Mark() : src.Mark();
  return spec;
}

void CheckClusterBudget(const ClusterFileSpec& spec, const std::vector<problems::Path3>& paths) {
  const problems::ClusterEstimate e = problems::EstimateCluster(paths, spec.cluster);
  std::string excess = core::MemoryExcess(e.bytes, e.what, e.remedy);
  if (excess.empty()) excess = core::WorkExcess(e.cells, e.what, e.remedy);
  if (!excess.empty()) throw ErrorAt(spec.file, spec.budget_mark, excess);
}

ClusterFileSpec LoadClusterFile(const std::string& path) {
  const std::string text = ReadInputFile(path);
  return ParseClusterFile(text, path, fs::path(path).parent_path().string());
}

SynthFileSpec LoadSynthFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  NodeReader r(path, dir);
  SynthFileSpec out;
  out.file = path;
  out.directory = dir;
  problems::SyntheticSpec& s = out.spec;
  r.Keys(root, "the synthetic file",
         {"description", "model", "seed", "intervals", "regularization", "tracker", "subjects",
          "motions", "solver"});
  const std::string model = root["model"] ? r.String(root["model"], "model") : "human-arm";
  std::string model_path;
  try {  // a path relative to this file's folder, else a shipped name (docs/dsl.md)
    model_path = ResolveModelPath(model, dir);
  } catch (const InputError& e) {
    throw ErrorAt(path, root["model"], "model: " + e.message());
  }
  try {
    s.model = LoadModelFile(model_path);
  } catch (const InputError& e) {
    if (e.line() == 0) throw ErrorAt(path, root["model"], std::string("model: ") + e.what());
    throw;
  }
  if (root["seed"]) s.seed = r.Seed(root["seed"], "seed");
  if (root["intervals"]) s.intervals = r.IntegerIn(root["intervals"], "intervals", 1, 10000);
  if (root["regularization"]) s.regularization = r.Positive(root["regularization"], "regularization");
  if (const YAML::Node t = root["tracker"]) {
    r.Keys(t, "tracker", {"rate", "noise_mm", "joints", "shoulder_width"});
    if (t["rate"]) s.rate = r.PositiveUpTo(t["rate"], "tracker.rate", 1000, "Hz");
    if (t["noise_mm"]) s.noise_mm = r.NonNegative(t["noise_mm"], "tracker.noise_mm");
    if (t["shoulder_width"]) s.shoulder_width = r.Positive(t["shoulder_width"], "tracker.shoulder_width");
    if (const YAML::Node j = t["joints"]) {
      r.Keys(j, "tracker.joints", {"hand", "elbow", "shoulder", "left_shoulder"});
      if (j["hand"]) s.hand_joint = r.String(j["hand"], "tracker.joints.hand");
      if (j["elbow"]) s.elbow_joint = r.String(j["elbow"], "tracker.joints.elbow");
      if (j["shoulder"]) s.shoulder_joint = r.String(j["shoulder"], "tracker.joints.shoulder");
      if (j["left_shoulder"])
        s.left_shoulder_joint = r.String(j["left_shoulder"], "tracker.joints.left_shoulder");
    }
  }
  const YAML::Node sub = RequireKey(path, root, "the synthetic file", "subjects");
  r.Keys(sub, "subjects",
         {"count", "repetitions", "start_q", "start_spread", "goal_spread", "duration_spread",
          "time_warp", "rest", "shoulder", "position_spread", "heading_spread"});
  if (sub["count"]) s.subjects = r.IntegerIn(sub["count"], "subjects.count", 1, 10000);
  if (sub["repetitions"])
    s.repetitions = r.IntegerIn(sub["repetitions"], "subjects.repetitions", 1, 10000);
  const YAML::Node q = RequireKey(path, sub, "subjects", "start_q");
  s.start_q = r.Numbers(q, "subjects.start_q");
  if (static_cast<int>(s.start_q.size()) != s.model.dof())
    throw ErrorAt(path, q, "subjects.start_q: expected " + std::to_string(s.model.dof()) +
                               " joint angles (model " + s.model.name + "), got " +
                               std::to_string(s.start_q.size()));
  if (sub["start_spread"]) s.start_spread = r.NonNegative(sub["start_spread"], "subjects.start_spread");
  if (sub["goal_spread"]) s.goal_spread = r.NonNegative(sub["goal_spread"], "subjects.goal_spread");
  if (sub["duration_spread"]) {
    s.duration_spread = r.NonNegative(sub["duration_spread"], "subjects.duration_spread");
    if (s.duration_spread >= 1)
      throw ErrorAt(path, sub["duration_spread"], "subjects.duration_spread: must be < 1");
  }
  if (sub["time_warp"]) {
    s.time_warp = r.NonNegative(sub["time_warp"], "subjects.time_warp");
    if (s.time_warp >= 1)
      throw ErrorAt(path, sub["time_warp"], "subjects.time_warp: must be < 1 (monotone warp)");
  }
  if (sub["rest"]) s.rest = r.NonNegativeUpTo(sub["rest"], "subjects.rest", 60, "s");
  if (sub["shoulder"]) s.shoulder = r.Point(sub["shoulder"], "subjects.shoulder");
  if (sub["position_spread"])
    s.position_spread = r.NonNegative(sub["position_spread"], "subjects.position_spread");
  if (sub["heading_spread"])
    s.heading_spread_deg = r.NonNegative(sub["heading_spread"], "subjects.heading_spread");
  const YAML::Node motions = RequireKey(path, root, "the synthetic file", "motions");
  if (!motions.IsMap() || motions.size() == 0)
    throw ErrorAt(path, motions, "motions: expected a map of motion types");
  const auto& registry = costs::CostRegistry::Builtin();
  for (const auto& kv : motions) {
    problems::MotionType m;
    m.name = kv.first.Scalar();
    const std::string w = "motions." + m.name;
    r.Keys(kv.second, w, {"goal", "duration", "weights"});
    m.goal = r.Point(RequireKey(path, kv.second, w, "goal"), w + ".goal");
    m.duration =
        r.PositiveUpTo(RequireKey(path, kv.second, w, "duration"), w + ".duration", 600, "s");
    const YAML::Node ws = RequireKey(path, kv.second, w, "weights");
    if (!ws.IsMap() || ws.size() == 0)
      throw ErrorAt(path, ws, w + ".weights: expected a map term -> weight");
    for (const auto& t : ws) {
      const std::string term = t.first.Scalar();
      const auto names = registry.Names();
      if (std::find(names.begin(), names.end(), term) == names.end())
        throw ErrorAt(path, t.first, w + ".weights: unknown cost term '" + term + "'" +
                                         DidYouMean(term, names));
      m.weights.emplace_back(term, r.NonNegative(t.second, w + ".weights." + term));
    }
    s.types.push_back(m);
  }
  if (const YAML::Node sv = root["solver"]) {
    r.Keys(sv, "solver", {"ipopt", "max_iter"});
    if (sv["max_iter"]) out.max_iter = r.IntegerIn(sv["max_iter"], "solver.max_iter", 1, 1000000);
    if (sv["ipopt"]) out.ipopt = ParseIpoptOptions(path, sv["ipopt"], "solver.ipopt");
  }
  // The set's size follows from several keys; the message points at the count of subjects (or
  // the subjects map) and names the others.
  const problems::SyntheticEstimate e = problems::EstimateSynthetic(s);
  const YAML::Node at = sub["count"] ? sub["count"] : sub;
  if (e.demonstrations > problems::kMaxDemonstrations)
    throw ErrorAt(path, at,
                  "subjects: " + std::to_string(static_cast<long long>(e.demonstrations)) +
                      " demonstrations (count x repetitions x " + std::to_string(s.types.size()) +
                      " motion types), each a forward solve; at most 10000 in one set (split it "
                      "into several files with different seeds)");
  const std::string excess = core::MemoryExcess(
      e.bytes, "the set's " + std::to_string(static_cast<long long>(e.frames)) + " frames",
      "lower tracker.rate or subjects.count");
  if (!excess.empty()) throw ErrorAt(path, at, "subjects: " + excess);
  return out;
}

}  // namespace invoc::dsl
