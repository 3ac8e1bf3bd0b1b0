#include "dsl/source_registry.h"

#include <stdexcept>
#include <utility>

#include "dsl/yaml_reader.h"
#include "problems/tracking_source.h"

namespace invoc::dsl {
namespace {

/// The checks every single-recording source shares: at least 4 samples (the smoothing fit and
/// the distance need them), at the source's `file`.
void CheckSamples(const ProblemSpec& spec, const SourceSpec& src, const models::Recording& r) {
  if (r.t.size() < 4)
    throw spec.ErrorAt(src.file_where, "source.tracking.file: at least 4 samples are needed, " +
                                           src.file + " has " + std::to_string(r.t.size()));
}

/// trajectory.csv (or a column-mapped CSV): the file as read, sampled at `rate` where it has no
/// time column.
SourceRecording LoadCsv(const ProblemSpec& spec) {
  const SourceSpec& src = *spec.source;
  SourceRecording out;
  if (src.columns) {
    problems::ColumnMap map;
    map.time = src.columns->time;
    for (int k = 0; k < 3; ++k) map.hand[k] = src.columns->hand[k];
    if (!src.columns->elbow.empty())
      for (int k = 0; k < 3; ++k) map.elbow[k] = src.columns->elbow[k];
    map.length_scale = problems::LengthScale(src.length_unit);
    map.time_scale = src.time_unit == "ms" ? 1e-3 : 1.0;
    out.trajectory = problems::ReadMappedCsv(src.file, map);
  } else {
    out.trajectory = problems::ReadTrajectoryCsv(src.file);
  }
  try {
    out.recording = out.trajectory.ToRecording(src.rate);
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(src.where, "source.tracking: " + std::string(e.what()) +
                                      " (source.tracking.rate)");
  }
  CheckSamples(spec, src, out.recording);
  out.name = std::filesystem::path(src.file).stem().string();
  return out;
}

std::string SegmentList(const std::vector<problems::TrackedSegment>& segments) {
  std::string s;
  for (std::size_t i = 0; i < segments.size() && i < 20; ++i)
    s += (i ? ", " : "") + std::to_string(i) + ": " + segments[i].name;
  if (segments.size() > 20) s += ", ...";
  return s;
}

/// A TUM Kitchen poses file: segmented (and resampled) exactly as a cluster file's source —
/// problems::LoadTrackingSource with the same options — then one reach, `segment`.
SourceRecording LoadTum(const ProblemSpec& spec) {
  const SourceSpec& src = *spec.source;
  problems::TrackingSourceOptions o;
  o.format = problems::TrackingFormat::kTumKitchen;
  o.folder = std::filesystem::path(src.file).parent_path().string();
  o.tum = src.tum;
  o.tum.poses_file = std::filesystem::path(src.file).filename().string();
  std::vector<problems::TrackedSegment> segments = problems::LoadTumKitchen(o.folder, o.tum);
  if (segments.empty())
    throw spec.ErrorAt(src.file_where,
                       "source.tracking.file: no reaching motion found in " + src.file +
                           " (see source.tracking.segmentation, label, speed, min_duration)");
  std::size_t pick = 0;
  if (src.segment.empty()) {
    if (segments.size() > 1)
      throw spec.ErrorAt(src.where, "source.tracking: " + src.file + " holds " +
                                        std::to_string(segments.size()) +
                                        " reaching motions; choose one with "
                                        "source.tracking.segment (an index or a name: " +
                                        SegmentList(segments) + ")");
  } else {
    bool found = false;
    for (std::size_t i = 0; i < segments.size() && !found; ++i)
      if (segments[i].name == src.segment || std::to_string(i) == src.segment) {
        pick = i;
        found = true;
      }
    if (!found)
      throw spec.ErrorAt(src.segment_where, "source.tracking.segment: no reaching motion '" +
                                                src.segment + "' in " + src.file + " (" +
                                                SegmentList(segments) + ")");
  }
  SourceRecording out;
  out.name = segments[pick].name;
  out.recording = std::move(segments[pick].recording);
  const models::Recording& r = out.recording;
  out.trajectory.t = r.t;
  out.trajectory.hand = r.hand;
  out.trajectory.elbow = r.elbow;
  CheckSamples(spec, src, r);
  return out;
}

}  // namespace

const SourceRegistry& SourceRegistry::Builtin() {
  static const SourceRegistry registry = [] {
    SourceRegistry r;
    const std::string recording = "identify, sweep, sparsity (source:), cluster, pipeline";
    r.Add({"trajectory-csv", "source.tracking: {file: F} (format csv, no columns)", recording,
           "a trajectory.csv as invoc solve writes it: t, hand_x/y/z or x/y/z, elbow_x/y/z, "
           "q_<joint>",
           LoadCsv});
    r.Add({"csv-columns", "source.tracking: {file: F, columns: {...}}", recording,
           "any CSV file through a column map (time, hand, elbow; length_unit, time_unit)",
           LoadCsv});
    r.Add({"tum-kitchen", "source.tracking: {file: poses.csv, format: tum-kitchen}", recording,
           "TUM Kitchen Data Set poses.csv (+ labels.csv), mm, segmented into reaches; one "
           "reach (segment) in a problem file",
           LoadTum});
    r.Add({"synthetic", "invoc synth FILE (subjects, motions, tracker)", "synth",
           "kitchen-like demonstrations with known weights, written as a TUM Kitchen folder",
           nullptr});
    r.Add({"cluster", "invoc cluster FILE (source.tracking + cluster), pipeline files",
           "cluster, pipeline",
           "the recordings of a tracking source grouped by DTW; the representatives identified",
           nullptr});
    r.Add({"robot", "source.robot: {...} (model file or URDF)", "transfer, validate",
           "a transfer task on a robot: identified weights, start, goal or a mapped human reach",
           nullptr});
    r.Add({"icub", "source.icub: {...} (model icub-arm)", "transfer, validate",
           "as robot, with the iCub's human-to-robot rotation diag(-1, -1, 1)", nullptr});
    return r;
  }();
  return registry;
}

void SourceRegistry::Add(SourceInfo info) {
  if (Find(info.name)) throw std::invalid_argument("source '" + info.name + "' already registered");
  sources_.push_back(std::move(info));
}

const SourceInfo* SourceRegistry::Find(const std::string& name) const {
  for (const SourceInfo& s : sources_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> SourceRegistry::Names() const {
  std::vector<std::string> names;
  for (const SourceInfo& s : sources_) names.push_back(s.name);
  return names;
}

std::string SourceName(const SourceSpec& source) {
  if (source.kind != "tracking") return source.kind;
  if (source.format == "tum-kitchen") return "tum-kitchen";
  return source.columns ? "csv-columns" : "trajectory-csv";
}

SourceRecording LoadSourceRecording(const ProblemSpec& spec, const SourceRegistry& registry) {
  if (!spec.source)
    throw spec.ErrorAt(spec.root_where,
                       "the problem file: identify needs a 'source' (the recorded motion)");
  const std::string name = SourceName(*spec.source);
  const SourceInfo* info = registry.Find(name);
  if (!info || !info->load)
    throw spec.ErrorAt(spec.source->where,
                       "source." + spec.source->kind + ": not a recorded motion (" +
                           (info ? info->commands : "no such source") +
                           "); identify reads source: tracking:");
  return info->load(spec);
}

void ParseTumKitchenKeys(NodeReader& r, const YAML::Node& t, const std::string& w,
                         problems::TumKitchenOptions* options) {
  problems::TumKitchenOptions& k = *options;
  auto time_scale = [&](const YAML::Node& n) {
    return r.Enum(n, w + ".time_unit", {"s", "ms"}) == "ms" ? 1e-3 : 1.0;
  };
  auto length_scale = [&](const YAML::Node& n) {
    return problems::LengthScale(r.Enum(n, w + ".length_unit", {"m", "cm", "mm"}));
  };
  if (t["joints"]) {
    const YAML::Node j = t["joints"];
    r.Keys(j, w + ".joints", {"hand", "elbow", "shoulder", "left_shoulder"});
    if (j["hand"]) k.hand_joint = r.String(j["hand"], w + ".joints.hand");
    if (j["elbow"]) k.elbow_joint = r.String(j["elbow"], w + ".joints.elbow");
    if (j["shoulder"]) k.shoulder_joint = r.String(j["shoulder"], w + ".joints.shoulder");
    if (j["left_shoulder"])
      k.left_shoulder_joint = r.String(j["left_shoulder"], w + ".joints.left_shoulder");
  }
  if (t["heading"] && !(t["heading"].IsScalar() && t["heading"].Scalar() == "auto"))
    k.heading_deg = r.Number(t["heading"], w + ".heading");
  if (t["length_unit"]) k.length_scale = length_scale(t["length_unit"]);
  if (t["time_unit"]) k.time_scale = time_scale(t["time_unit"]);
  if (t["segmentation"])
    k.segmentation = problems::ParseSegmentation(
        r.Enum(t["segmentation"], w + ".segmentation", {"auto", "labels", "speed"}));
  if (t["label"]) k.label = r.String(t["label"], w + ".label");
  if (t["label_column"]) k.label_column = r.String(t["label_column"], w + ".label_column");
  if (t["speed"]) {
    const YAML::Node s = t["speed"];
    r.Keys(s, w + ".speed", {"low", "high", "smoothing"});
    if (s["low"]) k.speed_low = r.Positive(s["low"], w + ".speed.low");
    if (s["high"]) k.speed_high = r.Positive(s["high"], w + ".speed.high");
    if (s["smoothing"])
      k.smoothing = r.IntegerIn(s["smoothing"], w + ".speed.smoothing", 0, 100000);
  }
  if (t["min_duration"])
    k.min_duration = r.NonNegativeUpTo(t["min_duration"], w + ".min_duration", 3600, "s");
  if (t["shoulder_origin"])
    k.shoulder_origin = problems::ParseShoulderOrigin(
        r.Enum(t["shoulder_origin"], w + ".shoulder_origin", {"frame", "mean", "median"}));
  if (t["rest_window"])
    k.rest_window = r.NonNegativeUpTo(t["rest_window"], w + ".rest_window", 3600, "s");
  if (t["rate"]) k.rate = r.NonNegativeUpTo(t["rate"], w + ".rate", 10000, "Hz");
}

}  // namespace invoc::dsl
