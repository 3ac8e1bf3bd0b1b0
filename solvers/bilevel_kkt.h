// The paper's bilevel method end to end: solve the lower level at the initial weights, build the
// KKT single-level NLP from that point (core/kkt.h, through a caller-supplied builder that adds
// the upper-level objective), and solve it with Ipopt.
#ifndef INVOC_SOLVERS_BILEVEL_KKT_H_
#define INVOC_SOLVERS_BILEVEL_KKT_H_

#include <functional>
#include <memory>
#include <vector>

#include "core/nlp.h"
#include "solvers/ipopt_solver.h"

namespace invoc::solvers {

struct BilevelKktResult {
  SolveReport lower;  ///< the lower-level solve at the initial weights (the starting point)
  SolveReport upper;  ///< the single-level KKT solve
};

/// Builds the single-level NLP from a lower-level point (x, λ).
using KktBuilder = std::function<std::shared_ptr<core::Nlp>(const std::vector<double>& x,
                                                            const std::vector<double>& lambda)>;

/// Never throws for solver outcomes: if the lower-level start does not converge, `upper` has
/// status "lower_level_failed", no point (x empty: the lower level's last iterate is in
/// `lower.x`), and the KKT NLP is not attempted.
BilevelKktResult SolveBilevelKkt(core::Nlp& lower, const KktBuilder& build,
                                 const IpoptSolverOptions& lower_options,
                                 const IpoptSolverOptions& upper_options);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_BILEVEL_KKT_H_
