// invoc pipeline end to end on data/synthetic-kitchen (examples/kitchen-pipeline.yaml): the
// tracking source is clustered into the 3 motion types and every cluster's representative is
// identified. Checks the structure of the outputs and that every identification converged — not
// the recovered weights: from one noisy medoid at N = 20 they are not within a tolerance the data
// supports (docs/sources.md, "Pipeline files"). And a bad pipeline file gives FILE:LINE:COL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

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

TEST(PipelineCli, KitchenSetClustersAndIdentifiesEveryCluster) {
  const fs::path dir = TempDir("kitchen");
  const fs::path out = dir / "out";
  const CliRun r = Invoc("pipeline \"" + kSource + "/examples/kitchen-pipeline.yaml\" --out \"" +
                             out.string() + "\"",
                         dir);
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

}  // namespace
