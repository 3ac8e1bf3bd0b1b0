#include "pipeline/synthesize.h"

#include <cstdio>
#include <stdexcept>

#include "dsl/input_error.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

SynthesizeResult Synthesize(const dsl::SynthFileSpec& file, const SynthesizeOptions& options,
                            Observer& observer) {
  solvers::IpoptSolverOptions so;
  so.ipopt = file.ipopt;
  if (!so.ipopt.count("tol")) so.ipopt["tol"] = "1e-8";
  so.max_iter = file.max_iter;
  so.progress = [&observer](const solvers::IterationInfo& it) { return observer.OnIteration(it); };
  const solvers::IpoptSolver solver(so);
  const int total = static_cast<int>(problems::EstimateSynthetic(file.spec).demonstrations);
  SynthesizeResult result;
  std::string failed_status;
  const problems::ForwardSolve solve = [&](core::Nlp& nlp, std::string* status) {
    const solvers::SolveReport r = solver.Solve(nlp);
    *status = r.status;
    ++result.solves;
    RunEvent run;
    run.index = result.solves - 1;
    run.total = total;
    run.status = r.status;
    run.objective = r.objective;
    run.seconds = r.timing.total_s;
    char detail[160];
    std::snprintf(detail, sizeof detail, "solve %d: %s, %d iterations, %.3f s", result.solves,
                  r.status.c_str(), r.iterations, r.timing.total_s);
    run.detail = detail;
    observer.OnRun(run);
    if (!r.converged()) failed_status = r.status;
    return r.converged() ? r.x : std::vector<double>{};
  };
  try {
    result.set = problems::GenerateSynthetic(file.spec, solve);
    result.status = "solved";
  } catch (const std::invalid_argument& e) {  // the description (problems/synthetic.h)
    throw dsl::InputError(file.file, 0, 0, e.what());
  } catch (const std::runtime_error& e) {  // a forward solve that did not converge
    result.status = failed_status.empty() ? "failed" : failed_status;
    result.message = e.what();
    result.set = {};
  }
  result.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - options.started).count();
  return result;
}

}  // namespace invoc::pipeline
