// The files of `invoc pipeline` from a pipeline::KitchenPipelineResult (docs/cli.md):
//   clusters.csv   trajectory,cluster
//   result.json    k, silhouette and per cluster: size, representative, weights, rmsd_mm,
//                  status (with a ground truth: the majority type, its hidden weights, L1 error)
//   summary.md     the same as a Markdown table
// written together, result.json last. Each cluster's own folder (cluster_<c>/) holds the
// identify files (report/identify_result.h), written as the cluster is done.
#ifndef INVOC_REPORT_KITCHEN_PIPELINE_RESULT_H_
#define INVOC_REPORT_KITCHEN_PIPELINE_RESULT_H_

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/kitchen_pipeline.h"

namespace invoc::report {

/// "TYPE (n/size)" of a cluster's majority type; "" without a ground truth.
std::string MajorityTypeCell(const pipeline::KitchenCluster& cluster);

/// result.json of `invoc pipeline` for pipeline file `file`.
nlohmann::json KitchenPipelineResultJson(const dsl::PipelineFileSpec& spec,
                                         const pipeline::KitchenPipelineResult& result,
                                         const std::string& file);
/// summary.md: the title, one line of figures and a table with a row per cluster.
std::string KitchenPipelineSummaryMd(const dsl::PipelineFileSpec& spec,
                                     const pipeline::KitchenPipelineResult& result);

/// The result.json left in cluster_<c>/ of a cluster that failed: command identify, the file,
/// its status and message. Throws std::runtime_error when it cannot be written.
void WriteFailedClusterResult(const std::filesystem::path& dir, const std::string& file,
                              const pipeline::KitchenCluster& cluster);

/// Writes clusters.csv, summary.md and result.json into `dir` (WriteResultSet). Throws
/// std::runtime_error when a file cannot be written.
void WriteKitchenPipelineResult(const std::filesystem::path& dir,
                                const dsl::PipelineFileSpec& spec,
                                const pipeline::KitchenPipelineResult& result,
                                const std::string& file);

}  // namespace invoc::report

#endif  // INVOC_REPORT_KITCHEN_PIPELINE_RESULT_H_
