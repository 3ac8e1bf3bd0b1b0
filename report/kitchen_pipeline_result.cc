#include "report/kitchen_pipeline_result.h"

#include <fstream>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "report/cluster_result.h"
#include "report/html_report.h"
#include "report/result_files.h"
#include "report/weight_uncertainty_result.h"

namespace invoc::report {
namespace {

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string IdentifyMethod(const dsl::PipelineFileSpec& spec) {
  return spec.problem.identify ? spec.problem.identify->method : dsl::IdentifySpec{}.method;
}

nlohmann::json ClusterJson(const pipeline::KitchenCluster& k) {
  nlohmann::json j;
  j["cluster"] = k.index;
  j["folder"] = k.folder;
  j["size"] = k.size;
  j["representative"] = k.representative;
  j["members"] = k.members;
  nlohmann::json w = nlohmann::json::object();
  for (std::size_t i = 0; i < k.terms.size(); ++i) w[k.terms[i]] = k.weights[i];
  j["weights"] = w;
  j["rmsd_mm"] = k.rmsd_mm;
  j["status"] = k.status;
  if (k.failed()) j["message"] = k.message;
  j["converged"] = k.converged;
  j["iterations"] = k.iterations;
  j["time_s"] = k.time_s;
  if (!k.failed()) {
    // The cluster's region (joint over the members, or the medoid's) and, for a joint
    // identification, each member recording's own at the cluster's weights: the joint one is
    // the smaller (information adds).
    j["weight_uncertainty"] = WeightUncertaintySummaryJson(k.weight_uncertainty);
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t m = 0; m < k.member_uncertainty.size(); ++m) {
      nlohmann::json one = WeightUncertaintySummaryJson(k.member_uncertainty[m]);
      one["name"] = k.member_names[m];
      per.push_back(one);
    }
    j["member_weight_uncertainty"] = per;
  }
  if (!k.type.empty()) {
    j["type"] = k.type;
    j["type_fraction"] = static_cast<double>(k.type_count) / k.size;
    if (k.has_true_weights) {
      nlohmann::json hidden = nlohmann::json::object();
      for (std::size_t i = 0; i < k.terms.size(); ++i) hidden[k.terms[i]] = k.true_weights[i];
      j["true_weights"] = hidden;
      j["l1_error"] = k.l1_error;
    }
  }
  return j;
}

/// One row of summary.md's table.
std::string SummaryRow(const pipeline::KitchenCluster& k, bool with_truth) {
  std::string wcell, truth_cell, l1_cell;
  for (std::size_t i = 0; i < k.weights.size(); ++i) wcell += (i ? ", " : "") + Fixed(k.weights[i], 3);
  if (k.has_true_weights) {
    for (std::size_t i = 0; i < k.true_weights.size(); ++i)
      truth_cell += (i ? ", " : "") + Fixed(k.true_weights[i], 2);
    l1_cell = Fixed(k.l1_error, 3);
  }
  std::ostringstream row;
  row << "| " << k.index << " | " << k.size << " | " << k.representative << " | " << wcell
      << " | " << Fixed(k.rmsd_mm, 2) << " | " << k.status << " | " << Fixed(k.time_s, 1);
  if (with_truth) row << " | " << MajorityTypeCell(k) << " | " << truth_cell << " | " << l1_cell;
  row << " |\n";
  return row.str();
}

}  // namespace

std::string MajorityTypeCell(const pipeline::KitchenCluster& k) {
  if (k.type.empty()) return "";
  return k.type + " (" + std::to_string(k.type_count) + "/" + std::to_string(k.size) + ")";
}

nlohmann::json KitchenPipelineResultJson(const dsl::PipelineFileSpec& spec,
                                         const pipeline::KitchenPipelineResult& result,
                                         const std::string& file) {
  const problems::ClusterResult& cl = result.clustering.clusters;
  const problems::ClusterOptions& copts = result.clustering.options;
  nlohmann::json clusters = nlohmann::json::array();
  for (const pipeline::KitchenCluster& k : result.clusters) clusters.push_back(ClusterJson(k));
  nlohmann::json j;
  j["command"] = "pipeline";
  j["file"] = file;
  j["title"] = spec.title;
  j["status"] = result.status;
  j["problem"] = spec.problem_file;
  j["method"] = problems::ClusterMethodName(copts.method);
  j["identify_method"] = IdentifyMethod(spec);
  j["intervals"] = spec.problem.intervals;
  j["identify_from"] = spec.identify_from;
  j["k"] = cl.k;
  j["k_chosen_by"] = result.clustering.k_chosen_by;
  j["silhouette"] = cl.silhouette;
  j["sizes"] = cl.sizes;
  j["trajectories"] = result.clustering.motions.size();
  j["terms"] = result.terms;
  j["clusters"] = clusters;
  if (!spec.ground_truth.empty()) j["ground_truth"] = spec.ground_truth;
  j["timing"] = {{"total_s", result.total_s}, {"cluster_s", result.cluster_s}};
  return j;
}

std::string KitchenPipelineSummaryMd(const dsl::PipelineFileSpec& spec,
                                     const pipeline::KitchenPipelineResult& result) {
  const problems::ClusterResult& cl = result.clustering.clusters;
  const bool with_truth = !spec.ground_truth.empty();
  std::ostringstream md;
  md << "# " << spec.title << "\n\n"
     << result.clustering.motions.size() << " motions, "
     << problems::ClusterMethodName(result.clustering.options.method) << ", k = " << cl.k
     << " (silhouette " << Fixed(cl.silhouette, 3) << "); identify " << IdentifyMethod(spec)
     << ", N = " << spec.problem.intervals << ". Weights in the order";
  for (const auto& t : result.terms) md << " " << t;
  md << ".\n\n| cluster | size | representative | weights | RMSD (mm) | status | time (s)";
  if (with_truth) md << " | majority type | hidden weights | L1 error";
  md << " |\n|---|---|---|---|---|---|---";
  if (with_truth) md << "|---|---|---";
  md << "|\n";
  for (const pipeline::KitchenCluster& k : result.clusters) md << SummaryRow(k, with_truth);
  return md.str();
}

void WriteFailedClusterResult(const std::filesystem::path& dir, const std::string& file,
                              const pipeline::KitchenCluster& k) {
  WriteFileAtomically(dir / "result.json",
                      JsonText({{"command", "identify"},
                                {"file", file},
                                {"status", k.status},
                                {"message", k.message}}));
}

void WriteKitchenPipelineResult(const std::filesystem::path& dir,
                                const dsl::PipelineFileSpec& spec,
                                const pipeline::KitchenPipelineResult& result,
                                const std::string& file) {
  std::vector<std::pair<std::string, std::string>> files = {
      {"clusters.csv", ClustersCsv(result.clustering)},
      {"summary.md", KitchenPipelineSummaryMd(spec, result)}};
  // Each cluster's human motion (its medoid's recording, or the DBA barycentre with k-means):
  // the path a transfer of the cluster compares the robot with (examples/kitchen-transfer/
  // run.sh passes it as human.file; docs/transfer.md, hand_path).
  for (std::size_t c = 0; c < result.clustering.representatives.size(); ++c)
    files.emplace_back("representative_" + std::to_string(c) + ".csv",
                       RecordingCsv(result.clustering.representatives[c]));
  const nlohmann::json j = KitchenPipelineResultJson(spec, result, file);
  // report.html (report/html_report.h): the summary, then one section per cluster with its
  // weights and the figure its identification wrote (cluster_<c>/paths.svg, read back), and a
  // link to the cluster's own report.
  HtmlReport page(spec.title.empty() ? std::filesystem::path(file).stem().string() : spec.title,
                  "pipeline", std::filesystem::path(file).filename().string());
  page.Section("Pipeline");
  page.Summary(j);
  std::vector<std::vector<std::string>> overview;
  for (const auto& c : result.clusters)
    overview.push_back({c.folder, std::to_string(c.size), c.representative, c.status,
                        Cell(c.rmsd_mm), MajorityTypeCell(c)});
  page.Table("clusters", {"cluster", "size", "representative", "status", "RMSD (mm)", "type"},
             overview);
  for (const auto& c : result.clusters) {
    page.Section("Cluster " + std::to_string(c.index) + ": " + c.representative);
    if (c.failed()) page.Paragraph("failed: " + c.message);
    std::vector<std::vector<std::string>> weights;
    for (std::size_t i = 0; i < c.terms.size(); ++i)
      weights.push_back({c.terms[i], i < c.weights.size() ? Cell(c.weights[i]) : "–",
                         c.has_true_weights && i < c.true_weights.size()
                             ? Cell(c.true_weights[i])
                             : "–"});
    page.Table("weights", {"term", "identified", "hidden (ground truth)"}, weights);
    page.KeyValues("identification", {{"status", c.status},
                                      {"RMSD (mm)", Cell(c.rmsd_mm)},
                                      {"iterations", std::to_string(c.iterations)},
                                      {"time (s)", Cell(c.time_s)},
                                      {"L1 error to the hidden weights",
                                       c.has_true_weights ? Cell(c.l1_error) : "–"},
                                      {"members", std::to_string(c.members.size())},
                                      {"report", c.folder + "/report.html"}});
    if (!c.terms.empty())
      page.Figure("weights of cluster " + std::to_string(c.index),
                  WeightsSvg(c.terms, c.weights, "cluster " + std::to_string(c.index)));
    std::ifstream paths(dir / c.folder / "paths.svg");
    if (paths) {
      std::stringstream svg;
      svg << paths.rdbuf();
      page.Figure("recorded and identified paths of cluster " + std::to_string(c.index) +
                      " (" + c.folder + "/paths.svg)",
                  svg.str());
    }
  }
  files.push_back({kReportHtmlName, page.Render()});
  WriteResultSet(dir, std::move(files), j);
}

}  // namespace invoc::report
