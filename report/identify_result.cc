// result.json and the figures of an identification (see identify_result.h).
#include "report/identify_result.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "report/identify_html.h"
#include "report/result_files.h"
#include "report/weight_uncertainty_result.h"

namespace invoc::report {

namespace fs = std::filesystem;

nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i)
    j[names[i]] = std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json IdentifiabilityJson(const formulation::IdentifiabilityReport& r) {
  nlohmann::json j;
  j["terms"] = r.terms;
  j["variables"] = r.variables;
  j["constraints"] = r.constraints;
  j["constraint_rank"] = r.constraint_rank;
  j["gradient_norms"] = TermMap(r.terms, r.gradient_norms);
  j["projected_gradient_norms"] = TermMap(r.terms, r.projected_norms);
  j["singular_values"] = r.singular_values;
  j["simplex_singular_values"] = r.simplex_singular_values;
  j["condition_number"] =
      std::isfinite(r.condition_number) ? nlohmann::json(r.condition_number) : nlohmann::json(nullptr);
  j["weak_direction"] = TermMap(r.terms, r.weak_direction);
  j["cosines"] = r.cosines;
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.indistinguishable)
    pairs.push_back({{"terms", {r.terms[p.a], r.terms[p.b]}}, {"cos", p.cos}, {"reason", p.reason}});
  j["indistinguishable"] = pairs;
  j["warnings"] = r.warnings;
  return j;
}

void AddMethodFigures(const pipeline::MethodFigures& figures, nlohmann::json* j) {
  using Kind = pipeline::MethodFigure::Kind;
  for (const pipeline::MethodFigure& f : figures.list()) {
    nlohmann::json value;
    switch (f.kind) {
      case Kind::kNumber: value = f.number; break;
      case Kind::kInteger: value = f.integer; break;
      case Kind::kText: value = f.text; break;
      case Kind::kNull: value = nullptr; break;
    }
    nlohmann::json* at = j;
    std::size_t begin = 0, dot;
    while ((dot = f.name.find('.', begin)) != std::string::npos) {
      at = &(*at)[f.name.substr(begin, dot - begin)];
      begin = dot + 1;
    }
    (*at)[f.name.substr(begin)] = value;
  }
}

/// The identified motion against every limit: each limit with its use, and the names of the
/// active and the violated ones ("elbow velocity", "hand plane").
nlohmann::json LimitsJson(const formulation::LimitCheck& check) {
  nlohmann::json list = nlohmann::json::array(), active = nlohmann::json::array(),
                 violated = nlohmann::json::array();
  for (const formulation::LimitUse& u : check.limits) {
    nlohmann::json j = {{"kind", u.kind},
                        {"name", u.name},
                        {"limit", u.limit},
                        {"unit", u.unit},
                        {"peak", u.peak},
                        {"active_nodes", u.active_nodes},
                        {"violated_nodes", u.violated_nodes},
                        {"in_lower_level", u.in_lower_level}};
    if (std::isfinite(u.ratio)) j["ratio"] = u.ratio;
    if (u.violated_nodes > 0) j["worst_violation"] = u.worst_violation;
    list.push_back(j);
    if (u.active_nodes > 0) active.push_back(u.name + " " + u.kind);
    if (u.violated_nodes > 0) violated.push_back(u.name + " " + u.kind);
  }
  return {{"ok", violated.empty()}, {"active", active}, {"violated", violated}, {"limits", list}};
}

nlohmann::json IdentifyResultJson(const pipeline::IdentifyInput& in,
                                  const pipeline::IdentifyResult& r) {
  const dsl::IdentifySpec& id = in.identify;
  const formulation::IdentifySpec& ispec = in.problem;
  const models::Recording& recording = in.recording;
  const std::vector<std::string>& names = r.terms;
  ResultTiming timing;
  timing.setup_s = r.timing.setup_s;
  timing.solver_s = r.timing.solver_s;
  timing.function_evaluations_s = r.timing.function_evaluations_s;
  timing.total_s = r.timing.total_s;

  nlohmann::json result = ResultJson(r.report, names, r.weights, timing);
  result["timing"]["identifiability_s"] = r.timing.identifiability_s;
  result["timing"]["single_terms_s"] = r.timing.single_terms_s;
  result["timing"]["weight_uncertainty_s"] = r.timing.weight_uncertainty_s;
  result["command"] = "identify";
  result["file"] = r.file;
  result["method"] = r.method;
  // maximum likelihood, or MAP with its prior (identify.prior, docs/method.md, "MAP estimate").
  result["estimate"] = formulation::PriorLabel(in.problem.prior);
  result["distance"] = id.distance;
  result["match_elbow"] = id.match_elbow;
  result["rmsd_mm"] = r.rmsd_mm;
  // The RMSD's two definitions (docs/method.md, "RMSD"): rmsd_mm is rmsd_time_mm.
  result["rmsd_time_mm"] = r.rmsd_time_mm;
  result["rmsd_arclength_mm"] = r.rmsd_arclength_mm;
  result["initial_weights"] = TermMap(names, r.initial_weights);
  result["fit_residual_mm"] = r.fit_residual_mm;
  result["smoothing"] = {{"degree", in.smoothing.degree},
                         {"rest_ends", id.smoothing_rest_ends},
                         {"residual_mm", in.smoothing.residual_mm}};
  if (in.trimmed) {  // identify.trim (problems/motion_onset.h); absent when off
    const problems::MotionWindow& w = in.window;
    result["trim"] = {{"rule", "speed"},
                      {"onset_s", w.onset_t},
                      {"offset_s", w.offset_t},
                      {"samples_dropped_before", w.dropped_before()},
                      {"samples_dropped_after", w.dropped_after()},
                      {"samples_kept", w.last - w.first + 1},
                      {"threshold_m_s", w.threshold},
                      {"peak_speed_m_s", w.peak_speed}};
  }
  result["single_term_rmsd_mm"] = TermMap(names, r.single_term_rmsd_mm);
  nlohmann::json single_status = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < r.single_term_status.size(); ++i)
    single_status[names[i]] = r.single_term_status[i];
  result["single_term_status"] = single_status;
  result["term_values"] = TermMap(names, r.term_values);
  result["references"] = TermMap(names, r.references);
  AddMethodFigures(r.method_figures, &result);
  result["lower_nlp"] = {{"variables", r.lower_nlp.variables},
                         {"constraints", r.lower_nlp.constraints},
                         {"jacobian_nnz", r.lower_nlp.jacobian_nnz},
                         {"hessian_nnz", r.lower_nlp.hessian_nnz}};
  // A method that iterates on the lower level itself: its NLP is the lower level.
  if (r.solves_lower_level) result["nlp"] = result["lower_nlp"];
  result["range_check"] = {{"ok", r.range_warnings.empty()}, {"warnings", r.range_warnings}};
  result["limits"] = LimitsJson(r.limits);
  result["lower_level_limits"] = ispec.lower_level_limits;
  result["identifiability"] = IdentifiabilityJson(r.identifiability);
  if (!r.identifiability_ok) result["identifiability"]["status"] = "failed";
  result["weight_uncertainty"] = WeightUncertaintyJson(r.weight_uncertainty);
  if (r.bootstrap) {
    result["weight_bootstrap"] = WeightBootstrapJson(*r.bootstrap, r.weight_uncertainty);
    result["timing"]["bootstrap_s"] = r.timing.bootstrap_s;
  } else if (!r.bootstrap_error.empty()) {
    result["weight_bootstrap"] = {{"status", "not run"}, {"reason", r.bootstrap_error}};
  }
  result["warnings"] = r.warnings;
  result["model"] = in.model.name;
  result["scheme"] = core::SchemeName(ispec.llp.scheme);
  result["intervals"] = ispec.llp.intervals;
  result["duration"] = ispec.llp.duration;
  result["regularization"] = ispec.llp.regularization;
  result["joint_names"] = in.model.ActiveJointNames();
  result["start_q"] = r.start_q;
  result["goal_q"] = r.goal_q;
  result["endpoints_from"] = in.endpoints.from;
  result["recording"] = {{"file", r.recording_name},
                         {"samples", recording.t.size()},
                         {"elbow", !recording.elbow.empty()},
                         {"duration", recording.t.back() - recording.t.front()}};
  return result;
}

std::vector<std::string> WriteIdentifyResult(const fs::path& out, const pipeline::IdentifyInput& in,
                         const pipeline::IdentifyResult& r, double resample_dt) {
  const std::string label = fs::path(r.file).filename().string();
  char title[160];
  std::snprintf(title, sizeof title, "%s: recorded and identified paths (RMSD %.3g mm, %s)",
                label.c_str(), r.rmsd_mm, r.report.status.c_str());
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  std::vector<std::pair<std::string, std::string>> files =
      TrajectoryFiles(r.motion, in.model.ActiveJointNames(), resample_dt);
  files.emplace_back("paths.svg", PathsFigureSvg(in.recording, r.motion, title));
  files.emplace_back("single_terms.svg",
                     SingleTermsSvg(r.terms, r.single_term_rmsd_mm, r.rmsd_mm, label));
  // Three terms: the simplex with the estimate and its confidence ellipse.
  if (std::string svg = WeightsTernarySvg(r.weight_uncertainty, label + ": weights and their 95 % region",
                                          r.bootstrap ? &*r.bootstrap : nullptr);
      !svg.empty())
    files.push_back({"weights.svg", std::move(svg)});
  // The method's last Ipopt solve (the KKT NLP; none for the derivative-free nested method).
  if (std::string svg = ConvergenceSvg(r.report.history, label + ": Ipopt's iterations");
      !svg.empty())
    files.push_back({"convergence.svg", std::move(svg)});
  nlohmann::json result = IdentifyResultJson(in, r);
  files.push_back({kReportHtmlName, IdentifyReportHtml(in, r, result)});  // html_report.h
  std::vector<std::string> names = {"result.json"};
  for (const auto& f : files) names.push_back(f.first);
  WriteResultSet(out, std::move(files), result);
  return names;
}

nlohmann::json JointIdentifyResultJson(const std::vector<pipeline::IdentifyInput>& inputs,
                                       const pipeline::JointIdentifyResult& r) {
  const pipeline::IdentifyInput& first = inputs.at(0);
  ResultTiming timing;
  timing.setup_s = r.setup_s;
  timing.solver_s = r.solver_s;
  timing.function_evaluations_s = r.function_evaluations_s;
  timing.total_s = r.total_s;
  const std::vector<std::string>& terms = r.terms;
  nlohmann::json j = ResultJson(r.report, terms, r.weights, timing);
  j["command"] = "identify";
  j["file"] = r.file;
  j["method"] = "kkt";
  j["joint"] = true;
  j["distance"] = first.identify.distance;
  j["match_elbow"] = first.identify.match_elbow;
  j["rmsd_mm"] = r.rmsd_mm;
  j["initial_weights"] = TermMap(terms, r.initial_weights);
  j["single_term_rmsd_mm"] = TermMap(terms, r.single_term_rmsd_mm);
  j["stationarity_residual"] = std::isfinite(r.stationarity_residual)
                                   ? nlohmann::json(r.stationarity_residual)
                                   : nlohmann::json(nullptr);
  j["lower_level"] = {{"status", r.lower_status},
                      {"iterations", r.lower_iterations},
                      {"total_s", r.lower_total_s}};
  j["kkt_setup_s"] = r.kkt_setup_s;
  j["identifiability"] = IdentifiabilityJson(r.identifiability);
  if (!r.identifiability_ok) j["identifiability"]["status"] = "failed";
  j["warnings"] = r.warnings;
  j["model"] = first.model.name;
  j["intervals"] = first.problem.llp.intervals;
  j["representative"] = r.names.at(r.representative);
  nlohmann::json members = nlohmann::json::array();
  for (std::size_t k = 0; k < r.members.size(); ++k) {
    const pipeline::IdentifyInput& in = inputs.at(k);
    const pipeline::JointMember& member = r.members[k];
    members.push_back({{"name", member.name},
                       {"samples", in.recording.t.size()},
                       {"duration", in.problem.llp.duration},
                       {"rmsd_mm", member.rmsd_mm},
                       {"rmsd_time_mm", member.rmsd_mm},
                       {"rmsd_arclength_mm", member.rmsd_arclength_mm},
                       {"start_q", member.start_q},
                       {"goal_q", member.goal_q},
                       {"endpoints_from", in.endpoints.from},
                       {"ik_error_mm", in.endpoints.ik_error_mm},
                       {"smoothing",
                        {{"degree", in.smoothing.degree},
                         {"residual_mm", in.smoothing.residual_mm}}},
                       {"weight_uncertainty", WeightUncertaintyJson(member.weight_uncertainty)}});
  }
  j["members"] = members;
  // The joint estimate's region; each member's own (at the joint weights) is in members[].
  j["weight_uncertainty"] = WeightUncertaintyJson(r.weight_uncertainty);
  return j;
}

void WriteJointIdentifyResult(const fs::path& out,
                              const std::vector<pipeline::IdentifyInput>& inputs,
                              const pipeline::JointIdentifyResult& r) {
  const int rep = r.representative;
  const pipeline::IdentifyInput& in = inputs.at(rep);
  const pipeline::JointMember& member = r.members.at(rep);
  char title[200];
  std::snprintf(title, sizeof title,
                "%s: %s, recorded and identified paths (joint over %d, RMSD %.3g mm, %s)",
                r.file.c_str(), member.name.c_str(), static_cast<int>(r.members.size()),
                member.rmsd_mm, r.report.status.c_str());
  // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", TrajectoryCsv(member.motion, in.model.ActiveJointNames())},
      {"paths.svg", PathsFigureSvg(in.recording, member.motion, title)},
      {"single_terms.svg", SingleTermsSvg(r.terms, r.single_term_rmsd_mm, r.rmsd_mm, r.file)}};
  nlohmann::json result = JointIdentifyResultJson(inputs, r);
  files.push_back({kReportHtmlName, JointIdentifyReportHtml(inputs, r, result)});
  WriteResultSet(out, std::move(files), result);
}

}  // namespace invoc::report
