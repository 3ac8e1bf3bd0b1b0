#include "report/identify_html.h"

#include <cstdio>
#include <filesystem>

#include "report/result_files.h"
#include "report/weight_uncertainty_result.h"

namespace invoc::report {

std::vector<std::pair<std::string, std::string>> JsonRows(const nlohmann::json& object,
                                                          const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> rows;
  if (!object.is_object()) return rows;
  auto scalar = [](const nlohmann::json& v) -> std::string {
    if (v.is_number_float()) return Cell(v.get<double>());
    if (v.is_string()) return v.get<std::string>();
    if (v.is_null()) return "–";
    return v.dump();
  };
  for (const auto& [key, v] : object.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (v.is_object()) {
      const auto sub = JsonRows(v, name);
      rows.insert(rows.end(), sub.begin(), sub.end());
    } else if (v.is_array()) {
      std::string joined;
      for (const auto& x : v) {
        std::string item;
        if (x.is_object()) {  // an object in a list: its entries "key value; …" in brackets
          for (const auto& [k, text] : JsonRows(x))
            item += (item.empty() ? "" : "; ") + k + " " + text;
          item = "[" + item + "]";
        } else {
          item = scalar(x);
        }
        joined += (joined.empty() ? "" : ", ") + item;
      }
      rows.push_back({name, joined.empty() ? "(none)" : joined});
    } else {
      rows.push_back({name, scalar(v)});
    }
  }
  return rows;
}

namespace {

/// term, initial and identified weight, and the term's own RMSD, one row per term.
void AddWeightsTable(HtmlReport* page, const std::vector<std::string>& terms,
                     const std::vector<double>& initial, const std::vector<double>& identified,
                     const std::vector<double>& single_rmsd, const std::string& rmsd_heading) {
  auto at = [](const std::vector<double>& v, std::size_t i) {
    return i < v.size() ? Cell(v[i]) : std::string("–");
  };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < terms.size(); ++i)
    rows.push_back({terms[i], at(initial, i), at(identified, i), at(single_rmsd, i)});
  page->Table("weights", {"term", "initial", "identified", rmsd_heading}, rows);
}

}  // namespace

void AddJsonArrayTable(HtmlReport* page, const std::string& caption, const nlohmann::json& array) {
  if (!array.is_array() || array.empty() || !array[0].is_object()) return;
  std::vector<std::string> header;
  for (const auto& [key, v] : array[0].items()) header.push_back(key);
  std::vector<std::vector<std::string>> rows;
  for (const auto& item : array) {
    std::vector<std::string> row;
    for (const std::string& key : header) {
      if (!item.contains(key)) {
        row.push_back("–");
        continue;
      }
      std::string cell;
      nlohmann::json one = nlohmann::json::object();
      one[key] = item[key];
      for (const auto& [k, v] : JsonRows(one))
        cell += (cell.empty() ? "" : "; ") + (k == key ? v : k.substr(key.size() + 1) + " " + v);
      row.push_back(cell);
    }
    rows.push_back(std::move(row));
  }
  page->Table(caption, header, rows);
}

void AddIdentifySections(HtmlReport* page, const pipeline::IdentifyInput& in,
                         const pipeline::IdentifyResult& r, const nlohmann::json& result) {
  page->Summary(result);
  // Weights: initial, identified, and per term whatever weight_uncertainty says of it.
  const nlohmann::json uncertainty =
      result.contains("weight_uncertainty") ? result["weight_uncertainty"] : nlohmann::json();
  AddWeightsTable(page, r.terms, r.initial_weights, r.weights, r.single_term_rmsd_mm,
                  "RMSD of the term alone (mm)");
  const std::string label = std::filesystem::path(r.file).filename().string();
  char title[200];
  std::snprintf(title, sizeof title, "%s: recorded and identified (RMSD %.3g mm, %s)",
                ProblemTitle(in.spec.description, r.file).c_str(), r.rmsd_mm,
                r.report.status.c_str());
  page->Animation("the identified motion", r.motion);
  page->Figure("recorded and identified hand and elbow paths and speeds (paths.svg)",
               PathsFigureSvg(in.recording, r.motion, title));
  page->Figure("RMSD of each term alone against the identified combination (single_terms.svg)",
               SingleTermsSvg(r.terms, r.single_term_rmsd_mm, r.rmsd_mm, label));
  page->Figure("identified weights", WeightsSvg(r.terms, r.weights, title));
  // Three terms: the simplex with the estimate and its 95 % region (weights.svg).
  const std::string ternary =
      WeightsTernarySvg(r.weight_uncertainty, label + ": weights and their 95 % region",
                        r.bootstrap ? &*r.bootstrap : nullptr);
  if (!ternary.empty())
    page->Figure("the weights on the simplex with their linearised 95 % region (weights.svg)",
                 ternary);
  const std::string convergence = ConvergenceSvg(r.report.history, label + ": Ipopt's iterations");
  if (!convergence.empty())
    page->Figure("Ipopt's convergence on the method's last solve (convergence.svg)", convergence);
  page->Figure("joints of the identified motion",
               JointFiguresSvg(r.motion, in.model.ActiveJointNames(), ModelJointLimits(in.model),
                               title));
  // The analyses last: long tables, read after the figures.
  if (uncertainty.is_object() && !uncertainty.empty())
    page->KeyValues("weight uncertainty", JsonRows(uncertainty));
  if (result.contains("weight_bootstrap"))
    page->KeyValues("parametric bootstrap", JsonRows(result["weight_bootstrap"]));
  if (result.contains("identifiability"))
    page->KeyValues("identifiability", JsonRows(result["identifiability"]));
}

std::string IdentifyReportHtml(const pipeline::IdentifyInput& in,
                               const pipeline::IdentifyResult& r, const nlohmann::json& result) {
  HtmlReport page(ProblemTitle(in.spec.description, r.file), "identify",
                  std::filesystem::path(r.file).filename().string());
  page.Section("Identification");
  AddIdentifySections(&page, in, r, result);
  return page.Render();
}

std::string JointIdentifyReportHtml(const std::vector<pipeline::IdentifyInput>& inputs,
                                    const pipeline::JointIdentifyResult& r,
                                    const nlohmann::json& result) {
  const pipeline::IdentifyInput& in = inputs.at(r.representative);
  const pipeline::JointMember& member = r.members.at(r.representative);
  const std::string name = ProblemTitle(in.spec.description, r.file);
  HtmlReport page(name, "identify (joint)", std::filesystem::path(r.file).filename().string());
  page.Section("Joint identification over " + std::to_string(r.members.size()) + " recordings");
  page.Summary(result);
  AddWeightsTable(&page, r.terms, r.initial_weights, r.weights, r.single_term_rmsd_mm,
                  "RMS RMSD of the term alone (mm)");
  if (result.contains("identifiability"))
    page.KeyValues("identifiability", JsonRows(result["identifiability"]));
  std::vector<std::vector<std::string>> members;
  for (const auto& m : r.members) members.push_back({m.name, Cell(m.rmsd_mm)});
  page.Table("members", {"recording", "RMSD (mm)"}, members);
  page.Section("Representative member: " + member.name);
  char title[200];
  std::snprintf(title, sizeof title, "%s: %s (RMSD %.3g mm)", name.c_str(), member.name.c_str(),
                member.rmsd_mm);
  page.Animation("the identified motion of " + member.name, member.motion);
  page.Figure("recorded and identified paths and speeds",
              PathsFigureSvg(in.recording, member.motion, title));
  page.Figure("identified weights", WeightsSvg(r.terms, r.weights, name));
  page.Figure("joints", JointFiguresSvg(member.motion, in.model.ActiveJointNames(),
                                        ModelJointLimits(in.model), title));
  return page.Render();
}

}  // namespace invoc::report
