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
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "report/result_files.h"
#include "report/svg_plot.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "problems/clustering.h"
#include "problems/tracking_source.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;

struct ClusterCommandOptions {
  std::string file;
  std::string out;
  int threads = 0;
};

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string RecordingCsv(const models::Recording& r) {
  std::ostringstream s;
  const bool elbow = r.elbow.size() == r.hand.size() && !r.elbow.empty();
  s << "t,hand_x,hand_y,hand_z" << (elbow ? ",elbow_x,elbow_y,elbow_z" : "") << "\n";
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    s << Num(r.t[k]);
    for (int a = 0; a < 3; ++a) s << "," << Num(r.hand[k][a]);
    if (elbow)
      for (int a = 0; a < 3; ++a) s << "," << Num(r.elbow[k][a]);
    s << "\n";
  }
  return s.str();
}

/// A qualitative palette (Okabe–Ito, colour-blind safe), repeated beyond eight clusters.
const char* Colour(int c) {
  static const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                   "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return kPalette[c % 8];
}

std::string ClusterSvg(const std::vector<problems::NamedRecording>& recs,
                       const problems::ClusterResult& r,
                       const std::vector<models::Recording>& reps, const std::string& title) {
  const char* names[3] = {"x (m)", "y (m)", "z (m)"};
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  report::SvgFigure fig(3, 380, 340);
  fig.set_title(title);
  for (const auto& pl : planes) {
    report::LinePlot plot(std::string("hand paths, ") + "xyz"[pl[0]] + "-" + "xyz"[pl[1]],
                  names[pl[0]], names[pl[1]]);
    plot.set_equal_aspect(true);
    std::vector<bool> named(r.k, false);
    for (std::size_t i = 0; i < recs.size(); ++i) {
      report::PlotSeries s;
      const int c = r.labels[i];
      if (!named[c]) {
        s.name = "cluster " + std::to_string(c) + " (" + std::to_string(r.sizes[c]) + ")";
        named[c] = true;
      }
      s.color = Colour(c);
      for (const auto& p : recs[i].recording.hand) {
        s.x.push_back(p[pl[0]]);
        s.y.push_back(p[pl[1]]);
      }
      plot.AddSeries(std::move(s));
    }
    for (int c = 0; c < r.k && c < static_cast<int>(reps.size()); ++c) {
      report::PlotSeries s;
      s.name = c == 0 ? "representatives" : "";
      s.color = Colour(c);
      s.dashed = true;
      for (const auto& p : reps[c].hand) {
        s.x.push_back(p[pl[0]]);
        s.y.push_back(p[pl[1]]);
      }
      plot.AddSeries(std::move(s));
    }
    fig.Add(std::move(plot));
  }
  return fig.Render();
}

int RunCluster(const ClusterCommandOptions& opts) {
  namespace fs = std::filesystem;
  const Clock::time_point t0 = Clock::now();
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
      "cluster", out, inputs, {"clusters.csv", "distances.csv", "clusters.svg", "result.json"});
  if (!folder) return kExitBadInput;
  if (opts.threads > 0) spec.cluster.threads = opts.threads;
  if (recs.size() < 2) {
    std::cerr << opts.file << ": the source has " << recs.size()
              << " recorded motion(s); clustering needs at least 2\n";
    return kExitBadInput;
  }
  if (spec.cluster.k > static_cast<int>(recs.size())) {
    std::cerr << opts.file << ": k = " << spec.cluster.k << " exceeds the " << recs.size()
              << " recorded motions\n";
    return kExitBadInput;
  }
  std::vector<problems::Path3> paths;
  std::vector<models::Recording> recordings;
  for (const auto& r : recs) {
    paths.push_back(r.recording.hand);
    recordings.push_back(r.recording);
  }
  const Clock::time_point t_load = Clock::now();
  try {  // the work of the clustering, before any DTW runs (core/work_budget.h)
    dsl::CheckClusterBudget(spec, paths);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const problems::DistanceMatrix d =
      problems::PairwiseDtw(paths, spec.cluster.dtw, spec.cluster.threads);
  const Clock::time_point t_matrix = Clock::now();
  const problems::ClusterResult r = problems::ClusterWithMatrix(paths, d, spec.cluster);
  const std::vector<models::Recording> reps =
      problems::Representatives(r, recordings, spec.cluster, spec.representative_rate);
  const Clock::time_point t_cluster = Clock::now();

  std::ostringstream clusters, dist;
  clusters << "trajectory,cluster\n";
  dist << "trajectory";
  for (const auto& rec : recs) dist << "," << rec.name;
  dist << "\n";
  for (std::size_t i = 0; i < recs.size(); ++i) {
    clusters << recs[i].name << "," << r.labels[i] << "\n";
    dist << recs[i].name;
    for (std::size_t j = 0; j < recs.size(); ++j) dist << "," << Num(d(i, j));
    dist << "\n";
  }
  nlohmann::json result;
  result["command"] = "cluster";
  result["file"] = opts.file;
  result["status"] = "solved";
  result["method"] = problems::ClusterMethodName(spec.cluster.method);
  result["k"] = r.k;
  result["k_chosen_by"] = spec.cluster.k > 0 ? "given" : "silhouette";
  result["silhouette"] = r.silhouette;
  nlohmann::json by_k = nlohmann::json::object();
  for (const auto& [k, s] : r.silhouette_by_k) by_k[std::to_string(k)] = s;
  result["silhouette_by_k"] = by_k;
  result["sizes"] = r.sizes;
  result["inertia"] = r.inertia;
  result["trajectories"] = recs.size();
  result["window"] = spec.cluster.dtw.window;
  result["normalize_start"] = spec.cluster.dtw.normalize_start;
  result["seed"] = spec.cluster.seed;
  nlohmann::json medoids = nlohmann::json::array(), rep_files = nlohmann::json::array();
  for (int c = 0; c < r.k; ++c) {
    medoids.push_back(recs[r.medoids[c]].name);
    rep_files.push_back("cluster_" + std::to_string(c) + ".csv");
  }
  result["medoids"] = medoids;
  result["representatives"] = rep_files;
  result["timing"] = {{"total_s", Seconds(t0, Clock::now())},
                      {"load_s", Seconds(t0, t_load)},
                      {"matrix_s", Seconds(t_load, t_matrix)},
                      {"cluster_s", Seconds(t_matrix, t_cluster)}};
  try {
    // Together, result.json last (report/result_files.h).
    std::vector<std::pair<std::string, std::string>> files = {{"clusters.csv", clusters.str()},
                                                              {"distances.csv", dist.str()}};
    for (int c = 0; c < r.k; ++c)
      files.emplace_back("cluster_" + std::to_string(c) + ".csv", RecordingCsv(reps[c]));
    files.emplace_back("clusters.svg", ClusterSvg(recs, r, reps, spec.title));
    report::WriteResultSet(out, std::move(files), result);
  } catch (const std::exception& e) {
    std::cerr << "invoc cluster: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::printf("invoc cluster %s: %zu motions, %s, k = %d, silhouette %.3f, sizes", opts.file.c_str(),
              recs.size(), problems::ClusterMethodName(spec.cluster.method), r.k, r.silhouette);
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
