// kitchen_diagnose: where weight recovery loses information on the synthetic kitchen generator,
// one nuisance at a time (docs/method.md, "Noisy recordings", has the measured ladder). Generates
// data/synthetic-kitchen/synth.yaml's reaches (by default 1 subject, no warp, no spread, no
// noise), identifies one reach per type (or, with `joint`, all reaches of a type together) by the
// KKT method and prints the weights, their error along and across the identifiability report's
// weak direction, and the RMSD. Arguments, any order:
//   warp | spread | noise=MM            the generator's time warp, start/goal/duration spread,
//                                       tracker noise (on every marker)
//   shoulder | loader                   read through the TUM loader at the tracker rate (shoulder)
//                                       or resampled to 50 Hz (loader) instead of the true frame
//   origin=frame|mean|median            the loader's shoulder origin (default frame)
//   ends=truth|ik|ikpos  goal=position|q  start and goal: the generator's, inverse kinematics of
//                                       the end samples (ikpos: goal as the last hand position)
//   smooth=D [norest]                   identify.smoothing degree (rest ends unless norest)
//   dist=path|time  n=N  trueT          distance, intervals, duration from the generator
//   subjects=K  joint  seed=S           more subjects, joint identification per type, noise seed
//   rate=HZ                             the tracker's frame rate (default synth.yaml's 25 Hz)
//   sens                                the hand path's RMSD per unit weight along/across d
// A diagnosis tool, not a test: CTest does not run it.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

#include "formulation/identifiability.h"
#include "formulation/identify_problem.h"
#include "formulation/joint_identify_problem.h"
#include "formulation/recording_smoothing.h"
#include "dsl/source_loader.h"
#include "models/inverse_kinematics.h"
#include "problems/synthetic.h"
#include "problems/tum_kitchen.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/ipopt_solver.h"

using namespace invoc;

namespace {
const std::vector<std::string> kTerms = {"hand_jerk", "joint_jerk", "torque_change"};

solvers::IpoptSolverOptions Opt(const char* tol) {
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = tol;
  o.ipopt["print_level"] = "0";
  o.max_iter = 500;
  return o;
}

struct Knobs {
  bool warp = false, spread = false, oracle_shoulder = true, loader = false;
  double noise = 0.0;
  std::string endpoints = "truth";  // truth | ik
  std::string goal = "position";    // position | q  (with truth endpoints)
  std::string distance = "time";
  int n = 40;
  bool sens = false;
  bool joint = false;
  int subjects = 1;
  long seed = 0;
  double rate = 0.0;  // 0: synth.yaml's
  bool true_t = false;
  int smooth = 0;
  bool rest = true;
  std::string origin = "frame";
};

Knobs Parse(int argc, char** argv) {
  Knobs k;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto val = [&](const char* key) { return a.substr(std::string(key).size()); };
    if (a == "warp") k.warp = true;
    else if (a == "spread") k.spread = true;
    else if (a == "shoulder") k.oracle_shoulder = false;
    else if (a == "loader") k.loader = true, k.oracle_shoulder = false;
    else if (a.rfind("noise=", 0) == 0) k.noise = std::atof(val("noise=").c_str());
    else if (a.rfind("ends=", 0) == 0) k.endpoints = val("ends=");
    else if (a.rfind("goal=", 0) == 0) k.goal = val("goal=");
    else if (a.rfind("dist=", 0) == 0) k.distance = val("dist=");
    else if (a == "trueT") k.true_t = true;
    else if (a == "sens") k.sens = true;
    else if (a == "joint") k.joint = true;
    else if (a.rfind("seed=", 0) == 0) k.seed = std::atol(val("seed=").c_str());
    else if (a.rfind("subjects=", 0) == 0) k.subjects = std::atoi(val("subjects=").c_str());
    else if (a == "norest") k.rest = false;
    else if (a.rfind("smooth=", 0) == 0) k.smooth = std::atoi(val("smooth=").c_str());
    else if (a.rfind("origin=", 0) == 0) k.origin = val("origin=");
    else if (a.rfind("rate=", 0) == 0) k.rate = std::atof(val("rate=").c_str());
    else if (a.rfind("n=", 0) == 0) k.n = std::atoi(val("n=").c_str());
  }
  return k;
}

}  // namespace

int main(int argc, char** argv) {
  const Knobs kn = Parse(argc, argv);
  dsl::SynthFileSpec file =
      dsl::LoadSynthFile(std::string(INVOC_SOURCE_DIR) + "/data/synthetic-kitchen/synth.yaml");
  problems::SyntheticSpec s = file.spec;
  s.subjects = kn.subjects;
  if (kn.seed) s.seed = kn.seed;
  s.noise_mm = kn.noise;
  if (kn.rate > 0) s.rate = kn.rate;
  if (!kn.warp) s.time_warp = 0.0;
  if (!kn.spread) s.start_spread = s.goal_spread = s.duration_spread = 0.0;
  const solvers::IpoptSolver fsolver(Opt("1e-10"));
  const problems::ForwardSolve solve = [&](core::Nlp& nlp, std::string* status) {
    const auto r = fsolver.Solve(nlp);
    *status = r.status;
    return r.x;
  };
  const problems::SyntheticSet set = problems::GenerateSynthetic(s, solve);
  std::vector<problems::TrackedSegment> loaded;
  if (!kn.oracle_shoulder) {
    const auto dir = std::filesystem::temp_directory_path() / ("kdiag_" + std::to_string(getpid()));
    problems::WriteTumKitchen(set, dir.string());
    problems::TumKitchenOptions o;
    o.rate = kn.loader ? 50.0 : 0.0;
    o.shoulder_origin = problems::ParseShoulderOrigin(kn.origin);
    loaded = problems::LoadTumKitchen(dir.string(), o);
    std::filesystem::remove_all(dir);
  }
  std::printf("knobs: warp %d spread %d noise %.1f shoulder %s loader %d ends %s goal %s dist %s "
              "N %d smooth %d rest %d origin %s\n",
              kn.warp, kn.spread, kn.noise, kn.oracle_shoulder ? "oracle" : "per-frame",
              kn.loader, kn.endpoints.c_str(), kn.goal.c_str(), kn.distance.c_str(), kn.n, kn.smooth, kn.rest, kn.origin.c_str());
  if (kn.sens) {
    // Hand-path sensitivity to the weights: forward solves (as the generator's) at w and at
    // w ± h·u for u the report's weak direction and the simplex direction across it.
    for (std::size_t si = 0; si < set.segments.size(); ++si) {
      const auto& g = set.segments[si];
      const auto& mt = s.types[g.type];
      std::vector<double> wt(3, 0.0);
      for (const auto& [term, v] : mt.weights)
        for (int i = 0; i < 3; ++i)
          if (kTerms[i] == term) wt[i] = v;
      auto forward = [&](const std::vector<double>& w, std::vector<double>* xout) {
        formulation::ReachingSpec rs;
        rs.model = s.model;
        const auto& reg = costs::CostRegistry::Builtin();
        for (int i = 0; i < 3; ++i) rs.terms.push_back({kTerms[i], reg.Defaults(kTerms[i]), w[i], {}});
        rs.start.q = g.start_q;
        rs.goal.position = {g.goal[0], g.goal[1], g.goal[2]};
        rs.duration = g.duration;
        rs.intervals = kn.n;
        rs.regularization = s.regularization;
        auto p = std::make_unique<formulation::ReachingProblem>(rs);
        const auto r = fsolver.Solve(p->transcription().nlp());
        *xout = r.x;
        return p;
      };
      std::vector<double> x0;
      auto p0 = forward(wt, &x0);
      const auto id = formulation::AnalyzeIdentifiability(p0->transcription().nlp(), x0, wt, kTerms);
      const formulation::Motion m0 = p0->Extract(x0.data());
      models::Recording r0;
      r0.t = m0.t;
      for (const auto& v : m0.points.at("hand")) r0.hand.push_back({v[0], v[1], v[2]});
      const auto& d = id.weak_direction;
      // across: in the simplex plane (sum 0), orthogonal to d.
      std::vector<double> e = {1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)};
      std::vector<double> c = {d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2], d[0] * e[1] - d[1] * e[0]};
      double cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      for (double& v : c) v /= cn;
      for (const char* dist : {"path", "time"}) {
        formulation::IdentifySpec is;
        is.llp = p0->spec();
        is.data = r0;
        is.distance = formulation::ParseDistance(dist);
        formulation::IdentifyProblem ip(is);
        double sens[2] = {0, 0};
        for (int dir = 0; dir < 2; ++dir) {
          const auto& u = dir == 0 ? d : c;
          double acc = 0; int cnt = 0;
          for (double h : {0.05, -0.05}) {
            std::vector<double> w = wt;
            bool ok = true;
            for (int i = 0; i < 3; ++i) { w[i] += h * u[i]; if (w[i] < 0) ok = false; }
            if (!ok) continue;
            std::vector<double> x1;
            auto p1 = forward(w, &x1);
            acc += ip.RmsdMm(p1->Extract(x1.data())) / std::abs(h);
            ++cnt;
          }
          sens[dir] = acc / cnt;
        }
        std::printf("%-9s %s: cond %.3g d (%.2f %.2f %.2f): RMSD per unit weight along d %.2f mm, "
                    "across (%.2f %.2f %.2f) %.2f mm\n", mt.name.c_str(), dist, id.condition_number,
                    d[0], d[1], d[2], sens[0], c[0], c[1], c[2], sens[1]);
      }
    }
    return 0;
  }
  std::map<int, std::vector<formulation::IdentifySpec>> by_type;
  for (std::size_t si = 0; si < set.segments.size(); ++si) {
    const problems::SyntheticSegment& g = set.segments[si];
    models::Recording rec;
    if (kn.oracle_shoulder) {
      const double psi = g.heading_deg * M_PI / 180, c = std::cos(psi), sn = std::sin(psi);
      for (long f = g.first_instance; f <= g.last_instance; ++f) {
        auto to_b = [&](const problems::Point3& pw) {
          const double vx = pw[0] / 1000 - g.shoulder_w[0], vy = pw[1] / 1000 - g.shoulder_w[1],
                       vz = pw[2] / 1000 - g.shoulder_w[2];
          return std::array<double, 3>{c * vx + sn * vy, -sn * vx + c * vy, vz};
        };
        rec.t.push_back(set.time[f] - set.time[g.first_instance]);
        rec.elbow.push_back(to_b(set.poses[f][2]));
        rec.hand.push_back(to_b(set.poses[f][3]));
      }
    } else {
      rec = loaded.at(si).recording;
      std::printf("  rest samples %zu before, %zu after\n", rec.hand_before.size(), rec.hand_after.size());
    }
    formulation::SmoothingReport sr;
    rec = formulation::SmoothRecording(rec, {kn.smooth, kn.rest}, &sr);
    formulation::IdentifySpec spec;
    formulation::ReachingSpec& l = spec.llp;
    l.model = s.model;
    const auto& reg = costs::CostRegistry::Builtin();
    for (const auto& t : kTerms) l.terms.push_back({t, reg.Defaults(t), 1.0 / 3, {}});
    l.duration = rec.t.back() - rec.t.front();
    if (kn.true_t) l.duration = g.duration;
    l.intervals = kn.n;
    l.regularization = s.regularization;
    if (kn.endpoints == "truth") {
      l.start.q = g.start_q;
      if (kn.goal == "position") {
        l.goal.position = {g.goal[0], g.goal[1], g.goal[2]};
      }
    }
    if (kn.endpoints == "ik" || kn.endpoints == "ikpos" || kn.goal == "q") {
      const models::InverseKinematics ik(s.model, {"hand", "elbow"});
      auto tg = [&](std::size_t k) {
        return std::vector<Eigen::Vector3d>{
            Eigen::Vector3d(rec.hand[k][0], rec.hand[k][1], rec.hand[k][2]),
            Eigen::Vector3d(rec.elbow[k][0], rec.elbow[k][1], rec.elbow[k][2])};
      };
      const auto first = ik.Solve(tg(0));
      models::IkOptions seeded;
      seeded.initial_guess = first.q;
      const auto last = ik.Solve(tg(rec.hand.size() - 1), seeded);
      if (kn.endpoints == "ik" || kn.endpoints == "ikpos") l.start.q = first.q;
      std::printf("  start ik - truth:");
      for (int i = 0; i < 5; ++i) std::printf(" %+.4f", first.q[i] - g.start_q[i]);
      std::printf("  (ik err %.2f mm)\n", 1e3 * first.rms_error);
      if (kn.endpoints == "ikpos")
        l.goal.position = {rec.hand.back()[0], rec.hand.back()[1], rec.hand.back()[2]};
      if (kn.endpoints == "ik" || kn.goal == "q") l.goal.q = last.q, l.goal.position.clear();
    }
    spec.data = rec;
    spec.distance = formulation::ParseDistance(kn.distance);
    if (kn.joint) {
      by_type[g.type].push_back(spec);
      continue;
    }
    formulation::IdentifyProblem problem(spec);
    const auto res = solvers::SolveBilevelKkt(
        problem.reaching().transcription().nlp(),
        [&](const std::vector<double>& x, const std::vector<double>& lam) {
          return std::static_pointer_cast<core::Nlp>(problem.BuildKkt(x, lam));
        },
        Opt("1e-8"), Opt("1e-8"));
    const auto w = problem.Weights(res.upper.x);
    const auto x = problem.LlpSolution(res.upper.x);
    const double rmsd = problem.RmsdMm(problem.reaching().Extract(x.data()));
    const auto id = formulation::AnalyzeIdentifiability(problem.reaching().transcription().nlp(), x, w,
                                                  kTerms);
    const auto& mt = s.types[g.type];
    std::vector<double> wt(3, 0.0);
    for (const auto& [term, v] : mt.weights)
      for (int i = 0; i < 3; ++i)
        if (kTerms[i] == term) wt[i] = v;
    double along = 0, l1 = 0;
    for (int i = 0; i < 3; ++i) along += (w[i] - wt[i]) * id.weak_direction[i], l1 += std::abs(w[i] - wt[i]);
    double r2 = 0;
    for (int i = 0; i < 3; ++i) r2 += std::pow(w[i] - wt[i] - along * id.weak_direction[i], 2);
    std::printf("%-9s true (%.2f %.2f %.2f) -> (%.3f %.3f %.3f) L1 %.3f along %+.3f across %.3f "
                "RMSD %.2f mm res %.2f %s  T %.3f (true %.3f)  cond %.3g d (%.2f %.2f %.2f)\n",
                mt.name.c_str(), wt[0], wt[1], wt[2], w[0], w[1], w[2], l1, along, std::sqrt(r2),
                rmsd, sr.residual_mm, res.upper.status.c_str(), l.duration, g.duration, id.condition_number,
                id.weak_direction[0], id.weak_direction[1], id.weak_direction[2]);
    std::fflush(stdout);
  }
  for (auto& [type, specs] : by_type) {
    formulation::JointIdentifyProblem jp(specs);
    const auto res = solvers::SolveBilevelKkt(
        jp.llp(),
        [&](const std::vector<double>& x, const std::vector<double>& lam) {
          return std::static_pointer_cast<core::Nlp>(jp.BuildKkt(x, lam));
        },
        Opt("1e-8"), Opt("1e-8"));
    const auto w = jp.Weights(res.upper.x);
    const auto x = jp.LlpSolution(res.upper.x);
    const auto id = formulation::AnalyzeIdentifiability(jp.llp(), x, w, kTerms);
    double rmsd2 = 0;
    for (int j = 0; j < jp.size(); ++j) {
      const auto xj = jp.MemberSolution(j, x);
      rmsd2 += std::pow(jp.member(j).RmsdMm(jp.member(j).reaching().Extract(xj.data())), 2);
    }
    const auto& mt = s.types[type];
    std::vector<double> wt(3, 0.0);
    for (const auto& [term, v] : mt.weights)
      for (int i = 0; i < 3; ++i)
        if (kTerms[i] == term) wt[i] = v;
    double along = 0, l1 = 0;
    for (int i = 0; i < 3; ++i) along += (w[i] - wt[i]) * id.weak_direction[i], l1 += std::abs(w[i] - wt[i]);
    double r2 = 0;
    for (int i = 0; i < 3; ++i) r2 += std::pow(w[i] - wt[i] - along * id.weak_direction[i], 2);
    std::printf("JOINT %-9s x%d true (%.2f %.2f %.2f) -> (%.3f %.3f %.3f) L1 %.3f along %+.3f across %.3f "
                "RMSD %.2f mm %s cond %.3g d (%.2f %.2f %.2f)\n", mt.name.c_str(), jp.size(),
                wt[0], wt[1], wt[2], w[0], w[1], w[2], l1, along, std::sqrt(r2),
                std::sqrt(rmsd2 / jp.size()), res.upper.status.c_str(), id.condition_number,
                id.weak_direction[0], id.weak_direction[1], id.weak_direction[2]);
  }
  return 0;
}
