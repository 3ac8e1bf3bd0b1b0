#include "report/cluster_result.h"

#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "report/result_files.h"
#include "report/svg_plot.h"

namespace invoc::report {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// A qualitative palette (Okabe–Ito, colour-blind safe), repeated beyond eight clusters.
const char* Colour(int c) {
  static const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                   "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return kPalette[c % 8];
}

}  // namespace

std::string ClustersCsv(const pipeline::ClusterResult& result) {
  std::ostringstream s;
  s << "trajectory,cluster\n";
  for (std::size_t i = 0; i < result.motions.size(); ++i)
    s << result.motions[i].name << "," << result.clusters.labels[i] << "\n";
  return s.str();
}

std::string DistancesCsv(const pipeline::ClusterResult& result) {
  const auto& motions = result.motions;
  const problems::DistanceMatrix& d = result.clusters.distances;
  std::ostringstream s;
  s << "trajectory";
  for (const auto& m : motions) s << "," << m.name;
  s << "\n";
  for (std::size_t i = 0; i < motions.size(); ++i) {
    s << motions[i].name;
    for (std::size_t j = 0; j < motions.size(); ++j) s << "," << Num(d(i, j));
    s << "\n";
  }
  return s.str();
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

std::string ClusterSvg(const pipeline::ClusterResult& result, const std::string& title) {
  const problems::ClusterResult& r = result.clusters;
  const std::vector<models::Recording>& reps = result.representatives;
  const char* names[3] = {"x (m)", "y (m)", "z (m)"};
  const int planes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  SvgFigure fig(3, 380, 340);
  fig.set_title(title);
  for (const auto& pl : planes) {
    LinePlot plot(std::string("hand paths, ") + "xyz"[pl[0]] + "-" + "xyz"[pl[1]], names[pl[0]],
                  names[pl[1]]);
    plot.set_equal_aspect(true);
    std::vector<bool> named(r.k, false);
    for (std::size_t i = 0; i < result.motions.size(); ++i) {
      PlotSeries s;
      const int c = r.labels[i];
      if (!named[c]) {
        s.name = "cluster " + std::to_string(c) + " (" + std::to_string(r.sizes[c]) + ")";
        named[c] = true;
      }
      s.color = Colour(c);
      for (const auto& p : result.motions[i].recording.hand) {
        s.x.push_back(p[pl[0]]);
        s.y.push_back(p[pl[1]]);
      }
      plot.AddSeries(std::move(s));
    }
    for (int c = 0; c < r.k && c < static_cast<int>(reps.size()); ++c) {
      PlotSeries s;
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

nlohmann::json ClusterResultJson(const pipeline::ClusterResult& result, const std::string& file) {
  const problems::ClusterResult& r = result.clusters;
  const problems::ClusterOptions& copts = result.options;
  nlohmann::json j;
  j["command"] = "cluster";
  j["file"] = file;
  j["status"] = result.status;
  j["method"] = problems::ClusterMethodName(copts.method);
  j["k"] = r.k;
  j["k_chosen_by"] = result.k_chosen_by;
  j["silhouette"] = r.silhouette;
  nlohmann::json by_k = nlohmann::json::object();
  for (const auto& [k, s] : r.silhouette_by_k) by_k[std::to_string(k)] = s;
  j["silhouette_by_k"] = by_k;
  j["sizes"] = r.sizes;
  j["inertia"] = r.inertia;
  j["trajectories"] = result.motions.size();
  j["window"] = copts.dtw.window;
  j["normalize_start"] = copts.dtw.normalize_start;
  j["seed"] = copts.seed;
  nlohmann::json medoids = nlohmann::json::array(), rep_files = nlohmann::json::array();
  for (int c = 0; c < r.k; ++c) {
    medoids.push_back(result.motions[r.medoids[c]].name);
    rep_files.push_back("cluster_" + std::to_string(c) + ".csv");
  }
  j["medoids"] = medoids;
  j["representatives"] = rep_files;
  j["timing"] = {{"total_s", result.timing.total_s},
                 {"load_s", result.timing.load_s},
                 {"matrix_s", result.timing.matrix_s},
                 {"cluster_s", result.timing.cluster_s}};
  return j;
}

void WriteClusterResult(const std::filesystem::path& dir, const pipeline::ClusterResult& result,
                        const std::string& file, const std::string& title) {
  // Together, result.json last (report/result_files.h).
  std::vector<std::pair<std::string, std::string>> files = {
      {"clusters.csv", ClustersCsv(result)}, {"distances.csv", DistancesCsv(result)}};
  for (int c = 0; c < result.k(); ++c)
    files.emplace_back("cluster_" + std::to_string(c) + ".csv",
                       RecordingCsv(result.representatives[c]));
  files.emplace_back("clusters.svg", ClusterSvg(result, title));
  WriteResultSet(dir, std::move(files), ClusterResultJson(result, file));
}

}  // namespace invoc::report
