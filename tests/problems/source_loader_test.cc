// dsl/source_loader: the two forms of a cluster file, the tracking keys, and FILE:LINE:COL
// errors (kept with the problems tests: the source files and their loader change together).
#include "dsl/source_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dsl/input_error.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

fs::path Folder() {
  const fs::path d = fs::path(testing::TempDir()) / "invoc_source_loader";
  fs::create_directories(d);
  std::ofstream(d / "a.csv") << "x,y,z\n0,0,0\n1,1,1\n";
  std::ofstream(d / "poses.csv") << "instance,time\n";
  return d;
}

/// Expects an InputError at line:col whose message contains `part`.
void ExpectError(const std::string& yaml, int line, int col, const std::string& part) {
  try {
    ParseClusterFile(yaml, "c.yaml", Folder().string());
    ADD_FAILURE() << "no error for\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), col) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SourceLoaderTest, BothFormsOfAClusterFile) {
  const std::string dir = Folder().string();
  const ClusterFileSpec a = ParseClusterFile(
      "source:\n  tracking: { files: [a.csv, a.csv], rate: 25 }\n"
      "cluster: { k: 3, method: kmedoids, window: 7, normalize_start: true, seed: 9 }\n",
      "c.yaml", dir);
  EXPECT_EQ(a.tracking.format, problems::TrackingFormat::kTrajectoryCsv);
  ASSERT_EQ(a.tracking.files.size(), 2u);
  EXPECT_EQ(fs::path(a.tracking.files[0]).filename(), "a.csv");
  EXPECT_DOUBLE_EQ(a.tracking.rate, 25.0);
  EXPECT_EQ(a.cluster.k, 3);
  EXPECT_EQ(a.cluster.method, problems::ClusterMethod::kKMedoids);
  EXPECT_EQ(a.cluster.dtw.window, 7);
  EXPECT_TRUE(a.cluster.dtw.normalize_start);
  EXPECT_EQ(a.cluster.seed, 9u);
  const ClusterFileSpec b = ParseClusterFile(
      "source:\n  cluster:\n    k: auto\n    k_range: [2, 4]\n"
      "    tracking: { folder: ., joints: { hand: HAL, shoulder: SBL, left_shoulder: '' },\n"
      "                heading: 90, segmentation: speed, speed: { low: 0.1 }, time_unit: ms }\n",
      "c.yaml", dir);
  EXPECT_EQ(b.tracking.format, problems::TrackingFormat::kTumKitchen);
  EXPECT_EQ(b.cluster.k, 0);
  EXPECT_EQ(b.cluster.k_max, 4);
  EXPECT_EQ(b.tracking.tum.hand_joint, "HAL");
  EXPECT_EQ(b.tracking.tum.left_shoulder_joint, "");
  EXPECT_DOUBLE_EQ(*b.tracking.tum.heading_deg, 90.0);
  EXPECT_EQ(b.tracking.tum.segmentation, problems::Segmentation::kSpeed);
  EXPECT_DOUBLE_EQ(b.tracking.tum.speed_low, 0.1);
  EXPECT_DOUBLE_EQ(b.tracking.tum.time_scale, 1e-3);
  EXPECT_DOUBLE_EQ(b.tracking.tum.length_scale, 1e-3);  // the data set's mm by default
}

TEST(SourceLoaderTest, ErrorsPointAtTheKey) {
  ExpectError("source:\n  tracking: { files: [a.csv] }\ncluster:\n  methd: kmeans\n", 4, 3,
              "unknown key 'methd' in cluster; did you mean 'method'?");
  ExpectError("source:\n  tracking: { files: [a.csv] }\ncluster: { method: kmedians }\n", 3, 20,
              "unknown value 'kmedians' (allowed: kmeans, kmedoids)");
  ExpectError("source:\n  tracking: { files: [nope.csv] }\n", 2, 23, "no such file 'nope.csv'");
  ExpectError("source:\n  tracking: { files: [a.csv], length_unit: mm }\n", 2, 44,
              "only with a column map");
  ExpectError("source:\n  tracking: { file: a.csv, columns: { hand: [x, y] } }\n", 2, 45,
              "expected three column names");
  ExpectError("source:\n  tracking: { file: a.csv }\ncluster: { k: 0 }\n", 3, 15, "must be >= 1");
  ExpectError("cluster: { k: 2 }\n", 1, 1, "missing 'source'");
}

}  // namespace
}  // namespace invoc::dsl
