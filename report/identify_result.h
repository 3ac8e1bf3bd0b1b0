// The files of `invoc identify` from a pipeline::IdentifyResult (pipeline/identify.h):
//   result.json       the contract keys plus weights, rmsd_mm, initial_weights, single-term
//                     RMSDs, the identifiability report, the method's own figures, ...
//   trajectory.csv    the identified motion
//   paths.svg         recorded vs computed paths (Fig. 6)
//   single_terms.svg  single-term RMSDs next to the identified one (Fig. 7)
// and the JSON pieces the joint identification's result.json shares with it.
#ifndef INVOC_REPORT_IDENTIFY_RESULT_H_
#define INVOC_REPORT_IDENTIFY_RESULT_H_

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/identifiability.h"
#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "pipeline/joint_identify.h"
#include "pipeline/method_registry.h"

namespace invoc::report {

/// term → value (null where not finite).
nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v);
/// The identifiability report as result.json writes it.
nlohmann::json IdentifiabilityJson(const formulation::IdentifiabilityReport& report);
/// Adds a method's figures to `j` (a dotted name nests: "lower_level.status").
void AddMethodFigures(const pipeline::MethodFigures& figures, nlohmann::json* j);

/// result.json of an identification.
nlohmann::json IdentifyResultJson(const pipeline::IdentifyInput& input,
                                  const pipeline::IdentifyResult& result);
/// Writes the four files into `out` together, result.json last (report/result_files.h). Throws
/// std::runtime_error when a file cannot be written.
/// With resample_dt > 0 also trajectory_uniform.csv (TrajectoryFiles). Returns the names of the
/// files written, result.json first.
std::vector<std::string> WriteIdentifyResult(const std::filesystem::path& out, const pipeline::IdentifyInput& input,
                         const pipeline::IdentifyResult& result, double resample_dt = 0.0);

/// result.json of a joint identification: the contract keys plus weights, rmsd_mm (RMS over the
/// members), members[] (name, samples, duration, rmsd_mm, start/goal, smoothing), the
/// identifiability report of the joint problem, single-term RMSDs. `inputs` as given to
/// pipeline::JointIdentify.
nlohmann::json JointIdentifyResultJson(const std::vector<pipeline::IdentifyInput>& inputs,
                                       const pipeline::JointIdentifyResult& result);
/// Its four files: result.json, and trajectory.csv, paths.svg of the representative member and
/// single_terms.svg (RMS over the members). Throws std::runtime_error.
void WriteJointIdentifyResult(const std::filesystem::path& out,
                              const std::vector<pipeline::IdentifyInput>& inputs,
                              const pipeline::JointIdentifyResult& result);

}  // namespace invoc::report

#endif  // INVOC_REPORT_IDENTIFY_RESULT_H_
