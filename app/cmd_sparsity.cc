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
// Which solver setting (pipeline/sparsity.h): each linear-solver setting (MUMPS orderings and
// scalings; ma27/ma57 when libhsl.so is found) measured in real Ipopt solves of the user's own
// problem, with Ipopt's timing split and MUMPS's factor size, and a recommended `solver:` block
// printed and written to result.json. With --vary intervals=… the growth exponent of each figure
// is fitted on log–log and plotted (growth.svg, report.html).
//
// Writes into DIR (default results/<FILE stem>/): result.json, sparsity.csv (one row per case and
// problem), solver_settings.csv (one row per case and setting), growth.svg (with ≥ 2 N),
// report.html and spy_<problem>_N<intervals>_<scheme>.svg (Jacobian, Hessian and augmented
// system). Exit status 0, or 2 for bad input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/output_folder.h"
#include "dsl/problem_loader.h"
#include "pipeline/sparsity.h"
#include "pipeline/sparsity_cases.h"
#include "report/sparsity_result.h"

namespace invoc::app {
namespace {

namespace fs = std::filesystem;

struct SparsityCommandOptions {
  std::string file;
  std::string out;
  std::vector<std::string> vary;
  bool no_orderings = false;
  bool no_solves = false;
  int repeats = 3;
  bool quiet = false;
};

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

void PrintReport(const pipeline::SparsityCase& c, const solvers::SparsityReport& r) {
  std::printf("\nN = %d, %s, %s: %d variables, %d constraints, Jacobian nnz %ld, Hessian "
              "nnz %ld (Ipopt: %ld + %ld, %ld; %d fixed variables)\n",
              c.intervals, core::SchemeName(c.scheme), r.name.c_str(), r.variables,
              r.constraints, r.jacobian_nnz, r.hessian_nnz, r.ipopt_equality_jacobian_nnz,
              r.ipopt_inequality_jacobian_nnz, r.ipopt_hessian_nnz, r.fixed_variables);
  PrintBlocks(r);
  std::printf("  augmented system: dimension %d, %ld non-zeros (lower)\n", r.kkt.dimension,
              r.kkt.nnz_lower);
  for (const auto& o : r.kkt.orderings) {
    if (!o.available) {
      std::printf("    %-8s n/a (%s)\n", o.ordering.c_str(), o.note.c_str());
      continue;
    }
    std::printf("    %-8s nnz(L) %9ld  fill %9ld (×%.2f)  %10.4g Mflop\n", o.ordering.c_str(),
                o.nnz_l, o.fill, r.kkt.nnz_lower ? double(o.nnz_l) / r.kkt.nnz_lower : 0.0,
                o.flops * 1e-6);
  }
}

/// Each case's two reports as it is done, and each solver setting's solves.
class SparsityPrinter : public pipeline::SparsityObserver {
 public:
  void OnSolverSetting(const pipeline::SparsityCase& c,
                       const pipeline::SolverSettingResult& s) override {
    if (!header_) {
      std::printf("\nsolver settings (real Ipopt solves; cpu: the solve's CPU s, best of the "
                  "repeats; the rest wall s from Ipopt's timing statistics)"
                  "\n%6s %-28s %-10s %5s %8s %8s %8s %8s %8s %8s %10s %8s %s\n",
                  "N", "setting", "status", "iter", "cpu", "wall", "init", "symbolic", "numeric",
                  "back", "factor", "MB", "same");
      header_ = true;
    }
    const solvers::IpoptSolveStatistics& t = s.ipopt_stats;
    std::printf("%6d %-28s %-10s %5d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %10ld %8.2f %s%s%s\n",
                c.intervals, s.label.c_str(), s.status.c_str(), s.iterations, s.cpu_s, s.wall_s,
                t.initialize_wall_s, t.symbolic_wall_s, t.numeric_wall_s, t.backsolve_wall_s,
                t.factor_doubles, t.factor_bytes() / 1e6, s.same_solution ? "yes" : "no",
                s.note.empty() ? "" : "  ", s.note.c_str());
  }
  void OnSparsityCase(const pipeline::SparsityCaseResult& c) override {
    header_ = false;
    PrintReport(c.c, c.forward);
    PrintReport(c.c, c.kkt);
  }

 private:
  bool header_ = false;
};

/// nnz(L) under ordering `name` (0 when the report has none).
long NnzL(const solvers::SparsityReport& r, const char* name) {
  for (const auto& o : r.kkt.orderings)
    if (o.ordering == name) return o.nnz_l;
  return 0;
}

void PrintTable(const pipeline::SparsityResult& result) {
  std::printf("\n%6s %-16s %-8s %7s %7s %8s %8s %7s %8s %10s %10s %10s\n", "N", "scheme",
              "problem", "n", "m", "J nnz", "H nnz", "K dim", "K nnz", "amd L", "colamd L",
              "metis L");
  for (const pipeline::SparsityCaseResult& c : result.cases)
    for (const solvers::SparsityReport* r : {&c.forward, &c.kkt})
      std::printf("%6d %-16s %-8s %7d %7d %8ld %8ld %7d %8ld %10ld %10ld %10ld\n", c.c.intervals,
                  core::SchemeName(c.c.scheme), r->name.c_str(), r->variables, r->constraints,
                  r->jacobian_nnz, r->hessian_nnz, r->kkt.dimension, r->kkt.nnz_lower,
                  NnzL(*r, "amd"), NnzL(*r, "colamd"), NnzL(*r, "metis"));
}

int RunSparsity(const SparsityCommandOptions& opts) {
  pipeline::SparsityOptions sparsity_options;  // its clock starts here: total_s includes loading
  sparsity_options.orderings = !opts.no_orderings;
  sparsity_options.solves = !opts.no_solves;
  sparsity_options.repeats = opts.repeats;
  // Input: an identify file (source) or a solve file (task).
  pipeline::SparsityInput input;
  try {
    input = pipeline::LoadSparsityInput(opts.file);
    sparsity_options.cases =
        pipeline::SparsityCasesFromVary(opts.vary, input.input.problem.llp.intervals,
                                        input.input.problem.llp.scheme);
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
  const fs::path out = OutputPath(opts.out, opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(  // locked until the end
      "sparsity", out, InputFilesOf(input.input.spec),
      {"result.json", "sparsity.csv", "solver_settings.csv", "growth.svg", "report.html"});
  if (!folder) return kExitBadInput;

  const std::size_t n = sparsity_options.cases.size();
  if (!opts.quiet)
    std::printf("invoc sparsity %s: model %s, %zu case%s\n", opts.file.c_str(),
                input.input.model.name.c_str(), n, n == 1 ? "" : "s");
  SparsityPrinter printer;
  pipeline::SparsityObserver silent;
  pipeline::SparsityResult result;
  try {
    result = pipeline::Sparsity(input, sparsity_options,
                                opts.quiet ? silent : static_cast<pipeline::SparsityObserver&>(printer));
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet && n > 1) PrintTable(result);
  if (!opts.quiet) {
    for (const auto& g : result.growth)
      std::printf("growth %-16s (%s): ∝ N^%.2f (R² %.3f)\n", g.figure.c_str(), g.scheme.c_str(),
                  g.exponent, g.r2);
    for (const std::string& u : result.unavailable) std::printf("%s\n", u.c_str());
    if (sparsity_options.solves) {
      std::printf("\nrecommended: %s (time ratio to the file's setting %.3f)\n%s",
                  result.recommended_label.c_str(), result.recommended_ratio,
                  report::SparsityRecommendedYaml(result).c_str());
    }
  }
  try {
    report::WriteSparsityResult(out, result, opts.file);
  } catch (const std::exception& e) {
    std::cerr << "invoc sparsity: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet)
    std::printf("\nwrote %s/{result.json, sparsity.csv, %sreport.html, %zu spy_*.svg}\n",
                out.string().c_str(),
                std::string(sparsity_options.solves ? "solver_settings.csv, " : "")
                    .append(result.growth.empty() ? "" : "growth.svg, ")
                    .c_str(),
                2 * n);
  return kExitSuccess;
}

}  // namespace

void RegisterSparsityCommand(CommandRegistry& registry) {
  SparsityCommandOptions& opts = registry.Options<SparsityCommandOptions>();
  CLI::App* cmd = registry.Add(
      "sparsity",
      "report the non-zeros of the forward and KKT NLPs per block, the augmented system Ipopt "
      "factorises and its fill-in under AMD, COLAMD, METIS orderings; measure each linear-solver "
      "setting in real solves and recommend a solver.ipopt block",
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
  cmd->add_flag("--no-solves", opts.no_solves,
                "do not measure the solver settings in real Ipopt solves");
  cmd->add_option("--repeats", opts.repeats,
                  "solves per solver setting; the fastest is kept (default 3: single timings on a shared machine spread by 2x)")
      ->check(CLI::Range(1, 100));
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, sparsity.csv, solver_settings.csv, growth.svg (≥ 2 N), report.html and "
      "spy_<problem>_N<intervals>_<scheme>.svg into --out. "
      "Exit status: 0 success, 2 bad input.");
}

}  // namespace invoc::app
