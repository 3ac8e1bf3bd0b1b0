// The files of `invoc cluster` from a pipeline::ClusterResult (docs/cli.md, "Contracts"):
//   clusters.csv      trajectory,cluster (clusters numbered from 0)
//   distances.csv     the pairwise DTW matrix, a header row and column of trajectory names
//   cluster_<c>.csv   each cluster's representative motion (t, hand_x…, elbow_x…)
//   clusters.svg      the hand paths in three planes, coloured by cluster
//   result.json       k, method, silhouette (and per k when chosen), sizes, inertia, timing
// written together, result.json last. The kitchen pipeline writes clusters.csv too.
#ifndef INVOC_REPORT_CLUSTER_RESULT_H_
#define INVOC_REPORT_CLUSTER_RESULT_H_

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "models/recording.h"
#include "pipeline/cluster.h"

namespace invoc::report {

/// clusters.csv: `trajectory,cluster`, one row per motion in the source's order.
std::string ClustersCsv(const pipeline::ClusterResult& result);
/// distances.csv: the DTW matrix (%.17g) with the trajectory names as header row and column.
std::string DistancesCsv(const pipeline::ClusterResult& result);
/// cluster_<c>.csv: `t,hand_x,hand_y,hand_z[,elbow_x,elbow_y,elbow_z]`, %.17g — the recorded
/// motion of an identify problem.
std::string RecordingCsv(const models::Recording& recording);
/// clusters.svg: every motion's hand path in the x–y, x–z and y–z planes coloured by cluster
/// (Okabe–Ito palette), the representatives dashed.
std::string ClusterSvg(const pipeline::ClusterResult& result, const std::string& title);
/// result.json of `invoc cluster` for cluster file `file`.
nlohmann::json ClusterResultJson(const pipeline::ClusterResult& result, const std::string& file);

/// Writes the five kinds of file into `dir` (WriteResultSet). Throws std::runtime_error when a
/// file cannot be written.
void WriteClusterResult(const std::filesystem::path& dir, const pipeline::ClusterResult& result,
                        const std::string& file, const std::string& title);

}  // namespace invoc::report

#endif  // INVOC_REPORT_CLUSTER_RESULT_H_
