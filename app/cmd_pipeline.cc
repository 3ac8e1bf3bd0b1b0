// invoc pipeline FILE [--out DIR]: tracking -> cluster -> identify per cluster in one run
// (docs/cli.md). Loads the file's tracking source, clusters the recorded motions by DTW of their
// hand paths (k-medoids by default, so that each representative is a recorded motion), and
// identifies the cost weights of each cluster — from all its members jointly (identify_from:
// members, the default) or from its representative alone (medoid) — with the file's problem. Writes
// into DIR (default results/<FILE stem>/):
//   clusters.csv   trajectory,cluster
//   cluster_<c>/   the identify outputs of cluster c (result.json, trajectory.csv, paths.svg,
//                  single_terms.svg)
//   result.json    k, silhouette and per cluster: size, representative, weights, rmsd_mm,
//                  status (with a ground truth: the majority type, its hidden weights, L1 error)
//   summary.md     the same as a Markdown table
// Exit status 0 every identification converged, 1 some did not (files written), 2 bad input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "pipeline/identify_input.h"
#include "app/identify_run.h"
#include "app/joint_identify_run.h"
#include "app/output_folder.h"
#include "report/result_files.h"
#include "app/solve_limits.h"
#include "dsl/pipeline_loader.h"
#include "dsl/yaml_error.h"
#include "problems/clustering.h"
#include "problems/tracking_source.h"
#include "solvers/solve_status.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct PipelineOptions {
  std::string file;
  std::string out;
  int threads = 0;
  bool quiet = false;
  SolveLimits limits;
};

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// A ground_truth.json of `invoc synth`: each segment's type and each type's hidden weights.
struct GroundTruth {
  std::map<std::string, std::string> type_of;  ///< segment name -> type
  std::vector<std::string> segment_types;      ///< in segment order
  std::map<std::string, std::map<std::string, double>> weights;  ///< type -> term -> weight
};

GroundTruth ReadGroundTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw dsl::InputError(path, 0, 0, "cannot read the file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw dsl::InputError(path, 0, 0, std::string("not valid JSON: ") + e.what());
  }
  GroundTruth g;
  try {
    for (const auto& t : j.at("types")) {
      auto& w = g.weights[t.at("name").get<std::string>()];
      for (auto it = t.at("weights").begin(); it != t.at("weights").end(); ++it)
        w[it.key()] = it->get<double>();
    }
    for (const auto& s : j.at("segments")) {
      const std::string type = s.at("type").get<std::string>();
      g.type_of[s.at("name").get<std::string>()] = type;
      g.segment_types.push_back(type);
    }
  } catch (const nlohmann::json::exception& e) {
    throw dsl::InputError(path, 0, 0,
                          std::string("expected the ground_truth.json of invoc synth: ") + e.what());
  }
  return g;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// Cluster c identified from all its members jointly, each with its own recording (smoothed,
/// start and goal by inverse kinematics); the medoid's motion is the one drawn.
IdentifyRunSummary IdentifyMembers(const dsl::PipelineFileSpec& spec,
                                   const models::ArmModel& model,
                                   const std::vector<problems::NamedRecording>& recs,
                                   const problems::ClusterResult& cl, int c,
                                   const IdentifyRunOptions& ro) {
  std::vector<pipeline::IdentifyInput> inputs;
  std::vector<std::string> names;
  int rep = 0;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (cl.labels[i] != c) continue;
    if (static_cast<int>(i) == cl.medoids[c]) rep = static_cast<int>(names.size());
    inputs.push_back(
        pipeline::MakeIdentifyInput(spec.problem, model, problems::Trajectory{}, recs[i].recording));
    names.push_back(recs[i].name);
  }
  return RunJointIdentification(inputs, names, rep, ro);
}

int RunPipeline(const PipelineOptions& opts) {
  const Clock::time_point t0 = Clock::now();
  dsl::PipelineFileSpec spec;
  models::ArmModel model;
  std::vector<problems::NamedRecording> recs;
  GroundTruth truth;
  const bool loaded = [&] {
    try {
      spec = dsl::LoadPipelineFile(opts.file);
      ApplySolveLimits(opts.limits, &spec.problem);
      model = dsl::LoadProblemModel(spec.problem);
      dsl::CheckAgainstModel(spec.problem, model);
      if (!spec.ground_truth.empty()) truth = ReadGroundTruth(spec.ground_truth);
      recs = problems::LoadTrackingSource(spec.cluster.tracking);
      return true;
    } catch (const dsl::InputError& e) {
      std::cerr << e.what() << "\n";
    } catch (const problems::DataError& e) {
      std::cerr << e.what() << "\n";
    }
    return false;
  }();
  if (!loaded) return kExitBadInput;
  const fs::path out = OutputPath(opts.out, opts.file);
  std::vector<fs::path> inputs = InputFilesOf(spec.problem);
  for (const fs::path& f : InputFilesOf(spec.cluster.tracking)) inputs.push_back(f);
  inputs.emplace_back(opts.file);
  inputs.emplace_back(spec.ground_truth);
  // Locked until the command ends, the clusters' folders too.
  const std::unique_ptr<OutputFolder> folder =
      OpenOutputFolder("pipeline", out, inputs, {"clusters.csv", "summary.md", "result.json"});
  if (!folder) return kExitBadInput;
  problems::ClusterOptions& copts = spec.cluster.cluster;
  if (opts.threads > 0) copts.threads = opts.threads;
  if (recs.size() < 2) {
    std::cerr << opts.file << ": the source has " << recs.size()
              << " recorded motion(s); clustering needs at least 2\n";
    return kExitBadInput;
  }
  if (copts.k > static_cast<int>(recs.size())) {
    std::cerr << opts.file << ": k = " << copts.k << " exceeds the " << recs.size()
              << " recorded motions\n";
    return kExitBadInput;
  }

  // --- cluster ---------------------------------------------------------------------------------
  std::vector<problems::Path3> paths;
  std::vector<models::Recording> recordings;
  for (const auto& r : recs) {
    paths.push_back(r.recording.hand);
    recordings.push_back(r.recording);
  }
  try {  // the work of the clustering, before any DTW runs (core/work_budget.h)
    dsl::CheckClusterBudget(spec.cluster, paths);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const problems::DistanceMatrix d = problems::PairwiseDtw(paths, copts.dtw, copts.threads);
  const problems::ClusterResult cl = problems::ClusterWithMatrix(paths, d, copts);
  const std::vector<models::Recording> reps =
      problems::Representatives(cl, recordings, copts, spec.cluster.representative_rate);
  const double cluster_s = Seconds(t0, Clock::now());
  std::ostringstream clusters_csv;
  clusters_csv << "trajectory,cluster\n";
  for (std::size_t i = 0; i < recs.size(); ++i)
    clusters_csv << recs[i].name << "," << cl.labels[i] << "\n";
  if (!opts.quiet)
    std::printf("invoc pipeline %s: %zu motions, %s, k = %d, silhouette %.3f (%.2f s)\n",
                opts.file.c_str(), recs.size(), problems::ClusterMethodName(copts.method), cl.k,
                cl.silhouette, cluster_s);

  // The type of each motion from the ground truth: by segment name, else by order.
  std::vector<std::string> type_of(recs.size());
  if (!spec.ground_truth.empty()) {
    for (std::size_t i = 0; i < recs.size(); ++i) {
      const auto it = truth.type_of.find(recs[i].name);
      if (it != truth.type_of.end())
        type_of[i] = it->second;
      else if (truth.segment_types.size() == recs.size())
        type_of[i] = truth.segment_types[i];
    }
  }

  // --- identify each representative -------------------------------------------------------------
  nlohmann::json clusters = nlohmann::json::array();
  bool all_converged = true;
  int failed_clusters = 0, input_errors = 0;
  std::vector<std::string> terms;
  std::ostringstream rows;
  // identify_from: members — every cluster from all its members at once (a KKT NLP with one
  // lower-level block per member): the noise of M recordings averages where one medoid's does
  // not (docs/method.md, "Noisy recordings"); medoid — from the representative alone.
  const bool joint = spec.identify_from == "members";
  for (int c = 0; c < cl.k; ++c) {
    const std::string name = "cluster_" + std::to_string(c);
    const std::string representative =
        joint ? "all " + std::to_string(cl.sizes[c]) + " members (medoid " +
                    recs[cl.medoids[c]].name + ")"
        : copts.method == problems::ClusterMethod::kKMedoids
            ? recs[cl.medoids[c]].name
            : "DBA barycentre (medoid " + recs[cl.medoids[c]].name + ")";
    IdentifyRunOptions ro;
    ro.file = opts.file + " " + name;
    ro.recording_name = representative;
    ro.out = out / name;
    ro.quiet = true;
    ro.started = Clock::now();
    // A cluster that cannot be identified (its representative out of reach, a folder that
    // cannot be written, …) is recorded with its status and message; the others go on.
    IdentifyRunSummary s;
    std::string error;
    try {
      s = joint ? IdentifyMembers(spec, model, recs, cl, c, ro)
                : RunIdentification(
                      pipeline::MakeIdentifyInput(spec.problem, model, problems::Trajectory{}, reps[c]), ro);
    } catch (const dsl::InputError& e) {
      error = e.what();
      s.status = solvers::status::kInvalidProblem;
    } catch (const std::exception& e) {
      error = e.what();
      s.status = solvers::status::kInternalError;
    }
    if (!error.empty()) {
      ++failed_clusters;
      input_errors += s.status == solvers::status::kInvalidProblem;
      std::cerr << "invoc pipeline: " << name << ": " << error << "\n";
      s.rmsd_mm = std::nan("");
      try {
        report::WriteFileAtomically(out / name / "result.json",
                            report::JsonText({{"command", "identify"}, {"file", ro.file},
                                      {"status", s.status}, {"message", error}}));
      } catch (const std::exception& e) {
        std::cerr << "invoc pipeline: " << name << ": " << e.what() << "\n";
      }
    }
    if (terms.empty()) terms = s.terms;
    all_converged = all_converged && s.converged;
    nlohmann::json j;
    j["cluster"] = c;
    j["folder"] = name;
    j["size"] = cl.sizes[c];
    j["representative"] = representative;
    std::vector<std::string> members;
    std::map<std::string, int> votes;
    for (std::size_t i = 0; i < recs.size(); ++i)
      if (cl.labels[i] == c) {
        members.push_back(recs[i].name);
        if (!type_of[i].empty()) ++votes[type_of[i]];
      }
    j["members"] = members;
    nlohmann::json w = nlohmann::json::object();
    for (std::size_t i = 0; i < s.terms.size(); ++i) w[s.terms[i]] = s.weights[i];
    j["weights"] = w;
    j["rmsd_mm"] = s.rmsd_mm;
    j["status"] = s.status;
    if (!error.empty()) j["message"] = error;
    j["converged"] = s.converged;
    j["iterations"] = s.iterations;
    j["time_s"] = s.total_s;
    std::string type_cell = "", truth_cell = "", l1_cell = "";
    if (!votes.empty()) {
      std::string best;
      int most = 0;
      for (const auto& [t, n] : votes)
        if (n > most) best = t, most = n;
      j["type"] = best;
      j["type_fraction"] = static_cast<double>(most) / cl.sizes[c];
      type_cell = best + " (" + std::to_string(most) + "/" + std::to_string(cl.sizes[c]) + ")";
      const auto tw = truth.weights.find(best);
      if (tw != truth.weights.end() && error.empty()) {
        nlohmann::json hidden = nlohmann::json::object();
        double l1 = 0.0;
        for (std::size_t i = 0; i < s.terms.size(); ++i) {
          const auto it = tw->second.find(s.terms[i]);
          const double h = it == tw->second.end() ? 0.0 : it->second;
          hidden[s.terms[i]] = h;
          l1 += std::abs(s.weights[i] - h);
          truth_cell += (i ? ", " : "") + Fixed(h, 2);
        }
        for (const auto& [term, h] : tw->second)  // hidden terms the problem does not have
          if (!w.contains(term)) l1 += std::abs(h);
        j["true_weights"] = hidden;
        j["l1_error"] = l1;
        l1_cell = Fixed(l1, 3);
      }
    }
    clusters.push_back(j);
    std::string wcell;
    for (std::size_t i = 0; i < s.weights.size(); ++i) wcell += (i ? ", " : "") + Fixed(s.weights[i], 3);
    rows << "| " << c << " | " << cl.sizes[c] << " | " << representative << " | " << wcell << " | "
         << Fixed(s.rmsd_mm, 2) << " | " << s.status << " | " << Fixed(s.total_s, 1);
    if (!spec.ground_truth.empty()) rows << " | " << type_cell << " | " << truth_cell << " | " << l1_cell;
    rows << " |\n";
    if (!opts.quiet) {
      std::printf("%s: %d motions, representative %s: weights", name.c_str(), cl.sizes[c],
                  representative.c_str());
      for (std::size_t i = 0; i < s.terms.size(); ++i)
        std::printf(" %s %.3f", s.terms[i].c_str(), s.weights[i]);
      std::printf(", RMSD %.2f mm, %s (%.1f s)%s%s\n", s.rmsd_mm, s.status.c_str(), s.total_s,
                  type_cell.empty() ? "" : ", type ", type_cell.c_str());
      std::fflush(stdout);
    }
  }

  nlohmann::json result;
  result["command"] = "pipeline";
  result["file"] = opts.file;
  result["title"] = spec.title;
  result["status"] = all_converged                ? "solved"
                     : failed_clusters == cl.k ? "failed"
                                               : "not_converged";
  result["problem"] = spec.problem_file;
  result["method"] = problems::ClusterMethodName(copts.method);
  result["identify_method"] =
      spec.problem.identify ? spec.problem.identify->method : dsl::IdentifySpec{}.method;
  result["intervals"] = spec.problem.intervals;
  result["identify_from"] = spec.identify_from;
  result["k"] = cl.k;
  result["k_chosen_by"] = copts.k > 0 ? "given" : "silhouette";
  result["silhouette"] = cl.silhouette;
  result["sizes"] = cl.sizes;
  result["trajectories"] = recs.size();
  result["terms"] = terms;
  result["clusters"] = clusters;
  if (!spec.ground_truth.empty()) result["ground_truth"] = spec.ground_truth;
  result["timing"] = {{"total_s", Seconds(t0, Clock::now())}, {"cluster_s", cluster_s}};

  std::ostringstream md;
  md << "# " << spec.title << "\n\n"
     << recs.size() << " motions, " << problems::ClusterMethodName(copts.method) << ", k = " << cl.k
     << " (silhouette " << Fixed(cl.silhouette, 3) << "); identify "
     << result["identify_method"].get<std::string>() << ", N = " << spec.problem.intervals
     << ". Weights in the order";
  for (const auto& t : terms) md << " " << t;
  md << ".\n\n| cluster | size | representative | weights | RMSD (mm) | status | time (s)";
  if (!spec.ground_truth.empty()) md << " | majority type | hidden weights | L1 error";
  md << " |\n|---|---|---|---|---|---|---";
  if (!spec.ground_truth.empty()) md << "|---|---|---";
  md << "|\n" << rows.str();
  try {
    std::vector<std::pair<std::string, std::string>> files = {
        {"clusters.csv", clusters_csv.str()}, {"summary.md", md.str()}};
    report::WriteResultSet(out, std::move(files), result);
  } catch (const std::exception& e) {
    std::cerr << "invoc pipeline: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("wrote %s/{clusters.csv, result.json, summary.md, cluster_<c>/} (%.1f s)\n",
                out.string().c_str(), Seconds(t0, Clock::now()));
  // Every cluster rejected as bad input: the input is bad (2); otherwise 1 when any failed.
  if (input_errors == cl.k) return kExitBadInput;
  return all_converged ? kExitSuccess : kExitNotConverged;
}

}  // namespace

void RegisterPipelineCommand(CommandRegistry& registry) {
  PipelineOptions& opts = registry.Options<PipelineOptions>();
  CLI::App* cmd = registry.Add(
      "pipeline", "tracking -> cluster -> identify per cluster, with a summary of the weights",
      [&opts] { return RunPipeline(opts); });
  cmd->add_option("FILE", opts.file, "pipeline file (YAML, docs/sources.md)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->add_option("--threads", opts.threads, "threads of the DTW matrix (default: all cores)")
      ->check(CLI::Range(0, 256));
  AddSolveLimitOptions(cmd, &opts.limits, true);
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes clusters.csv, result.json, summary.md and cluster_<c>/ (the identify outputs) into "
      "--out; a cluster that fails is recorded with its status and the others go on. Exit "
      "status: 0 every cluster identified, 1 some not converged or failed (files written), 2 "
      "bad input (also when every cluster was rejected as bad input).");
}

}  // namespace invoc::app
