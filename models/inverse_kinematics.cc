#include "models/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "models/kinematics.h"

namespace invoc::models {

InverseKinematics::InverseKinematics(const ArmModel& model, const std::vector<std::string>& points)
    : model_(model), points_(points) {
  if (points.empty()) throw std::invalid_argument("inverse kinematics needs at least one point");
  const JointSymbols s = JointSymbols::Create(model_);
  core::ExprVector p;
  for (const std::string& name : points) {
    const core::ExprVector pk = PointPosition(model_, name, s.q);
    p.insert(p.end(), pk.begin(), pk.end());
  }
  core::ExprVector jac;
  for (const auto& row : core::Jacobian(p, s.q)) jac.insert(jac.end(), row.begin(), row.end());
  fn_ = core::Function("ik", {s.q}, {p, jac});
}

IkResult InverseKinematics::Solve(const std::vector<Eigen::Vector3d>& targets,
                                  const IkOptions& opt) const {
  const int n = model_.dof(), k = static_cast<int>(points_.size());
  if (static_cast<int>(targets.size()) != k)
    throw std::invalid_argument("inverse kinematics: expected " + std::to_string(k) +
                                " targets, got " + std::to_string(targets.size()));
  const std::vector<double> lo = model_.LowerLimits(), hi = model_.UpperLimits();
  auto finite = [](double v) { return std::isfinite(v); };  // ±kNoLimit: no limit
  Eigen::VectorXd q_ref(n);
  for (int i = 0; i < n; ++i) {
    if (!opt.initial_guess.empty()) {
      q_ref(i) = opt.initial_guess.at(static_cast<std::size_t>(i));
    } else {
      q_ref(i) = finite(lo[i]) && finite(hi[i]) ? 0.5 * (lo[i] + hi[i])
                 : finite(lo[i])                ? std::max(0.0, lo[i])
                 : finite(hi[i])                ? std::min(0.0, hi[i])
                                                : 0.0;
    }
  }
  Eigen::VectorXd w = Eigen::VectorXd::Ones(3 * k);
  for (int j = 0; j < k && !opt.weights.empty(); ++j) w.segment(3 * j, 3).setConstant(opt.weights.at(j));
  Eigen::VectorXd t(3 * k);
  for (int j = 0; j < k; ++j) t.segment(3 * j, 3) = targets[j];

  core::Workspace ws = fn_.MakeWorkspace();
  Eigen::VectorXd p(3 * k);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac(3 * k, n);
  // cost(q) = Σ w ‖p − t‖² + ρ ‖q − q_ref‖²; leaves p and J evaluated at q.
  auto eval = [&](const Eigen::VectorXd& q, double rho) {
    const double* in[] = {q.data()};
    double* out[] = {p.data(), jac.data()};
    fn_.Eval(in, out, &ws);
    const Eigen::VectorXd r = p - t;
    return (w.array() * r.array().square()).sum() + rho * (q - q_ref).squaredNorm();
  };
  auto clamp = [&](Eigen::VectorXd q) {
    for (int i = 0; i < n; ++i) q(i) = std::clamp(q(i), lo[i], hi[i]);
    return q;
  };
  int iterations = 0;
  // Projected Levenberg–Marquardt from q; returns the final cost.
  auto run = [&](Eigen::VectorXd* qp, double rho, int max_iterations) {
    Eigen::VectorXd& q = *qp;
    q = clamp(q);
    double cost = eval(q, rho), lambda = 1e-3;
    for (int it = 0; it < max_iterations && cost > opt.tolerance; ++it) {
      ++iterations;
      const Eigen::MatrixXd jw = w.cwiseSqrt().asDiagonal() * jac;
      const Eigen::VectorXd rw = w.cwiseSqrt().cwiseProduct(p - t);
      Eigen::MatrixXd h = jw.transpose() * jw;
      h.diagonal().array() += rho;
      const Eigen::VectorXd g = jw.transpose() * rw + rho * (q - q_ref);
      bool improved = false;
      for (int tries = 0; tries < 30; ++tries) {
        Eigen::MatrixXd a = h;
        a.diagonal() += lambda * (h.diagonal().array() + 1e-12).matrix();
        const Eigen::VectorXd q_new = clamp(q - a.ldlt().solve(g));
        const double c_new = eval(q_new, rho);
        if (c_new < cost) {
          const double step = (q_new - q).norm();
          q = q_new;
          cost = c_new;
          lambda = std::max(lambda / 3, 1e-12);
          improved = step > 1e-15;
          break;
        }
        lambda *= 4;
      }
      if (!improved) break;
      eval(q, rho);  // p and J at the accepted q
    }
    return cost;
  };

  std::mt19937 rng(12345);
  IkResult best;
  double best_cost = HUGE_VAL;
  Eigen::VectorXd q_best = q_ref;
  for (int start = 0; start < std::max(1, opt.starts); ++start) {
    Eigen::VectorXd q = q_ref;
    if (start > 0)
      for (int i = 0; i < n; ++i) {
        const double a = finite(lo[i]) ? lo[i] : -M_PI, b = finite(hi[i]) ? hi[i] : M_PI;
        q(i) = std::uniform_real_distribution<double>(a, b)(rng);
      }
    const double cost = run(&q, opt.regularization, opt.max_iterations);
    if (cost < best_cost) {
      best_cost = cost;
      q_best = q;
    }
    if (best_cost <= opt.tolerance) break;
  }
  // Polish without the pull towards q_ref: ρ chose the branch and the unseen joints; the point
  // error alone now decides the rest (LM's damping keeps unobservable directions still).
  run(&q_best, 0.0, 50);
  best.q.assign(q_best.data(), q_best.data() + n);
  eval(q_best, 0.0);
  best.rms_error = std::sqrt((p - t).squaredNorm() / k);
  best.iterations = iterations;
  return best;
}

}  // namespace invoc::models
