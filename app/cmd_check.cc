// invoc check: the derivative checker. Compares the exact gradient, constraint Jacobian and
// Lagrangian Hessian with central finite differences and the declared sparsity patterns
// (core/derivative_check.h), on a problem file (its forward NLP and, with --kkt, the KKT
// reformulation used by identify) or on the built-in Hock–Schittkowski zoo.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/solve_limits.h"
#include "core/derivative_check.h"
#include "dsl/input_error.h"
#include "pipeline/derivative_check.h"
#include "problems/trajectory_csv.h"
#include "solvers/ipopt_solver.h"
#include "solvers/zoo/hs_problems.h"

namespace invoc::app {
namespace {

struct CheckOptions {
  std::string file;
  bool zoo = false;
  std::vector<std::string> problems;
  bool solve = false;
  bool progress = false;
  double step = 1e-5;
  double tolerance = 1e-6;
  bool kkt = false;
  SolveLimits limits;  ///< with --solve
};

// Checks the forward NLP of a problem file (and its KKT reformulation with --kkt).
int CheckFile(const CheckOptions& opts, const core::DerivativeCheckOptions& check_options) {
  std::unique_ptr<formulation::ReachingProblem> problem;
  try {
    problem = pipeline::MakeCheckedProblem(opts.file, opts.kkt);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const problems::DataError& e) {  // the recording of an identify file
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << opts.file << ": " << e.what() << '\n';
    return kExitBadInput;
  }
  const pipeline::NlpDerivativeCheck f = pipeline::CheckForwardDerivatives(*problem, check_options);
  std::printf("%s forward problem: %d variables, %d constraints: %s\n", opts.file.c_str(),
              f.variables, f.constraints, f.report.ok() ? "ok" : "FAILED");
  std::cout << f.report.Summary().substr(f.report.Summary().find('\n') + 1);
  bool ok = f.report.ok();
  if (opts.kkt) {
    const pipeline::NlpDerivativeCheck k = pipeline::CheckKktDerivatives(*problem, check_options);
    std::printf("%s KKT reformulation: %d variables, %d constraints%s: %s\n", opts.file.c_str(),
                k.variables, k.constraints,
                k.complementarity_pairs > 0
                    ? (" (an MPCC: " + std::to_string(k.complementarity_pairs) +
                       " complementarity pairs)").c_str()
                    : "",
                k.report.ok() ? "ok" : "FAILED");
    std::cout << k.report.Summary().substr(k.report.Summary().find('\n') + 1);
    ok = ok && k.report.ok();
  }
  return ok ? kExitSuccess : kExitNotConverged;
}

int RunCheck(const CheckOptions& opts) {
  core::DerivativeCheckOptions file_check;
  file_check.step = opts.step;
  file_check.tolerance = opts.tolerance;
  if (!opts.file.empty()) return CheckFile(opts, file_check);
  if (!opts.zoo) {
    std::cerr << "invoc check: give a problem FILE or --zoo\n";
    return kExitBadInput;
  }
  std::vector<solvers::zoo::ZooProblem> problems;
  if (opts.problems.empty()) {
    problems = solvers::zoo::HockSchittkowskiProblems();
  } else {
    for (const std::string& name : opts.problems) {
      try {
        problems.push_back(solvers::zoo::HockSchittkowskiProblem(name));
      } catch (const std::invalid_argument& e) {
        std::cerr << "invoc check: " << e.what() << '\n';
        return kExitBadInput;
      }
    }
  }

  core::DerivativeCheckOptions check_options;
  check_options.step = opts.step;
  check_options.tolerance = opts.tolerance;
  int failed = 0, unsolved = 0;
  for (const solvers::zoo::ZooProblem& p : problems) {
    core::SymbolicNlp nlp(p.spec);
    const std::vector<double> x = pipeline::CheckPoint(nlp);
    const core::DerivativeCheckReport r = core::CheckDerivatives(nlp, x.data(), check_options);
    std::printf("%-11s %d variables, %d constraints: %s\n", p.name.c_str(), nlp.num_variables(),
                nlp.num_constraints(), r.ok() ? "ok" : "FAILED");
    std::cout << r.Summary().substr(r.Summary().find('\n') + 1);
    if (!r.ok()) ++failed;

    if (opts.solve) {
      solvers::IpoptSolverOptions solver_options;
      ApplySolveLimits(opts.limits, &solver_options);
      if (opts.progress) {
        solver_options.progress = [](const solvers::IterationInfo& it) {
          std::printf("    iter %3d  f %+.8e  inf_pr %.2e  inf_du %.2e%s\n", it.iteration,
                      it.objective, it.inf_pr, it.inf_du, it.restoration ? "  (restoration)" : "");
          return true;
        };
      }
      const solvers::SolveReport s = solvers::IpoptSolver(solver_options).Solve(nlp);
      std::printf("  ipopt: %s in %d iterations, f = %.9g (published %.9g), %.2f ms\n",
                  s.status.c_str(), s.iterations, s.objective, p.f_star, 1e3 * s.timing.total_s);
      if (!s.solved()) ++unsolved;
    }
  }
  std::printf("%zu problems: %d with derivative errors%s\n", problems.size(), failed,
              opts.solve ? (", " + std::to_string(unsolved) + " not solved").c_str() : "");
  return failed > 0 || unsolved > 0 ? kExitNotConverged : kExitSuccess;
}

}  // namespace

void RegisterCheckCommand(CommandRegistry& registry) {
  CheckOptions& opts = registry.Options<CheckOptions>();
  CLI::App* cmd = registry.Add(
      "check",
      "compare exact derivatives (gradient, Jacobian, Lagrangian Hessian) and sparsity "
      "patterns with central finite differences",
      [&opts] { return RunCheck(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML): checks its forward NLP");
  cmd->add_flag("--kkt", opts.kkt,
                "with FILE: also check the KKT reformulation used by identify (third "
                "derivatives of the lower level)");
  cmd->add_flag("--zoo", opts.zoo, "check the built-in Hock-Schittkowski problems");
  cmd->add_option("--problem", opts.problems, "only these zoo problems (hs071, rosenbrock, ...)");
  cmd->add_flag("--solve", opts.solve, "also solve each problem with Ipopt");
  cmd->add_flag("--progress", opts.progress, "with --solve: print one line per Ipopt iteration");
  AddSolveLimitOptions(cmd, &opts.limits, false);
  cmd->add_option("--step", opts.step, "relative finite-difference step h (default 1e-5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tolerance", opts.tolerance,
                  "largest accepted error |exact - fd| / max(1, |fd|) (default 1e-6)")
      ->check(CLI::PositiveNumber);
  cmd->footer(
      "Prints, per problem, the worst error of each derivative and where it is. Exit status: 0 "
      "all derivatives agree (and, with --solve, all problems solved), 1 a derivative or "
      "pattern is wrong or a solve did not converge, 2 bad input.");
}

}  // namespace invoc::app
