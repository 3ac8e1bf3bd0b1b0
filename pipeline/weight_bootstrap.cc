// The parametric bootstrap of identified weights (see weight_bootstrap.h).
#include "pipeline/weight_bootstrap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "formulation/recording_smoothing.h"

namespace invoc::pipeline {
namespace {

// A point of the identified motion at the recording's time t: the motion spans [0, T] over the
// recording's [t₀, t₁] (the time distance's map), linear between nodes.
std::array<double, 3> MotionAt(const formulation::Motion& m, const std::string& point,
                               double s /* normalised time 0..1 */) {
  const auto& p = m.points.at(point);
  const double tq = s * m.t.back();
  if (tq <= m.t.front()) return {p.front()[0], p.front()[1], p.front()[2]};
  if (tq >= m.t.back()) return {p.back()[0], p.back()[1], p.back()[2]};
  const std::size_t j = std::upper_bound(m.t.begin(), m.t.end(), tq) - m.t.begin() - 1;
  const double a = (tq - m.t[j]) / (m.t[j + 1] - m.t[j]);
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = (1 - a) * p[j][c] + a * p[j + 1][c];
  return out;
}

}  // namespace

WeightBootstrap BootstrapWeights(const IdentifyInput& in, const IdentifyResult& r,
                                 const BootstrapOptions& options) {
  const WeightUncertainty& u = r.weight_uncertainty;
  if (!u.ok) throw std::invalid_argument("bootstrap: the linearised region is not available (" +
                                         u.error + ")");
  const auto started = std::chrono::steady_clock::now();
  const int k = static_cast<int>(r.weights.size());
  WeightBootstrap b;
  b.replicas = options.replicas;
  const auto& t = in.recording.t;
  const double t0 = t.front(), span = t.back() - t.front();
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(in.spec);
  const MethodOptions method_options = MethodOptionsFromSpec(r.method, in.identify);
  for (int rep = 0; rep < options.replicas; ++rep) {
    std::mt19937_64 rng(options.seed + static_cast<std::uint64_t>(rep));
    std::normal_distribution<double> hand(0.0, 1e-3 * u.hand_noise_mm);
    std::normal_distribution<double> elbow(0.0, 1e-3 * u.elbow_noise_mm);
    IdentifyInput replica = in;
    models::Recording& rec = replica.recording;
    rec.hand_before.clear();
    rec.hand_after.clear();
    rec.elbow_before.clear();
    rec.elbow_after.clear();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double s = (t[i] - t0) / span;
      rec.hand[i] = MotionAt(r.motion, "hand", s);
      for (double& v : rec.hand[i]) v += hand(rng);
      if (in.problem.use_elbow) {
        rec.elbow[i] = MotionAt(r.motion, "elbow", s);
        for (double& v : rec.elbow[i]) v += elbow(rng);
      }
    }
    replica.smoothed = formulation::SmoothRecording(
        rec, {in.identify.smoothing, in.identify.smoothing_rest_ends});
    replica.problem.data = replica.smoothed;
    std::unique_ptr<formulation::IdentifyProblem> problem = MakeIdentifyProblem(replica);
    std::unique_ptr<MethodSession> session =
        MakeMethodSession(r.method, *problem, solver_options, method_options);
    const MethodResult m = session->Solve(in.initial_weights, SilentObserver());
    if (!m.converged || static_cast<int>(m.weights.size()) != k) continue;
    ++b.converged;
    b.weights.push_back(m.weights);
  }
  b.mean.assign(k, 0.0);
  b.covariance.assign(k, std::vector<double>(k, 0.0));
  const int n = b.converged;
  for (const auto& w : b.weights)
    for (int i = 0; i < k; ++i) b.mean[i] += w[i] / n;
  for (const auto& w : b.weights)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        b.covariance[i][j] += (w[i] - b.mean[i]) * (w[j] - b.mean[j]) / std::max(1, n - 1);
  for (const WeightDirection& d : u.directions) {
    double var = 0.0;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) var += d.direction[i] * b.covariance[i][j] * d.direction[j];
    b.direction_sd.push_back(std::sqrt(std::max(0.0, var)));
    b.sd_ratio.push_back(d.sd > 0 ? b.direction_sd.back() / d.sd : std::nan(""));
  }
  b.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return b;
}

}  // namespace invoc::pipeline
