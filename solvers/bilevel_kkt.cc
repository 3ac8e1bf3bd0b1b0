#include "solvers/bilevel_kkt.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

BilevelKktResult SolveBilevelMpcc(core::Nlp& lower, const MpccBuilder& build,
                                  const core::KktLayout& layout,
                                  const IpoptSolverOptions& lower_options,
                                  const IpoptSolverOptions& upper_options,
                                  const std::vector<double>& schedule) {
  std::shared_ptr<core::BlockNlp> kkt;
  MpccHomotopy homotopy;
  homotopy.schedule = schedule;
  BilevelKktResult result = SolveBilevelKkt(
      lower,
      [&](const SolveReport& r) {
        kkt = build(r);
        // The layout is complete once the builder has run: relax only when there are pairs.
        if (layout.num_complementarity() > 0)
          homotopy.relax = [&](double tau) {
            core::SetComplementarityRelaxation(kkt.get(), layout, tau);
          };
        return std::static_pointer_cast<core::Nlp>(kkt);
      },
      lower_options, upper_options, homotopy);
  result.kkt = std::move(kkt);
  return result;
}

std::string ClassifyBiactive(const std::vector<double>& gamma, const std::vector<double>& nu,
                             double tol) {
  bool s = true, m = true, c = true;
  for (std::size_t i = 0; i < gamma.size(); ++i) {
    const double g = std::abs(gamma[i]) <= tol ? 0.0 : gamma[i];
    const double n = std::abs(nu[i]) <= tol ? 0.0 : nu[i];
    s = s && g >= 0 && n >= 0;
    m = m && (g * n == 0.0 || (g > 0 && n > 0));
    c = c && g * n >= 0.0;
  }
  return s ? "S" : m ? "M" : c ? "C" : "weak";
}

std::string MpccStationarity::Describe() const {
  if (biactive == 0) return "S-stationary (strong; no biactive pairs)";
  char buf[200];
  const char* what = type == "S"   ? "S-stationary (strong): the biactive multipliers are >= 0"
                     : type == "M" ? "M-stationary: a biactive multiplier is negative, its "
                                     "partner zero"
                     : type == "C" ? "C-stationary: biactive multipliers of equal sign, some "
                                     "negative"
                                   : "weakly stationary only: biactive multipliers of "
                                     "opposite signs";
  std::snprintf(buf, sizeof buf, "%s (%d biactive, %d with a negative multiplier, min %.2e)",
                what, biactive, biactive_negative, min_multiplier);
  return buf;
}

MpccStationarity MpccStationarityAt(core::BlockNlp& kkt, const core::KktLayout& layout,
                                    const SolveReport& upper,
                                    const core::ComplementarityState& state, double zero_tol) {
  using Pair = core::KktLayout::Pair;
  MpccStationarity out;
  const int np = layout.num_complementarity();
  out.gamma.assign(np, 0.0);
  out.nu.assign(np, 0.0);
  out.g.assign(np, 0.0);
  out.h.assign(np, 0.0);
  const std::vector<double>& x = upper.x;
  std::vector<double> g(kkt.num_constraints());
  kkt.Constraints(x.data(), g.data());
  // Ipopt's convention: L = D + λᵀc − z_Lᵀ(x − x_L) + z_Uᵀ(x − x_U), λ ≥ 0 at an upper row
  // bound, ≤ 0 at a lower one.
  const auto z = [&](int v) { return upper.z_lower[v] + upper.z_upper[v]; };
  for (int i = 0; i < np; ++i) {
    const Pair& p = layout.pairs[i];
    const double gm = std::abs(x[p.multiplier]);  // G: μ with its sign made ≥ 0
    const double zg = z(p.multiplier);            // the multiplier of G ≥ 0
    const int row = layout.constraint_row() + p.index;
    const int var = layout.x_offset() + p.index;
    double h = 0.0, kappa = 0.0;
    switch (p.side) {
      case Pair::kRowLower: h = g[row] - p.bound; kappa = -upper.lambda[row]; break;
      case Pair::kRowUpper: h = p.bound - g[row]; kappa = upper.lambda[row]; break;
      case Pair::kVariableLower: h = x[var] - p.bound; kappa = upper.z_lower[var]; break;
      case Pair::kVariableUpper: h = p.bound - x[var]; kappa = upper.z_upper[var]; break;
    }
    const double eta = upper.lambda[p.row];
    out.gamma[i] = zg - eta * h;
    out.nu[i] = kappa - eta * gm;
    out.g[i] = gm;
    out.h[i] = h;
  }
  double scale = 1.0;
  for (int i : state.active_pairs)
    scale = std::max({scale, std::abs(out.gamma[i]), std::abs(out.nu[i])});
  out.tol = zero_tol * scale;
  std::vector<double> bg, bn;
  for (int i : state.biactive_pairs) {
    bg.push_back(out.gamma[i]);
    bn.push_back(out.nu[i]);
    if (std::min(out.gamma[i], out.nu[i]) < -out.tol) ++out.biactive_negative;
    out.min_multiplier = std::min(out.min_multiplier, std::min(out.gamma[i], out.nu[i]));
  }
  out.biactive = static_cast<int>(state.biactive_pairs.size());
  out.type = ClassifyBiactive(bg, bn, out.tol);
  return out;
}

}  // namespace invoc::solvers
