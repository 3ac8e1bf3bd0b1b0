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
#include "report/result_files.h"
#include "app/solve_limits.h"
#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "solvers/ipopt_solver.h"
#include "solvers/solve_status.h"

namespace invoc::app {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct SolveOptions {
  std::string file;
  std::string out;
  bool quiet = false;
  SolveLimits limits;
};

/// Progress lines are printed for every kEvery-th Ipopt iteration (and the last one).
constexpr int kEvery = 5;

/// ReachingProblem reports what it finds while building (an unreachable goal, options that do
/// not fit the model) as std::invalid_argument; place the message at the part of the file it
/// concerns.
dsl::InputError LocateBuildError(const dsl::ProblemSpec& spec, const std::string& what) {
  auto starts = [&](const std::string& p) { return what.compare(0, p.size(), p) == 0; };
  if (starts("task.goal") && spec.goal) return spec.ErrorAt(spec.goal->where, what);
  if (starts("task.start") && spec.start) return spec.ErrorAt(spec.start->where, what);
  for (const dsl::CostSpec& c : spec.costs)
    if (what.find(c.name) != std::string::npos) return spec.ErrorAt(c.where, what);
  return spec.ErrorAt(spec.root_where, what);
}

void PrintIteration(const solvers::IterationInfo& it) {
  std::printf("%6d%c %15.8e %11.3e %11.3e\n", it.iteration, it.restoration ? 'r' : ' ',
              it.objective, it.inf_pr, it.inf_du);
  std::fflush(stdout);
}

nlohmann::json Array(const std::vector<double>& v) { return nlohmann::json(v); }

int RunSolve(const SolveOptions& opts) {
  namespace fs = std::filesystem;
  const Clock::time_point t_begin = Clock::now();
  // First thing: Ctrl-C stops the solve at the next iteration and the last iterate is written
  // (status interrupted) — also when it comes during loading or set-up, which must not take the
  // default action.
  solvers::InstallInterruptHandlers();

  dsl::ProblemSpec spec;
  formulation::ReachingSpec reaching;
  try {
    spec = dsl::LoadProblemFile(opts.file);
    ApplySolveLimits(opts.limits, &spec);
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
      "solve", out, InputFilesOf(spec), {"result.json", "trajectory.csv", "hand.svg"});
  if (!folder) return kExitBadInput;
  // Set-up: the symbols, the transcription and the compiled node functions.
  const Clock::time_point t_setup = Clock::now();
  std::unique_ptr<formulation::ReachingProblem> problem;
  try {
    problem = std::make_unique<formulation::ReachingProblem>(reaching);
  } catch (const std::invalid_argument& e) {
    std::cerr << LocateBuildError(spec, e.what()).what() << "\n";
    return kExitBadInput;
  }
  const double setup_s = Seconds(t_setup, Clock::now());

  solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(spec);
  solvers::IterationInfo last;
  bool last_printed = false;
  if (!opts.quiet) {
    std::printf("invoc solve %s: model %s, %d intervals (%s), T = %g s, terms:",
                opts.file.c_str(), reaching.model.name.c_str(), reaching.intervals,
                core::SchemeName(reaching.scheme), reaching.duration);
    const auto w = spec.Weights();
    for (std::size_t i = 0; i < spec.costs.size(); ++i)
      std::printf(" %s %g", spec.costs[i].name.c_str(), w[i]);
    std::printf("\n  iter       objective      inf_pr      inf_du\n");
    solver_options.progress = [&last, &last_printed](const solvers::IterationInfo& it) {
      last = it;
      last_printed = it.iteration % kEvery == 0;
      if (last_printed) PrintIteration(it);
      return true;
    };
  }
  const solvers::IpoptSolver solver(solver_options);
  const solvers::SolveReport report = solver.Solve(problem->transcription().nlp());
  if (!opts.quiet && !last_printed && report.iterations > 0) PrintIteration(last);

  report::ResultTiming timing;
  timing.setup_s = setup_s;
  timing.solver_s = report.timing.solver_s;
  timing.function_evaluations_s = report.timing.function_evaluations_s;
  timing.total_s = Seconds(t_begin, Clock::now());

  const std::vector<std::string> names = problem->term_names();
  nlohmann::json result = report::ResultJson(report, names, spec.Weights(), timing);
  result["command"] = "solve";
  result["file"] = opts.file;
  result["model"] = reaching.model.name;
  result["scheme"] = core::SchemeName(reaching.scheme);
  result["intervals"] = reaching.intervals;
  result["duration"] = reaching.duration;
  result["regularization"] = reaching.regularization;
  result["joint_names"] = reaching.model.ActiveJointNames();
  result["start_q"] = Array(problem->start_q());
  result["goal_q"] = Array(problem->goal_q());
  nlohmann::json term_values = nlohmann::json::object(), references = nlohmann::json::object();
  // The solver's last iterate; the initial guess where it returned none (report.last_iterate).
  std::vector<double> x = report.x;
  if (x.empty()) {
    core::Nlp& nlp = problem->transcription().nlp();
    x.resize(nlp.num_variables());
    nlp.InitialGuess(x.data());
  }
  const formulation::Motion motion = problem->Extract(x.data());
  {
    const auto values = problem->NormalizedTermValues(x.data());
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
      term_values[names[i]] = values[i];
  }
  for (std::size_t i = 0; i < names.size() && i < problem->references().size(); ++i)
    references[names[i]] = problem->references()[i];
  result["term_values"] = term_values;
  result["references"] = references;

  try {
    // Together, result.json last (report/result_files.h): a failed write leaves the previous set.
    std::vector<std::pair<std::string, std::string>> files = {
        {"trajectory.csv", report::TrajectoryCsv(motion, reaching.model.ActiveJointNames())},
        {"hand.svg", report::HandFigureSvg({{"computed", motion}},
                                   fs::path(opts.file).filename().string() + " (" +
                                       report.status + ")")}};
    report::WriteResultSet(out, std::move(files), result);
  } catch (const std::exception& e) {
    std::cerr << "invoc solve: " << e.what() << "\n";
    return kExitBadInput;
  }

  if (!opts.quiet) {
    std::printf("status: %s%s%s\n", report.status.c_str(), report.message.empty() ? "" : " — ",
                report.message.c_str());
    std::printf("iterations: %d   objective: %.10g   constraint violation: %.2e\n",
                report.iterations, report.objective, report.constraint_violation);
    std::printf(
        "time: total %.4f s (setup %.4f s, solver %.4f s, function evaluations %.4f s)\n",
        timing.total_s, timing.setup_s, timing.solver_s, timing.function_evaluations_s);
    std::printf("nlp: %d variables, %d constraints, Jacobian nnz %ld, Hessian nnz %ld\n",
                report.nlp.variables, report.nlp.constraints, report.nlp.jacobian_nnz,
                report.nlp.hessian_nnz);
    std::printf("wrote %s/{result.json, trajectory.csv, hand.svg}\n", out.string().c_str());
  }
  if (report.status == solvers::status::kInterrupted) {
    std::fprintf(stderr, "invoc solve: %s; the last iterate is in %s\n", report.message.c_str(),
                 out.string().c_str());
    return 128 + solvers::InterruptSignal();
  }
  return report.solved() ? kExitSuccess : kExitNotConverged;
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
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json, trajectory.csv and hand.svg into --out (from the last iterate when the "
      "solver fails; result.json's status says why). Exit status: 0 solved, 1 the solver did not "
      "converge (results still written), 2 bad input or an output that cannot be written.");
}

}  // namespace invoc::app
