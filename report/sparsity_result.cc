#include "report/sparsity_result.h"

#include <cstdio>

#include "report/result_files.h"
#include "report/spy_plot.h"

namespace invoc::report {
namespace {

/// The orderings of sparsity.csv's columns, in order.
const std::vector<std::string>& CsvOrderings() {
  static const std::vector<std::string> kOrderings = {"natural", "amd",   "colamd",
                                                      "symamd",  "metis", "nesdis"};
  return kOrderings;
}

nlohmann::json GroupsJson(const std::vector<solvers::IndexGroup>& groups) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& g : groups) j.push_back({{"name", g.name}, {"begin", g.begin}, {"end", g.end}});
  return j;
}

std::string CaseLabel(const pipeline::SparsityCase& c) {
  return "N" + std::to_string(c.intervals) + "_" + core::SchemeName(c.scheme);
}

std::vector<SpyGroup> Spy(const std::vector<solvers::IndexGroup>& g) {
  std::vector<SpyGroup> out;
  for (const auto& x : g) out.push_back({x.name, x.begin, x.end});
  return out;
}

std::string SpySvg(const solvers::SparsityReport& r, const std::string& title) {
  std::vector<SpyPanel> panels(3);
  panels[0].title = "constraint Jacobian";
  panels[0].pattern = r.jacobian;
  panels[0].row_groups = Spy(r.row_groups);
  panels[0].col_groups = Spy(r.variable_groups);
  panels[1].title = "Lagrangian Hessian";
  panels[1].pattern = r.hessian;
  panels[1].mirror = true;
  panels[1].row_groups = panels[1].col_groups = Spy(r.variable_groups);
  panels[2].title = "augmented system Ipopt factorises";
  panels[2].pattern = r.kkt.pattern;
  panels[2].mirror = true;
  panels[2].row_groups = panels[2].col_groups = Spy(r.kkt.groups);
  return SpyFigureSvg(panels, title);
}

const solvers::OrderingStats* Find(const solvers::SparsityReport& r, const std::string& name) {
  for (const auto& o : r.kkt.orderings)
    if (o.ordering == name && o.available) return &o;
  return nullptr;
}

}  // namespace

nlohmann::json SparsityReportJson(const solvers::SparsityReport& r) {
  nlohmann::json j;
  j["variables"] = r.variables;
  j["constraints"] = r.constraints;
  j["equality_constraints"] = r.equality_constraints;
  j["fixed_variables"] = r.fixed_variables;
  j["jacobian_nnz"] = r.jacobian_nnz;
  j["hessian_nnz"] = r.hessian_nnz;
  j["ipopt"] = {{"equality_jacobian_nnz", r.ipopt_equality_jacobian_nnz},
                {"inequality_jacobian_nnz", r.ipopt_inequality_jacobian_nnz},
                {"hessian_nnz", r.ipopt_hessian_nnz}};
  nlohmann::json blocks = nlohmann::json::array();
  for (const auto& b : r.blocks)
    blocks.push_back({{"kind", b.kind},
                      {"role", b.role},
                      {"instances", b.instances},
                      {"outputs", b.outputs},
                      {"constraint_rows", b.constraint_rows},
                      {"jacobian_local", b.jacobian_local},
                      {"jacobian_touched", b.jacobian_touched},
                      {"jacobian_own", b.jacobian_own},
                      {"hessian_local", b.hessian_local},
                      {"hessian_touched", b.hessian_touched},
                      {"hessian_own", b.hessian_own}});
  j["blocks"] = blocks;
  j["variable_groups"] = GroupsJson(r.variable_groups);
  j["row_groups"] = GroupsJson(r.row_groups);
  nlohmann::json jr = nlohmann::json::array(), hr = nlohmann::json::array();
  for (const auto& c : r.jacobian_regions)
    jr.push_back({{"rows", c.rows}, {"cols", c.cols}, {"nnz", c.nnz}});
  for (const auto& c : r.hessian_regions)
    hr.push_back({{"rows", c.rows}, {"cols", c.cols}, {"nnz", c.nnz}});
  j["jacobian_regions"] = jr;
  j["hessian_regions"] = hr;
  nlohmann::json ord = nlohmann::json::array();
  for (const auto& o : r.kkt.orderings)
    ord.push_back({{"ordering", o.ordering},
                   {"available", o.available},
                   {"nnz_l", o.nnz_l},
                   {"fill", o.fill},
                   {"fill_ratio", r.kkt.nnz_lower > 0 ? double(o.nnz_l) / r.kkt.nnz_lower : 0.0},
                   {"flops", o.flops},
                   {"analyse_s", o.analyse_s},
                   {"note", o.note}});
  j["kkt_matrix"] = {{"dimension", r.kkt.dimension},
                     {"free_variables", r.kkt.free_variables},
                     {"slacks", r.kkt.slacks},
                     {"nnz_lower", r.kkt.nnz_lower},
                     {"orderings", ord}};
  return j;
}

nlohmann::json SparsityResultJson(const pipeline::SparsityResult& result, const std::string& file) {
  nlohmann::json jcases = nlohmann::json::array();
  for (const pipeline::SparsityCaseResult& c : result.cases) {
    nlohmann::json jc;
    jc["intervals"] = c.c.intervals;
    jc["scheme"] = core::SchemeName(c.c.scheme);
    jc["forward"] = SparsityReportJson(c.forward);
    jc["kkt"] = SparsityReportJson(c.kkt);
    jcases.push_back(jc);
  }
  nlohmann::json first_nlp;  // the first case's forward NLP
  if (!result.cases.empty()) {
    const solvers::SparsityReport& fwd = result.cases.front().forward;
    first_nlp = {{"variables", fwd.variables},
                 {"constraints", fwd.constraints},
                 {"jacobian_nnz", fwd.jacobian_nnz},
                 {"hessian_nnz", fwd.hessian_nnz}};
  }
  nlohmann::json j;
  j["status"] = result.status;
  j["command"] = "sparsity";
  j["file"] = file;
  j["model"] = result.model;
  j["source"] =
      result.identify_file ? "identify file" : "solve file (KKT of its reference motion)";
  j["distance"] = formulation::DistanceName(result.distance);
  j["nlp"] = first_nlp;
  j["cases"] = jcases;
  j["timing"] = {{"total_s", result.total_s}};
  return j;
}

std::string SparsityCsv(const pipeline::SparsityResult& result) {
  std::string csv =
      "intervals,scheme,problem,variables,constraints,jacobian_nnz,hessian_nnz,kkt_dimension,"
      "kkt_nnz";
  for (const auto& o : CsvOrderings()) csv += "," + o + "_nnz_l," + o + "_fill," + o + "_flops";
  csv += "\n";
  for (const pipeline::SparsityCaseResult& c : result.cases)
    for (const solvers::SparsityReport* r : {&c.forward, &c.kkt}) {
      char row[256];
      std::snprintf(row, sizeof row, "%d,%s,%s,%d,%d,%ld,%ld,%d,%ld", c.c.intervals,
                    core::SchemeName(c.c.scheme), r->name.c_str(), r->variables, r->constraints,
                    r->jacobian_nnz, r->hessian_nnz, r->kkt.dimension, r->kkt.nnz_lower);
      csv += row;
      for (const auto& o : CsvOrderings()) {
        if (const solvers::OrderingStats* s = Find(*r, o)) {
          std::snprintf(row, sizeof row, ",%ld,%ld,%.6g", s->nnz_l, s->fill, s->flops);
          csv += row;
        } else {
          csv += ",,,";
        }
      }
      csv += "\n";
    }
  return csv;
}

std::vector<std::pair<std::string, std::string>> SparsitySpyPlots(
    const pipeline::SparsityResult& result, const std::string& label) {
  std::vector<std::pair<std::string, std::string>> svgs;
  for (const pipeline::SparsityCaseResult& c : result.cases)
    for (const solvers::SparsityReport* r : {&c.forward, &c.kkt})
      svgs.emplace_back("spy_" + r->name + "_" + CaseLabel(c.c) + ".svg",
                        SpySvg(*r, label + ": " + r->name + " NLP, N = " +
                                       std::to_string(c.c.intervals) + ", " +
                                       core::SchemeName(c.c.scheme)));
  return svgs;
}

void WriteSparsityResult(const std::filesystem::path& dir, const pipeline::SparsityResult& result,
                         const std::string& file) {
  // Together, result.json last (report/result_files.h).
  std::vector<std::pair<std::string, std::string>> files =
      SparsitySpyPlots(result, std::filesystem::path(file).filename().string());
  files.emplace(files.begin(), "sparsity.csv", SparsityCsv(result));
  WriteResultSet(dir, std::move(files), SparsityResultJson(result, file));
}

}  // namespace invoc::report
