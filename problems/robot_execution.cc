#include "problems/robot_execution.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/work_budget.h"

namespace invoc::problems {
namespace {

using Matrix8 = Eigen::Matrix<double, 8, 8>;
using Vector8 = Eigen::Matrix<double, 8, 1>;

/// The inverse of the Hermite conditions on [0, 1]: rows 0..3 the r-th derivative at s = 0,
/// rows 4..7 at s = 1, of p(s) = Σ cᵢ sⁱ.
const Matrix8& HermiteInverse() {
  static const Matrix8 inv = [] {
    Matrix8 m = Matrix8::Zero();
    for (int r = 0; r < 4; ++r) {
      double fact = 1.0;
      for (int k = 1; k <= r; ++k) fact *= k;
      m(r, r) = fact;  // d^r/ds^r s^r at 0
      for (int i = r; i < 8; ++i) {
        double c = 1.0;  // i (i−1) … (i−r+1)
        for (int k = 0; k < r; ++k) c *= (i - k);
        m(4 + r, i) = c;
      }
    }
    return Matrix8(m.fullPivLu().inverse());
  }();
  return inv;
}

/// p, p', p'' of the polynomial with coefficients c at s.
void Horner(const Vector8& c, double s, double* p, double* dp, double* ddp) {
  double v = 0, d = 0, dd = 0;
  for (int i = 7; i >= 0; --i) {
    dd = dd * s + 2 * d;
    d = d * s + v;
    v = v * s + c[i];
  }
  *p = v;
  *dp = d;
  *ddp = dd;
}

int Interval(const std::vector<double>& t, double x) {
  const int N = static_cast<int>(t.size()) - 1;
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  return std::min(std::max(static_cast<int>(it - t.begin()) - 1, 0), N - 1);
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

NodeTrajectory SplitNodes(const std::vector<double>& t, const std::vector<std::vector<double>>& z,
                          int n, int m) {
  NodeTrajectory out;
  out.t = t;
  for (const auto& zk : z) {
    out.q.emplace_back(zk.begin(), zk.begin() + n);
    out.qd.emplace_back(zk.begin() + n, zk.begin() + 2 * n);
    out.qdd.emplace_back(zk.begin() + 2 * n, zk.begin() + 3 * n);
    out.qddd.emplace_back(zk.begin() + 3 * n + m, zk.begin() + 4 * n + m);
  }
  return out;
}

void EvaluateReference(const NodeTrajectory& nodes, double t, std::vector<double>* q,
                       std::vector<double>* qd, std::vector<double>* qdd) {
  if (nodes.t.size() < 2) throw std::invalid_argument("reference: fewer than two nodes");
  const double tc = std::clamp(t, nodes.t.front(), nodes.t.back());
  const int k = Interval(nodes.t, tc);
  const double h = nodes.t[k + 1] - nodes.t[k];
  const double s = (tc - nodes.t[k]) / h;
  const int n = static_cast<int>(nodes.q[k].size());
  q->resize(n);
  qd->resize(n);
  if (qdd) qdd->resize(n);
  for (int i = 0; i < n; ++i) {
    Vector8 y;
    y << nodes.q[k][i], h * nodes.qd[k][i], h * h * nodes.qdd[k][i],
        h * h * h * nodes.qddd[k][i], nodes.q[k + 1][i], h * nodes.qd[k + 1][i],
        h * h * nodes.qdd[k + 1][i], h * h * h * nodes.qddd[k + 1][i];
    const Vector8 c = HermiteInverse() * y;
    double p, dp, ddp;
    Horner(c, s, &p, &dp, &ddp);
    (*q)[i] = p;
    (*qd)[i] = dp / h;
    if (qdd) (*qdd)[i] = ddp / (h * h);
  }
  if (t > nodes.t.back()) {  // at rest after T
    std::fill(qd->begin(), qd->end(), 0.0);
    if (qdd) std::fill(qdd->begin(), qdd->end(), 0.0);
  }
}

double SampledTrajectoryBytesPerSample(int joints) {
  // t: 8 bytes, q and q̇: a vector object (24) and its heap block (8n rounded up to 16, plus a
  // 16-byte header) each; the outer vectors grow by doubling (up to 2× slack).
  const double row = 24.0 + 16.0 * std::ceil(8.0 * std::max(joints, 1) / 16.0) + 16.0;
  return 2.0 * (8.0 + 2.0 * row);
}

ExecutionEstimate EstimateExecution(double duration, double settle, double rate, int joints) {
  ExecutionEstimate e;
  e.reference_samples = std::ceil(std::max(0.0, duration) * rate - 1e-9) + 1.0;
  e.executed_samples = e.reference_samples + std::ceil(std::max(0.0, settle) * rate - 1e-9);
  const double per = SampledTrajectoryBytesPerSample(joints);
  // Reference and execution, and the hand path of each (Eigen::Vector3d, reserved exactly).
  e.bytes = (e.reference_samples + e.executed_samples) * (per + 24.0);
  e.steps = e.executed_samples * std::max(joints, 1) * 1002.0 +
            e.reference_samples * e.executed_samples;
  return e;
}

namespace {

std::string Approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// Refuses sample counts beyond the memory budget (before any allocation) and returns them as
/// size_t.
std::size_t CheckedSamples(double samples, int joints, const char* what) {
  core::CheckMemory(samples * SampledTrajectoryBytesPerSample(joints),
                    std::string(what) + " of " + Approx(samples) + " samples",
                    "lower transfer.rate, transfer.settle or transfer.max_duration");
  return static_cast<std::size_t>(samples);
}

}  // namespace

SampledTrajectory SampleReference(const NodeTrajectory& nodes, double rate) {
  if (!(rate > 0)) throw std::invalid_argument("controller rate must be positive");
  if (nodes.t.size() < 2) throw std::invalid_argument("reference: fewer than two nodes");
  SampledTrajectory s;
  s.dt = 1.0 / rate;
  const double T = nodes.t.back() - nodes.t.front();
  const int joints = nodes.q.empty() ? 1 : static_cast<int>(nodes.q[0].size());
  const std::size_t J =
      CheckedSamples(std::ceil(T * rate - 1e-9) + 1.0, joints, "the sampled reference") - 1;
  for (std::size_t j = 0; j <= J; ++j) {
    const double t = j * s.dt;
    std::vector<double> q, qd;
    EvaluateReference(nodes, nodes.t.front() + t, &q, &qd);
    s.t.push_back(t);
    s.q.push_back(std::move(q));
    s.qd.push_back(std::move(qd));
  }
  return s;
}

SampledTrajectory SimulatePController(const SampledTrajectory& ref,
                                      const ControllerOptions& options) {
  SampledTrajectory out;
  out.dt = ref.dt;
  if (ref.q.empty()) return out;
  const int n = static_cast<int>(ref.q[0].size());
  const std::size_t J = ref.q.size() - 1;
  // In double first: settle / dt (3e7 s at 100 Hz) overflowed an int sample count.
  const std::size_t total =
      CheckedSamples(double(J) + 1.0 + std::ceil(std::max(0.0, options.settle) / ref.dt - 1e-9),
                     n, "the simulated execution") - 1;
  std::vector<double> q = ref.q[0];
  for (std::size_t j = 0; j <= total; ++j) {
    const std::vector<double>& target = ref.q[std::min(j, J)];
    std::vector<double> cmd(n);
    for (int i = 0; i < n; ++i) {
      double v = options.kp * (target[i] - q[i]);
      if (!options.velocity_limit.empty())
        v = std::clamp(v, -options.velocity_limit[i], options.velocity_limit[i]);
      cmd[i] = v;
    }
    out.t.push_back(j * ref.dt);
    out.q.push_back(q);
    out.qd.push_back(cmd);
    for (int i = 0; i < n; ++i) q[i] += ref.dt * cmd[i];
  }
  return out;
}

std::vector<Eigen::Vector3d> PointPath(const models::ArmFunctions& arm, const std::string& point,
                                       const std::vector<std::vector<double>>& q) {
  std::vector<Eigen::Vector3d> path;
  path.reserve(q.size());
  for (const auto& qk : q) {
    const auto p = arm.PointPosition(point, qk);
    path.emplace_back(p[0], p[1], p[2]);
  }
  return path;
}

Deviation PathDeviation(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b) {
  Deviation d;
  if (a.empty() || b.empty()) return d;
  core::CheckWork(double(a.size()) * double(b.size()),
                  "the path deviation of " + Approx(a.size()) + " x " + Approx(b.size()) + " samples",
                  "lower transfer.rate, transfer.settle or transfer.max_duration");
  double sum = 0.0;
  for (const Eigen::Vector3d& p : b) {
    double best = (p - a[0]).norm();
    for (std::size_t k = 0; k + 1 < a.size(); ++k)
      best = std::min(best, DistanceToSegment(p, a[k], a[k + 1]));
    d.max = std::max(d.max, best);
    sum += best * best;
  }
  d.rms = std::sqrt(sum / b.size());
  return d;
}

Deviation TimeDeviation(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b) {
  Deviation d;
  if (a.empty() || b.empty()) return d;
  double sum = 0.0;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const double e = (b[j] - a[std::min(j, a.size() - 1)]).norm();
    d.max = std::max(d.max, e);
    sum += e * e;
  }
  d.rms = std::sqrt(sum / b.size());
  return d;
}

double RelativeLineDeviation(const std::vector<Eigen::Vector3d>& path) {
  if (path.size() < 2) return 0.0;
  const Eigen::Vector3d a = path.front(), u = path.back() - path.front();
  const double len = u.norm();
  if (!(len > 0)) return 0.0;
  double worst = 0.0;
  for (const Eigen::Vector3d& p : path) {
    const Eigen::Vector3d r = p - a;
    worst = std::max(worst, (r - r.dot(u) / (len * len) * u).norm());
  }
  return worst / len;
}

double LimitMargins::min_joint() const {
  double m = std::numeric_limits<double>::infinity();
  for (double v : lower) m = std::min(m, v);
  for (double v : upper) m = std::min(m, v);
  return m;
}

double LimitMargins::min_velocity() const {
  double m = std::numeric_limits<double>::infinity();
  for (double v : velocity) m = std::min(m, v);
  return m;
}

LimitMargins ComputeLimitMargins(const SampledTrajectory& s, const std::vector<double>& lower,
                                 const std::vector<double>& upper,
                                 const std::vector<double>& velocity_limit) {
  const std::size_t n = lower.size();
  const double inf = std::numeric_limits<double>::infinity();
  LimitMargins m;
  m.lower.assign(n, inf);
  m.upper.assign(n, inf);
  m.velocity.assign(n, inf);
  for (std::size_t j = 0; j < s.q.size(); ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      m.lower[i] = std::min(m.lower[i], s.q[j][i] - lower[i]);
      m.upper[i] = std::min(m.upper[i], upper[i] - s.q[j][i]);
      if (i < velocity_limit.size())
        m.velocity[i] = std::min(m.velocity[i], velocity_limit[i] - std::abs(s.qd[j][i]));
    }
  }
  return m;
}

ControllerLag ComputeLag(const SampledTrajectory& reference, const SampledTrajectory& executed,
                         const std::vector<Eigen::Vector3d>& reference_hand,
                         const std::vector<Eigen::Vector3d>& executed_hand, double max_delay) {
  ControllerLag lag;
  if (reference.q.size() < 2 || executed.q.empty()) return lag;
  const double dt = reference.dt;
  const long J = static_cast<long>(reference.q.size()) - 1;
  const std::size_t n = reference.q[0].size();
  core::CheckWork((max_delay / 5e-4 + 1) * double(executed.q.size()) * double(n),
                  "the controller-lag search over " + Approx(executed.q.size()) + " samples",
                  "lower transfer.rate or transfer.settle");
  auto ref_at = [&](double t, std::size_t i) {
    const double x = std::clamp(t / dt, 0.0, static_cast<double>(J));
    const long j = std::min(static_cast<long>(x), J - 1);
    const double f = x - j;
    return (1 - f) * reference.q[j][i] + f * reference.q[j + 1][i];
  };
  double best = std::numeric_limits<double>::infinity();
  for (double d = 0.0; d <= max_delay + 1e-12; d += 5e-4) {
    double sum = 0.0;
    for (std::size_t j = 0; j < executed.q.size(); ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const double e = executed.q[j][i] - ref_at(executed.t[j] - d, i);
        sum += e * e;
      }
    if (sum < best) {
      best = sum;
      lag.delay_s = d;
    }
  }
  // 95 % of the way along the start–goal line.
  auto t95 = [&](const std::vector<Eigen::Vector3d>& p, const std::vector<double>& t) {
    const Eigen::Vector3d a = reference_hand.front(), u = reference_hand.back() - a;
    const double l2 = u.squaredNorm();
    if (!(l2 > 0)) return 0.0;
    for (std::size_t j = 0; j < p.size(); ++j)
      if ((p[j] - a).dot(u) / l2 >= 0.95) {
        if (j == 0) return t[0];
        const double s0 = (p[j - 1] - a).dot(u) / l2, s1 = (p[j] - a).dot(u) / l2;
        return t[j - 1] + (0.95 - s0) / (s1 - s0) * (t[j] - t[j - 1]);
      }
    return std::numeric_limits<double>::quiet_NaN();
  };
  lag.t95_lag_s = t95(executed_hand, executed.t) - t95(reference_hand, reference.t);
  return lag;
}

}  // namespace invoc::problems
