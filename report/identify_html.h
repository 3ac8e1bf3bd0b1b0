// report.html of an identification (report/html_report.h): the sections an identify page has,
// also used by the kitchen pipeline's page for each cluster.
#ifndef INVOC_REPORT_IDENTIFY_HTML_H_
#define INVOC_REPORT_IDENTIFY_HTML_H_

#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/identify.h"
#include "pipeline/joint_identify.h"
#include "report/html_report.h"

namespace invoc::report {

/// Adds to `page`: the summary of `result` (IdentifyResultJson's), the weights (initial and
/// identified, with the weight_uncertainty object's per-term entries where result.json has
/// them), the identifiability report, the arm's animation, recorded vs identified paths and
/// speeds (paths.svg), the single-term RMSDs (single_terms.svg), joints with the model's limits.
void AddIdentifySections(HtmlReport* page, const pipeline::IdentifyInput& input,
                         const pipeline::IdentifyResult& r, const nlohmann::json& result);

/// The whole page of `invoc identify`.
std::string IdentifyReportHtml(const pipeline::IdentifyInput& input,
                               const pipeline::IdentifyResult& r, const nlohmann::json& result);

/// The page of a joint identification: summary, weights, identifiability, a table of the
/// members, and the representative member's animation, paths and joints.
std::string JointIdentifyReportHtml(const std::vector<pipeline::IdentifyInput>& inputs,
                                    const pipeline::JointIdentifyResult& r,
                                    const nlohmann::json& result);

/// Rows of a JSON object's entries: numbers (%.6g), strings, and arrays of them joined by ", ";
/// nested objects as "key.sub". For the tables of result.json's analyses.
std::vector<std::pair<std::string, std::string>> JsonRows(const nlohmann::json& object,
                                                          const std::string& prefix = "");

/// A table of an array of JSON objects (one row each, the first object's keys as columns; cells
/// as JsonRows writes them). Nothing for an empty or non-array value.
void AddJsonArrayTable(HtmlReport* page, const std::string& caption, const nlohmann::json& array);

}  // namespace invoc::report

#endif  // INVOC_REPORT_IDENTIFY_HTML_H_
