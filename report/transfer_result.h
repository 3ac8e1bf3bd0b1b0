// The files of `invoc transfer` (docs/transfer.md) from a pipeline::TransferResult: result.json,
// trajectory.csv (the OCP's nodes), reference_<rate>hz.csv and execution.csv (the sampled
// reference and its simulated execution with the hand path) and transfer.svg (Fig. 8 of the
// paper: hand paths and joint speeds against their limits).
#ifndef INVOC_REPORT_TRANSFER_RESULT_H_
#define INVOC_REPORT_TRANSFER_RESULT_H_

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/transfer.h"

namespace invoc::report {

/// result.json of a transfer: the contract keys (report/result_files.h's ResultJson, for the
/// last round) with the transfer's status, then the task, the duration rounds, the controller,
/// deviations, lag, limit margins and term values. `file` is the problem file as named on the
/// command line; `total_s` the command's whole wall time (timing.total_s).
nlohmann::json TransferResultJson(const pipeline::TransferInput& input,
                                  const pipeline::TransferResult& result, const std::string& file,
                                  double total_s);

/// result.json's hand_path.human_line_deviation_relative (docs/transfer.md): the max distance
/// of the human hand path — as the source gave it (a recording: every sample; a pipeline's
/// cluster: its representative's path, examples/kitchen-transfer/run.sh), its ends at the
/// task's start and goal, mapped into the robot frame — from the straight start–goal line,
/// over the line's length (problems::RelativeLineDeviation; invariant under the map, a
/// similarity). Null when the task has no human path between its ends (a direct goal, or a
/// human reach given by start and goal only): there is nothing to compare, not a straight line.
nlohmann::json HumanLineDeviationRelative(const problems::RobotTask& task);

/// "reference_<rate>hz.csv" (%g of the controller rate).
std::string TransferReferenceName(const pipeline::TransferResult& result);

/// t, q_<joint>…, qd_<joint>…, hand_x, hand_y, hand_z per sample (reference or execution).
std::string SampledTrajectoryCsv(const problems::SampledTrajectory& s,
                                 const std::vector<Eigen::Vector3d>& hand,
                                 const std::vector<std::string>& joints);

/// transfer.svg: hand paths relative to their start (human or start–goal line, planned,
/// executed) in the three planes, and each joint's |q̇| / limit over the reference.
std::string TransferFigureSvg(const pipeline::TransferResult& result, const std::string& title);

/// Writes the five files into `dir` together, result.json last (WriteResultSet). Throws
/// std::runtime_error as WriteResultSet does.
void WriteTransferResult(const std::filesystem::path& dir, const pipeline::TransferInput& input,
                         const pipeline::TransferResult& result, const std::string& file,
                         double total_s);

}  // namespace invoc::report

#endif  // INVOC_REPORT_TRANSFER_RESULT_H_
