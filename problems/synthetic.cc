#include "problems/synthetic.h"

#include "core/work_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace invoc::problems {
namespace {

/// Catmull–Rom interpolation of node samples p(t_k) at time τ (clamped to the ends): C¹, exact
/// for cubics on a uniform grid, so the node spacing of the forward solve (T/N ≈ 25 ms) leaves
/// interpolation errors far below the tracker noise.
Point3 Interpolate(const std::vector<double>& t, const std::vector<std::vector<double>>& p,
                   double tau) {
  const std::size_t n = t.size();
  if (tau <= t.front()) return {p[0][0], p[0][1], p[0][2]};
  if (tau >= t.back()) return {p[n - 1][0], p[n - 1][1], p[n - 1][2]};
  std::size_t k = std::upper_bound(t.begin(), t.end(), tau) - t.begin() - 1;
  k = std::min(k, n - 2);
  const double h = t[k + 1] - t[k], u = (tau - t[k]) / h;
  const std::size_t km = k > 0 ? k - 1 : k, kp = std::min(k + 2, n - 1);
  Point3 out;
  for (int a = 0; a < 3; ++a) {
    const double p0 = p[k][a], p1 = p[k + 1][a];
    const double m0 = (p1 - p[km][a]) / (t[k + 1] - t[km]) * h;
    const double m1 = (p[kp][a] - p0) / (t[kp] - t[k]) * h;
    const double u2 = u * u, u3 = u2 * u;
    out[a] = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
             (u3 - u2) * m1;
  }
  return out;
}

struct Placement {
  Point3 shoulder;  ///< m
  double psi;       ///< rad
};

void WriteAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

SyntheticEstimate EstimateSynthetic(const SyntheticSpec& spec) {
  SyntheticEstimate e;
  e.demonstrations = double(std::max(spec.subjects, 0)) * std::max(spec.repetitions, 0) *
                     spec.types.size();
  double longest = 0.0;
  for (const MotionType& m : spec.types) longest = std::max(longest, m.duration);
  longest *= 1.0 + std::max(0.0, spec.duration_spread);
  const double per_demo = std::ceil(0.8 * spec.rate) + 2.0 * std::round(spec.rest * spec.rate) +
                          std::floor(longest * spec.rate + 1e-9) + 1.0;
  e.frames = e.demonstrations * per_demo;
  // Per frame: the time (8), the four joints' points (a vector: 24 + 96 + 16), the label (a
  // string of up to 25 characters: 32 + 48), each with push_back's 2× slack; then ~180
  // characters of CSV text, with std::string's 2× slack.
  e.bytes = e.frames * (2.0 * (8 + 136 + 80) + 2.0 * 180);
  return e;
}

SyntheticSet GenerateSynthetic(const SyntheticSpec& spec, const ForwardSolve& solve) {
  {
    const SyntheticEstimate e = EstimateSynthetic(spec);
    if (e.demonstrations > kMaxDemonstrations)
      throw core::WorkBudgetError(
          "synthetic: " + std::to_string(static_cast<long long>(e.demonstrations)) +
          " demonstrations (subjects x repetitions x motion types), each a forward solve; at "
          "most 10000 in one set");
    core::CheckMemory(e.bytes, "the synthetic set's " + std::to_string(long(e.frames)) + " frames",
                      "lower tracker.rate or subjects.count");
  }
  if (spec.types.empty()) throw std::invalid_argument("synthetic: no motion types");
  if (static_cast<int>(spec.start_q.size()) != spec.model.dof())
    throw std::invalid_argument("synthetic: start_q has " + std::to_string(spec.start_q.size()) +
                                " joint angles, model " + spec.model.name + " has " +
                                std::to_string(spec.model.dof()));
  if (spec.time_warp < 0 || spec.time_warp >= 1)
    throw std::invalid_argument("synthetic: time_warp must lie in [0, 1)");
  if (spec.rate <= 0) throw std::invalid_argument("synthetic: rate must be > 0");
  const auto& registry = costs::CostRegistry::Builtin();
  const auto names = registry.Names();
  for (const MotionType& m : spec.types)
    for (const auto& [term, w] : m.weights)
      if (std::find(names.begin(), names.end(), term) == names.end())
        throw std::invalid_argument("synthetic: unknown cost term '" + term + "' in motion '" +
                                    m.name + "'");

  std::mt19937_64 rng(spec.seed);
  auto uniform = [&](double r) { return std::uniform_real_distribution<double>(-r, r)(rng); };
  std::normal_distribution<double> noise(0.0, spec.noise_mm);

  SyntheticSet set;
  set.joints = {spec.shoulder_joint, spec.left_shoulder_joint, spec.elbow_joint,
                spec.hand_joint};
  const double dt = 1.0 / spec.rate;
  double clock = 0.0;
  long instance = 0;
  // One frame: hand and elbow in B (m) → world (mm) with noise.
  auto emit = [&](const Placement& pl, const Point3& hand_b, const Point3& elbow_b,
                  const std::string& label) {
    const double c = std::cos(pl.psi), s = std::sin(pl.psi);
    auto world = [&](const Point3& b) {
      return Point3{1000 * (pl.shoulder[0] + c * b[0] - s * b[1]) + noise(rng),
                    1000 * (pl.shoulder[1] + s * b[0] + c * b[1]) + noise(rng),
                    1000 * (pl.shoulder[2] + b[2]) + noise(rng)};
    };
    set.poses.push_back({world({0, 0, 0}), world({0, spec.shoulder_width, 0}), world(elbow_b),
                         world(hand_b)});
    set.time.push_back(clock);
    set.labels.push_back(label);
    clock += dt;
    return instance++;
  };

  for (int subject = 0; subject < spec.subjects; ++subject) {
    const Placement pl{{spec.shoulder[0] + uniform(spec.position_spread),
                        spec.shoulder[1] + uniform(spec.position_spread), spec.shoulder[2]},
                       uniform(spec.heading_spread_deg) * M_PI / 180.0};
    std::vector<int> order;
    for (int r = 0; r < spec.repetitions; ++r)
      for (int t = 0; t < static_cast<int>(spec.types.size()); ++t) order.push_back(t);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> reps(spec.types.size(), 0);
    bool have_last = false;
    Point3 last_hand{}, last_elbow{};
    for (int type : order) {
      const MotionType& mt = spec.types[type];
      SyntheticSegment seg;
      seg.type = type;
      seg.subject = subject;
      seg.repetition = reps[type]++;
      seg.shoulder_w = pl.shoulder;
      seg.heading_deg = pl.psi * 180.0 / M_PI;
      for (double q : spec.start_q) seg.start_q.push_back(q + uniform(spec.start_spread));
      for (int a = 0; a < 3; ++a) seg.goal[a] = mt.goal[a] + uniform(spec.goal_spread);
      seg.duration = mt.duration * (1.0 + uniform(spec.duration_spread));
      seg.warp = uniform(spec.time_warp);

      formulation::ReachingSpec rs;
      rs.model = spec.model;
      for (const auto& [term, w] : mt.weights)
        rs.terms.push_back({term, registry.Defaults(term), w, {}});
      rs.start.q = seg.start_q;
      rs.goal.position = {seg.goal[0], seg.goal[1], seg.goal[2]};
      rs.duration = seg.duration;
      rs.intervals = spec.intervals;
      rs.regularization = spec.regularization;
      formulation::ReachingProblem problem(rs);
      const std::vector<double> x = solve(problem.transcription().nlp(), &seg.solver_status);
      if (x.empty())
        throw std::runtime_error("synthetic: the forward solve of motion '" + mt.name +
                                 "' (subject " + std::to_string(subject) + ") failed: " +
                                 seg.solver_status);
      const formulation::Motion motion = problem.Extract(x.data());
      const auto& hand = motion.points.at("hand");
      const auto elbow_it = motion.points.find("elbow");
      const auto& elbow = elbow_it != motion.points.end() ? elbow_it->second : hand;
      auto at = [&](const std::vector<std::vector<double>>& p, double tau) {
        return Interpolate(motion.t, p, tau);
      };
      const Point3 h0 = at(hand, 0.0), e0 = at(elbow, 0.0);
      // Return from the previous goal to this start: a minimum-jerk line in frame B.
      if (have_last) {
        const int n = static_cast<int>(std::ceil(0.8 * spec.rate));
        for (int k = 1; k <= n; ++k) {
          const double u = k / double(n), sg = u * u * u * (10 - 15 * u + 6 * u * u);
          Point3 h, e;
          for (int a = 0; a < 3; ++a) {
            h[a] = last_hand[a] + sg * (h0[a] - last_hand[a]);
            e[a] = last_elbow[a] + sg * (e0[a] - last_elbow[a]);
          }
          emit(pl, h, e, "LoweringAnObject");
        }
      }
      const int rest = static_cast<int>(std::round(spec.rest * spec.rate));
      for (int k = 0; k < rest; ++k) emit(pl, h0, e0, "ReleasingGraspOfSomething");
      // The reach, sampled at the tracker rate; the warp w keeps w(0) = 0 and w(1) = 1.
      const int frames = static_cast<int>(std::floor(seg.duration * spec.rate + 1e-9));
      for (int k = 0; k <= frames; ++k) {
        const double s = std::min(1.0, k * dt / seg.duration);
        const double tau = seg.duration * (s - seg.warp / M_PI * std::sin(M_PI * s));
        const long id = emit(pl, at(hand, tau), at(elbow, tau), "Reaching");
        if (k == 0) seg.first_instance = id;
        seg.last_instance = id;
      }
      last_hand = at(hand, seg.duration);
      last_elbow = at(elbow, seg.duration);
      for (int k = 0; k < rest; ++k) emit(pl, last_hand, last_elbow, "TakingSomething");
      have_last = true;
      set.segments.push_back(seg);
    }
  }
  return set;
}

std::vector<std::pair<std::string, std::string>> TumKitchenFiles(const SyntheticSet& set) {
  std::string poses = "instance,time";
  for (const std::string& j : set.joints) poses += "," + j + "X," + j + "Y," + j + "Z";
  poses += "\n";
  std::string labels = "instance,lefthand,righthand,trunk\n";
  char buf[64];
  for (std::size_t f = 0; f < set.time.size(); ++f) {
    std::snprintf(buf, sizeof buf, "%zu,%.4f", f, set.time[f]);
    poses += buf;
    for (const Point3& p : set.poses[f]) {
      std::snprintf(buf, sizeof buf, ",%.2f,%.2f,%.2f", p[0], p[1], p[2]);
      poses += buf;
    }
    poses += "\n";
    labels += std::to_string(f) + ",Idle," + set.labels[f] + ",StandingStill\n";
  }
  return {{"poses.csv", poses}, {"labels.csv", labels}};
}

void WriteTumKitchen(const SyntheticSet& set, const std::string& folder) {
  namespace fs = std::filesystem;
  fs::create_directories(folder);
  for (const auto& [name, text] : TumKitchenFiles(set)) WriteAtomically(fs::path(folder) / name, text);
}

}  // namespace invoc::problems
