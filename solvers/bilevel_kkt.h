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

#include "core/kkt.h"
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
  /// The KKT NLP that was built (SolveBilevelMpcc only; null when the lower level failed).
  std::shared_ptr<core::BlockNlp> kkt;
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

/// Builds a KKT NLP of core::BuildKktNlp from the lower level's solve (x, λ, z_L, z_U).
using MpccBuilder = std::function<std::shared_ptr<core::BlockNlp>(const SolveReport& lower)>;

/// The one call for a KKT NLP of core/kkt.h: solves the lower level, builds the NLP, and when
/// `layout` (filled by the builder, read after it) has complementarity pairs runs the relaxation
/// homotopy over `schedule` with core::SetComplementarityRelaxation; without pairs, one solve.
/// The NLP built is result.kkt.
BilevelKktResult SolveBilevelMpcc(core::Nlp& lower, const MpccBuilder& build,
                                  const core::KktLayout& layout,
                                  const IpoptSolverOptions& lower_options,
                                  const IpoptSolverOptions& upper_options,
                                  const std::vector<double>& schedule = MpccHomotopy{}.schedule);

/// MPCC stationarity at the homotopy's last point, told from the signs of the biactive pairs'
/// MPCC multipliers. For a pair 0 ≤ G ⟂ H ≥ 0 (G the lower level's multiplier μ, H its gap)
/// relaxed to G·H ≤ τ with multiplier η ≥ 0, and Ipopt's multipliers z_G ≥ 0 of G ≥ 0 and
/// κ ≥ 0 of H ≥ 0, the relaxed NLP's stationarity reads
///   ∇D + Σ η (H ∇G + G ∇H) − z_G ∇G − κ ∇H + … = 0,
/// so the MPCC multipliers of G and H are γ = z_G − η H and ν = κ − η G (Scholtes 2001;
/// Hoheisel, Kanzow, Schwartz 2013). On the biactive set B (G = H = 0) the types are
/// (Scheel, Scholtes 2000): S (strong) γ, ν ≥ 0; M γ ν = 0 or γ, ν > 0; C γ ν ≥ 0; else weak.
/// With B empty the point is S-stationary.
struct MpccStationarity {
  std::string type;            ///< "S", "M", "C" or "weak"
  int biactive = 0;
  int biactive_negative = 0;   ///< biactive pairs with γ or ν < −tol
  double min_multiplier = 0.0; ///< min over B of min(γ, ν); 0 with B empty
  double tol = 0.0;            ///< the zero tolerance used
  std::vector<double> gamma, nu;  ///< per pair of layout.pairs
  std::vector<double> g, h;       ///< G (μ made ≥ 0) and H (the gap), per pair
  /// One phrase for result.json and the terminal.
  std::string Describe() const;
};

/// The type of a biactive set from its (γ, ν): a multiplier within `tol` of 0 counts as 0.
std::string ClassifyBiactive(const std::vector<double>& gamma, const std::vector<double>& nu,
                             double tol);

/// γ, ν of every pair from the KKT NLP's solution `upper` (x, λ, z_L, z_U) and the type on the
/// biactive pairs of `state` (core::InspectComplementarity at upper.x). `zero_tol`: a
/// multiplier is 0 when |·| ≤ zero_tol · max(1, max over the active pairs of |γ|, |ν|).
MpccStationarity MpccStationarityAt(core::BlockNlp& kkt, const core::KktLayout& layout,
                                    const SolveReport& upper,
                                    const core::ComplementarityState& state,
                                    double zero_tol = 1e-6);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_BILEVEL_KKT_H_
