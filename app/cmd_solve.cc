// invoc solve FILE [--out DIR] [--max-iter N] [--max-time S] [--quiet]: the forward problem — the optimal reaching motion of the
// file's arm for the file's cost weights. Writes result.json, trajectory.csv and hand.svg into
// DIR (default results/<FILE stem>/), also when the solver fails: then from its last iterate, with
// the status word (solvers/solve_status.h) in result.json. Exit status 0 solved, 1 not converged
// (files written), 2 bad input or a file that cannot be written.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/progress_printer.h"
#include "app/solve_limits.h"
#include "dsl/problem_loader.h"
#include "pipeline/solve.h"
#include "report/solve_result.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"

namespace invoc::app {
namespace {

struct SolveOptions {
  std::string file;
  std::string out;
  bool quiet = false;
  double resample_dt = 0.0;  ///< --resample: > 0 also trajectory_uniform.csv
  std::string warm_start;    ///< --warm-start RESULT: a result folder or trajectory.csv
  SolveLimits limits;
};

/// The terminal lines of a solve (app/progress_printer.h): the header once the problem is built,
/// then every 5th Ipopt iteration and the last one (Flush).
class SolvePrinter : public ProgressPrinter {
 public:
  explicit SolvePrinter(std::string file) : file_(std::move(file)) {}
  void OnStage(const std::string& stage, const std::string& detail) override {
    ProgressPrinter::OnStage(stage, "invoc solve " + file_ + ": " + detail +
                                        "\n  iter       objective      inf_pr      inf_du");
  }

 private:
  std::string file_;
};

void PrintSummary(const pipeline::SolveResult& r, const std::filesystem::path& out,
                  const std::vector<std::string>& written) {
  const solvers::SolveReport& report = r.report;
  std::printf("status: %s%s%s\n", report.status.c_str(), report.message.empty() ? "" : " — ",
              report.message.c_str());
  std::printf("iterations: %d   objective: %.10g   constraint violation: %.2e\n",
              report.iterations, report.objective, report.constraint_violation);
  std::printf("time: total %.4f s (setup %.4f s, solver %.4f s, function evaluations %.4f s)\n",
              r.timing.total_s, r.timing.setup_s, r.timing.solver_s,
              r.timing.function_evaluations_s);
  std::printf("nlp: %d variables, %d constraints, Jacobian nnz %ld, Hessian nnz %ld\n",
              report.nlp.variables, report.nlp.constraints, report.nlp.jacobian_nnz,
              report.nlp.hessian_nnz);
  std::printf("wrote %s/{%s}\n", out.string().c_str(), JoinNames(written).c_str());
}

int RunSolve(const SolveOptions& opts) {
  namespace fs = std::filesystem;
  pipeline::SolveOptions solve_options;  // its clock starts here: total_s includes loading
  // First thing: Ctrl-C stops the solve at the next iteration and the last iterate is written
  // (status interrupted) — also when it comes during loading or set-up, which must not take the
  // default action.
  solvers::InstallInterruptHandlers();

  dsl::ProblemSpec spec;
  formulation::ReachingSpec reaching;
  try {
    spec = dsl::LoadProblemFile(opts.file);
    ApplySolveLimits(opts.limits, &spec);
    if (!opts.warm_start.empty()) {
      // Read in full before the output folder is opened, so RESULT may be --out itself.
      spec.initial_guess = opts.warm_start;
      spec.initial_guess_where = {};
      spec.initial_guess_from = "--warm-start " + opts.warm_start;
      spec.warm_start = true;
    }
    models::ArmModel model = dsl::LoadProblemModel(spec);
    dsl::CheckAgainstModel(spec, model);
    reaching = dsl::MakeReachingSpec(spec, std::move(model));
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  // The output folder, locked until the command ends, and never over one of its inputs.
  const fs::path out = OutputPath(opts.out, opts.file);
  const std::unique_ptr<OutputFolder> folder = OpenOutputFolder(
      "solve", out, InputFilesOf(spec),
      {"result.json", "trajectory.csv", "trajectory_uniform.csv", "hand.svg", "convergence.svg",
       "report.html"});
  if (!folder) return kExitBadInput;

  SolvePrinter printer(opts.file);
  pipeline::SolveResult result;
  try {
    result = pipeline::Solve(spec, reaching, solve_options,
                             opts.quiet ? pipeline::SilentObserver() : printer);
  } catch (const dsl::InputError& e) {  // the problem cannot be built from the file
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) printer.Flush();  // the last iteration, if not yet printed
  std::vector<std::string> written;
  try {
    written = report::WriteSolveResult(out, result, opts.file, &reaching.model, spec.description,
                                       opts.resample_dt);
  } catch (const std::exception& e) {
    std::cerr << "invoc solve: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) PrintSummary(result, out, written);
  if (result.status == solvers::status::kInterrupted) {
    std::fprintf(stderr, "invoc solve: %s; the last iterate is in %s\n", result.message.c_str(),
                 out.string().c_str());
    return 128 + solvers::InterruptSignal();
  }
  return result.solved() ? kExitSuccess : kExitNotConverged;
}

}  // namespace

void RegisterSolveCommand(CommandRegistry& registry) {
  SolveOptions& opts = registry.Options<SolveOptions>();
  CLI::App* cmd = registry.Add(
      "solve", "solve the forward problem: the optimal reaching motion for given cost weights",
      [&opts] { return RunSolve(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML)")->required();
  cmd->add_option("--out", opts.out,
                  "output folder for result.json, trajectory.csv and hand.svg (default: "
                  "results/<FILE stem>)");
  AddSolveLimitOptions(cmd, &opts.limits, false);
  AddResampleOption(cmd, &opts.resample_dt);
  cmd->add_option("--warm-start", opts.warm_start,
                  "start from an earlier result: its folder or trajectory.csv, interpolated onto "
                  "the grid, with Ipopt's barrier started near its end (docs/dsl.md, \"Initial "
                  "guesses\")");
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, trajectory.csv, hand.svg, convergence.svg and report.html into --out (from the last iterate when the "
      "solver fails; result.json's status says why). Exit status: 0 solved, 1 the solver did not "
      "converge (results still written), 2 bad input or an output that cannot be written.");
}

}  // namespace invoc::app
