// invoc cluster FILE [--out DIR]: groups the recorded motions of a tracking source by DTW of
// their hand paths (k-means with DBA barycentres, or k-medoids; k given or by silhouette), as in
// Fig. 5 of the paper. Writes into DIR (default results/<FILE stem>/):
//   clusters.csv      trajectory,cluster (clusters numbered from 0)
//   distances.csv     the pairwise DTW matrix, a header row and column of trajectory names
//   result.json       k, method, silhouette (and per k when chosen), sizes, inertia, timing
//   cluster_<c>.csv   each cluster's representative motion (t, hand_x…, elbow_x…), the
//                     recorded motion of an identify problem
//   clusters.svg      the hand paths in three planes, coloured by cluster
// Exit status 0, 2 bad input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "dsl/source_loader.h"
#include "dsl/input_error.h"
#include "pipeline/cluster.h"
#include "problems/tracking_source.h"
#include "report/cluster_result.h"

namespace invoc::app {
namespace {

struct ClusterCommandOptions {
  std::string file;
  std::string out;
  int threads = 0;
};

int RunCluster(const ClusterCommandOptions& opts) {
  namespace fs = std::filesystem;
  pipeline::ClusterOptions cluster_options;  // its clock starts here: load_s includes loading
  cluster_options.threads = opts.threads;
  dsl::ClusterFileSpec spec;
  std::vector<problems::NamedRecording> recs;
  try {
    spec = dsl::LoadClusterFile(opts.file);
    recs = problems::LoadTrackingSource(spec.tracking);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  std::vector<fs::path> inputs = InputFilesOf(spec.tracking);
  inputs.emplace_back(opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "cluster", out, inputs, {"clusters.csv", "distances.csv", "clusters.svg", "result.json", "report.html"});
  if (!folder) return kExitBadInput;
  pipeline::ClusterResult result;
  try {  // too few motions, a k above their number, work above the budget: before any DTW
    result = pipeline::Cluster(spec, std::move(recs), cluster_options);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    report::WriteClusterResult(out, result, opts.file, spec.title);
  } catch (const std::exception& e) {
    std::cerr << "invoc cluster: " << e.what() << "\n";
    return kExitBadInput;
  }
  const problems::ClusterResult& r = result.clusters;
  std::printf("invoc cluster %s: %zu motions, %s, k = %d, silhouette %.3f, sizes",
              opts.file.c_str(), result.motions.size(),
              problems::ClusterMethodName(result.options.method), r.k, r.silhouette);
  for (int s : r.sizes) std::printf(" %d", s);
  std::printf(" -> %s\n", out.string().c_str());
  return kExitSuccess;
}
}  // namespace

void RegisterClusterCommand(CommandRegistry& registry) {
  ClusterCommandOptions& opts = registry.Options<ClusterCommandOptions>();
  CLI::App* cmd = registry.Add(
      "cluster", "cluster recorded motions by DTW of their hand paths (k-means with DBA, or k-medoids)",
      [&opts] { return RunCluster(opts); });
  cmd->add_option("FILE", opts.file, "cluster file (YAML, docs/sources.md)")->required();
  cmd->add_option("--out", opts.out, "output folder (default: results/<FILE stem>)");
  cmd->add_option("--threads", opts.threads, "threads of the DTW matrix (default: all cores)")
      ->check(CLI::Range(0, 256));
  cmd->footer("Writes clusters.csv, distances.csv, result.json, cluster_<c>.csv and clusters.svg "
              "into --out. Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
