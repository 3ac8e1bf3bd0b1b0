// trajectory.csv, generic CSV and TUM Kitchen loaders on small files written here: values and
// units, column order, line numbers of malformed rows, segmentation and the shoulder frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <random>

#include "problems/trajectory_csv.h"
#include "problems/tum_kitchen.h"

namespace invoc::problems {
namespace {

namespace fs = std::filesystem;

fs::path TestDir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("invoc_loaders_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

/// Runs f, expects a DataError whose message starts with "FILE:LINE:" and contains `part`.
template <typename F>
void ExpectDataError(F f, const fs::path& file, int line, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error for " << file;
  } catch (const DataError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    const std::string prefix =
        file.string() + ":" + (line > 0 ? std::to_string(line) + ":" : std::string());
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(TrajectoryCsvTest, ReadsHandElbowJointsAndTimeInAnyColumnOrder) {
  const fs::path d = TestDir("traj");
  Write(d / "a.csv",
        "q_elbow,hand_z,t,elbow_x,elbow_y,elbow_z,hand_x,q_shoulder,hand_y\n"
        "0.5,0.3,0.0,1,2,3,0.1,0.25,0.2\n"
        "\n"  // blank lines are skipped
        "0.6,0.6,0.1,4,5,6,0.4,0.35,0.5\r\n");
  const Trajectory t = ReadTrajectoryCsv((d / "a.csv").string());
  ASSERT_EQ(t.hand.size(), 2u);
  EXPECT_EQ(t.hand[0], (Point3{0.1, 0.2, 0.3}));
  EXPECT_EQ(t.hand[1], (Point3{0.4, 0.5, 0.6}));
  EXPECT_EQ(t.elbow[1], (Point3{4, 5, 6}));
  EXPECT_EQ(t.t, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(t.joint_names, (std::vector<std::string>{"elbow", "shoulder"}));
  EXPECT_EQ(t.q[1], (std::vector<double>{0.6, 0.35}));
  // x,y,z when there are no hand_ columns; no t: the recording needs a rate.
  Write(d / "b.csv", "y,x,z\n2,1,3\n5,4,6\n8,7,9\n");
  const Trajectory b = ReadTrajectoryCsv((d / "b.csv").string());
  EXPECT_EQ(b.hand[2], (Point3{7, 8, 9}));
  EXPECT_TRUE(b.elbow.empty());
  EXPECT_THROW(b.ToRecording(), std::invalid_argument);
  EXPECT_DOUBLE_EQ(b.ToRecording(25.0).t[2], 2.0 / 25.0);
}

TEST(TrajectoryCsvTest, MalformedRowsNameTheirLine) {
  const fs::path d = TestDir("bad");
  const fs::path f = d / "bad.csv";
  auto read = [&] { ReadTrajectoryCsv(f.string()); };
  Write(f, "t,x,y,z\n0,1,2,3\n0.1,1,2\n");
  ExpectDataError(read, f, 3, "expected 4 fields");
  Write(f, "t,x,y,z\n0,1,2,3\n\n0.1,1,abc,3\n");
  ExpectDataError(read, f, 4, "column 'y': expected a number, got 'abc'");
  Write(f, "t,x,y,z\n0,1,2,3\n0.1,nan,2,3\n");
  ExpectDataError(read, f, 3, "non-finite");
  Write(f, "t,x,y,z\n0,1,2,3\n0.1,inf,2,3\n");
  ExpectDataError(read, f, 3, "non-finite");
  Write(f, "t,x,y,z\n0,1,2,3\n0.1,1e999,2,3\n");
  ExpectDataError(read, f, 3, "expected a number");
  Write(f, "t,x,y,z\n0.2,1,2,3\n0.1,1,2,3\n");
  ExpectDataError(read, f, 3, "time goes backwards");
  Write(f, "t,hand_x,hand_y,hnd_z\n0,1,2,3\n");
  ExpectDataError(read, f, 1, "no column 'hand_z' (t, hand_x, hand_y, hnd_z); did you mean");
  Write(f, "t,x,y,z\n");
  ExpectDataError(read, f, 1, "no data rows");
  ExpectDataError([&] { ReadTrajectoryCsv((d / "missing.csv").string()); }, d / "missing.csv",
                  0, "no such file");
}

TEST(TrajectoryCsvTest, ColumnMapWithUnits) {
  const fs::path d = TestDir("map");
  Write(d / "m.csv", "ms;wx;wy;wz;ex;ey;ez\n0;100;200;300;1;2;3\n20;110;210;310;4;5;6\n");
  ColumnMap map;
  map.time = "ms";
  map.hand = {"wx", "wy", "wz"};
  map.elbow = {"ex", "ey", "ez"};
  map.length_scale = LengthScale("mm");
  map.time_scale = 0.001;
  map.delimiter = ';';
  const Trajectory t = ReadMappedCsv((d / "m.csv").string(), map);
  EXPECT_DOUBLE_EQ(t.t[1], 0.02);
  EXPECT_DOUBLE_EQ(t.hand[1][2], 0.31);
  EXPECT_DOUBLE_EQ(t.elbow[0][1], 0.002);
  map.hand[1] = "wyy";
  ExpectDataError([&] { ReadMappedCsv((d / "m.csv").string(), map); }, d / "m.csv", 1,
                  "no column 'wyy'");
  EXPECT_THROW(LengthScale("inch"), std::invalid_argument);
}

// A TUM-layout folder: the subject stands at `origin` facing heading ψ; two reaches of the
// hand relative to the shoulder along a minimum-jerk profile, with rests between them. Column
// order shuffled; labels for the reaches only.
struct Scene {
  double psi = 0.7;                     // rad
  Point3 shoulder_w{1200, -300, 1400};  // mm
  std::vector<Point3> goals_b = {{0.35, -0.1, -0.2}, {0.2, 0.15, 0.1}};  // m, frame B
  Point3 rest_b{0.0, -0.05, -0.5};
};

void WriteScene(const fs::path& d, const Scene& s, bool labels) {
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  // B → W: p_W = s_W + R_z(ψ) p_B, in mm.
  auto to_w = [&](const Point3& b, const Point3& sh) {
    return Point3{sh[0] + 1000 * (c * b[0] - sn * b[1]), sh[1] + 1000 * (sn * b[0] + c * b[1]),
                  sh[2] + 1000 * b[2]};
  };
  std::ofstream poses(d / "poses.csv"), lab(d / "labels.csv");
  poses << std::setprecision(12);
  poses << "HARZ,instance,SBLY,HARX,SBRX,time,SBRY,HARY,SBRZ,SBLX,SBLZ,UARX,UARY,UARZ\n";
  lab << "instance,lefthand,righthand,trunk\n";
  const double rate = 25.0;
  int inst = 100;
  double t = 3.0;
  auto frame = [&](const Point3& hand_b, bool reaching) {
    const Point3 sh = s.shoulder_w;
    const Point3 left = to_w({0, 0.35, 0}, sh);  // the left shoulder 0.35 m to the left
    const Point3 h = to_w(hand_b, sh), e = to_w({0, 0, -0.28}, sh);
    poses << h[2] << "," << inst << "," << left[1] << "," << h[0] << "," << sh[0] << "," << t
          << "," << sh[1] << "," << h[1] << "," << sh[2] << "," << left[0] << "," << left[2]
          << "," << e[0] << "," << e[1] << "," << e[2] << "\n";
    lab << inst << ",Idle," << (reaching ? "rEaChInG" : "TakingSomething") << ",Standing\n";
    ++inst;
    t += 1.0 / rate;
  };
  Point3 from = s.rest_b;
  for (const Point3& g : s.goals_b) {
    for (int k = 0; k < 12; ++k) frame(from, false);
    const int n = 25;  // 1 s reach: frames 0 … 24 on the minimum-jerk profile
    for (int k = 0; k < n; ++k) {
      const double u = k / double(n - 1), sig = u * u * u * (10 - 15 * u + 6 * u * u);
      frame({from[0] + sig * (g[0] - from[0]), from[1] + sig * (g[1] - from[1]),
             from[2] + sig * (g[2] - from[2])},
            true);
    }
    from = g;
  }
  for (int k = 0; k < 12; ++k) frame(from, false);
  poses.close();
  lab.close();
  if (!labels) fs::remove(d / "labels.csv");
}

TEST(TumKitchenTest, LabelSegmentationInTheShoulderFrame) {
  const fs::path d = TestDir("tum");
  const Scene s;
  WriteScene(d, s, true);
  TumKitchenOptions o;
  o.rate = 0;  // keep the frames
  const auto segs = LoadTumKitchen(d.string(), o);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[0].first_instance, 112);
  EXPECT_EQ(segs[0].last_instance, 136);
  EXPECT_NEAR(segs[0].heading_deg, s.psi * 180 / M_PI, 1e-7);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& r = segs[i].recording;
    ASSERT_EQ(r.hand.size(), 25u);
    EXPECT_NEAR(r.t.front(), 0.0, 1e-12);
    EXPECT_NEAR(r.t.back(), 24 / 25.0, 1e-9);
    // The end of each reach is its goal in frame B (mm → m, translated and rotated back);
    // the values are written with 12 significant digits, so 1e-9 m is round-off.
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(r.hand.back()[a], s.goals_b[i][a], 1e-9);
      EXPECT_NEAR(r.elbow.back()[a], (Point3{0, 0, -0.28})[a], 1e-9);
    }
    EXPECT_NEAR(segs[i].shoulder[0][0], s.shoulder_w[0] / 1000, 1e-9);
  }
}

TEST(TumKitchenTest, SpeedSegmentationFindsTheSameReachesAndResamples) {
  const fs::path d = TestDir("tum_speed");
  Scene s;
  WriteScene(d, s, false);
  TumKitchenOptions o;
  o.rate = 100;
  const auto segs = LoadTumKitchen(d.string(), o);
  ASSERT_EQ(segs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& r = segs[i].recording;
    // The speed threshold cuts the slow start and end of the bell-shaped profile, so the
    // segment lies inside the labelled one (frames 112 … 136 for the first reach).
    EXPECT_GE(segs[i].first_instance, 112 + 37 * static_cast<long>(i));
    EXPECT_LE(segs[i].last_instance, 136 + 37 * static_cast<long>(i));
    EXPECT_GT(r.t.back(), 0.5);
    for (std::size_t k = 1; k < r.t.size(); ++k) EXPECT_NEAR(r.t[k] - r.t[k - 1], 0.01, 1e-12);
    // Ends close to the goal: the cut-off part of the profile moves < 2 cm.
    double d2 = 0;
    for (int a = 0; a < 3; ++a) d2 += std::pow(r.hand.back()[a] - s.goals_b[i][a], 2);
    EXPECT_LT(std::sqrt(d2), 0.02);
  }
  // A fixed heading of 0 leaves the world axes: the end point is then R_z(ψ) g, not g.
  o.heading_deg = 0.0;
  const auto world = LoadTumKitchen(d.string(), o);
  ASSERT_EQ(world.size(), 2u);
  EXPECT_GT(std::abs(world[0].recording.hand.back()[1] - segs[0].recording.hand.back()[1]), 0.1);
}

TEST(TumKitchenTest, ErrorsNameFileAndLine) {
  const fs::path d = TestDir("tum_bad");
  WriteScene(d, Scene{}, true);
  {
    std::ofstream(d / "poses.csv", std::ios::app) << "1,2,3\n";
  }
  int lines = 0;
  {
    std::ifstream in(d / "poses.csv");
    for (std::string l; std::getline(in, l);) ++lines;
  }
  ExpectDataError([&] { LoadTumKitchen(d.string()); }, d / "poses.csv", lines, "expected 14");
  TumKitchenOptions o;
  o.hand_joint = "HRA";
  WriteScene(d, Scene{}, true);
  ExpectDataError([&] { LoadTumKitchen(d.string(), o); }, d / "poses.csv", 1, "no column 'HRAX'");
  EXPECT_THROW(LoadTumKitchen((d / "nowhere").string()), DataError);
}

TEST(TumKitchenTest, ResampleIsLinearAndKeepsTheEnds) {
  models::Recording r;
  r.t = {1.0, 1.5, 2.0};
  r.hand = {{0, 0, 0}, {1, 2, 3}, {3, 2, 1}};
  const models::Recording u = Resample(r, 4.0);
  ASSERT_EQ(u.t.size(), 5u);
  EXPECT_DOUBLE_EQ(u.t[4], 1.0);
  EXPECT_DOUBLE_EQ(u.hand[1][1], 1.0);   // halfway to (1, 2, 3)
  EXPECT_DOUBLE_EQ(u.hand[3][0], 2.0);   // halfway from (1, 2, 3) to (3, 2, 1)
  EXPECT_EQ(u.hand.back(), r.hand.back());
}

}  // namespace
}  // namespace invoc::problems
