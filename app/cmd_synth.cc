// invoc synth FILE [--out DIR]: a synthetic set of kitchen-like demonstrations (problems/
// synthetic.h) from a YAML description (docs/sources.md): forward solves of the arm model with
// each motion type's hidden weights, written in the TUM Kitchen layout (poses.csv, labels.csv)
// with ground_truth.json (motion type and hidden weights per segment). Exit status 0, 1 when a
// forward solve did not converge (nothing written), 2 bad input.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "report/result_files.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "problems/synthetic.h"
#include "solvers/ipopt_solver.h"

namespace invoc::app {
namespace {
struct SynthOptions {
  std::string file;
  std::string out;
  bool quiet = false;
};

nlohmann::json Weights(const problems::MotionType& m) {
  nlohmann::json w = nlohmann::json::object();
  for (const auto& [term, value] : m.weights) w[term] = value;
  return w;
}

int RunSynth(const SynthOptions& opts) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  dsl::SynthFileSpec file;
  try {
    file = dsl::LoadSynthFile(opts.file);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "synth", out, {opts.file}, {"poses.csv", "labels.csv", "ground_truth.json"});
  if (!folder) return kExitBadInput;
  solvers::IpoptSolverOptions so;
  so.ipopt = file.ipopt;
  if (!so.ipopt.count("tol")) so.ipopt["tol"] = "1e-8";
  so.max_iter = file.max_iter;
  const solvers::IpoptSolver solver(so);
  int solves = 0;
  const problems::ForwardSolve solve = [&](core::Nlp& nlp, std::string* status) {
    const solvers::SolveReport r = solver.Solve(nlp);
    *status = r.status;
    ++solves;
    if (!opts.quiet)
      std::printf("  solve %d: %s, %d iterations, %.3f s\n", solves, r.status.c_str(),
                  r.iterations, r.timing.total_s);
    return r.converged() ? r.x : std::vector<double>{};
  };
  problems::SyntheticSet set;
  try {
    set = problems::GenerateSynthetic(file.spec, solve);
  } catch (const std::invalid_argument& e) {
    std::cerr << opts.file << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::cerr << opts.file << ": " << e.what() << "\n";
    return kExitNotConverged;
  }
  const problems::SyntheticSpec& s = file.spec;
  nlohmann::json truth;
  truth["command"] = "synth";
  truth["file"] = fs::path(opts.file).filename().string();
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
  truth["timing"] = {{"total_s", std::chrono::duration<double>(
                                     std::chrono::steady_clock::now() - t0).count()}};
  try {
    // Together, ground_truth.json last with the others' manifest (report/result_files.h).
    report::WriteResultSet(out, problems::TumKitchenFiles(set), truth, "ground_truth.json");
  } catch (const std::exception& e) {
    std::cerr << "invoc synth: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("invoc synth: %zu demonstrations, %zu frames -> %s\n", set.segments.size(),
                set.time.size(), out.string().c_str());
  return kExitSuccess;
}
}  // namespace

void RegisterSynthCommand(CommandRegistry& registry) {
  SynthOptions& opts = registry.Options<SynthOptions>();
  CLI::App* cmd = registry.Add(
      "synth",
      "generate synthetic kitchen demonstrations: forward solves with hidden weights per motion "
      "type, written in the TUM Kitchen layout with ground_truth.json",
      [&opts] { return RunSynth(opts); });
  cmd->add_option("FILE", opts.file, "synthetic-set file (YAML, docs/sources.md)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->add_flag("--quiet", opts.quiet, "no progress lines");
  cmd->footer("Writes poses.csv, labels.csv and ground_truth.json into --out. Exit status: 0 "
              "success, 1 a forward solve did not converge, 2 bad input.");
}

}  // namespace invoc::app
