// The transcription schemes' convergence on the one forward problem with a closed form (issue 16):
// minimum hand jerk, ∫ ‖d³p/dt³‖² dt with the hand at rest at both ends, is the Flash–Hogan
// straight line p(t) = p₀ + (p_T − p₀)(10s³ − 15s⁴ + 6s⁵), s = t/T, whenever the arm can follow
// it, and its optimal value is 720 ‖p_T − p₀‖² / T⁵ (per coordinate ∫ (D σ‴/T³)² T ds with
// ∫₀¹ (60 − 360s + 360s²)² ds = 720). For each arm (planar 2-link between two postures, human
// arm to a hand goal), scheme and N = 10…160 the program prints
//   dev_mm   max over the nodes of the hand's distance from that line (between the computed end
//            points, at the node times),
//   J/J*     the scheme's own quadrature of ∫ ‖p‴‖² over 720 D²/T⁵ (> 1 when the discrete
//            optimum is a feasible-looking motion; < 1 means the discretisation is exploited),
//   order    log2(dev(N/2)/dev(N)), the observed order of the deviation,
//   D_mm     the hand's displacement ‖p_T − p₀‖ (a one-step time shift of the whole motion
//            would deviate by the peak speed times h, 1.875 D/N).
// The human arm needs the regularisation ε ∫ ‖q⃛‖²/ref for its joint null space: the toolkit's
// default ε = 1e-4 unless --epsilon says otherwise (its bias on the deviation is ~0.01 mm); the
// planar arm has none (2 joints, 2-D hand).
//
//   ./build/bench/scheme_convergence_benchmark [--max-n 160] [--arm planar|human] [--scheme S]
//                                              [--epsilon E]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "formulation/reaching_problem.h"
#include "solvers/ipopt_solver.h"

namespace {

using invoc::formulation::ReachingProblem;
using invoc::formulation::ReachingSpec;

ReachingSpec Spec(const std::string& arm, int n, invoc::core::Scheme scheme, double epsilon) {
  ReachingSpec s;
  invoc::formulation::TermChoice hand{
      "hand_jerk", invoc::costs::CostRegistry::Builtin().Defaults("hand_jerk"), 1.0, {}};
  s.terms = {hand};
  s.intervals = n;
  s.scheme = scheme;
  s.joint_bounds = false;
  s.velocity_bounds = false;
  if (arm == "planar") {
    s.model = invoc::dsl::LoadModel("planar-2link");
    s.regularization = 0.0;
    s.start.q = {0.3, 1.9};
    s.goal.q = {0.9, 1.2};
    s.duration = 1.0;
  } else {
    s.model = invoc::dsl::LoadModel("human-arm");
    s.regularization = epsilon;
    s.start.q = {0.3, 0.2, 0.0, 1.4, 0.0};
    s.goal.position = {0.40, -0.16, -0.05};
    s.duration = 0.9;
  }
  return s;
}

struct Point {
  double dev_mm = NAN, ratio = NAN, distance_mm = NAN;
  int iterations = 0;
  std::string status;
};

Point Run(const std::string& arm, int n, invoc::core::Scheme scheme, double epsilon) {
  ReachingProblem p(Spec(arm, n, scheme, epsilon));
  invoc::solvers::IpoptSolverOptions opts;
  opts.ipopt["tol"] = "1e-10";
  opts.max_iter = 1000;
  const auto r = invoc::solvers::IpoptSolver(opts).Solve(p.transcription().nlp());
  Point out;
  out.status = r.status;
  out.iterations = r.iterations;
  if (r.x.empty()) return out;
  const auto m = p.Extract(r.x.data());
  const auto& hand = m.points.at("hand");
  const double T = m.t.back();
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) d2 += std::pow(hand.back()[a] - hand.front()[a], 2);
  const double optimum = 720.0 * d2 / std::pow(T, 5);
  double worst = 0.0;
  for (std::size_t k = 0; k < m.t.size(); ++k) {
    const double s = m.t[k] / T;
    const double sigma = s * s * s * (10 - 15 * s + 6 * s * s);
    double e2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double ref = hand.front()[a] + (hand.back()[a] - hand.front()[a]) * sigma;
      e2 += std::pow(hand[k][a] - ref, 2);
    }
    worst = std::max(worst, std::sqrt(e2));
  }
  out.dev_mm = 1e3 * worst;
  out.distance_mm = 1e3 * std::sqrt(d2);
  out.ratio = p.NormalizedTermValues(r.x.data())[0] * p.references()[0] / optimum;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int max_n = 160;
  double epsilon = 1e-4;
  std::vector<std::string> arms = {"planar", "human"};
  std::vector<invoc::core::Scheme> schemes = {invoc::core::Scheme::kTrapezoidal,
                                              invoc::core::Scheme::kEuler,
                                              invoc::core::Scheme::kHermiteSimpson};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max-n")) {
      max_n = std::atoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--epsilon")) {
      epsilon = std::atof(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--arm")) {
      arms = {argv[i + 1]};
    } else if (!std::strcmp(argv[i], "--scheme")) {
      schemes = {invoc::core::ParseScheme(argv[i + 1])};
    } else {
      std::fprintf(stderr, "usage: %s [--max-n N] [--arm planar|human] [--scheme S] [--epsilon E]\n", argv[0]);
      return 2;
    }
  }
  for (const std::string& arm : arms) {
    std::printf("\n%s arm: minimum hand jerk against Flash-Hogan (epsilon %g)\n", arm.c_str(),
                arm == "planar" ? 0.0 : epsilon);
    std::printf("%-16s %5s %10s %7s %10s %8s %6s  %s\n", "scheme", "N", "dev_mm", "order",
                "J/J*", "D_mm", "iter", "status");
    for (invoc::core::Scheme scheme : schemes) {
      double previous = NAN;
      for (int n = 10; n <= max_n; n *= 2) {
        const Point pt = Run(arm, n, scheme, epsilon);
        const double order = std::log2(previous / pt.dev_mm);
        std::printf("%-16s %5d %10.4f %7.2f %10.6f %8.2f %6d  %s\n",
                    invoc::core::SchemeName(scheme), n, pt.dev_mm, order, pt.ratio,
                    pt.distance_mm, pt.iterations, pt.status.c_str());
        std::fflush(stdout);
        previous = pt.dev_mm;
      }
    }
  }
  return 0;
}
