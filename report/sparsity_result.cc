#include "report/sparsity_result.h"

#include <cmath>
#include <cstdio>

#include "report/html_report.h"
#include "report/result_files.h"
#include "report/spy_plot.h"
#include "report/svg_plot.h"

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

std::string SpySvg(const solvers::SparsityReport& r, const pipeline::SpyPatterns& spy,
                   const std::string& title) {
  std::vector<SpyPanel> panels(3);
  panels[0].title = "constraint Jacobian";
  panels[0].cells = spy.jacobian;
  panels[0].row_groups = Spy(r.row_groups);
  panels[0].col_groups = Spy(r.variable_groups);
  panels[1].title = "Lagrangian Hessian";
  panels[1].cells = spy.hessian;
  panels[1].row_groups = panels[1].col_groups = Spy(r.variable_groups);
  panels[2].title = "augmented system Ipopt factorises";
  panels[2].cells = spy.augmented;
  panels[2].row_groups = panels[2].col_groups = Spy(r.kkt.groups);
  return SpyFigureSvg(panels, title);
}

const solvers::OrderingStats* Find(const solvers::SparsityReport& r, const std::string& name) {
  for (const auto& o : r.kkt.orderings)
    if (o.ordering == name && o.available) return &o;
  return nullptr;
}

nlohmann::json SettingJson(const pipeline::SolverSettingResult& s) {
  const solvers::IpoptSolveStatistics& t = s.ipopt_stats;
  const double it = t.iterations > 0 ? t.iterations : 1;
  nlohmann::json j;
  j["label"] = s.label;
  j["ipopt"] = s.ipopt;
  j["available"] = s.available;
  j["note"] = s.note;
  j["status"] = s.status;
  j["iterations"] = s.iterations;
  j["solves"] = s.solves;
  j["wall_s"] = s.wall_s;
  j["cpu_s"] = s.cpu_s;
  j["ipopt_timing_cpu_s"] = {{"overall", t.overall_cpu_s},
                             {"initialize_iterates", t.initialize_cpu_s},
                             {"symbolic", t.symbolic_cpu_s},
                             {"numeric", t.numeric_cpu_s},
                             {"backsolve", t.backsolve_cpu_s}};
  j["ipopt_timing_wall_s"] = {{"overall", t.overall_wall_s},
                              {"initialize_iterates", t.initialize_wall_s},
                              {"symbolic", t.symbolic_wall_s},
                              {"numeric", t.numeric_wall_s},
                              {"backsolve", t.backsolve_wall_s},
                              {"function_evaluations", t.function_wall_s}};
  j["per_iteration_wall_s"] = {{"symbolic", t.symbolic_wall_s / it},
                               {"numeric", t.numeric_wall_s / it},
                               {"backsolve", t.backsolve_wall_s / it}};
  j["symbolic_factorizations"] = t.symbolic_count;
  j["numeric_factorizations"] = t.numeric_count;
  j["mumps_pivot_order_used"] = t.pivot_order_used;
  j["factor_entries"] = t.factor_doubles;
  j["factor_integers"] = t.factor_integers;
  j["factor_bytes"] = t.factor_bytes();
  j["weights"] = s.weights;
  j["max_weight_change"] = std::isfinite(s.max_weight_change) ? s.max_weight_change : -1.0;
  j["max_x_change"] = std::isfinite(s.max_x_change) ? s.max_x_change : -1.0;
  j["same_solution"] = s.same_solution;
  j["eligible"] = s.eligible;
  return j;
}

/// The recommended solver block as YAML text.
std::string RecommendedYaml(const std::map<std::string, std::string>& file_ipopt,
                            const std::map<std::string, std::string>& recommended) {
  std::map<std::string, std::string> block = file_ipopt;
  for (const auto& [k, v] : recommended) block[k] = v;
  if (block.empty()) return "solver:\n  ipopt: {}   # invoc's defaults\n";
  std::string y = "solver:\n  ipopt:\n";
  for (const auto& [k, v] : block) y += "    " + k + ": " + v + "\n";
  return y;
}

}  // namespace

std::string SparsityRecommendedYaml(const pipeline::SparsityResult& result) {
  return RecommendedYaml(result.file_ipopt, result.recommended);
}

std::string SolverSettingsCsv(const pipeline::SparsityResult& result) {
  std::string csv =
      "intervals,scheme,setting,available,status,iterations,solves,wall_s,cpu_s,overall_cpu_s,"
      "initialize_cpu_s,symbolic_cpu_s,numeric_cpu_s,backsolve_cpu_s,symbolic_wall_s,"
      "numeric_wall_s,backsolve_wall_s,numeric_factorizations,pivot_order_used,factor_entries,"
      "factor_bytes,max_weight_change,max_x_change,same_solution,eligible,recommended\n";
  for (const pipeline::SparsityCaseResult& c : result.cases)
    for (std::size_t i = 0; i < c.settings.size(); ++i) {
      const pipeline::SolverSettingResult& s = c.settings[i];
      const solvers::IpoptSolveStatistics& t = s.ipopt_stats;
      char row[1024];
      std::snprintf(row, sizeof row,
                    "%d,%s,\"%s\",%d,%s,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,"
                    "%ld,%.6g,%.3g,%.3g,%d,%d,%d\n",
                    c.c.intervals, core::SchemeName(c.c.scheme), s.label.c_str(), s.available,
                    s.status.c_str(), s.iterations, s.solves, s.wall_s, s.cpu_s, t.overall_cpu_s,
                    t.initialize_cpu_s, t.symbolic_cpu_s, t.numeric_cpu_s, t.backsolve_cpu_s,
                    t.symbolic_wall_s, t.numeric_wall_s, t.backsolve_wall_s, t.numeric_count,
                    t.pivot_order_used, t.factor_doubles, t.factor_bytes(),
                    std::isfinite(s.max_weight_change) ? s.max_weight_change : -1.0,
                    std::isfinite(s.max_x_change) ? s.max_x_change : -1.0, s.same_solution,
                    s.eligible, static_cast<int>(i) == c.recommended);
      csv += row;
    }
  return csv;
}

std::string GrowthSvg(const pipeline::SparsityResult& result, const std::string& label) {
  if (result.growth.empty()) return "";
  SvgFigure fig(2);
  fig.set_title(label + ": growth with N (log–log; lines: least-squares fits)");
  for (const pipeline::GrowthFit& g : result.growth) {
    char title[160];
    std::snprintf(title, sizeof title, "%s (%s): exponent %.2f, R² %.3f", g.figure.c_str(),
                  g.scheme.c_str(), g.exponent, g.r2);
    LinePlot plot(title, "log₁₀ N (intervals)", "log₁₀ " + g.figure);
    PlotSeries measured;
    measured.name = "measured";
    measured.markers = true;
    measured.line = false;
    PlotSeries fit;
    fit.name = "fit c·N^p";
    fit.dashed = true;
    for (std::size_t i = 0; i < g.n.size(); ++i) {
      measured.x.push_back(std::log10(g.n[i]));
      measured.y.push_back(std::log10(g.y[i]));
      fit.x.push_back(std::log10(g.n[i]));
      fit.y.push_back(std::log10(g.coefficient * std::pow(g.n[i], g.exponent)));
    }
    plot.AddSeries(std::move(measured));
    plot.AddSeries(std::move(fit));
    fig.Add(std::move(plot));
  }
  return fig.Render();
}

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
    if (!c.settings.empty()) {
      nlohmann::json js = nlohmann::json::array();
      for (const auto& st : c.settings) js.push_back(SettingJson(st));
      jc["solver_settings"] = {{"problem", c.solved_problem},
                               {"settings", js},
                               {"recommended", c.settings[c.recommended].label}};
    }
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
  if (!result.cases.empty() && !result.cases.front().settings.empty()) {
    std::map<std::string, std::string> block = result.file_ipopt;
    for (const auto& [k, v] : result.recommended) block[k] = v;
    j["recommended"] = {{"label", result.recommended_label},
                        {"time_ratio_to_file_setting", result.recommended_ratio},
                        {"solver", {{"ipopt", block}}},
                        {"rule",
                         "least CPU time (best of the repeats) with the file setting's converged status and the same "
                         "solution (weights within 1e-6; forward: x within 1e-6·max(1,|x|∞)), "
                         "geometric mean of time ratios over the cases, kept only when > 5 % "
                         "faster"}};
  }
  nlohmann::json growth = nlohmann::json::array();
  for (const auto& g : result.growth)
    growth.push_back({{"figure", g.figure},
                      {"scheme", g.scheme},
                      {"intervals", g.n},
                      {"values", g.y},
                      {"exponent", g.exponent},
                      {"coefficient", g.coefficient},
                      {"r2", g.r2}});
  j["growth"] = growth;
  j["unavailable_solvers"] = result.unavailable;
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
    for (const auto& [r, spy] :
         {std::pair(&c.forward, &c.forward_spy), std::pair(&c.kkt, &c.kkt_spy)})
      svgs.emplace_back("spy_" + r->name + "_" + CaseLabel(c.c) + ".svg",
                        SpySvg(*r, *spy, label + ": " + r->name + " NLP, N = " +
                                             std::to_string(c.c.intervals) + ", " +
                                             core::SchemeName(c.c.scheme)));
  return svgs;
}

void WriteSparsityResult(const std::filesystem::path& dir, const pipeline::SparsityResult& result,
                         const std::string& file) {
  // Together, result.json last (report/result_files.h).
  std::vector<std::pair<std::string, std::string>> files =
      SparsitySpyPlots(result, std::filesystem::path(file).filename().string());
  const std::string label = std::filesystem::path(file).filename().string();
  files.emplace(files.begin(), "sparsity.csv", SparsityCsv(result));
  const nlohmann::json json = SparsityResultJson(result, file);
  const bool solved = !result.cases.empty() && !result.cases.front().settings.empty();
  if (solved) files.emplace_back("solver_settings.csv", SolverSettingsCsv(result));
  const std::string growth = GrowthSvg(result, label);
  if (!growth.empty()) files.emplace_back("growth.svg", growth);
  // report.html: the settings' table per case, the recommendation and the growth figure.
  HtmlReport page("Sparsity and solver settings: " + label, "sparsity", file);
  page.Section("Recommended solver block");
  if (solved) {
    char ratio[96];
    std::snprintf(ratio, sizeof ratio, " (time ratio to the file's setting %.3f)",
                  result.recommended_ratio);
    page.Paragraph("Recommended: " + result.recommended_label + ratio + "\n" +
                   SparsityRecommendedYaml(result));
  } else {
    page.Paragraph("No solves were measured (--no-solves).");
  }
  for (const std::string& u : result.unavailable) page.Paragraph(u);
  for (const pipeline::SparsityCaseResult& c : result.cases) {
    page.Section("N = " + std::to_string(c.c.intervals) + ", " + core::SchemeName(c.c.scheme));
    std::vector<std::vector<std::string>> rows;
    for (const auto& st : c.settings) {
      const solvers::IpoptSolveStatistics& t = st.ipopt_stats;
      rows.push_back({st.label, st.status, std::to_string(st.iterations), Cell(st.cpu_s),
                      Cell(t.symbolic_wall_s), Cell(t.numeric_wall_s), Cell(t.backsolve_wall_s),
                      Cell(t.initialize_wall_s), std::to_string(t.factor_doubles),
                      Cell(t.factor_bytes() / 1e6), st.eligible ? "yes" : "no", st.note});
    }
    if (!rows.empty())
      page.Table("solver settings, " + c.solved_problem + " (wall s; Ipopt's timing statistics)",
                 {"setting", "status", "iterations", "solve CPU s", "symbolic s", "numeric s",
                  "back-solve s", "initialise s", "factor entries", "factor MB", "eligible",
                  "note"},
                 rows);
    std::vector<std::vector<std::string>> orows;
    for (const solvers::SparsityReport* r : {&c.forward, &c.kkt})
      for (const auto& o : r->kkt.orderings)
        if (o.available)
          orows.push_back({r->name, o.ordering, std::to_string(o.nnz_l), std::to_string(o.fill),
                           Cell(o.flops)});
    page.Table("fill-in of the augmented system (symbolic analysis)",
               {"problem", "ordering", "nnz(L)", "fill", "flops"}, orows);
  }
  if (!growth.empty()) {
    page.Section("Growth with N");
    std::vector<std::vector<std::string>> grows;
    for (const auto& g : result.growth)
      grows.push_back({g.figure, g.scheme, Cell(g.exponent), Cell(g.coefficient), Cell(g.r2)});
    page.Table("y ≈ c·N^p, least squares on log–log", {"figure", "scheme", "p", "c", "R²"},
               grows);
    page.Figure("growth (log–log)", growth);
  }
  files.emplace_back(kReportHtmlName, page.Render());
  WriteResultSet(dir, std::move(files), json);
}

}  // namespace invoc::report
