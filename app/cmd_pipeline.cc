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
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/solve_limits.h"
#include "dsl/pipeline_loader.h"
#include "dsl/yaml_error.h"
#include "pipeline/kitchen_pipeline.h"
#include "problems/tracking_source.h"
#include "report/identify_result.h"
#include "report/kitchen_pipeline_result.h"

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

/// The pipeline file, its problem's model, the ground truth and the recorded motions; false
/// (the error printed) for bad input.
bool LoadInput(const PipelineOptions& opts, pipeline::KitchenPipelineInput* input) {
  try {
    *input = pipeline::LoadKitchenPipelineInput(opts.file);
    ApplySolveLimits(opts.limits, &input->spec.problem);
    return true;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
  }
  return false;
}

/// The terminal lines of the pipeline, and each cluster's files: its identify outputs in
/// cluster_<c>/ as it is identified (a failure to write them fails the cluster), or the
/// result.json of a cluster that failed.
/// The cluster's 95 % half widths per term (joint over the members, or the medoid's) and, for a
/// joint identification, each member recording's own at the cluster's weights.
void PrintRegions(const pipeline::KitchenCluster& k) {
  const pipeline::WeightUncertainty& u = k.weight_uncertainty;
  if (!u.ok) return;
  auto widths = [&](const pipeline::WeightUncertainty& v) {
    std::string text;
    char buf[96];
    for (std::size_t i = 0; i < v.terms.size(); ++i) {
      std::snprintf(buf, sizeof buf, " %s ±%.3f", v.terms[i].c_str(), v.weight_half_width[i]);
      text += buf;
    }
    return text;
  };
  std::printf("  %s region (95 %%):%s\n",
              k.member_uncertainty.empty() ? "the representative's" : "joint", widths(u).c_str());
  for (std::size_t m = 0; m < k.member_uncertainty.size(); ++m)
    if (k.member_uncertainty[m].ok)
      std::printf("  %s alone at these weights:%s\n", k.member_names[m].c_str(),
                  widths(k.member_uncertainty[m]).c_str());
}

class PipelineWriter : public pipeline::KitchenPipelineObserver {
 public:
  PipelineWriter(const PipelineOptions& opts, fs::path out) : opts_(opts), out_(std::move(out)) {}

  void OnClustered(const pipeline::ClusterResult& cl, double cluster_s) override {
    if (opts_.quiet) return;
    std::printf("invoc pipeline %s: %zu motions, %s, k = %d, silhouette %.3f (%.2f s)\n",
                opts_.file.c_str(), cl.motions.size(),
                problems::ClusterMethodName(cl.options.method), cl.k(), cl.clusters.silhouette,
                cluster_s);
  }
  void OnClusterIdentified(const pipeline::KitchenCluster& k,
                           const pipeline::ClusterIdentification& id) override {
    if (id.joint) report::WriteJointIdentifyResult(out_ / k.folder, *id.inputs, *id.joint);
    if (id.single) report::WriteIdentifyResult(out_ / k.folder, id.inputs->front(), *id.single);
  }
  void OnClusterDone(const pipeline::KitchenCluster& k) override {
    if (k.failed()) {
      std::cerr << "invoc pipeline: " << k.folder << ": " << k.message << "\n";
      try {
        report::WriteFailedClusterResult(out_ / k.folder, opts_.file + " " + k.folder, k);
      } catch (const std::exception& e) {
        std::cerr << "invoc pipeline: " << k.folder << ": " << e.what() << "\n";
      }
    }
    if (opts_.quiet) return;
    std::printf("%s: %d motions, representative %s: weights", k.folder.c_str(), k.size,
                k.representative.c_str());
    for (std::size_t i = 0; i < k.terms.size(); ++i)
      std::printf(" %s %.3f", k.terms[i].c_str(), k.weights[i]);
    const std::string type = report::MajorityTypeCell(k);
    std::printf(", RMSD %.2f mm, %s (%.1f s)%s%s\n", k.rmsd_mm, k.status.c_str(), k.time_s,
                type.empty() ? "" : ", type ", type.c_str());
    PrintRegions(k);
    std::fflush(stdout);
  }

 private:
  const PipelineOptions& opts_;
  fs::path out_;
};

int RunPipeline(const PipelineOptions& opts) {
  const Clock::time_point t0 = Clock::now();
  pipeline::KitchenPipelineInput input;
  if (!LoadInput(opts, &input)) return kExitBadInput;
  const dsl::PipelineFileSpec& spec = input.spec;
  const fs::path out = OutputPath(opts.out, opts.file);
  std::vector<fs::path> inputs = InputFilesOf(spec.problem);
  for (const fs::path& f : InputFilesOf(spec.cluster.tracking)) inputs.push_back(f);
  inputs.emplace_back(opts.file);
  inputs.emplace_back(spec.ground_truth);
  // Locked until the command ends, the clusters' folders too.
  const std::unique_ptr<OutputFolder> folder =
      OpenOutputFolder("pipeline", out, inputs, {"clusters.csv", "summary.md", "result.json", "report.html"});
  if (!folder) return kExitBadInput;

  pipeline::KitchenPipelineOptions options;
  options.threads = opts.threads;
  options.started = t0;
  PipelineWriter writer(opts, out);
  pipeline::KitchenPipelineResult result;
  try {  // too few motions, a k above their number, work above the budget: before any DTW
    result = pipeline::RunKitchenPipeline(input, options, writer);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    report::WriteKitchenPipelineResult(out, spec, result, opts.file);
  } catch (const std::exception& e) {
    std::cerr << "invoc pipeline: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("wrote %s/{clusters.csv, result.json, summary.md, cluster_<c>/} (%.1f s)\n",
                out.string().c_str(), Seconds(t0, Clock::now()));
  // Every cluster rejected as bad input: the input is bad (2); otherwise 1 when any failed.
  if (result.input_errors == result.clustering.k()) return kExitBadInput;
  return result.all_converged ? kExitSuccess : kExitNotConverged;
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
