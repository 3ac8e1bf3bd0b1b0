// invoc pipeline end to end on data/synthetic-kitchen (examples/kitchen-pipeline.yaml): the
// tracking source is clustered into the 3 motion types and every cluster is identified from all
// its members jointly. Checks the structure of the outputs, that every identification converged,
// and the recovered weights against the hidden ones with tolerances derived from the hand path's
// sensitivity to the weights and the tracker noise (below, and docs/method.md, "Noisy
// recordings"). And a bad pipeline file gives FILE:LINE:COL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "formulation/identifiability.h"
#include "formulation/identify_problem.h"
#include "dsl/source_loader.h"
#include "solvers/ipopt_solver.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = invoc::testing::kSourceDir;

using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::Slurp;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("invoc_pipeline_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The kitchen example, run once for the tests below.
class KitchenPipeline : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("kitchen"));
    run_ = new CliRun(Invoc("pipeline \"" + kSource + "/examples/kitchen-pipeline.yaml\" --out \"" +
                                (*dir_ / "out").string() + "\"",
                            *dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
  }
  static fs::path* dir_;
  static CliRun* run_;
};
fs::path* KitchenPipeline::dir_ = nullptr;
CliRun* KitchenPipeline::run_ = nullptr;

TEST_F(KitchenPipeline, ClustersAndIdentifiesEveryCluster) {
  const fs::path out = *dir_ / "out";
  const CliRun& r = *run_;
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const char* f : {"clusters.csv", "result.json", "summary.md"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;

  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(j["command"], "pipeline");
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["method"], "kmedoids");
  ASSERT_EQ(j["k"], 3);
  ASSERT_EQ(j["clusters"].size(), 3u);
  const std::set<std::string> terms = {"hand_jerk", "joint_jerk", "torque_change"};
  int members = 0;
  std::set<std::string> types;
  for (const auto& c : j["clusters"]) {
    const std::string folder = c["folder"];
    for (const char* f : {"result.json", "trajectory.csv", "paths.svg", "single_terms.svg"})
      EXPECT_TRUE(fs::is_regular_file(out / folder / f)) << folder << "/" << f;
    EXPECT_EQ(c["status"], "solved") << folder;
    EXPECT_TRUE(c["converged"].get<bool>()) << folder;
    EXPECT_TRUE(c["representative"].is_string());
    EXPECT_GT(c["rmsd_mm"].get<double>(), 0.0);
    members += c["size"].get<int>();
    double sum = 0.0;
    for (const auto& t : terms) {
      ASSERT_TRUE(c["weights"].contains(t)) << folder << " " << t;
      const double w = c["weights"][t];
      EXPECT_GE(w, -1e-6);
      sum += w;
      EXPECT_TRUE(c["true_weights"].contains(t)) << folder << " " << t;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << folder;
    EXPECT_TRUE(c["l1_error"].is_number()) << folder;
    types.insert(c["type"].get<std::string>());
    // The cluster's own folder holds the identify result of its representative.
    const nlohmann::json id = nlohmann::json::parse(Slurp(out / folder / "result.json"));
    EXPECT_EQ(id["status"], c["status"]);
    EXPECT_DOUBLE_EQ(id["rmsd_mm"].get<double>(), c["rmsd_mm"].get<double>());
  }
  EXPECT_EQ(members, j["trajectories"].get<int>());
  EXPECT_EQ(types.size(), 3u) << "each cluster's majority type differs";

  const std::string csv = Slurp(out / "clusters.csv");
  EXPECT_EQ(csv.rfind("trajectory,cluster\n", 0), 0u);
  const std::string md = Slurp(out / "summary.md");
  EXPECT_NE(md.find("| cluster | size | representative | weights |"), std::string::npos) << md;
  EXPECT_NE(md.find("L1 error"), std::string::npos);
}

/// How far the hand path moves per unit of weight, at the hidden weights w of one motion type on
/// its nominal task (synth.yaml: q̄_start, the type's goal and duration, the generator's N and
/// ε): forward optima at w ± h·u (h = 0.05, the sides that stay in the simplex) compared with the
/// optimum at w by the path distance, for u = d (the identifiability report's weakest direction
/// at w) and u = c (the simplex direction across d). Computed from forward solves only — not
/// from anything the pipeline identified.
struct Sensitivity {
  std::vector<double> d, c;
  double along_mm = 0.0, across_mm = 0.0;  ///< RMSD (mm) per unit weight along d and along c
};

Sensitivity HandPathSensitivity(const invoc::problems::SyntheticSpec& s,
                                const invoc::problems::MotionType& type,
                                const std::vector<std::string>& terms,
                                const std::vector<double>& w) {
  using namespace invoc;
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  const solvers::IpoptSolver solver(o);
  auto forward = [&](const std::vector<double>& wk, std::vector<double>* x) {
    formulation::ReachingSpec rs;
    rs.model = s.model;
    for (std::size_t i = 0; i < terms.size(); ++i)
      rs.terms.push_back({terms[i], costs::CostRegistry::Builtin().Defaults(terms[i]), wk[i], {}});
    rs.start.q = s.start_q;
    rs.goal.position = {type.goal[0], type.goal[1], type.goal[2]};
    rs.duration = type.duration;
    rs.intervals = s.intervals;
    rs.regularization = s.regularization;
    auto p = std::make_unique<formulation::ReachingProblem>(rs);
    const solvers::SolveReport r = solver.Solve(p->transcription().nlp());
    EXPECT_TRUE(r.solved()) << type.name << ": " << r.Summary();
    *x = r.x;
    return p;
  };
  std::vector<double> x0;
  auto p0 = forward(w, &x0);
  const auto report = formulation::AnalyzeIdentifiability(p0->transcription().nlp(), x0, w, terms);
  Sensitivity out;
  out.d = report.weak_direction;
  // c = d × (1, 1, 1)/√3: in the simplex plane, orthogonal to d.
  const double r3 = 1.0 / std::sqrt(3.0);
  out.c = {(out.d[1] - out.d[2]) * r3, (out.d[2] - out.d[0]) * r3, (out.d[0] - out.d[1]) * r3};
  const double cn = std::sqrt(out.c[0] * out.c[0] + out.c[1] * out.c[1] + out.c[2] * out.c[2]);
  for (double& v : out.c) v /= cn;
  const formulation::Motion m0 = p0->Extract(x0.data());
  formulation::IdentifySpec is;
  is.llp = p0->spec();
  for (const auto& v : m0.points.at("hand")) is.data.hand.push_back({v[0], v[1], v[2]});
  is.data.t = m0.t;
  is.distance = formulation::Distance::kPath;
  const formulation::IdentifyProblem distance(is);
  for (int dir = 0; dir < 2; ++dir) {
    const std::vector<double>& u = dir == 0 ? out.d : out.c;
    double sum = 0.0;
    int sides = 0;
    for (double h : {0.05, -0.05}) {
      std::vector<double> wk = w;
      bool inside = true;
      for (std::size_t i = 0; i < wk.size(); ++i) inside = (wk[i] += h * u[i]) >= 0 && inside;
      if (!inside) continue;
      std::vector<double> x1;
      auto p1 = forward(wk, &x1);
      sum += distance.RmsdMm(p1->Extract(x1.data())) / 0.05;
      ++sides;
    }
    (dir == 0 ? out.along_mm : out.across_mm) = sides ? sum / sides : 0.0;
  }
  return out;
}

// The weights of one cluster against its type's hidden weights, split along the weak direction
// d and across it (c), beside the errors least squares from the data could reach: Σn samples of
// white noise σ per coordinate determine a weight direction u to σ_u = σ / (s_u √Σn), s_u the
// RMSD per unit weight along u (HandPathSensitivity; Σn the members' tracker frames — resampling
// to the pipeline's rate adds no information).
struct ClusterError {
  std::string type;
  double along = 0.0, across = 0.0;  ///< |ŵ − w| along d (signed) and across d
  double sigma_d = 0.0, sigma_c = 0.0;
  double rmsd_mm = 0.0, noise_mm = 0.0;  ///< the cluster's RMSD, the set's tracker σ
};

/// For every cluster of a pipeline's result.json (out/result.json) on a synthetic set `set` (its
/// synth.yaml and ground_truth.json): the errors and their noise limits, printed.
std::vector<ClusterError> WeightErrors(const fs::path& out, const fs::path& set) {
  std::vector<ClusterError> errors;
  const nlohmann::json j = nlohmann::json::parse(Slurp(out / "result.json"));
  const nlohmann::json truth = nlohmann::json::parse(Slurp(set / "ground_truth.json"));
  const invoc::dsl::SynthFileSpec synth = invoc::dsl::LoadSynthFile((set / "synth.yaml").string());
  const double sigma = truth["noise_mm"].get<double>();
  std::map<std::string, int> frames;  // segment name → tracker frames
  for (const auto& g : truth["segments"])
    frames[g["name"].get<std::string>()] =
        g["last_instance"].get<int>() - g["first_instance"].get<int>() + 1;
  const std::vector<std::string> terms = j["terms"].get<std::vector<std::string>>();
  EXPECT_EQ(j["identify_from"], "members");
  for (const auto& c : j["clusters"]) {
    ClusterError e;
    e.type = c["type"];
    const invoc::problems::MotionType* mt = nullptr;
    for (const auto& t : synth.spec.types)
      if (t.name == e.type) mt = &t;
    EXPECT_NE(mt, nullptr) << e.type;
    if (!mt) continue;
    std::vector<double> w, wh;
    for (const auto& t : terms) {
      w.push_back(c["true_weights"][t].get<double>());
      wh.push_back(c["weights"][t].get<double>());
    }
    int n = 0;
    for (const auto& m : c["members"]) n += frames.at(m.get<std::string>());
    const Sensitivity s = HandPathSensitivity(synth.spec, *mt, terms, w);
    double across2 = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) e.along += (wh[i] - w[i]) * s.d[i];
    for (std::size_t i = 0; i < w.size(); ++i)
      across2 += std::pow(wh[i] - w[i] - e.along * s.d[i], 2);
    e.across = std::sqrt(across2);
    e.sigma_d = sigma / (s.along_mm * std::sqrt(n));
    e.sigma_c = sigma / (s.across_mm * std::sqrt(n));
    e.rmsd_mm = c["rmsd_mm"].get<double>();
    e.noise_mm = sigma;
    std::printf("%-9s hidden (%.2f %.2f %.2f) identified (%.3f %.3f %.3f), RMSD %.2f mm; d (%.2f "
                "%.2f %.2f): s_d %.2f mm, s_c %.2f mm, n %d -> sigma_d %.3f, sigma_c %.4f; error "
                "along d %+.3f, across %.4f\n",
                e.type.c_str(), w[0], w[1], w[2], wh[0], wh[1], wh[2], e.rmsd_mm, s.d[0], s.d[1],
                s.d[2], s.along_mm, s.across_mm, n, e.sigma_d, e.sigma_c, e.along, e.across);
    errors.push_back(e);
  }
  return errors;
}

// data/synthetic-kitchen (σ = 2 mm, 25 Hz, 4 reaches per type). Measured:
//   cupboard  s_d 1.5 mm, s_c 29 mm,  Σn 119  →  σ_d 0.12, σ_c 0.006
//   table     s_d 0.36 mm, s_c 6.9 mm, Σn 88  →  σ_d 0.59, σ_c 0.031
//   drawer    s_d 2.7 mm, s_c 2.3 mm, Σn 103  →  σ_d 0.07, σ_c 0.087
// so along d the 2 mm data cannot fix the weights (table: ±4σ_d spans the simplex), across d they
// can. Beyond the noise of the path itself, start and goal postures come from inverse kinematics
// of the (smoothed) noisy hand and elbow, off by ≈ 0.01 rad per joint; over four noise seeds of
// this set (tests/problems/kitchen_diagnose.cc, docs/method.md) that moved the estimates by up to
// 0.7 along d and 0.015 across d beyond 4σ_c. Tolerances: across ≤ 4σ_c + 0.02, along ≤ 4σ_d +
// 0.5 (loose on purpose: the weak direction is not identifiable from 2 mm data; the test
// SupportedKitchenPipeline below is the one where it is). And the RMSD of every cluster is below
// σ√3 = 3.5 mm, the RMS 3-D error of one raw sample: the motion fits the smoothed reach, not the
// noise (it was 9–12 mm before smoothing and the shoulder-origin fix).
TEST_F(KitchenPipeline, RecoversEveryTypesWeightsAcrossTheWeakDirection) {
  ASSERT_EQ(run_->status, 0) << run_->out << run_->err;
  const auto errors = WeightErrors(*dir_ / "out", kSource + "/data/synthetic-kitchen");
  ASSERT_EQ(errors.size(), 3u);
  for (const ClusterError& e : errors) {
    EXPECT_LT(e.across, 4 * e.sigma_c + 0.02) << e.type;
    EXPECT_LT(std::abs(e.along), 4 * e.sigma_d + 0.5) << e.type;
    EXPECT_LT(e.rmsd_mm, e.noise_mm * std::sqrt(3.0)) << e.type;
  }
}

/// A second synthetic set, generated here, where the data do support identifying the weights
/// along d: data/synthetic-kitchen's generator (types, subjects, spreads, time warp, seed) with
/// the tracker at 50 Hz and 0.2 mm noise instead of 25 Hz and 2 mm — σ/√Σn ten times smaller
/// per unit of hand-path sensitivity. The pipeline runs on it with the shipped identify problem
/// (examples/kitchen-identify.yaml) and the kitchen example's tracking options.
class SupportedKitchenPipeline : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("supported"));
    const fs::path set = *dir_ / "set";
    fs::create_directories(set);
    std::ofstream(set / "synth.yaml")
        << "model: human-arm\nseed: 2011\nintervals: 40\n"
           "tracker:\n  rate: 50\n  noise_mm: 0.2\n"
           "  joints: { hand: HAR, elbow: UAR, shoulder: SBR, left_shoulder: SBL }\n"
           "subjects:\n  count: 4\n  repetitions: 1\n  start_q: [0.3, 0.2, 0.0, 1.4, 0.0]\n"
           "  start_spread: 0.05\n  goal_spread: 0.03\n  duration_spread: 0.1\n"
           "  time_warp: 0.3\n  rest: 0.4\n  shoulder: [1.5, 2.0, 1.4]\n"
           "  position_spread: 0.4\n  heading_spread: 180\n"
           "motions:\n"
           "  cupboard: { goal: [0.30, -0.10, 0.30], duration: 1.1,\n"
           "              weights: { hand_jerk: 0.6, joint_jerk: 0.3, torque_change: 0.1 } }\n"
           "  table: { goal: [0.45, -0.10, -0.10], duration: 0.9,\n"
           "           weights: { hand_jerk: 0.2, joint_jerk: 0.2, torque_change: 0.6 } }\n"
           "  drawer: { goal: [0.30, -0.20, -0.35], duration: 1.0,\n"
           "            weights: { hand_jerk: 0.1, joint_jerk: 0.7, torque_change: 0.2 } }\n"
           "solver: { max_iter: 500, ipopt: { tol: 1.0e-8 } }\n";
    std::ofstream(*dir_ / "pipeline.yaml")
        << "source:\n  tracking: { format: tum-kitchen, folder: set, segmentation: labels, "
           "rate: 50,\n              shoulder_origin: median, rest_window: 0.2 }\n"
           "cluster: { k: 3, method: kmedoids, window: 20 }\n"
           "problem: \"" << kSource << "/examples/kitchen-identify.yaml\"\n"
           "ground_truth: set/ground_truth.json\nidentify_from: members\n";
    fs::create_directories(*dir_ / "synth");
    fs::create_directories(*dir_ / "pipeline");
    synth_ = new CliRun(Invoc("synth \"" + (set / "synth.yaml").string() + "\" --out \"" +
                                  set.string() + "\"",
                              *dir_ / "synth"));
    run_ = new CliRun(Invoc("pipeline \"" + (*dir_ / "pipeline.yaml").string() + "\" --out \"" +
                                (*dir_ / "out").string() + "\"",
                            *dir_ / "pipeline"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete synth_;
    delete run_;
  }
  static fs::path* dir_;
  static CliRun *synth_, *run_;
};
fs::path* SupportedKitchenPipeline::dir_ = nullptr;
CliRun* SupportedKitchenPipeline::synth_ = nullptr;
CliRun* SupportedKitchenPipeline::run_ = nullptr;

// Measured on this set (seed 2011; printed by WeightErrors):
//   cupboard  s_d 1.49 mm, s_c 28.9 mm, Σn 216  →  σ_d 0.009, σ_c 0.0005
//   table     s_d 0.36 mm, s_c 6.91 mm, Σn 180  →  σ_d 0.041, σ_c 0.0022
//   drawer    s_d 2.68 mm, s_c 2.27 mm, Σn 200  →  σ_d 0.005, σ_c 0.0062
// so σ_d ≤ 0.05 for every type (asserted: the set is the demonstration only if it holds).
// Tolerance along d: 4σ_d + kBiasAlong + kEndpointsAlong, across: 4σ_c + kBiasAcross +
// kEndpointsAcross, with (tests/problems/kitchen_diagnose.cc `warp spread loader origin=median
// smooth=10 dist=path n=20 subjects=4 joint rate=50`, docs/method.md "Noisy recordings"):
//  - kBias: the error without noise (noise=0, seeds 2011 and 1, true or IK endpoints) — the
//    identification's N = 20 against the generator's N = 40, the smoothing, the time warp:
//    ≤ 0.010 along d, ≤ 0.004 across.
//  - kEndpoints: start and goal postures from inverse kinematics of the noisy end samples
//    instead of the generator's (ends=ik against ends=truth, noise=0.2, seeds 2011, 1, 2, 3): the
//    estimates moved by ≤ 0.034 along d (cupboard 0.027, table 0.034, drawer 0.030) and ≤ 0.012
//    across.
// Over seeds 1–6 and 2011 of this set through `invoc pipeline` the largest |error| / tolerance
// was 0.62 along d (cupboard, seed 1: +0.050 against 0.081) and 0.44 across (drawer, seed 2011:
// 0.018 against 0.042).
// NB for cupboard and drawer the seed spread along d (RMS 0.023 and 0.021) is 2.5–4× σ_d, also
// with the generator's endpoints and its exact shoulder frame: the white-noise limit
// underestimates those two types' error; kEndpoints covers the gap on these seeds.
constexpr double kBiasAlong = 0.01, kBiasAcross = 0.005;
constexpr double kEndpointsAlong = 0.035, kEndpointsAcross = 0.012;
TEST_F(SupportedKitchenPipeline, RecoversEveryTypesWeightsAlongAndAcrossTheWeakDirection) {
  ASSERT_EQ(synth_->status, 0) << synth_->out << synth_->err;
  ASSERT_EQ(run_->status, 0) << run_->out << run_->err;
  const auto errors = WeightErrors(*dir_ / "out", *dir_ / "set");
  ASSERT_EQ(errors.size(), 3u);
  std::set<std::string> types;
  for (const ClusterError& e : errors) {
    types.insert(e.type);
    EXPECT_LE(e.sigma_d, 0.05) << e.type << ": the set should support identification along d";
    EXPECT_LT(std::abs(e.along), 4 * e.sigma_d + kBiasAlong + kEndpointsAlong) << e.type;
    EXPECT_LT(e.across, 4 * e.sigma_c + kBiasAcross + kEndpointsAcross) << e.type;
    EXPECT_LT(e.rmsd_mm, e.noise_mm * std::sqrt(3.0)) << e.type;
  }
  EXPECT_EQ(types.size(), 3u) << "each cluster's majority type differs";
}

// Clusters that do not converge (issue 9): with `--max-iter 3` every cluster's KKT solve stops at
// its limit. Each is recorded with its status and the last iterate's files, the clusters after a
// failed one are still identified, the summary says so, and the exit status is 1.
TEST(PipelineCli, ClustersThatStopAtTheLimitAreRecordedAndTheOthersGoOn) {
  const fs::path dir = TempDir("limit");
  const CliRun r = Invoc("pipeline \"" + kSource + "/examples/kitchen-pipeline.yaml\" --out \"" +
                             (dir / "out").string() + "\" --max-iter 3",
                         dir);
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "out/result.json"));
  EXPECT_EQ(j["status"], "not_converged");
  ASSERT_EQ(j["clusters"].size(), 3u);
  const std::string md = Slurp(dir / "out/summary.md");
  for (const nlohmann::json& c : j["clusters"]) {
    EXPECT_EQ(c["status"], "maximum_iterations") << c.dump();
    EXPECT_EQ(c["converged"], false);
    EXPECT_EQ(c["iterations"], 3);
    const fs::path folder = dir / "out" / c["folder"].get<std::string>();
    const nlohmann::json id = nlohmann::json::parse(Slurp(folder / "result.json"));
    EXPECT_EQ(id["status"], "maximum_iterations");
    EXPECT_EQ(id["point"], "last_iterate");
    for (const char* f : {"trajectory.csv", "paths.svg", "single_terms.svg"})
      EXPECT_TRUE(fs::file_size(folder / f) > 0) << folder / f;
  }
  EXPECT_NE(md.find("maximum_iterations"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(PipelineCli, BadFileGivesFileLineColumn) {
  const fs::path dir = TempDir("bad");
  const fs::path file = dir / "p.yaml";
  std::ofstream(file) << "source:\n  tracking: { format: tum-kitchen, folder: \"" << kSource
                      << "/data/synthetic-kitchen\" }\ncluster: { k: 3 }\nproblme: x.yaml\n";
  const CliRun r = Invoc("pipeline \"" + file.string() + "\" --out \"" + (dir / "o").string() + "\"",
                         dir);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("p.yaml:4:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'problem'"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// The new keys' errors are located: identify_from in the pipeline file, identify.smoothing in
// the problem file, shoulder_origin in the tracking source.
TEST(PipelineCli, BadIdentifyFromSmoothingAndShoulderOriginAreLocated) {
  const fs::path dir = TempDir("badkeys");
  const std::string folder = kSource + "/data/synthetic-kitchen";
  std::ofstream(dir / "bad-smoothing.yaml")
      << "model: human-arm\ndiscretization: { intervals: 10 }\ncosts: [hand_jerk, joint_jerk]\n"
         "identify:\n  smoothing: 3\n";
  std::ofstream(dir / "ok.yaml")
      << "model: human-arm\ndiscretization: { intervals: 10 }\ncosts: [hand_jerk, joint_jerk]\n";
  std::ofstream(dir / "p1.yaml") << "source:\n  tracking: { folder: \"" << folder
                                 << "\" }\ncluster: { k: 3 }\nproblem: ok.yaml\nidentify_from: all\n";
  std::ofstream(dir / "p2.yaml") << "source:\n  tracking: { folder: \"" << folder
                                 << "\" }\ncluster: { k: 3 }\nproblem: bad-smoothing.yaml\n";
  std::ofstream(dir / "p3.yaml") << "source:\n  tracking: { folder: \"" << folder
                                 << "\", shoulder_origin: per_frame }\ncluster: { k: 3 }\n"
                                    "problem: ok.yaml\n";
  const CliRun r1 = Invoc("pipeline \"" + (dir / "p1.yaml").string() + "\"", dir);
  EXPECT_EQ(r1.status, 2) << r1.err;
  EXPECT_NE(r1.err.find("p1.yaml:5:16: identify_from: expected members or medoid"),
            std::string::npos)
      << r1.err;
  const CliRun r2 = Invoc("pipeline \"" + (dir / "p2.yaml").string() + "\"", dir);
  EXPECT_EQ(r2.status, 2) << r2.err;
  EXPECT_NE(r2.err.find("bad-smoothing.yaml:5:14: identify.smoothing: must be 0 (none) or in 5..30"),
            std::string::npos)
      << r2.err;
  const CliRun r3 = Invoc("pipeline \"" + (dir / "p3.yaml").string() + "\"", dir);
  EXPECT_EQ(r3.status, 2) << r3.err;
  EXPECT_NE(r3.err.find("p3.yaml:2:"), std::string::npos) << r3.err;
  EXPECT_NE(r3.err.find("shoulder_origin"), std::string::npos) << r3.err;
  fs::remove_all(dir);
}

}  // namespace
