#include "solvers/bilevel_kkt.h"

namespace invoc::solvers {

BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options) {
  BilevelKktResult result;
  result.lower = IpoptSolver(lower_options).Solve(lower);
  if (!result.lower.converged()) {
    result.upper.status = status::kLowerLevelFailed;
    result.upper.message = "the lower level did not converge at the initial weights (" +
                           result.lower.status + "); the KKT problem was not attempted";
    return result;
  }
  std::shared_ptr<core::Nlp> kkt = build(result.lower.x, result.lower.lambda);
  result.upper = IpoptSolver(upper_options).Solve(*kkt);
  return result;
}

}  // namespace invoc::solvers
