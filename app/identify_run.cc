// The identify run shared by `invoc identify` and `invoc pipeline` (see identify_run.h).
#include "app/identify_run.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "app/output_folder.h"
#include "app/progress_printer.h"
#include "pipeline/identify.h"
#include "pipeline/identify_warnings.h"
#include "report/identify_result.h"

namespace invoc::app {
namespace {

/// The limits the identified motion is at (and whether the lower level kept them), and for an
/// MPCC its relaxation and stationarity: one line each, only where there is something to say.
void PrintLimits(const pipeline::IdentifyResult& r) {
  std::string active;
  for (const formulation::LimitUse& u : r.limits.limits)
    if (u.active_nodes > 0)
      active += (active.empty() ? "" : ", ") + u.name + " " + u.kind + " (" +
                std::to_string(u.active_nodes) + " nodes, " +
                (u.in_lower_level ? "kept" : "not in the lower level") + ")";
  if (!active.empty() || r.limits.num_violated() > 0)
    std::printf("limits: at %s; %d violated\n", active.empty() ? "none" : active.c_str(),
                r.limits.num_violated());
  const pipeline::MethodFigure* pairs = r.method_figures.Find("mpcc.pairs");
  if (!pairs || pairs->integer == 0) return;
  const auto text = [&](const char* name) {
    const pipeline::MethodFigure* f = r.method_figures.Find(name);
    return f ? f->text : std::string("?");
  };
  const auto integer = [&](const char* name) {
    const pipeline::MethodFigure* f = r.method_figures.Find(name);
    return f ? f->integer : -1LL;
  };
  const pipeline::MethodFigure* tau = r.method_figures.Find("mpcc.final_relaxation");
  std::printf("MPCC: %lld complementarity pairs, relaxation %.0e (tau:iterations %s), %lld "
              "active, %lld biactive: %s\n",
              pairs->integer, tau ? tau->number : NAN, text("mpcc.iterations_per_step").c_str(),
              integer("mpcc.active_pairs"), integer("mpcc.biactive_pairs"),
              text("mpcc.stationarity").c_str());
  const pipeline::MethodFigure* moved = r.method_figures.Find("verification.hand_rmsd_mm");
  if (moved)
    std::printf("re-solve at the identified weights: %s, hand moved %.2g mm\n",
                text("verification.status").c_str(), moved->number);
}

/// The lines after the solve: status, weights, RMSD, single terms, identifiability, warnings,
/// counts, timing, sizes, the files written.
void PrintSummary(const pipeline::IdentifyInput& input, const pipeline::IdentifyResult& r,
                  const std::filesystem::path& out, const std::vector<std::string>& written) {
  const std::vector<std::string>& names = r.terms;
  const solvers::SolveReport& report = r.report;
  std::printf("status: %s%s%s\n", report.status.c_str(), report.message.empty() ? "" : " — ",
              report.message.c_str());
  std::printf("weights:");
  for (std::size_t i = 0; i < names.size(); ++i)
    std::printf(" %s %.6f", names[i].c_str(), r.weights[i]);
  // A MAP estimate says so (identify.prior); the maximum likelihood one stays unlabelled.
  if (!input.problem.prior.kind.empty())
    std::printf("\nestimate: %s", formulation::PriorLabel(input.problem.prior).c_str());
  // distance: path compares at equal arc length along a smooth fit of the recorded path (its
  // residual bounds what the RMSD can reach); distance: time compares at equal times, no fit.
  // Both over the nodes (uniform in time); the arc-length figure samples both paths uniformly
  // in arc length (docs/method.md, "RMSD").
  if (input.identify.distance == "time")
    std::printf("\nRMSD: %.4g mm (nodes uniform in time, at equal times); %.4g mm uniform in arc "
                "length", r.rmsd_mm, r.rmsd_arclength_mm);
  else
    std::printf("\nRMSD: %.4g mm (nodes uniform in time, at equal arc length; path fit residual "
                "%.3g mm); %.4g mm uniform in arc length", r.rmsd_mm, r.fit_residual_mm,
                r.rmsd_arclength_mm);
  const pipeline::MethodFigure* residual = r.method_figures.Find("stationarity_residual");
  if (residual && residual->kind == pipeline::MethodFigure::Kind::kNumber)
    std::printf("   stationarity residual: %.2e", residual->number);
  if (input.identify.single_terms) {
    std::printf("\nsingle terms (RMSD mm):");
    for (std::size_t i = 0; i < names.size(); ++i)
      std::printf(" %s %.4g", names[i].c_str(), r.single_term_rmsd_mm[i]);
  } else {
    std::printf("\nsingle terms: not solved (identify.single_terms: false)");
  }
  std::printf("\nidentifiability: condition number on the simplex %.3g, weakest direction",
              r.identifiability.condition_number);
  for (std::size_t i = 0; i < r.identifiability.weak_direction.size(); ++i)
    std::printf(" %s %+.3f", names[i].c_str(), r.identifiability.weak_direction[i]);
  std::printf("\n");
  const pipeline::WeightUncertainty& u = r.weight_uncertainty;
  if (u.ok)
    for (const pipeline::WeightDirection& d : u.directions)
      std::printf("weights: %s%s%s\n", d.text.c_str(),
                  u.covariance_of == "likelihood" ? "" : "  (Laplace posterior)",
                  d.identifiable ? "" : "  (not identifiable)");
  if (r.bootstrap) {
    const pipeline::WeightBootstrap& b = *r.bootstrap;
    std::printf("bootstrap: %d/%d replicas converged in %.2f s; sd bootstrap/linearised:",
                b.converged, b.replicas, b.total_s);
    for (double ratio : b.sd_ratio) std::printf(" %.2f", ratio);
    std::printf("\n");
  }
  PrintLimits(r);
  for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("%s: %d   objective: %.10g\n", r.count_word.c_str(), report.iterations,
              report.objective);
  std::printf("time: total %.4f s (setup %.4f s, solver %.4f s, function evaluations %.4f s)\n",
              r.timing.total_s, r.timing.setup_s, r.timing.solver_s,
              r.timing.function_evaluations_s);
  std::printf("nlp: %d variables, %d constraints, Jacobian nnz %ld, Hessian nnz %ld\n",
              report.nlp.variables, report.nlp.constraints, report.nlp.jacobian_nnz,
              report.nlp.hessian_nnz);
  std::printf("wrote %s/{%s}\n", out.string().c_str(), JoinNames(written).c_str());
}

}  // namespace

IdentifyRunSummary RunIdentification(const pipeline::IdentifyInput& input,
                                     const IdentifyRunOptions& ro) {
  pipeline::IdentifyOptions options;
  options.file = ro.file;
  options.recording_name = ro.recording_name;
  options.started = ro.started;
  options.bootstrap = ro.bootstrap;
  // Warnings are printed by the summary, after the identifiability line.
  ProgressPrinter::Options po;
  po.print_warnings = false;
  ProgressPrinter printer(po);
  pipeline::Observer& observer = ro.quiet ? pipeline::SilentObserver() : printer;
  pipeline::IdentifyResult r = pipeline::Identify(input, options, observer);
  // The recording against the model's scales and the fit against the recording's extent
  // (dsl/plausibility.h), first in the warnings: a unit mix-up explains the rest.
  pipeline::AddPlausibilityWarnings(input, ro.recording_name, &r);
  printer.Flush();  // the solve's last iteration, when it was not printed
  IdentifyRunSummary summary;
  summary.status = r.report.status;
  summary.converged = r.converged;
  if (r.bootstrap && !r.bootstrap->root) return summary;  // MPI ranks ≠ 0 write nothing
  std::vector<std::string> written =
      report::WriteIdentifyResult(ro.out, input, r, ro.resample_dt);
  if (r.bootstrap && ro.bootstrap && !ro.bootstrap->journal.empty())
    written.push_back("bootstrap.jsonl");
  if (!ro.quiet) PrintSummary(input, r, ro.out, written);

  summary.terms = r.terms;
  summary.weights = r.weights;
  summary.rmsd_mm = r.rmsd_mm;
  summary.iterations = r.report.iterations;
  summary.total_s = r.timing.total_s;
  summary.result = report::IdentifyResultJson(input, r);
  return summary;
}

}  // namespace invoc::app
