#include "formulation/identify_problem.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "models/kinematics.h"

namespace invoc::formulation {
namespace {

constexpr double kChordSmoothing = 1e-6;  // m

using Path = std::vector<std::array<double, 3>>;

// Catmull–Rom interpolation of samples (t_j, y_j) at time t (clamped to the range).
std::array<double, 3> Interpolate(const std::vector<double>& t, const Path& y, double tq) {
  const int n = static_cast<int>(t.size());
  if (tq <= t.front()) return y.front();
  if (tq >= t.back()) return y.back();
  const int j = static_cast<int>(std::upper_bound(t.begin(), t.end(), tq) - t.begin()) - 1;
  const double h = t[j + 1] - t[j];
  const double s = (tq - t[j]) / h;
  std::array<double, 3> out{};
  for (int a = 0; a < 3; ++a) {
    // Tangents by central differences (one-sided at the ends).
    auto slope = [&](int i) {
      const int lo = std::max(0, i - 1), hi = std::min(n - 1, i + 1);
      return (y[hi][a] - y[lo][a]) / (t[hi] - t[lo]);
    };
    const double m0 = slope(j) * h, m1 = slope(j + 1) * h;
    const double s2 = s * s, s3 = s2 * s;
    out[a] = (2 * s3 - 3 * s2 + 1) * y[j][a] + (s3 - 2 * s2 + s) * m0 +
             (-2 * s3 + 3 * s2) * y[j + 1][a] + (s3 - s2) * m1;
  }
  return out;
}

double ChebyshevValue(const std::vector<double>& c, double sigma) {
  const double x = 2.0 * sigma - 1.0;
  double t0 = 1.0, t1 = x, v = c[0] + (c.size() > 1 ? c[1] * x : 0.0);
  for (std::size_t j = 2; j < c.size(); ++j) {
    const double t2 = 2.0 * x * t1 - t0;
    v += c[j] * t2;
    t0 = t1;
    t1 = t2;
  }
  return v;
}

core::Expr ChebyshevExpr(const core::ExprVector& c, const core::Expr& sigma) {
  const core::Expr x = 2.0 * sigma - 1.0;
  core::Expr t0(1.0), t1 = x, v = c[0] + c[1] * x;
  for (std::size_t j = 2; j < c.size(); ++j) {
    const core::Expr t2 = 2.0 * x * t1 - t0;
    v += c[j] * t2;
    t0 = t1;
    t1 = t2;
  }
  return v;
}

// ‖p(q) − target‖² for the time distance.
core::Expr TimeDistanceExpr(const models::ArmModel& model, const std::string& point,
                            const core::ExprVector& q, const core::ExprVector& target) {
  const core::ExprVector p = models::PointPosition(model, point, q);
  core::Expr d2(0.0);
  for (int a = 0; a < 3; ++a) d2 += square(p[a] - target[a]);
  return d2;
}

// ‖p(q) − P(S_k / S_N)‖² for the path distance; c holds 3 × nc Chebyshev coefficients.
core::Expr PathDistanceExpr(const models::ArmModel& model, const std::string& point,
                            const core::ExprVector& q, const core::Expr& s_k,
                            const core::Expr& s_n, const core::ExprVector& c) {
  const int nc = static_cast<int>(c.size()) / 3;
  const core::ExprVector p = models::PointPosition(model, point, q);
  core::Expr d2(0.0);
  for (int a = 0; a < 3; ++a) {
    const core::ExprVector ca(c.begin() + a * nc, c.begin() + (a + 1) * nc);
    d2 += square(p[a] - ChebyshevExpr(ca, s_k / s_n));
  }
  return d2;
}

// Smoothed chord √(‖p(q_b) − p(q_a)‖² + ε²).
core::Expr ChordExpr(const models::ArmModel& model, const std::string& point,
                     const core::ExprVector& qa, const core::ExprVector& qb) {
  const core::ExprVector p0 = models::PointPosition(model, point, qa);
  const core::ExprVector p1 = models::PointPosition(model, point, qb);
  core::Expr chord2(kChordSmoothing * kChordSmoothing);
  for (int a = 0; a < 3; ++a) chord2 += square(p1[a] - p0[a]);
  return sqrt(chord2);
}

core::ExprVector WithGradient(const core::Expr& f, const core::ExprVector& wrt) {
  core::ExprVector out{f};
  const core::ExprVector g = core::Gradient(f, wrt);
  out.insert(out.end(), g.begin(), g.end());
  return out;
}

}  // namespace

Distance ParseDistance(const std::string& name) {
  if (name == "path") return Distance::kPath;
  if (name == "time") return Distance::kTime;
  throw std::invalid_argument("unknown distance '" + name + "'; allowed: path, time");
}

const char* DistanceName(Distance d) { return d == Distance::kPath ? "path" : "time"; }

std::vector<double> NormalizedArcLength(const Path& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) d2 += std::pow(path[k][a] - path[k - 1][a], 2);
    s[k] = s[k - 1] + std::sqrt(d2 + kChordSmoothing * kChordSmoothing);
  }
  for (double& v : s) v /= s.back();
  return s;
}

std::array<std::vector<double>, 3> FitPathByArcLength(const Path& path, int degree,
                                                       double* residual_mm) {
  const std::vector<double> sigma = NormalizedArcLength(path);
  const int m = static_cast<int>(path.size());
  degree = std::min(degree, m - 1);
  Eigen::MatrixXd basis(m, degree + 1);
  for (int i = 0; i < m; ++i) {
    const double x = 2.0 * sigma[i] - 1.0;
    basis(i, 0) = 1.0;
    if (degree >= 1) basis(i, 1) = x;
    for (int j = 2; j <= degree; ++j) basis(i, j) = 2.0 * x * basis(i, j - 1) - basis(i, j - 2);
  }
  const auto qr = basis.colPivHouseholderQr();
  std::array<std::vector<double>, 3> coefs;
  double worst = 0.0;
  for (int a = 0; a < 3; ++a) {
    Eigen::VectorXd y(m);
    for (int i = 0; i < m; ++i) y[i] = path[i][a];
    const Eigen::VectorXd c = qr.solve(y);
    coefs[a].assign(c.data(), c.data() + c.size());
    worst = std::max(worst, (basis * c - y).cwiseAbs().maxCoeff());
  }
  if (residual_mm) *residual_mm = 1e3 * worst;
  return coefs;
}

IdentifyProblem::IdentifyProblem(const IdentifySpec& spec) : spec_(spec) {
  // The KKT conditions of a free-T lower level would need derivatives in T of the stationarity
  // rows, and the fit a recording whose duration is itself unknown: not yet.
  if (spec_.llp.free_duration)
    throw std::invalid_argument("discretization.duration: identification with a free duration "
                                "is not supported yet; give the duration as a number (s)");
  const Recording& d = spec_.data;
  if (d.t.size() < 4) throw std::invalid_argument("recording: at least 4 samples are needed");
  if (d.hand.size() != d.t.size())
    throw std::invalid_argument("recording: hand positions and times differ in number");
  if (spec_.use_elbow && d.elbow.size() != d.t.size())
    throw std::invalid_argument("recording: elbow matching needs an elbow position per sample");
  for (std::size_t j = 1; j < d.t.size(); ++j)
    if (!(d.t[j] > d.t[j - 1]))
      throw std::invalid_argument("recording: times must increase (sample " + std::to_string(j) +
                                  ")");
  // The KKT conditions of a bounded lower level are complementarity conditions (an MPCC,
  // core/kkt.h): limits are kept only when the problem asks for them (docs/method.md).
  if (!spec_.lower_level_limits) {
    spec_.llp.joint_bounds = false;
    spec_.llp.velocity_bounds = false;
    spec_.llp.limits = MotionLimits{};
  }
  reaching_ = std::make_unique<ReachingProblem>(spec_.llp);
  const double tol = spec_.free_ends_tolerance;
  if (!(tol >= 0.0 && tol <= 0.5))
    throw std::invalid_argument("identify.free_ends.tolerance: must be > 0 and <= 0.5 (rad)");
  if (tol > 0.0) {
    free_end_rows_ = reaching_->StartPostureRows();
    const std::vector<int> goal = reaching_->GoalPostureRows();
    free_end_rows_.insert(free_end_rows_.end(), goal.begin(), goal.end());
  }
  if (spec_.use_elbow && spec_.llp.model.PointIndex("elbow") < 0)
    throw std::invalid_argument("identify: model " + spec_.llp.model.name +
                                " has no 'elbow' point to match");
  FitPathByArcLength(d.hand, spec_.fit_degree, &fit_residual_mm_);
  BuildDistanceFunctions();
}

void IdentifyProblem::BuildDistanceFunctions() {
  const models::ArmModel& model = spec_.llp.model;
  const core::Transcription& t = reaching_->transcription();
  const int dof = model.dof(), n = t.intervals();
  const std::vector<std::string> names = {"hand", "elbow"};
  for (int p = 0; p < (spec_.use_elbow ? 2 : 1); ++p) {
    const Path& data = p == 0 ? spec_.data.hand : spec_.data.elbow;
    PointDistance pd;
    pd.point = names[p];
    const core::ExprVector q = core::Expr::Symbols("q_d", dof);
    if (spec_.distance == Distance::kTime) {
      const core::ExprVector target = core::Expr::Symbols("target_d", 3);
      pd.node = core::Function("time_distance", {q, target},
                               {WithGradient(TimeDistanceExpr(model, names[p], q, target), q)});
      const auto& td = spec_.data.t;
      for (int k = 0; k <= n; ++k) {
        const double tq = td.front() + (td.back() - td.front()) * (static_cast<double>(k) / n);
        const auto y = Interpolate(td, data, tq);
        pd.node_params.push_back({y[0], y[1], y[2]});
      }
    } else {
      const auto fit = FitPathByArcLength(data, spec_.fit_degree, nullptr);
      const int nc = static_cast<int>(fit[0].size());
      const core::Expr s_k = core::Expr::Symbol("S_kd"), s_n = core::Expr::Symbol("S_Nd");
      const core::ExprVector c = core::Expr::Symbols("cheb_d", 3 * nc);
      core::ExprVector vars = q;
      vars.push_back(s_k);
      vars.push_back(s_n);
      pd.node = core::Function(
          "path_distance", {vars, c},
          {WithGradient(PathDistanceExpr(model, names[p], q, s_k, s_n, c), vars)});
      std::vector<double> cvals;
      for (int a = 0; a < 3; ++a) cvals.insert(cvals.end(), fit[a].begin(), fit[a].end());
      pd.node_params.assign(n + 1, cvals);
      const core::ExprVector qa = core::Expr::Symbols("q_ad", dof), qb = core::Expr::Symbols("q_bd", dof);
      core::ExprVector ab = qa;
      ab.insert(ab.end(), qb.begin(), qb.end());
      pd.chord = core::Function("chord", {ab}, {WithGradient(ChordExpr(model, names[p], qa, qb), ab)});
    }
    distances_.push_back(std::move(pd));
  }
}

double IdentifyProblem::Distance(const std::vector<double>& x,
                                 std::vector<double>* gradient) const {
  const core::Transcription& t = reaching_->transcription();
  const int dof = spec_.llp.model.dof(), n = t.intervals();
  const double coef = 1e6 / (static_cast<double>(distances_.size()) * (n + 1));
  if (gradient) gradient->assign(x.size(), 0.0);
  auto q_of = [&](int k) {
    std::vector<double> q(dof);
    for (int i = 0; i < dof; ++i) q[i] = x[t.NodeIndex(k, i)];
    return q;
  };
  auto add_q = [&](int k, const double* g, double scale) {
    if (!gradient) return;
    for (int i = 0; i < dof; ++i) (*gradient)[t.NodeIndex(k, i)] += scale * g[i];
  };
  double total = 0.0;
  for (const PointDistance& pd : distances_) {
    if (spec_.distance == Distance::kTime) {
      for (int k = 0; k <= n; ++k) {
        const auto out = pd.node({q_of(k), pd.node_params[k]})[0];
        total += coef * out[0];
        add_q(k, out.data() + 1, coef);
      }
      continue;
    }
    // Path: S_k = Σ_{j<k} c_j; D = coef Σ_k d²(q_k, S_k, S_N).
    std::vector<std::vector<double>> chord(n);
    std::vector<double> s(n + 1, 0.0);
    for (int k = 0; k < n; ++k) {
      std::vector<double> ab = q_of(k);
      const auto qb = q_of(k + 1);
      ab.insert(ab.end(), qb.begin(), qb.end());
      chord[k] = pd.chord({ab})[0];
      s[k + 1] = s[k] + chord[k][0];
    }
    std::vector<double> g_s(n + 1, 0.0);
    double g_sn = 0.0;
    for (int k = 0; k <= n; ++k) {
      std::vector<double> v = q_of(k);
      v.push_back(s[k]);
      v.push_back(s[n]);
      const auto out = pd.node({v, pd.node_params[k]})[0];
      total += coef * out[0];
      add_q(k, out.data() + 1, coef);
      g_s[k] += coef * out[1 + dof];
      g_sn += coef * out[2 + dof];
    }
    if (!gradient) continue;
    // ∂D/∂c_j = Σ_{k>j} ∂D/∂S_k + ∂D/∂S_N; then through c_j(q_j, q_{j+1}).
    double suffix = 0.0;
    for (int j = n - 1; j >= 0; --j) {
      suffix += g_s[j + 1];
      const double dc = suffix + g_sn;
      add_q(j, chord[j].data() + 1, dc);
      add_q(j + 1, chord[j].data() + 1 + dof, dc);
    }
  }
  return total;
}

std::shared_ptr<core::BlockNlp> IdentifyProblem::BuildKkt(const std::vector<double>& llp_x,
                                                         const std::vector<double>& llp_lambda,
                                                         const std::vector<double>& z_lower,
                                                         const std::vector<double>& z_upper) {
  core::Transcription& t = reaching_->transcription();
  // The KKT NLP holds the resolved end postures; the offsets δ are relative to them.
  ResetEndPostures();
  const int nd = num_free_end_offsets();
  auto kkt = core::BuildKktNlp(t.nlp(), &layout_, num_extra_variables() + nd,
                               num_extra_constraints());
  AddDistanceBlocks(kkt.get(), layout_.x_offset(), layout_.extra_offset(), layout_.extra_row(),
                    1.0);
  AddPriorBlocks(kkt.get());
  // Free end postures: −δ_j added to the primal row q_k,i − q_ref,i = 0, so that it reads
  // q_k,i = q_ref,i + δ_j with |δ_j| ≤ tolerance a bound of the upper level's own variable. The
  // stationarity rows ∇ₓL = 0 do not involve δ: the lower level still sees its ends as given
  // (by the upper level), no multiplier and no complementarity arise.
  free_end_offset_ = layout_.extra_offset() + num_extra_variables();
  if (nd > 0) {
    const core::Expr d = core::Expr::Symbol("delta_end");
    const int kind = kkt->AddKind(std::make_shared<core::BlockKind>(
        "free_end", core::ExprVector{d}, core::ExprVector{}, core::ExprVector{d}));
    const int n = spec_.llp.model.dof();
    const auto joints = spec_.llp.model.ActiveJointNames();
    for (int j = 0; j < nd; ++j) {
      core::BlockInstance in;
      in.vars = {free_end_offset_ + j};
      in.rows = {layout_.constraint_row() + free_end_rows_[j]};
      in.coefs = {-1.0};
      kkt->AddInstance(kind, std::move(in));
      kkt->x_lower()[free_end_offset_ + j] = -spec_.free_ends_tolerance;
      kkt->x_upper()[free_end_offset_ + j] = spec_.free_ends_tolerance;
      kkt->variable_names()[free_end_offset_ + j] =
          std::string(j < n ? "free_end.start[" : "free_end.goal[") + joints[j % n] + "]";
    }
  }
  InitExtraVariables(kkt.get(), llp_x, layout_.extra_offset());
  SetKktStart(kkt.get(), t.weights(), llp_x, llp_lambda, z_lower, z_upper);
  kkt->Finalize();
  return kkt;
}

void IdentifyProblem::SetKktStart(core::BlockNlp* kkt, const std::vector<double>& w,
                                  const std::vector<double>& llp_x,
                                  const std::vector<double>& llp_lambda,
                                  const std::vector<double>& z_lower,
                                  const std::vector<double>& z_upper) const {
  auto& x0 = kkt->x0();
  std::copy(w.begin(), w.end(), x0.begin() + layout_.weight_offset());
  std::copy(llp_x.begin(), llp_x.end(), x0.begin() + layout_.x_offset());
  std::copy(llp_lambda.begin(), llp_lambda.end(), x0.begin() + layout_.lambda_offset());
  core::InitBoundMultipliers(kkt, layout_, z_lower, z_upper);
  SetArcLengthStart(&x0, llp_x, layout_.extra_offset());
  for (int j = 0; j < num_free_end_offsets(); ++j) x0[free_end_offset_ + j] = 0.0;
}

std::vector<double> IdentifyProblem::EndOffsets(const std::vector<double>& kkt_x) const {
  if (free_end_rows_.empty() || free_end_offset_ < 0) return {};
  return std::vector<double>(kkt_x.begin() + free_end_offset_,
                             kkt_x.begin() + free_end_offset_ + num_free_end_offsets());
}

void IdentifyProblem::SetEndPostures(const std::vector<double>& kkt_x) {
  const std::vector<double> d = EndOffsets(kkt_x);
  if (d.empty()) return;
  const int n = spec_.llp.model.dof();
  std::vector<double> start = reaching_->start_q(), goal = reaching_->goal_q();
  for (int i = 0; i < n; ++i) start[i] += d[i];
  if (static_cast<int>(d.size()) == 2 * n)
    for (int i = 0; i < n; ++i) goal[i] += d[n + i];
  reaching_->SetEndPostures(start, goal);
}

void IdentifyProblem::ResetEndPostures() {
  if (!free_end_rows_.empty()) reaching_->SetEndPostures(reaching_->start_q(), reaching_->goal_q());
}

int IdentifyProblem::num_extra_variables() const {
  const int points = spec_.use_elbow ? 2 : 1, n = reaching_->transcription().intervals();
  return spec_.distance == Distance::kPath ? points * (n + 1) : 0;
}

int IdentifyProblem::num_extra_constraints() const {
  const int points = spec_.use_elbow ? 2 : 1, n = reaching_->transcription().intervals();
  return spec_.distance == Distance::kPath ? points * n : 0;
}

void IdentifyProblem::AddDistanceBlocks(core::BlockNlp* kkt, int x_offset, int extra_offset,
                                        int extra_row, double scale) {
  const int n = reaching_->transcription().intervals();
  const int points = spec_.use_elbow ? 2 : 1;
  const double coef = scale * 1e6 / (points * (n + 1));  // mean squared distance in mm²
  const std::vector<std::string> names = {"hand", "elbow"};
  for (int p = 0; p < points; ++p) {
    const Path& data = p == 0 ? spec_.data.hand : spec_.data.elbow;
    if (spec_.distance == Distance::kPath)
      AddPathDistance(kkt, names[p], data, coef, x_offset, extra_offset + p * (n + 1),
                      extra_row + p * n);
    else
      AddTimeDistance(kkt, names[p], data, coef, x_offset);
  }
}

void IdentifyProblem::SetArcLengthStart(std::vector<double>* x0, const std::vector<double>& llp_x,
                                        int extra_offset) const {
  if (spec_.distance != Distance::kPath) return;
  const int n = reaching_->transcription().intervals();
  const int points = spec_.use_elbow ? 2 : 1;
  const std::vector<std::string> names = {"hand", "elbow"};
  const Motion m = reaching_->Extract(llp_x.data());
  for (int p = 0; p < points; ++p) {
    const auto& computed = m.points.at(names[p]);
    double s = 0.0;
    for (int k = 0; k <= n; ++k) {
      if (k > 0) {
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a) d2 += std::pow(computed[k][a] - computed[k - 1][a], 2);
        s += std::sqrt(d2 + kChordSmoothing * kChordSmoothing);
      }
      (*x0)[extra_offset + p * (n + 1) + k] = s;
    }
  }
}

void IdentifyProblem::InitExtraVariables(core::BlockNlp* kkt, const std::vector<double>& llp_x,
                                         int extra_offset) const {
  if (spec_.distance != Distance::kPath) return;
  const int n = reaching_->transcription().intervals();
  const int points = spec_.use_elbow ? 2 : 1;
  SetArcLengthStart(&kkt->x0(), llp_x, extra_offset);
  for (int p = 0; p < points; ++p) {
    // S_0 = 0 as a bound: it is the upper level's own variable, no complementarity arises.
    kkt->x_lower()[extra_offset + p * (n + 1)] = 0.0;
    kkt->x_upper()[extra_offset + p * (n + 1)] = 0.0;
  }
}

void IdentifyProblem::AddTimeDistance(core::BlockNlp* kkt, const std::string& point,
                                      const Path& data, double coef, int x_offset) {
  core::Transcription& t = reaching_->transcription();
  const models::ArmModel& model = spec_.llp.model;
  const int dof = model.dof();
  const core::ExprVector q = core::Expr::Symbols("q_dist", dof);
  const core::ExprVector target = core::Expr::Symbols("target", 3);
  const core::Expr d2 = TimeDistanceExpr(model, point, q, target);
  const int kind = kkt->AddKind(
      std::make_shared<core::BlockKind>("time_distance_" + point, q, target, core::ExprVector{d2}));
  const double T = t.duration();
  const auto& td = spec_.data.t;
  for (int k = 0; k <= t.intervals(); ++k) {
    core::BlockInstance in;
    for (int i = 0; i < dof; ++i) in.vars.push_back(x_offset + t.NodeIndex(k, i));
    const double tq = td.front() + (td.back() - td.front()) * (k * t.step() / T);
    const auto y = Interpolate(td, data, tq);
    in.params.assign(y.begin(), y.end());
    in.rows = {core::BlockInstance::kObjective};
    in.coefs = {coef};
    kkt->AddInstance(kind, std::move(in));
  }
}

void IdentifyProblem::AddPathDistance(core::BlockNlp* kkt, const std::string& point,
                                      const Path& data, double coef, int x_offset, int s0,
                                      int row0) {
  core::Transcription& t = reaching_->transcription();
  const models::ArmModel& model = spec_.llp.model;
  const int dof = model.dof(), n = t.intervals();
  double residual = 0.0;
  const auto fit = FitPathByArcLength(data, spec_.fit_degree, &residual);
  const int nc = static_cast<int>(fit[0].size());
  // Node kind: ‖p(q_k) − P(S_k / S_N)‖² with the fit's coefficients as parameters.
  const core::ExprVector q = core::Expr::Symbols("q_path", dof);
  const core::Expr s_k = core::Expr::Symbol("S_k"), s_n = core::Expr::Symbol("S_N");
  const core::ExprVector c = core::Expr::Symbols("cheb", 3 * nc);
  const core::Expr d2 = PathDistanceExpr(model, point, q, s_k, s_n, c);
  core::ExprVector vars = q;
  vars.push_back(s_k);
  vars.push_back(s_n);
  const int node_kind = kkt->AddKind(
      std::make_shared<core::BlockKind>("path_distance_" + point, vars, c, core::ExprVector{d2}));
  std::vector<double> cvals;
  for (int a = 0; a < 3; ++a) cvals.insert(cvals.end(), fit[a].begin(), fit[a].end());
  for (int k = 0; k <= n; ++k) {
    core::BlockInstance in;
    for (int i = 0; i < dof; ++i) in.vars.push_back(x_offset + t.NodeIndex(k, i));
    in.vars.push_back(s0 + k);
    in.vars.push_back(s0 + n);
    in.params = cvals;
    in.rows = {core::BlockInstance::kObjective};
    in.coefs = {coef};
    kkt->AddInstance(node_kind, std::move(in));
  }
  // Interval kind: S_{k+1} − S_k − √(‖p(q_{k+1}) − p(q_k)‖² + ε²) = 0.
  const core::ExprVector q0 = core::Expr::Symbols("q_a", dof), q1 = core::Expr::Symbols("q_b", dof);
  const core::Expr sa = core::Expr::Symbol("S_a"), sb = core::Expr::Symbol("S_b");
  const core::Expr chord = ChordExpr(model, point, q0, q1);
  core::ExprVector ivars = q0;
  ivars.insert(ivars.end(), q1.begin(), q1.end());
  ivars.push_back(sa);
  ivars.push_back(sb);
  const int chord_kind = kkt->AddKind(std::make_shared<core::BlockKind>(
      "arc_length_" + point, ivars, core::ExprVector{}, core::ExprVector{sb - sa - chord}));
  for (int k = 0; k < n; ++k) {
    core::BlockInstance in;
    for (int i = 0; i < dof; ++i) in.vars.push_back(x_offset + t.NodeIndex(k, i));
    for (int i = 0; i < dof; ++i) in.vars.push_back(x_offset + t.NodeIndex(k + 1, i));
    in.vars.push_back(s0 + k);
    in.vars.push_back(s0 + k + 1);
    in.rows = {row0 + k};
    in.coefs = {1.0};
    kkt->AddInstance(chord_kind, std::move(in));
  }
}

double IdentifyProblem::PriorScale() const {
  // n = nodes × matched points, as in AddDistanceBlocks' coefficient.
  const int points = spec_.use_elbow ? 2 : 1, n = reaching_->transcription().intervals();
  const double sigma = spec_.prior.noise_mm;
  return 2.0 * sigma * sigma / (points * (n + 1));
}

double IdentifyProblem::PriorTerm(const std::vector<double>& w,
                                  std::vector<double>* gradient) const {
  const WeightPrior& p = spec_.prior;
  if (gradient) gradient->assign(w.size(), 0.0);
  if (p.kind.empty()) return 0.0;
  const double c = PriorScale();
  double total = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (p.kind == "gaussian") {
      // (c/2) (w_i − μ_i)² / s²: −log N up to a constant, times c.
      const double a = c / (p.sd * p.sd);
      total += 0.5 * a * (w[i] - p.mean[i]) * (w[i] - p.mean[i]);
      if (gradient) (*gradient)[i] = a * (w[i] - p.mean[i]);
    } else if (p.alpha[i] > 1.0) {
      total -= c * (p.alpha[i] - 1.0) * std::log(w[i]);
      if (gradient) (*gradient)[i] = -c * (p.alpha[i] - 1.0) / w[i];
    }
  }
  return total;
}

void IdentifyProblem::AddPriorBlocks(core::BlockNlp* kkt) const {
  const WeightPrior& p = spec_.prior;
  if (p.kind.empty()) return;
  const int k = layout_.num_weights;
  if (static_cast<int>(p.kind == "gaussian" ? p.mean.size() : p.alpha.size()) != k)
    throw std::invalid_argument("identify.prior: one value per cost term expected");
  const double c = PriorScale();
  const core::Expr w = core::Expr::Symbol("w_prior");
  const core::Expr m = core::Expr::Symbol("prior_mean");
  // One block per weight: the Expr's exact gradient and Hessian (1/s² or (α − 1)/w², times c).
  if (p.kind == "gaussian") {
    const int kind = kkt->AddKind(std::make_shared<core::BlockKind>(
        "prior_gaussian", core::ExprVector{w}, core::ExprVector{m},
        core::ExprVector{0.5 * (w - m) * (w - m)}));
    for (int i = 0; i < k; ++i) {
      core::BlockInstance in;
      in.vars = {layout_.weight_offset() + i};
      in.params = {p.mean[i]};
      in.rows = {core::BlockInstance::kObjective};
      in.coefs = {c / (p.sd * p.sd)};
      kkt->AddInstance(kind, std::move(in));
    }
    return;
  }
  const int kind = kkt->AddKind(std::make_shared<core::BlockKind>(
      "prior_dirichlet", core::ExprVector{w}, core::ExprVector{}, core::ExprVector{-core::log(w)}));
  for (int i = 0; i < k; ++i) {
    if (!(p.alpha[i] > 1.0)) continue;  // α = 1: a flat factor
    core::BlockInstance in;
    in.vars = {layout_.weight_offset() + i};
    in.rows = {core::BlockInstance::kObjective};
    in.coefs = {c * (p.alpha[i] - 1.0)};
    kkt->AddInstance(kind, std::move(in));
  }
}

namespace {

std::string NumberList(const std::vector<double>& v) {
  std::string s = "[";
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", v[i]);
    s += buf;
  }
  return s + "]";
}

}  // namespace

std::string PriorLabel(const WeightPrior& prior) {
  if (prior.kind.empty()) return "maximum likelihood";
  char buf[32];
  if (prior.kind == "gaussian") {
    std::snprintf(buf, sizeof buf, "%g", prior.sd);
    return "MAP (gaussian prior mean " + NumberList(prior.mean) + ", sd " + buf + ")";
  }
  return "MAP (dirichlet prior alpha " + NumberList(prior.alpha) + ")";
}

std::vector<double> NegLogPriorHessian(const WeightPrior& prior, const std::vector<double>& w) {
  if (prior.kind.empty()) return {};
  std::vector<double> h(w.size(), 0.0);
  for (std::size_t i = 0; i < w.size(); ++i)
    h[i] = prior.kind == "gaussian" ? 1.0 / (prior.sd * prior.sd)
                                    : (prior.alpha[i] - 1.0) / (w[i] * w[i]);
  return h;
}

std::vector<double> IdentifyProblem::Weights(const std::vector<double>& kkt_x) const {
  return std::vector<double>(kkt_x.begin() + layout_.weight_offset(),
                             kkt_x.begin() + layout_.weight_offset() + layout_.num_weights);
}

std::vector<double> IdentifyProblem::LlpSolution(const std::vector<double>& kkt_x) const {
  return std::vector<double>(kkt_x.begin() + layout_.x_offset(),
                             kkt_x.begin() + layout_.x_offset() + layout_.num_llp_variables);
}

namespace {

/// The motion's path of point `name` ("hand" or "elbow").
Path PointPath(const Motion& motion, const char* name) {
  Path path;
  for (const auto& v : motion.points.at(name)) path.push_back({v[0], v[1], v[2]});
  return path;
}

}  // namespace

double IdentifyProblem::RmsdMm(const Motion& motion) const {
  const int points = spec_.use_elbow ? 2 : 1;
  double sum = 0.0;
  int count = 0;
  for (int p = 0; p < points; ++p) {
    const Path& data = p == 0 ? spec_.data.hand : spec_.data.elbow;
    const Path computed = PointPath(motion, p == 0 ? "hand" : "elbow");
    std::vector<std::array<double, 3>> reference(computed.size());
    if (spec_.distance == Distance::kTime) {
      const auto& td = spec_.data.t;
      const double T = motion.t.back();
      for (std::size_t k = 0; k < computed.size(); ++k)
        reference[k] = Interpolate(td, data, td.front() + (td.back() - td.front()) * motion.t[k] / T);
    } else {
      const auto fit = FitPathByArcLength(data, spec_.fit_degree, nullptr);
      const auto sigma = NormalizedArcLength(computed);
      for (std::size_t k = 0; k < computed.size(); ++k)
        for (int a = 0; a < 3; ++a) reference[k][a] = ChebyshevValue(fit[a], sigma[k]);
    }
    for (std::size_t k = 0; k < computed.size(); ++k, ++count)
      for (int a = 0; a < 3; ++a) sum += std::pow(computed[k][a] - reference[k][a], 2);
  }
  return 1e3 * std::sqrt(sum / count);
}

double IdentifyProblem::RmsdArcLengthMm(const Motion& motion) const {
  constexpr int kSamples = 200;
  double sum = 0.0;
  int count = 0;
  for (int p = 0; p < (spec_.use_elbow ? 2 : 1); ++p) {
    const Path computed = PointPath(motion, p == 0 ? "hand" : "elbow");
    const auto fit = FitPathByArcLength(p == 0 ? spec_.data.hand : spec_.data.elbow,
                                        spec_.fit_degree, nullptr);
    // The nodes against their normalised arc length, interpolated as the time distance
    // interpolates a recording against time (Catmull–Rom: a chord's sagitta would otherwise
    // show as a floor of ~0.05 mm between exact paths at N = 40).
    const std::vector<double> sigma = NormalizedArcLength(computed);
    for (int j = 0; j < kSamples; ++j, ++count) {
      const double s = (j + 0.5) / kSamples;
      const auto c = Interpolate(sigma, computed, s);
      for (int a = 0; a < 3; ++a) sum += std::pow(c[a] - ChebyshevValue(fit[a], s), 2);
    }
  }
  return 1e3 * std::sqrt(sum / count);
}

}  // namespace invoc::formulation
