// The linearised confidence region of the weights (see weight_uncertainty.h).
#include "pipeline/weight_uncertainty.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "formulation/recording_smoothing.h"
#include "solvers/lower_level_sensitivity.h"

namespace invoc::pipeline {
namespace {

using Path = std::vector<std::array<double, 3>>;

// Σ_j c_j T_j(2σ − 1) by the three-term recurrence.
double Chebyshev(const std::vector<double>& c, double sigma) {
  const double u = 2.0 * sigma - 1.0;
  double prev = 1.0, cur = u, sum = c[0];
  if (c.size() > 1) sum += c[1] * u;
  for (std::size_t j = 2; j < c.size(); ++j) {
    const double next = 2.0 * u * cur - prev;
    sum += c[j] * next;
    prev = cur;
    cur = next;
  }
  return sum;
}

// The recording at time tq, linear between samples (clamped). The identification interpolates
// by Catmull–Rom; for the *noise* propagated through a smoothed recording (a polynomial
// sampled densely) the two agree to the interpolation error of the polynomial; without smoothing
// and with nodes between samples linear weights give a smaller variance (at mid-interval 1/2 of
// σ² against Catmull–Rom's 0.66).
std::array<double, 3> AtTime(const std::vector<double>& t, const Path& y, double tq) {
  if (tq <= t.front()) return y.front();
  if (tq >= t.back()) return y.back();
  const std::size_t j = std::upper_bound(t.begin(), t.end(), tq) - t.begin() - 1;
  const double s = (tq - t[j]) / (t[j + 1] - t[j]);
  std::array<double, 3> out{};
  for (int a = 0; a < 3; ++a) out[a] = (1 - s) * y[j][a] + s * y[j + 1][a];
  return out;
}

struct Setup {
  formulation::IdentifyProblem* problem;
  std::vector<std::string> points;  // matched: hand[, elbow]
  const WeightUncertaintyOptions* options;
};

Path PointPath(const formulation::Motion& m, const std::string& point) {
  Path p;
  for (const auto& v : m.points.at(point)) p.push_back({v[0], v[1], v[2]});
  return p;
}

const Path& DataPath(const models::Recording& r, std::size_t point) {
  return point == 0 ? r.hand : r.elbow;
}

// The compared reference at the nodes (m), from a compared (smoothed) recording, for the
// computed motion `m`: hand then elbow, node by node, x y z.
std::vector<double> Reference(const Setup& s, const models::Recording& compared,
                              const formulation::Motion& m) {
  const formulation::IdentifySpec& spec = s.problem->spec();
  std::vector<double> out;
  for (std::size_t p = 0; p < s.points.size(); ++p) {
    const Path& data = DataPath(compared, p);
    const Path computed = PointPath(m, s.points[p]);
    if (spec.distance == formulation::Distance::kTime) {
      const double T = m.t.back(), t0 = compared.t.front(), t1 = compared.t.back();
      for (std::size_t k = 0; k < computed.size(); ++k) {
        const auto v = AtTime(compared.t, data, t0 + (t1 - t0) * m.t[k] / T);
        out.insert(out.end(), v.begin(), v.end());
      }
    } else {
      const auto fit = formulation::FitPathByArcLength(data, spec.fit_degree, nullptr);
      const auto sigma = formulation::NormalizedArcLength(computed);
      for (std::size_t k = 0; k < computed.size(); ++k)
        for (int a = 0; a < 3; ++a) out.push_back(Chebyshev(fit[a], sigma[k]));
    }
  }
  return out;
}

// The part of the residual that moves with x (mm): p(x) − [path: P(σ(p(x)))].
Eigen::VectorXd MovingResidual(const Setup& s, const std::vector<double>& x) {
  const formulation::Motion m = s.problem->reaching().Extract(x.data());
  std::vector<double> p;
  for (const std::string& point : s.points)
    for (const auto& v : m.points.at(point)) p.insert(p.end(), v.begin(), v.begin() + 3);
  Eigen::VectorXd r = Eigen::Map<Eigen::VectorXd>(p.data(), p.size());
  if (s.problem->spec().distance == formulation::Distance::kPath) {
    const std::vector<double> ref = Reference(s, s.problem->spec().data, m);
    r -= Eigen::Map<const Eigen::VectorXd>(ref.data(), ref.size());
  }
  return 1e3 * r;
}

models::Recording Smooth(const Setup& s, const models::Recording& raw) {
  if (s.options->smoothing_degree <= 0) return raw;
  return formulation::SmoothRecording(
      raw, {s.options->smoothing_degree, s.options->smoothing_rest_ends});
}

// Σ‖raw − smoothed‖² (m²) of one point's samples and rest samples, and their count.
double SmoothingRss(const models::Recording& raw, const models::Recording& smoothed,
                    std::size_t point, int* rows) {
  const Path& a = DataPath(raw, point);
  const Path& b = DataPath(smoothed, point);
  double rss = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) rss += std::pow(a[i][c] - b[i][c], 2);
  *rows = static_cast<int>(a.size());
  const Path& before = point == 0 ? raw.hand_before : raw.elbow_before;
  const Path& after = point == 0 ? raw.hand_after : raw.elbow_after;
  for (const auto& v : before)
    for (int c = 0; c < 3; ++c) rss += std::pow(v[c] - b.front()[c], 2);
  for (const auto& v : after)
    for (int c = 0; c < 3; ++c) rss += std::pow(v[c] - b.back()[c], 2);
  *rows += static_cast<int>(before.size() + after.size());
  return rss;
}

std::string Combination(const std::vector<std::string>& terms, const WeightDirection& d) {
  std::string text;
  char buf[128];
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const double c = d.direction[i];
    if (std::abs(c) < 0.05) continue;
    std::snprintf(buf, sizeof buf, "%s%.2f %s", text.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + "),
                  std::abs(c), terms[i].c_str());
    text += buf;
  }
  std::snprintf(buf, sizeof buf, " = %.3f ± %.3f", d.value, d.half_width);
  return text + buf;
}

// Orthonormal basis of the tangent space {Σ δw = 0}: the last k − 1 columns of the Q of (1…1).
Eigen::MatrixXd TangentBasis(int k) {
  const Eigen::MatrixXd Q = Eigen::VectorXd::Ones(k).householderQr().householderQ();
  return Q.rightCols(k - 1);
}

// One recording's linearisation at ŵ: J = ∂r/∂w (mr × k, mm per unit weight), its projection
// on the tangent space J_T = J B, and per matched point p the noise's normal matrix per mm² of
// σ_p, N_p = Σ_c (J_Tᵀ g_c)(J_Tᵀ g_c)ᵀ over p's raw coordinates c (g_c = ∂ref/∂raw_c), so that
// J_Tᵀ G diag(σ²) Gᵀ J_T = Σ_p σ_p² N_p.
struct Part {
  Eigen::MatrixXd J, JT;
  Eigen::MatrixXd N[2];
  double count = 0.0;  // nodes × matched points
  double rss = 0.0;    // ‖r‖² (mm²) at ŵ
};

// The re-solve at ŵ, ∂x*/∂w, J and N_p for one recording; the noise fields and the
// sensitivity's of `u`. False with u->error on failure.
bool Linearise(formulation::IdentifyProblem& problem, const models::Recording& recording,
               const std::vector<double>& weights, const std::vector<double>& x0,
               const WeightUncertaintyOptions& options, WeightUncertainty* u, Part* part) {
  const int k = static_cast<int>(weights.size());
  Setup s{&problem, {"hand"}, &options};
  if (problem.spec().use_elbow) s.points.push_back("elbow");

  // --- the lower level at ŵ and ∂x*/∂w --------------------------------------------------------
  core::BlockNlp& llp = problem.reaching().transcription().nlp();
  const std::vector<double> saved = llp.weights();
  llp.SetWeights(weights);
  solvers::IpoptSolverOptions solver_options = options.solver;
  solver_options.progress = nullptr;
  solvers::WarmStart warm;
  warm.x = x0;
  const solvers::SolveReport sol = solvers::IpoptSolver(solver_options).Solve(llp, warm);
  if (!sol.converged()) {
    llp.SetWeights(saved);
    u->error = "the lower-level re-solve at the identified weights did not converge (" +
               sol.status + ")";
    return false;
  }
  solvers::Sensitivity sens;
  std::string error;
  const bool sens_ok = solvers::LowerLevelSensitivity(llp, sol.x, sol.lambda, sol.z_lower,
                                                      sol.z_upper, &sens, &error);
  llp.SetWeights(saved);
  if (!sens_ok) {
    u->error = error;
    return false;
  }
  u->sensitivity_message = sens.message;
  u->one_sided = sens.one_sided();
  if (u->one_sided)
    u->warnings.push_back("weight uncertainty: " + sens.message +
                          "; the linearised region holds for the directions that keep them active");

  // --- J = ∂r/∂w by central differences of r along ∂x*/∂wᵢ --------------------------------
  const int n = sens.variables;
  const Eigen::VectorXd r0 = MovingResidual(s, sol.x);
  const int mr = static_cast<int>(r0.size());
  u->residuals = mr;
  Eigen::MatrixXd& J = part->J;
  J.resize(mr, k);
  for (int i = 0; i < k; ++i) {
    const double* v = sens.dx_dw.data() + static_cast<std::size_t>(i) * n;
    double vmax = 0.0;
    for (int j = 0; j < n; ++j) vmax = std::max(vmax, std::abs(v[j]));
    if (vmax == 0.0) {
      J.col(i).setZero();
      continue;
    }
    // A step of 1e-6 in the largest variable: the residual's second derivative is O(1) in rad,
    // so truncation ~1e-12 relative; round-off 1e-16/1e-6.
    const double t = 1e-6 / vmax;
    std::vector<double> xp = sol.x, xm = sol.x;
    for (int j = 0; j < n; ++j) {
      xp[j] += t * v[j];
      xm[j] -= t * v[j];
    }
    J.col(i) = (MovingResidual(s, xp) - MovingResidual(s, xm)) / (2 * t);
  }
  part->JT = J * TangentBasis(k);
  part->count = static_cast<double>(mr) / 3.0;
  const double rmsd = problem.RmsdMm(problem.reaching().Extract(sol.x.data()));
  part->rss = rmsd * rmsd * part->count;

  // --- σ: given, or estimated ------------------------------------------------------------------
  const models::Recording& compared = problem.spec().data;
  u->hand_noise_mm = options.hand_noise_mm;
  u->elbow_noise_mm = options.elbow_noise_mm;
  const bool given = options.hand_noise_mm > 0 && (!problem.spec().use_elbow ||
                                                   options.elbow_noise_mm > 0);
  if (given) {
    u->noise_source = "file";
  } else if (options.smoothing_degree > 0) {
    u->noise_source = "smoothing residual";
    const int free = options.smoothing_degree + 1 - (options.smoothing_rest_ends ? 4 : 0);
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      int rows = 0;
      const double rss = SmoothingRss(recording, compared, p, &rows);
      const int dof = 3 * (rows - free);
      const double sigma = dof > 0 ? 1e3 * std::sqrt(rss / dof) : 0.0;
      (p == 0 ? u->hand_noise_mm : u->elbow_noise_mm) = sigma;
      if (p == 0) u->noise_dof = dof;
    }
  } else {
    u->noise_source = "identification residual";
    u->noise_dof = mr - (k - 1);
    const double sigma = u->noise_dof > 0 ? std::sqrt(part->rss / u->noise_dof) : 0.0;
    u->hand_noise_mm = u->elbow_noise_mm = sigma;
  }

  // --- N_p, G by central differences of the reference over the raw coordinates (the map is
  // linear for the time distance; the path fit's is linearised).
  const formulation::Motion motion = problem.reaching().Extract(sol.x.data());
  part->N[0] = part->N[1] = Eigen::MatrixXd::Zero(k - 1, k - 1);
  models::Recording raw = recording;
  constexpr double kStep = 1e-6;  // m: 1e-3 mm
  try {
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      Path* blocks[3] = {p == 0 ? &raw.hand : &raw.elbow,
                         p == 0 ? &raw.hand_before : &raw.elbow_before,
                         p == 0 ? &raw.hand_after : &raw.elbow_after};
      for (Path* block : blocks)
        for (auto& sample : *block)
          for (int a = 0; a < 3; ++a) {
            const double keep = sample[a];
            sample[a] = keep + kStep;
            const std::vector<double> rp = Reference(s, Smooth(s, raw), motion);
            sample[a] = keep - kStep;
            const std::vector<double> rm = Reference(s, Smooth(s, raw), motion);
            sample[a] = keep;
            Eigen::VectorXd g(mr);
            for (int i = 0; i < mr; ++i) g[i] = (rp[i] - rm[i]) / (2 * kStep);  // mm per mm
            const Eigen::VectorXd col = part->JT.transpose() * g;
            part->N[p] += col * col.transpose();
            ++u->noise_samples;
          }
    }
  } catch (const std::exception& e) {
    u->error = std::string("noise propagation failed: ") + e.what();
    return false;
  }
  return true;
}

// The region of the estimate that minimises Σ_j c_j ‖r_j‖² over the recordings `parts` (one for
// a single recording), σ_j per recording and point:
//   M = Σ_j c_j J_Tjᵀ J_Tj,   Cov_T = M⁻¹ (Σ_j c_j² Σ_p σ_jp² N_jp) M⁻¹,
// which is A G diag(σ²) Gᵀ Aᵀ with A = M⁻¹ [c_j J_Tjᵀ]_j (the sandwich of weighted least
// squares; for one recording A = (J_TᵀJ_T)⁻¹ J_Tᵀ). Directions, intervals and warnings into `u`.
void Summarize(const std::vector<const Part*>& parts, const std::vector<double>& c,
               const std::vector<std::array<double, 2>>& sigma,
               const WeightUncertaintyOptions& options, const std::vector<double>& weak_direction,
               WeightUncertainty* u) {
  const int k = static_cast<int>(u->weights.size());
  const Eigen::MatrixXd B = TangentBasis(k);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(k - 1, k - 1), N = M;
  double count = 0.0;
  for (std::size_t j = 0; j < parts.size(); ++j) {
    M += c[j] * parts[j]->JT.transpose() * parts[j]->JT;
    for (int p = 0; p < 2; ++p) N += c[j] * c[j] * sigma[j][p] * sigma[j][p] * parts[j]->N[p];
    count += parts[j]->count;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> me(M);
  const double lmin = me.eigenvalues().minCoeff(), lmax = me.eigenvalues().maxCoeff();
  if (!(lmin > 1e-14 * std::max(lmax, 1e-300))) {
    u->error = "the identified path does not move with some weight direction (J_T is rank "
               "deficient): no finite region";
    return;
  }
  u->condition_number = std::sqrt(lmax / lmin);
  const Eigen::MatrixXd Minv = M.ldlt().solve(Eigen::MatrixXd::Identity(k - 1, k - 1));
  Eigen::MatrixXd cov = Minv * N * Minv;
  cov = 0.5 * (cov + cov.transpose());
  if (static_cast<int>(options.prior_hessian.size()) == k) {
    // Laplace: the posterior's precision is the likelihood's plus the prior's, Bᵀ H B on the
    // tangent space (docs/method.md, "MAP estimate").
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(k - 1, k - 1);
    const Eigen::VectorXd h = Eigen::Map<const Eigen::VectorXd>(options.prior_hessian.data(), k);
    const Eigen::MatrixXd precision =
        cov.ldlt().solve(I) + B.transpose() * h.asDiagonal() * B;
    cov = precision.ldlt().solve(I);
    cov = 0.5 * (cov + cov.transpose());
    u->covariance_of = "posterior (Laplace)";
  }
  // RMSD change along a unit direction d of the weights: √(Σ_j ‖J_j d‖² / Σ_j count_j).
  auto rmsd_per_unit = [&](const Eigen::VectorXd& d) {
    double s2 = 0.0;
    for (const Part* part : parts) s2 += (part->J * d).squaredNorm();
    return std::sqrt(s2 / count);
  };

  // --- directions, intervals and warnings -------------------------------------------------
  const Eigen::MatrixXd cov_w = B * cov * B.transpose();
  u->covariance.assign(k, std::vector<double>(k));
  u->weight_half_width.resize(k);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) u->covariance[i][j] = cov_w(i, j);
    u->weight_half_width[i] = options.z * std::sqrt(std::max(0.0, cov_w(i, i)));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ce(cov);
  const Eigen::Map<const Eigen::VectorXd> w_hat(u->weights.data(), k);
  for (int j = 0; j < k - 1; ++j) {  // ascending variance: best determined first
    Eigen::VectorXd dir = B * ce.eigenvectors().col(j);
    Eigen::Index big = 0;
    dir.cwiseAbs().maxCoeff(&big);
    if (dir[big] < 0) dir = -dir;
    WeightDirection d;
    d.direction.assign(dir.data(), dir.data() + k);
    d.value = dir.dot(w_hat);
    d.sd = std::sqrt(std::max(0.0, ce.eigenvalues()[j]));
    d.half_width = options.z * d.sd;
    d.rmsd_mm_per_unit = rmsd_per_unit(dir);
    d.simplex_width = dir.maxCoeff() - dir.minCoeff();
    d.identifiable = 2 * d.half_width <= options.warn_fraction * d.simplex_width;
    d.text = Combination(u->terms, d);
    if (!d.identifiable) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    " is not identifiable from %s: its %.0f %% interval spans %.0f "
                    "%% of the simplex along it (more than %.0f %%; %.3g mm of RMSD per unit "
                    "weight, noise %.3g mm from the %s)",
                    parts.size() == 1 ? "this recording" : "these recordings",
                    100 * (1 - std::erfc(options.z / std::sqrt(2.0))),
                    100 * 2 * d.half_width / d.simplex_width, 100 * options.warn_fraction,
                    d.rmsd_mm_per_unit, u->hand_noise_mm, u->noise_source.c_str());
      u->warnings.push_back("weights: " + d.text + buf);
    }
    u->directions.push_back(d);
  }
  u->weak_direction_rmsd_mm_per_unit = std::nan("");
  if (static_cast<int>(weak_direction.size()) == k)
    u->weak_direction_rmsd_mm_per_unit =
        rmsd_per_unit(Eigen::Map<const Eigen::VectorXd>(weak_direction.data(), k));
  u->ok = true;
}

// The fields every region starts with; false with the reason for fewer than two terms.
bool Begin(formulation::IdentifyProblem& problem, const std::vector<double>& weights,
           const WeightUncertaintyOptions& options, WeightUncertainty* u) {
  u->terms = problem.reaching().term_names();
  u->weights = weights;
  u->z = options.z;
  u->warn_fraction = options.warn_fraction;
  if (weights.size() < 2) {
    u->error = "one cost term: its weight is 1, there is nothing to estimate";
    return false;
  }
  return true;
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

WeightUncertainty AnalyzeWeightUncertainty(formulation::IdentifyProblem& problem,
                                           const models::Recording& recording,
                                           const std::vector<double>& weights,
                                           const std::vector<double>& x0,
                                           const WeightUncertaintyOptions& options,
                                           const std::vector<double>& weak_direction) {
  const auto started = std::chrono::steady_clock::now();
  WeightUncertainty u;
  Part part;
  if (!Begin(problem, weights, options, &u) ||
      !Linearise(problem, recording, weights, x0, options, &u, &part))
    return u;
  Summarize({&part}, {1.0}, {{u.hand_noise_mm, u.elbow_noise_mm}}, options, weak_direction, &u);
  u.seconds = SecondsSince(started);
  return u;
}

JointWeightUncertainty AnalyzeJointWeightUncertainty(
    const std::vector<WeightUncertaintyMember>& members, const std::vector<double>& weights,
    const std::vector<double>& weak_direction) {
  const auto started = std::chrono::steady_clock::now();
  JointWeightUncertainty out;
  WeightUncertainty& joint = out.joint;
  if (members.empty()) {
    joint.error = "no recordings";
    return out;
  }
  const WeightUncertaintyOptions& first = members.front().options;
  std::vector<Part> parts(members.size());
  std::vector<const Part*> ok_parts;
  std::vector<double> c;
  std::vector<std::array<double, 2>> sigma;
  double rss = 0.0;
  int residuals = 0;
  bool all = Begin(*members.front().problem, weights, first, &joint);
  for (std::size_t j = 0; j < members.size(); ++j) {
    const WeightUncertaintyMember& m = members[j];
    const auto t0 = std::chrono::steady_clock::now();
    WeightUncertainty& u = out.members.emplace_back();
    if (!Begin(*m.problem, weights, m.options, &u) ||
        !Linearise(*m.problem, *m.recording, weights, m.x, m.options, &u, &parts[j])) {
      if (all) joint.error = "recording " + std::to_string(j) + ": " + u.error;
      all = false;
      continue;
    }
    // This recording alone at the joint weights: the region its own identification would have
    // if it had landed there.
    Summarize({&parts[j]}, {1.0}, {{u.hand_noise_mm, u.elbow_noise_mm}}, m.options,
              weak_direction, &u);
    u.seconds = SecondsSince(t0);
    ok_parts.push_back(&parts[j]);
    // The joint objective is (1/M) Σ_j ‖r_j‖² / count_j (formulation/joint_identify_problem.h).
    c.push_back(1.0 / parts[j].count);
    sigma.push_back({u.hand_noise_mm, u.elbow_noise_mm});
    rss += parts[j].rss;
    residuals += u.residuals;
    joint.noise_samples += u.noise_samples;
    joint.noise_dof += u.noise_dof;
    joint.one_sided = joint.one_sided || u.one_sided;
    if (u.one_sided) joint.warnings.push_back("recording " + std::to_string(j) + ": " + u.warnings.front());
  }
  if (!all) return out;
  const WeightUncertainty& u0 = out.members.front();
  joint.noise_source = u0.noise_source;
  joint.sensitivity_message = u0.sensitivity_message;
  joint.residuals = residuals;
  if (joint.noise_source == "identification residual") {
    // One σ from all the residuals: Σ_j ‖r_j‖² / (Σ_j mr_j − (k − 1)).
    const int k = static_cast<int>(weights.size());
    joint.noise_dof = residuals - (k - 1);
    const double s = joint.noise_dof > 0 ? std::sqrt(rss / joint.noise_dof) : 0.0;
    for (auto& v : sigma) v = {s, s};
    joint.hand_noise_mm = joint.elbow_noise_mm = s;
  } else {
    // Each recording keeps its own σ; the joint's figure is their root mean square.
    double h = 0.0, e = 0.0;
    for (const auto& v : sigma) h += v[0] * v[0], e += v[1] * v[1];
    joint.hand_noise_mm = std::sqrt(h / sigma.size());
    joint.elbow_noise_mm = std::sqrt(e / sigma.size());
    if (joint.noise_source == "file") joint.noise_dof = 0;
  }
  Summarize(ok_parts, c, sigma, first, weak_direction, &joint);
  joint.seconds = SecondsSince(started);
  return out;
}

}  // namespace invoc::pipeline
