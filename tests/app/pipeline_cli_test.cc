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

#include <nlohmann/json.hpp>

#include "costs/identifiability.h"
#include "costs/identify_problem.h"
#include "dsl/source_loader.h"
#include "solvers/ipopt_solver.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = INVOC_SOURCE_DIR;

struct CliRun {
  int status = -1;
  std::string out, err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliRun Invoc(const std::string& args, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("\"") + INVOC_EXE + "\" " + args + " >\"" + out.string() +
                          "\" 2>\"" + err.string() + "\"";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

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
    costs::ReachingSpec rs;
    rs.model = s.model;
    for (std::size_t i = 0; i < terms.size(); ++i)
      rs.terms.push_back({terms[i], costs::CostRegistry::Builtin().Defaults(terms[i]), wk[i], {}});
    rs.start.q = s.start_q;
    rs.goal.position = {type.goal[0], type.goal[1], type.goal[2]};
    rs.duration = type.duration;
    rs.intervals = s.intervals;
    rs.regularization = s.regularization;
    auto p = std::make_unique<costs::ReachingProblem>(rs);
    const solvers::SolveReport r = solver.Solve(p->transcription().nlp());
    EXPECT_TRUE(r.solved()) << type.name << ": " << r.Summary();
    *x = r.x;
    return p;
  };
  std::vector<double> x0;
  auto p0 = forward(w, &x0);
  const auto report = costs::AnalyzeIdentifiability(p0->transcription().nlp(), x0, w, terms);
  Sensitivity out;
  out.d = report.weak_direction;
  // c = d × (1, 1, 1)/√3: in the simplex plane, orthogonal to d.
  const double r3 = 1.0 / std::sqrt(3.0);
  out.c = {(out.d[1] - out.d[2]) * r3, (out.d[2] - out.d[0]) * r3, (out.d[0] - out.d[1]) * r3};
  const double cn = std::sqrt(out.c[0] * out.c[0] + out.c[1] * out.c[1] + out.c[2] * out.c[2]);
  for (double& v : out.c) v /= cn;
  const costs::Motion m0 = p0->Extract(x0.data());
  costs::IdentifySpec is;
  is.llp = p0->spec();
  for (const auto& v : m0.points.at("hand")) is.data.hand.push_back({v[0], v[1], v[2]});
  is.data.t = m0.t;
  is.distance = costs::Distance::kPath;
  const costs::IdentifyProblem distance(is);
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

// The weights of every cluster against its type's hidden weights. Least squares from Σn samples
// of white noise σ per coordinate determines a weight direction u to σ_u = σ / (s_u √Σn), s_u the
// RMSD per unit weight along u (HandPathSensitivity; Σn the members' tracker frames, 25 Hz — the
// 50 Hz resampling adds no information). Measured on this set (σ = 2 mm):
//   cupboard  s_d 1.5 mm, s_c 29 mm,  Σn 119  →  σ_d 0.12, σ_c 0.006
//   table     s_d 0.36 mm, s_c 6.9 mm, Σn 88  →  σ_d 0.59, σ_c 0.031
//   drawer    s_d 2.7 mm, s_c 2.3 mm, Σn 103  →  σ_d 0.07, σ_c 0.087
// so along d the 2 mm data cannot fix the weights (table: ±4σ_d spans the simplex), across d they
// can. Beyond the noise of the path itself, start and goal postures come from inverse kinematics
// of the (smoothed) noisy hand and elbow, off by ≈ 0.01 rad per joint; over four noise seeds of
// this set (tests/problems/kitchen_diagnose.cc, docs/method.md) that moved the estimates by up to
// 0.7 along d and 0.015 across d beyond 4σ_c. Tolerances: across ≤ 4σ_c + 0.02, along ≤ 4σ_d +
// 0.5 (loose on purpose: the weak direction is not identifiable from 2 mm data). And the RMSD of
// every cluster is below σ√3 = 3.5 mm, the RMS 3-D error of one raw sample: the motion fits the
// smoothed reach, not the noise (it was 9–12 mm before smoothing and the shoulder-origin fix).
TEST_F(KitchenPipeline, RecoversEveryTypesWeightsAcrossTheWeakDirection) {
  ASSERT_EQ(run_->status, 0) << run_->out << run_->err;
  const nlohmann::json j = nlohmann::json::parse(Slurp(*dir_ / "out" / "result.json"));
  const nlohmann::json truth =
      nlohmann::json::parse(Slurp(kSource + "/data/synthetic-kitchen/ground_truth.json"));
  const invoc::dsl::SynthFileSpec synth =
      invoc::dsl::LoadSynthFile(kSource + "/data/synthetic-kitchen/synth.yaml");
  const double sigma = truth["noise_mm"].get<double>();
  std::map<std::string, int> frames;  // segment name → tracker frames
  for (const auto& g : truth["segments"])
    frames[g["name"].get<std::string>()] =
        g["last_instance"].get<int>() - g["first_instance"].get<int>() + 1;
  const std::vector<std::string> terms = j["terms"].get<std::vector<std::string>>();
  ASSERT_EQ(j["identify_from"], "members");
  for (const auto& c : j["clusters"]) {
    const std::string type = c["type"];
    const invoc::problems::MotionType* mt = nullptr;
    for (const auto& t : synth.spec.types)
      if (t.name == type) mt = &t;
    ASSERT_NE(mt, nullptr) << type;
    std::vector<double> w, wh;
    for (const auto& t : terms) {
      w.push_back(c["true_weights"][t].get<double>());
      wh.push_back(c["weights"][t].get<double>());
    }
    int n = 0;
    for (const auto& m : c["members"]) n += frames.at(m.get<std::string>());
    const Sensitivity s = HandPathSensitivity(synth.spec, *mt, terms, w);
    double along = 0.0, across2 = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) along += (wh[i] - w[i]) * s.d[i];
    for (std::size_t i = 0; i < w.size(); ++i)
      across2 += std::pow(wh[i] - w[i] - along * s.d[i], 2);
    const double sd = sigma / (s.along_mm * std::sqrt(n)), sc = sigma / (s.across_mm * std::sqrt(n));
    std::printf("%-9s hidden (%.2f %.2f %.2f) identified (%.3f %.3f %.3f), RMSD %.2f mm; d (%.2f "
                "%.2f %.2f): s_d %.2f mm, s_c %.2f mm, n %d -> sigma_d %.3f, sigma_c %.4f; error "
                "along d %+.3f (tol %.2f), across %.4f (tol %.3f)\n",
                type.c_str(), w[0], w[1], w[2], wh[0], wh[1], wh[2], c["rmsd_mm"].get<double>(),
                s.d[0], s.d[1], s.d[2], s.along_mm, s.across_mm, n, sd, sc, along,
                4 * sd + 0.5, std::sqrt(across2), 4 * sc + 0.02);
    EXPECT_LT(std::sqrt(across2), 4 * sc + 0.02) << type;
    EXPECT_LT(std::abs(along), 4 * sd + 0.5) << type;
    EXPECT_LT(c["rmsd_mm"].get<double>(), sigma * std::sqrt(3.0)) << type;
  }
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
