#include "report/synth_result.h"

#include "report/result_files.h"

namespace invoc::report {
namespace {

nlohmann::json Weights(const problems::MotionType& m) {
  nlohmann::json w = nlohmann::json::object();
  for (const auto& [term, value] : m.weights) w[term] = value;
  return w;
}

}  // namespace

nlohmann::json SynthGroundTruthJson(const dsl::SynthFileSpec& file,
                                    const pipeline::SynthesizeResult& result,
                                    const std::string& path) {
  const problems::SyntheticSpec& s = file.spec;
  const problems::SyntheticSet& set = result.set;
  nlohmann::json truth;
  truth["command"] = "synth";
  truth["file"] = std::filesystem::path(path).filename().string();
  truth["model"] = s.model.name;
  truth["joint_names"] = s.model.ActiveJointNames();
  truth["seed"] = s.seed;
  truth["rate"] = s.rate;
  truth["noise_mm"] = s.noise_mm;
  truth["intervals"] = s.intervals;
  truth["frames"] = set.time.size();
  truth["joints"] = {{"hand", s.hand_joint},
                     {"elbow", s.elbow_joint},
                     {"shoulder", s.shoulder_joint},
                     {"left_shoulder", s.left_shoulder_joint}};
  nlohmann::json types = nlohmann::json::array();
  for (const problems::MotionType& m : s.types)
    types.push_back({{"name", m.name},
                     {"weights", Weights(m)},
                     {"goal", m.goal},
                     {"duration", m.duration}});
  truth["types"] = types;
  nlohmann::json segs = nlohmann::json::array();
  for (const problems::SyntheticSegment& g : set.segments) {
    const problems::MotionType& m = s.types[g.type];
    segs.push_back({{"name", std::to_string(g.first_instance) + "-" +
                                 std::to_string(g.last_instance)},
                    {"type", m.name},
                    {"type_index", g.type},
                    {"weights", Weights(m)},
                    {"subject", g.subject},
                    {"repetition", g.repetition},
                    {"start_q", g.start_q},
                    {"goal", g.goal},
                    {"duration", g.duration},
                    {"time_warp", g.warp},
                    {"first_instance", g.first_instance},
                    {"last_instance", g.last_instance},
                    {"shoulder_w", g.shoulder_w},
                    {"heading_deg", g.heading_deg},
                    {"solver_status", g.solver_status}});
  }
  truth["segments"] = segs;
  truth["timing"] = {{"total_s", result.total_s}};
  return truth;
}

void WriteSynthResult(const std::filesystem::path& dir, const dsl::SynthFileSpec& file,
                      const pipeline::SynthesizeResult& result, const std::string& path) {
  // Together, ground_truth.json last with the others' manifest (report/result_files.h).
  WriteResultSet(dir, problems::TumKitchenFiles(result.set),
                 SynthGroundTruthJson(file, result, path), "ground_truth.json");
}

}  // namespace invoc::report
