// The paper's bilevel method end to end: solve the lower level at the initial weights, build the
// KKT single-level NLP from that point (core/kkt.h, through a caller-supplied builder that adds
// the upper-level objective), and solve it with Ipopt. When the lower level has inequalities or
// bounds the KKT NLP is an MPCC in Scholtes' relaxation μ·gap ≤ τ (core/kkt.h): it is solved
// for a decreasing sequence of τ, each solve warm-started from the last (primal point and all
// multipliers), and the last solve's point is the result.
#ifndef INVOC_SOLVERS_BILEVEL_KKT_H_
#define INVOC_SOLVERS_BILEVEL_KKT_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp.h"
#include "solvers/ipopt_solver.h"

namespace invoc::solvers {

/// One solve of the relaxation homotopy.
struct HomotopyStep {
  double tau = 0.0;
  std::string status;
  int iterations = 0;
  double total_s = 0.0;
};

struct BilevelKktResult {
  SolveReport lower;  ///< the lower-level solve at the initial weights (the starting point)
  SolveReport upper;  ///< the single-level KKT solve (the last homotopy step's)
  std::vector<HomotopyStep> steps;  ///< empty without complementarity
  double final_tau = 0.0;           ///< τ of the returned point (0: no relaxation)
};

/// The relaxation homotopy of an MPCC: `relax(τ)` sets τ in the NLP the builder returned.
/// Without `relax` (no complementarity pairs) one solve is made.
struct MpccHomotopy {
  std::function<void(double tau)> relax;
  /// Decreasing τ ≥ 0; docs/method.md ("Limits in the lower level") says why these: the first
  /// step does the work from the lower level's (already complementary) solution, the second
  /// tightens the products to below Ipopt's tolerance in a few warm-started iterations.
  std::vector<double> schedule = {1e-6, 1e-9};
};

/// Builds the single-level NLP from the lower level's solve (x, λ and the bound multipliers).
using KktReportBuilder = std::function<std::shared_ptr<core::Nlp>(const SolveReport& lower)>;

/// Builds the single-level NLP from a lower-level point (x, λ).
using KktBuilder = std::function<std::shared_ptr<core::Nlp>(const std::vector<double>& x,
                                                            const std::vector<double>& lambda)>;

/// Never throws for solver outcomes: if the lower-level start does not converge, `upper` has
/// status "lower_level_failed", no point (x empty: the lower level's last iterate is in
/// `lower.x`), and the KKT NLP is not attempted.
BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options);

/// The same with the relaxation homotopy. A step that does not converge ends the homotopy: the
/// result is that step's report (its status says what happened), and `final_tau` the τ of the
/// last converged step. Progress callbacks see every step's iterations.
BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktReportBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options,
                                 const MpccHomotopy& homotopy);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_BILEVEL_KKT_H_
