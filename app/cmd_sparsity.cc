// invoc sparsity FILE [--out DIR] [--vary intervals=25,50,100] [--vary scheme=trapezoidal,…]:
// where the non-zeros of the forward NLP and of its KKT single-level reformulation come from
// (per block kind and per block of rows and variables), the augmented system Ipopt factorises
// and its fill-in and flop count under the AMD, COLAMD, SYMAMD, METIS and nested-dissection
// orderings (solvers/sparsity_report.h), for every combination of the --vary values.
//
// An identify file gives both problems as `invoc identify` builds them. A solve file gives its
// forward problem, and the KKT problem of identifying its own reference motion (the distance of
// its identify block, else path): the patterns do not depend on the data.
//
// Writes into DIR (default results/<FILE stem>/): result.json, sparsity.csv (one row per case and
// problem) and spy_<problem>_N<intervals>_<scheme>.svg (Jacobian, Hessian and augmented system).
// Exit status 0, or 2 for bad input.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "pipeline/identify_input.h"
#include "app/output_folder.h"
#include "report/result_files.h"
#include "report/spy_plot.h"
#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "solvers/sparsity_report.h"

namespace invoc::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SparsityCommandOptions {
  std::string file;
  std::string out;
  std::vector<std::string> vary;
  bool no_orderings = false;
  bool quiet = false;
};

struct Case {
  int intervals;
  core::Scheme scheme;
};

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// The cases: the cartesian product of the --vary values, the file's own where a key is absent.
/// Throws std::invalid_argument for a bad --vary.
std::vector<Case> MakeCases(const std::vector<std::string>& vary, int intervals,
                            core::Scheme scheme) {
  std::vector<int> ns = {intervals};
  std::vector<core::Scheme> schemes = {scheme};
  for (const std::string& v : vary) {
    const auto eq = v.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--vary " + v + ": expected KEY=V1,V2,… (intervals, scheme)");
    const std::string key = v.substr(0, eq);
    const auto values = Split(v.substr(eq + 1), ',');
    if (values.empty()) throw std::invalid_argument("--vary " + v + ": no values");
    if (key == "intervals") {
      ns.clear();
      for (const std::string& s : values) {
        std::size_t pos = 0;
        int n = 0;
        try {
          n = std::stoi(s, &pos);
        } catch (const std::exception&) {
          pos = 0;
        }
        if (pos != s.size() || n < 1)
          throw std::invalid_argument("--vary intervals: '" + s + "' is not an integer ≥ 1");
        ns.push_back(n);
      }
    } else if (key == "scheme") {
      schemes.clear();
      for (const std::string& s : values) schemes.push_back(core::ParseScheme(s));
    } else {
      throw std::invalid_argument("--vary: unknown key '" + key + "' (intervals, scheme)");
    }
  }
  std::vector<Case> cases;
  for (core::Scheme s : schemes)
    for (int n : ns) cases.push_back({n, s});
  return cases;
}

nlohmann::json GroupsJson(const std::vector<solvers::IndexGroup>& groups) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& g : groups) j.push_back({{"name", g.name}, {"begin", g.begin}, {"end", g.end}});
  return j;
}

nlohmann::json ReportJson(const solvers::SparsityReport& r) {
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

std::string CaseLabel(const Case& c) {
  return "N" + std::to_string(c.intervals) + "_" + core::SchemeName(c.scheme);
}

std::vector<report::SpyGroup> Spy(const std::vector<solvers::IndexGroup>& g) {
  std::vector<report::SpyGroup> out;
  for (const auto& x : g) out.push_back({x.name, x.begin, x.end});
  return out;
}

std::string SpySvg(const solvers::SparsityReport& r, const std::string& title) {
  std::vector<report::SpyPanel> panels(3);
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
  return report::SpyFigureSvg(panels, title);
}

const solvers::OrderingStats* Find(const solvers::SparsityReport& r, const std::string& name) {
  for (const auto& o : r.kkt.orderings)
    if (o.ordering == name && o.available) return &o;
  return nullptr;
}

void PrintBlocks(const solvers::SparsityReport& r) {
  std::printf("  %-26s %-28s %5s %9s %9s %9s %9s\n", "block kind", "role", "inst", "J local",
              "J own", "H local", "H own");
  for (const auto& b : r.blocks)
    std::printf("  %-26s %-28s %5d %9ld %9ld %9ld %9ld\n", b.kind.c_str(), b.role.c_str(),
                b.instances, b.jacobian_local, b.jacobian_own, b.hessian_local, b.hessian_own);
  std::printf("  Jacobian by rows × variables:");
  for (const auto& c : r.jacobian_regions)
    std::printf(" [%s × %s] %ld", c.rows.c_str(), c.cols.c_str(), c.nnz);
  std::printf("\n  Hessian by variables:");
  for (const auto& c : r.hessian_regions)
    std::printf(" [%s × %s] %ld", c.rows.c_str(), c.cols.c_str(), c.nnz);
  std::printf("\n");
}

int RunSparsity(const SparsityCommandOptions& opts) {
  const Clock::time_point t_begin = Clock::now();
  // Input: an identify file (source) or a solve file (task).
  pipeline::IdentifyInput input;
  bool identify_file = false;
  std::vector<Case> cases;
  try {
    dsl::ProblemSpec spec = dsl::LoadProblemFile(opts.file);
    identify_file = spec.source.has_value();
    if (identify_file) {
      input = pipeline::LoadIdentifyInput(opts.file);
    } else {
      input.spec = spec;
      input.model = dsl::LoadProblemModel(spec);
      dsl::CheckAgainstModel(spec, input.model);
      input.identify = spec.identify ? *spec.identify : dsl::IdentifySpec{};
      input.problem.llp = dsl::MakeReachingSpec(spec, input.model);
      input.problem.distance = formulation::ParseDistance(input.identify.distance);
      input.problem.fit_degree = input.identify.path_fit_degree;
    }
    cases = MakeCases(opts.vary, input.problem.llp.intervals, input.problem.llp.scheme);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "invoc sparsity: " << e.what() << "\n";
    return kExitBadInput;
  }

  solvers::SparsityOptions sopts;
  sopts.orderings = !opts.no_orderings;
  const std::vector<std::string> orderings = {"natural", "amd",   "colamd",
                                              "symamd",  "metis", "nesdis"};
  const fs::path out = OutputPath(opts.out, opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "sparsity", out, InputFilesOf(input.spec), {"result.json", "sparsity.csv"});
  if (!folder) return kExitBadInput;
  const std::string label = fs::path(opts.file).filename().string();

  nlohmann::json jcases = nlohmann::json::array();
  std::string csv =
      "intervals,scheme,problem,variables,constraints,jacobian_nnz,hessian_nnz,kkt_dimension,"
      "kkt_nnz";
  for (const auto& o : orderings) csv += "," + o + "_nnz_l," + o + "_fill," + o + "_flops";
  csv += "\n";
  std::vector<std::pair<std::string, std::string>> svgs;
  nlohmann::json first_nlp;
  if (!opts.quiet)
    std::printf("invoc sparsity %s: model %s, %zu case%s\n", opts.file.c_str(),
                input.model.name.c_str(), cases.size(), cases.size() == 1 ? "" : "s");
  for (const Case& c : cases) {
    formulation::IdentifySpec ispec = input.problem;
    ispec.llp.intervals = c.intervals;
    ispec.llp.scheme = c.scheme;
    std::unique_ptr<formulation::IdentifyProblem> problem;
    std::vector<double> x0;
    try {
      if (!identify_file) {
        // The KKT problem of identifying the file's own reference motion.
        formulation::ReachingProblem reference(ispec.llp);
        core::BlockNlp& nlp = reference.transcription().nlp();
        x0.resize(nlp.num_variables());
        nlp.InitialGuess(x0.data());
        const formulation::Motion m = reference.Extract(x0.data());
        ispec.data = {};
        ispec.data.t = m.t;
        for (const auto& v : m.points.at("hand")) ispec.data.hand.push_back({v[0], v[1], v[2]});
        ispec.use_elbow = false;
      }
      problem = std::make_unique<formulation::IdentifyProblem>(ispec);
    } catch (const std::invalid_argument& e) {
      std::cerr << input.spec.ErrorAt(input.spec.root_where, e.what()).what() << "\n";
      return kExitBadInput;
    }
    core::BlockNlp& llp = problem->reaching().transcription().nlp();
    x0.assign(llp.num_variables(), 0.0);
    llp.InitialGuess(x0.data());
    const auto kkt = problem->BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
    const solvers::SparsityReport fwd = solvers::AnalyzeSparsity(llp, "forward", nullptr, sopts);
    const solvers::SparsityReport inv =
        solvers::AnalyzeSparsity(*kkt, "kkt", &problem->layout(), sopts);

    nlohmann::json jc;
    jc["intervals"] = c.intervals;
    jc["scheme"] = core::SchemeName(c.scheme);
    jc["forward"] = ReportJson(fwd);
    jc["kkt"] = ReportJson(inv);
    jcases.push_back(jc);
    if (first_nlp.is_null())
      first_nlp = {{"variables", fwd.variables},
                   {"constraints", fwd.constraints},
                   {"jacobian_nnz", fwd.jacobian_nnz},
                   {"hessian_nnz", fwd.hessian_nnz}};
    for (const solvers::SparsityReport* r : {&fwd, &inv}) {
      char row[256];
      std::snprintf(row, sizeof row, "%d,%s,%s,%d,%d,%ld,%ld,%d,%ld", c.intervals,
                    core::SchemeName(c.scheme), r->name.c_str(), r->variables, r->constraints,
                    r->jacobian_nnz, r->hessian_nnz, r->kkt.dimension, r->kkt.nnz_lower);
      csv += row;
      for (const auto& o : orderings) {
        const solvers::OrderingStats* s = Find(*r, o);
        if (s) {
          std::snprintf(row, sizeof row, ",%ld,%ld,%.6g", s->nnz_l, s->fill, s->flops);
          csv += row;
        } else {
          csv += ",,,";
        }
      }
      csv += "\n";
      svgs.emplace_back("spy_" + r->name + "_" + CaseLabel(c) + ".svg",
                        SpySvg(*r, label + ": " + r->name + " NLP, N = " +
                                       std::to_string(c.intervals) + ", " +
                                       core::SchemeName(c.scheme)));
    }
    if (!opts.quiet) {
      for (const solvers::SparsityReport* r : {&fwd, &inv}) {
        std::printf("\nN = %d, %s, %s: %d variables, %d constraints, Jacobian nnz %ld, Hessian "
                    "nnz %ld (Ipopt: %ld + %ld, %ld; %d fixed variables)\n",
                    c.intervals, core::SchemeName(c.scheme), r->name.c_str(), r->variables,
                    r->constraints, r->jacobian_nnz, r->hessian_nnz,
                    r->ipopt_equality_jacobian_nnz, r->ipopt_inequality_jacobian_nnz,
                    r->ipopt_hessian_nnz, r->fixed_variables);
        PrintBlocks(*r);
        std::printf("  augmented system: dimension %d, %ld non-zeros (lower)\n", r->kkt.dimension,
                    r->kkt.nnz_lower);
        for (const auto& o : r->kkt.orderings) {
          if (!o.available) {
            std::printf("    %-8s n/a (%s)\n", o.ordering.c_str(), o.note.c_str());
            continue;
          }
          std::printf("    %-8s nnz(L) %9ld  fill %9ld (×%.2f)  %10.4g Mflop\n",
                      o.ordering.c_str(), o.nnz_l, o.fill,
                      r->kkt.nnz_lower ? double(o.nnz_l) / r->kkt.nnz_lower : 0.0, o.flops * 1e-6);
        }
      }
    }
  }
  if (!opts.quiet && cases.size() > 1) {
    std::printf("\n%6s %-16s %-8s %7s %7s %8s %8s %7s %8s %10s %10s %10s\n", "N", "scheme",
                "problem", "n", "m", "J nnz", "H nnz", "K dim", "K nnz", "amd L", "colamd L",
                "metis L");
    for (const auto& jc : jcases)
      for (const char* p : {"forward", "kkt"}) {
        const auto& r = jc[p];
        auto l = [&](const char* name) -> long {
          for (const auto& o : r["kkt_matrix"]["orderings"])
            if (o["ordering"] == name) return o["nnz_l"].get<long>();
          return 0;
        };
        std::printf("%6d %-16s %-8s %7d %7d %8ld %8ld %7d %8ld %10ld %10ld %10ld\n",
                    jc["intervals"].get<int>(), jc["scheme"].get<std::string>().c_str(), p,
                    r["variables"].get<int>(), r["constraints"].get<int>(),
                    r["jacobian_nnz"].get<long>(), r["hessian_nnz"].get<long>(),
                    r["kkt_matrix"]["dimension"].get<int>(), r["kkt_matrix"]["nnz_lower"].get<long>(),
                    l("amd"), l("colamd"), l("metis"));
      }
  }

  nlohmann::json result;
  result["status"] = "ok";
  result["command"] = "sparsity";
  result["file"] = opts.file;
  result["model"] = input.model.name;
  result["source"] = identify_file ? "identify file" : "solve file (KKT of its reference motion)";
  result["distance"] = formulation::DistanceName(input.problem.distance);
  result["nlp"] = first_nlp;
  result["cases"] = jcases;
  result["timing"] = {{"total_s",
                       std::chrono::duration<double>(Clock::now() - t_begin).count()}};
  try {
    // Together, result.json last (report/result_files.h).
    std::vector<std::pair<std::string, std::string>> files = svgs;
    files.emplace(files.begin(), "sparsity.csv", csv);
    report::WriteResultSet(out, std::move(files), result);
  } catch (const std::exception& e) {
    std::cerr << "invoc sparsity: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("\nwrote %s/{result.json, sparsity.csv, %zu spy_*.svg}\n", out.string().c_str(),
                svgs.size());
  return kExitSuccess;
}

}  // namespace

void RegisterSparsityCommand(CommandRegistry& registry) {
  SparsityCommandOptions& opts = registry.Options<SparsityCommandOptions>();
  CLI::App* cmd = registry.Add(
      "sparsity",
      "report the non-zeros of the forward and KKT NLPs per block, the augmented system Ipopt "
      "factorises and its fill-in under AMD, COLAMD, METIS orderings",
      [&opts] { return RunSparsity(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML): a solve or an identify file")
      ->required();
  cmd->add_option("--out", opts.out,
                  "output folder for result.json, sparsity.csv and spy_*.svg (default: "
                  "results/<FILE stem>)");
  cmd->add_option("--vary", opts.vary,
                  "KEY=V1,V2,…: tabulate over intervals=… and/or scheme=… (repeatable; the "
                  "cases are all combinations)");
  cmd->add_flag("--no-orderings", opts.no_orderings,
                "count non-zeros only; skip the symbolic factorisations");
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, sparsity.csv and spy_<problem>_N<intervals>_<scheme>.svg into --out. "
      "Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
