#include "solvers/bilevel_nested.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace invoc::solvers {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

struct Algorithm {
  const char* name;
  nlopt_algorithm id;
  bool gradient;
};

// The algorithms that handle bounds and the simplex's inequality constraint themselves.
const Algorithm kAlgorithms[] = {
    {"LN_COBYLA", NLOPT_LN_COBYLA, false},
    {"LD_SLSQP", NLOPT_LD_SLSQP, true},
    {"LD_MMA", NLOPT_LD_MMA, true},  // inequality constraints only: fine for Σv ≤ 1
    {"LN_AUGLAG", NLOPT_LN_AUGLAG, false},
    {"LD_AUGLAG", NLOPT_LD_AUGLAG, true},
};

const Algorithm* FindAlgorithm(const std::string& name) {
  for (const Algorithm& a : kAlgorithms)
    if (name == a.name) return &a;
  return nullptr;
}

// The search runs over the n − 1 free weights v = (w₁ … wₙ₋₁), wₙ = 1 − Σv, with 0 ≤ v ≤ 1 and
// the inequality Σv ≤ 1: every point NLopt evaluates is then a convex combination. (With the
// equality Σw = 1 in the full space COBYLA's trial points left the simplex — its first steps
// move one weight by 0.1 — and identify-planar did not converge in 300 evaluations.) A trial
// point may violate Σv ≤ 1 by the constraint's tolerance; ToWeights scales it back.
std::vector<double> ToWeights(unsigned nv, const double* v) {
  std::vector<double> w(v, v + nv);
  double sum = 0.0;
  for (double& x : w) {
    x = std::max(0.0, x);
    sum += x;
  }
  if (sum > 1.0)
    for (double& x : w) x /= sum;
  w.push_back(std::max(0.0, 1.0 - std::min(sum, 1.0)));
  return w;
}

std::vector<double> ProjectToSimplex(std::vector<double> w) {
  for (double& v : w) v = std::max(0.0, v);
  const double s = std::accumulate(w.begin(), w.end(), 0.0);
  if (s <= 0.0) return std::vector<double>(w.size(), 1.0 / w.size());
  for (double& v : w) v /= s;
  return w;
}

struct Context {
  nlopt_opt opt;
  Clock::time_point started;
  core::BlockNlp* lower;
  const UpperObjective* upper;
  const NestedOptions* options;
  NestedResult* result;
  WarmStart warm;
  std::vector<double> best_w;
  double best = HUGE_VAL;
  SolveReport best_inner;
  std::string error;         ///< the first exception thrown inside an evaluation
  bool out_of_time = false;  ///< the wall-clock limit stopped the loop inside an evaluation
  bool out_of_evaluations = false;  ///< the evaluation limit stopped the loop (see Evaluate)
  bool interrupted = false;  ///< Ctrl-C or SIGTERM (solvers/solve_status.h) stopped the loop
  // The last evaluation, for a point NLopt asks for again (AUGLAG evaluates its start, then its
  // subsidiary BOBYQA evaluates it once more).
  std::vector<double> last_w, last_grad;
  double last_value = HUGE_VAL;
};

double Evaluate(Context& c, unsigned n, const double* w, double* grad);

// NLopt is C: an exception must not unwind through it. Record it and force NLopt to stop.
// NLopt's point is v (n − 1 free weights); dD/dvᵢ = dD/dwᵢ − dD/dwₙ.
double Objective(unsigned nv, const double* v, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  try {
    const std::vector<double> w = ToWeights(nv, v);
    std::vector<double> grad_w(grad ? w.size() : 0);
    const double value = Evaluate(c, static_cast<unsigned>(w.size()), w.data(),
                                  grad ? grad_w.data() : nullptr);
    if (grad)
      for (unsigned i = 0; i < nv; ++i) grad[i] = grad_w[i] - grad_w[nv];
    return value;
  } catch (const std::exception& e) {
    if (c.error.empty()) c.error = e.what();
  } catch (...) {
    if (c.error.empty()) c.error = "unknown exception";
  }
  nlopt_force_stop(c.opt);
  if (grad) std::fill(grad, grad + nv, 0.0);
  return HUGE_VAL;
}

double Evaluate(Context& c, unsigned n, const double* w, double* grad) {
  std::vector<double> weights(w, w + n);
  if (weights == c.last_w && (!grad || c.last_grad.size() == n)) {
    if (grad) std::copy(c.last_grad.begin(), c.last_grad.end(), grad);
    return c.last_value;
  }
  // The evaluation limit is enforced here, not only by NLopt: a subsidiary optimizer (BOBYQA
  // inside AUGLAG) evaluates its whole initial interpolation set (2n + 1 points) before it
  // looks at the outer limit.
  if (Interrupted()) {
    c.interrupted = true;
    nlopt_force_stop(c.opt);
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;
  }
  if (c.result->evaluations >= c.options->max_evaluations) {
    c.out_of_evaluations = true;
    nlopt_force_stop(c.opt);
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;
  }
  c.lower->SetWeights(weights);
  // The wall-clock limit covers the whole loop: NLopt checks it only between evaluations, so
  // each inner solve gets what is left of it.
  IpoptSolverOptions inner_options = c.options->inner;
  if (c.options->max_time_s > 0) {
    const double left = c.options->max_time_s - Seconds(c.started);
    if (left <= 0) {
      c.out_of_time = true;
      nlopt_force_stop(c.opt);
      if (grad) std::fill(grad, grad + n, 0.0);
      return HUGE_VAL;
    }
    if (inner_options.max_wall_time <= 0 || inner_options.max_wall_time > left)
      inner_options.max_wall_time = left;
  }
  const auto t0 = Clock::now();
  SolveReport inner = IpoptSolver(inner_options).Solve(*c.lower, c.warm);
  c.result->inner_s += Seconds(t0);
  ++c.result->evaluations;
  const bool ok = inner.converged();
  if (!ok) ++c.result->inner_failures;
  if (ok) c.warm = WarmStart{inner.x, inner.lambda, inner.z_lower, inner.z_upper};
  std::vector<double> dD_dx;
  const double value = (*c.upper)(inner.x, grad ? &dD_dx : nullptr);
  if (grad) {
    std::vector<double> dD_dw;
    std::string error;
    const auto t1 = Clock::now();
    ActiveSet active;
    if (ok && Hypergradient(*c.lower, inner.x, inner.lambda, inner.z_lower, inner.z_upper, dD_dx,
                            &dD_dw, &active, &error)) {
      std::copy(dD_dw.begin(), dD_dw.end(), grad);
      if (active.weakly_active > 0) ++c.result->one_sided_gradients;
    } else {
      if (ok) ++c.result->hypergradient_failures;
      std::fill(grad, grad + n, 0.0);
    }
    c.result->hypergradient_s += Seconds(t1);
  }
  if (ok && value < c.best) {
    c.best = value;
    c.best_w = weights;
    c.best_inner = inner;
  }
  // A failed inner solve is an expected event: its value stands, counted in inner_failures.
  c.last_w = weights;
  c.last_value = std::isfinite(value) ? value : HUGE_VAL;
  if (grad)
    c.last_grad.assign(grad, grad + n);
  else
    c.last_grad.clear();
  if (c.options->progress) c.options->progress(c.result->evaluations, weights, value);
  return c.last_value;
}

// Σv ≤ 1, i.e. wₙ ≥ 0.
double SumAtMostOne(unsigned nv, const double* v, double* grad, void*) {
  if (grad) std::fill(grad, grad + nv, 1.0);
  return std::accumulate(v, v + nv, 0.0) - 1.0;
}

}  // namespace

// The derivative-free default is the augmented Lagrangian around BOBYQA, not COBYLA: on B1
// (examples/identify-planar.yaml) it converges in 52 evaluations to the hidden weights, where
// COBYLA crawls along the flat hand-jerk/torque-change valley and stops at its 300-evaluation
// limit 0.004 away; on the human arm (examples/identify-reach.yaml) 61 evaluations, 3.3 s, against
// COBYLA's 300, 14.6 s, to the same D (docs/method.md).
std::string DefaultNloptAlgorithm(bool use_gradient) {
  return use_gradient ? "LD_SLSQP" : "LN_AUGLAG";
}

std::vector<std::string> NloptAlgorithmNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : kAlgorithms) names.push_back(a.name);
  return names;
}

bool Hypergradient(core::BlockNlp& lower, const std::vector<double>& x,
                   const std::vector<double>& lambda, const std::vector<double>& dD_dx,
                   std::vector<double>* dD_dw, std::string* error) {
  return Hypergradient(lower, x, lambda, {}, {}, dD_dx, dD_dw, nullptr, error);
}

// dD/dw = (∂x*/∂w)ᵀ ∂D/∂x: the same reduced KKT factorisation as the weights' covariance
// (solvers/lower_level_sensitivity.h). Equivalent to the adjoint form dD/dwᵢ = −aᵀ∇Fᵢ with
// K a = [∇D; 0] since K is symmetric; one solve per weight instead of one, for k ≤ 10 weights.
bool Hypergradient(core::BlockNlp& lower, const std::vector<double>& x,
                   const std::vector<double>& lambda, const std::vector<double>& z_lower,
                   const std::vector<double>& z_upper, const std::vector<double>& dD_dx,
                   std::vector<double>* dD_dw, ActiveSet* active, std::string* error) {
  Sensitivity s;
  if (!LowerLevelSensitivity(lower, x, lambda, z_lower, z_upper, &s, error)) return false;
  if (active) *active = s.active;
  dD_dw->assign(s.weights, 0.0);
  for (int i = 0; i < s.weights; ++i) {
    double dot = 0.0;
    for (int j = 0; j < s.variables; ++j)
      dot += dD_dx[j] * s.dx_dw[static_cast<std::size_t>(i) * s.variables + j];
    (*dD_dw)[i] = dot;
  }
  return true;
}

namespace {

// The strict-complementarity check at the returned weights, and its fallback (NestedResult).
void CheckGradientAtResult(core::BlockNlp& lower, const UpperObjective& upper,
                           const NestedOptions& options, NestedResult* result) {
  const SolveReport& in = result->inner;
  std::vector<double> dD_dx, dD_dw;
  upper(in.x, &dD_dx);
  ActiveSet active;
  std::string error;
  lower.SetWeights(result->weights);
  if (!Hypergradient(lower, in.x, in.lambda, in.z_lower, in.z_upper, dD_dx, &dD_dw, &active,
                     &error)) {
    result->gradient_at_result = "failed";
  } else if (active.weakly_active > 0) {
    result->gradient_at_result = "one-sided";
    result->weakly_active_at_result = active.weakly_active_names;
  } else {
    result->gradient_at_result = "two-sided";
    return;
  }
  // Fallback: no derivative to trust, so look for descent directly. A move of h along
  // eₖ − eₗ stays on the simplex when wₗ ≥ h; D must not drop by more than the inner solves'
  // noise (Ipopt tol 1e-8 relative on the scaled problem: 1e-7 relative, 1e-9 mm² absolute).
  const std::vector<double>& w = result->weights;
  const double h = options.fallback_step;
  const double slack = 1e-7 * std::abs(result->objective) + 1e-9;
  std::string descent;
  const WarmStart warm{in.x, in.lambda, in.z_lower, in.z_upper};
  for (std::size_t k = 0; k < w.size(); ++k)
    for (std::size_t l = 0; l < w.size(); ++l) {
      if (k == l || w[l] < h) continue;
      std::vector<double> wt = w;
      wt[k] += h;
      wt[l] -= h;
      lower.SetWeights(wt);
      const SolveReport r = IpoptSolver(options.inner).Solve(lower, warm);
      ++result->fallback_solves;
      if (!r.converged()) continue;
      const double d = upper(r.x, nullptr);
      if (d < result->objective - slack) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s+w%zu-w%zu (D %.6g -> %.6g)",
                      descent.empty() ? "" : ", ", k + 1, l + 1, result->objective, d);
        descent += buf;
      }
    }
  lower.SetWeights(w);
  result->fallback_check = descent.empty() ? "no descent" : "descent along " + descent;
}

}  // namespace

NestedResult SolveNested(core::BlockNlp& lower, const UpperObjective& upper,
                         const std::vector<double>& w0, const NestedOptions& options) {
  const auto t0 = Clock::now();
  NestedResult result;
  const std::string name =
      options.algorithm.empty() ? DefaultNloptAlgorithm(options.use_gradient) : options.algorithm;
  const Algorithm* alg = FindAlgorithm(name);
  if (!alg || alg->gradient != options.use_gradient) {
    result.status = status::kInvalidOption;
    std::string allowed;
    for (const Algorithm& a : kAlgorithms)
      if (a.gradient == options.use_gradient) allowed += (allowed.empty() ? "" : ", ") + std::string(a.name);
    result.message = "NLopt algorithm '" + name + "' is not available for this method; allowed: " +
                     allowed;
    return result;
  }
  const unsigned nw = static_cast<unsigned>(lower.num_weights());
  if (nw < 2) {  // one term: its weight is 1, there is nothing to search
    result.weights.assign(nw, 1.0);
    lower.SetWeights(result.weights);
    result.inner = IpoptSolver(options.inner).Solve(lower);
    result.evaluations = 1;
    result.inner_failures = result.inner.converged() ? 0 : 1;
    result.objective = result.inner.x.empty() ? HUGE_VAL : upper(result.inner.x, nullptr);
    result.status = result.inner.converged() ? status::kSolved : status::kLowerLevelFailed;
    result.message = "one cost term: weight 1, one lower-level solve";
    result.total_s = Seconds(t0);
    return result;
  }
  const unsigned nv = nw - 1;  // the free weights (see ToWeights)
  nlopt_opt opt = nlopt_create(alg->id, nv);
  nlopt_opt local = nullptr;
  if (alg->id == NLOPT_LN_AUGLAG || alg->id == NLOPT_LD_AUGLAG) {
    local = nlopt_create(alg->gradient ? NLOPT_LD_LBFGS : NLOPT_LN_BOBYQA, nv);
    nlopt_set_xtol_rel(local, options.xtol_rel);
    nlopt_set_local_optimizer(opt, local);
  }
  const std::vector<double> lb(nv, 0.0), ub(nv, 1.0);
  nlopt_set_lower_bounds(opt, lb.data());
  nlopt_set_upper_bounds(opt, ub.data());
  Context ctx;
  ctx.opt = opt;
  ctx.started = t0;
  ctx.lower = &lower;
  ctx.upper = &upper;
  ctx.options = &options;
  ctx.result = &result;
  nlopt_set_min_objective(opt, Objective, &ctx);
  nlopt_add_inequality_constraint(opt, SumAtMostOne, nullptr, 1e-10);
  nlopt_set_maxeval(opt, options.max_evaluations);
  nlopt_set_xtol_rel(opt, options.xtol_rel);
  nlopt_set_ftol_abs(opt, options.ftol_abs);
  if (options.max_time_s > 0) nlopt_set_maxtime(opt, options.max_time_s);
  if (!alg->gradient) {
    // Initial step of the derivative-free search: a tenth of the simplex.
    const std::vector<double> dx(nv, 0.1);
    nlopt_set_initial_step(opt, dx.data());
  }
  const std::vector<double> start = ProjectToSimplex(w0);
  std::vector<double> v(start.begin(), start.begin() + nv);
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt, v.data(), &f);
  nlopt_destroy(opt);
  if (local) nlopt_destroy(local);
  std::string text;
  result.status = NloptStatusWord(r, &text);
  result.message = "NLopt " + name + ": " + text;
  if (!ctx.error.empty()) {
    result.status = status::kEvaluationError;
    result.message += "; an evaluation threw: " + ctx.error;
  } else if (ctx.interrupted) {
    result.status = status::kInterrupted;
    result.message = "NLopt " + name + ": interrupted by " + InterruptName(InterruptSignal());
  } else if (ctx.out_of_evaluations) {
    result.status = status::kMaximumEvaluations;
    result.message = "NLopt " + name + ": the evaluation limit (" +
                     std::to_string(options.max_evaluations) + ") was reached";
  } else if (ctx.out_of_time) {
    result.status = status::kMaximumTime;
    result.message = "NLopt " + name + ": the time limit (" + std::to_string(options.max_time_s) +
                     " s) was reached";
  }
  if (!ctx.best_w.empty()) {
    // Return the best converged evaluation (NLopt's final point is one of them or equals it).
    result.weights = ctx.best_w;
    result.objective = ctx.best;
    result.inner = ctx.best_inner;
  } else {
    // No converged evaluation: NLopt's last point, one of the evaluated ones (so a convex
    // combination: ToWeights), whose lower-level solve already failed — not solved again.
    result.weights = ToWeights(nv, v.data());
    result.objective = f;
    if (result.status == status::kSolved) {
      result.status = status::kLowerLevelFailed;
      result.message += "; no lower-level solve converged";
    }
  }
  if (options.use_gradient && !ctx.best_w.empty()) CheckGradientAtResult(lower, upper, options,
                                                                         &result);
  lower.SetWeights(result.weights);
  result.total_s = Seconds(t0);
  return result;
}

}  // namespace invoc::solvers
