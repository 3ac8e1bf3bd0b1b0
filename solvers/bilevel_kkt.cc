#include "solvers/bilevel_kkt.h"

#include <map>
#include <string>

namespace invoc::solvers {

BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options) {
  return SolveBilevelKkt(
      lower, [&](const SolveReport& r) { return build(r.x, r.lambda); }, lower_options,
      upper_options, MpccHomotopy{{}, {}});
}

BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktReportBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options,
                                 const MpccHomotopy& homotopy) {
  BilevelKktResult result;
  result.lower = IpoptSolver(lower_options).Solve(lower);
  if (!result.lower.converged()) {
    result.upper.status = status::kLowerLevelFailed;
    result.upper.message = "the lower level did not converge at the initial weights (" +
                           result.lower.status + "); the KKT problem was not attempted";
    return result;
  }
  std::shared_ptr<core::Nlp> kkt = build(result.lower);
  if (!homotopy.relax || homotopy.schedule.empty()) {
    result.upper = IpoptSolver(upper_options).Solve(*kkt);
    return result;
  }
  // Later steps start from the last one's primal-dual point: a small barrier parameter and
  // small pushes off the bounds, so that Ipopt does not throw the warm start away (Ipopt's
  // warm-start options; the caller's own values win).
  IpoptSolverOptions warm_options = upper_options;
  for (const auto& [name, value] :
       std::map<std::string, std::string>{{"mu_init", "1e-6"},
                                           {"warm_start_bound_push", "1e-9"},
                                           {"warm_start_slack_bound_push", "1e-9"},
                                           {"warm_start_mult_bound_push", "1e-9"}})
    warm_options.ipopt.emplace(name, value);
  WarmStart warm;
  for (std::size_t i = 0; i < homotopy.schedule.size(); ++i) {
    const double tau = homotopy.schedule[i];
    homotopy.relax(tau);
    SolveReport step = i == 0 ? IpoptSolver(upper_options).Solve(*kkt)
                              : IpoptSolver(warm_options).Solve(*kkt, warm);
    result.steps.push_back({tau, step.status, step.iterations, step.timing.total_s});
    const bool ok = step.converged();
    if (i > 0) {
      // The report of the whole homotopy: iterations and times summed over the steps.
      step.iterations += result.upper.iterations;
      step.timing.total_s += result.upper.timing.total_s;
      step.timing.solver_s += result.upper.timing.solver_s;
      step.timing.function_evaluations_s += result.upper.timing.function_evaluations_s;
    }
    result.upper = std::move(step);
    if (!ok) break;
    result.final_tau = tau;
    warm = WarmStart{result.upper.x, result.upper.lambda, result.upper.z_lower,
                     result.upper.z_upper};
  }
  return result;
}

}  // namespace invoc::solvers
