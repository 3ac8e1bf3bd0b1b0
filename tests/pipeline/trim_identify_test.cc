// identify.trim through the use case (LoadIdentifyInput → Identify, the path every recording
// source takes): the planar reach of examples/identify-planar.yaml (data/planar-reach.csv, hidden
// weights 0.5, 0.3, 0.2 of hand jerk, joint jerk and torque change; 51 samples at 50 Hz) with
// seeded 1 mm tracker noise on every hand coordinate, written once as recorded (the motion
// alone) and once padded with 0.3 s of still, equally noisy samples at both ends. Identified on
// a coarse grid (N = 20) by kkt with the default smoothing and distance and identify.noise 1 mm,
// start and goal by inverse kinematics:
// - the padded recording with trim: speed identifies the same weights as the motion alone within
//   the motion alone's 95 % interval along every eigen-direction (both share the noise on the
//   motion; what differs is only where the window is cut, which must matter less than the noise);
// - its window drops about the 15 padded samples at each end;
// - the terminal's trim line, and malformed trim blocks as located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "dsl/input_error.h"
#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "problems/trajectory_csv.h"

namespace invoc::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr int kPad = 15;  // 0.3 s at 50 Hz

fs::path Folder() {
  const fs::path d = fs::path(::testing::TempDir()) / "invoc_trim_identify";
  fs::create_directories(d);
  return d;
}

// The recording (t, hand) with noise; `pad` still samples before and after.
void WriteRecording(const fs::path& file, int pad) {
  const problems::Trajectory tr =
      problems::ReadTrajectoryCsv(std::string(INVOC_SOURCE_DIR) + "/data/planar-reach.csv");
  const std::size_t n = tr.hand.size();
  const double dt = tr.t[1] - tr.t[0];
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1e-3);
  // The noise of the motion's samples is drawn first, so both files share it.
  std::vector<std::array<double, 3>> motion(n), before(kPad), after(kPad);
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < 3; ++i) motion[k][i] = tr.hand[k][i] + noise(rng);
  for (int k = 0; k < kPad; ++k)
    for (int i = 0; i < 3; ++i) {
      before[k][i] = tr.hand.front()[i] + noise(rng);
      after[k][i] = tr.hand.back()[i] + noise(rng);
    }
  std::ofstream out(file);
  out.precision(17);
  out << "t,hand_x,hand_y,hand_z\n";
  int row = 0;
  auto put = [&](const std::array<double, 3>& p) {
    out << row++ * dt << "," << p[0] << "," << p[1] << "," << p[2] << "\n";
  };
  for (int k = 0; k < pad; ++k) put(before[k]);
  for (const auto& p : motion) put(p);
  for (int k = 0; k < pad; ++k) put(after[k]);
}

fs::path WriteProblem(const std::string& name, const std::string& csv, const std::string& trim,
                      const std::string& distance = "path") {
  const fs::path file = Folder() / name;
  std::ofstream out(file);
  out << "model: planar-2link\n"
         "discretization: { intervals: 20, scheme: trapezoidal }\n"
         "source:\n"
         "  tracking: { file: " << csv << " }\n"
         "costs:\n"
         "  hand_jerk:     { reference: 25.0 }\n"
         "  joint_jerk:    { reference: 666.666666666666667 }\n"
         "  torque_change: { reference: 11.9047619047619048 }\n"
         "regularization: 0\n"
         "identify:\n"
         "  method: kkt\n"
         "  distance: " << distance << "\n"
         "  initial_weights: equal\n"
         "  noise: { hand_mm: 1 }\n";
  if (!trim.empty()) out << "  trim: " << trim << "\n";
  out << "solver:\n  ipopt: { tol: 1.0e-10 }\n";
  return file;
}

struct StageRecorder : Observer {
  std::vector<std::pair<std::string, std::string>> stages;
  void OnStage(const std::string& stage, const std::string& detail) override {
    stages.emplace_back(stage, detail);
  }
};

struct Outcome {
  IdentifyInput in;
  IdentifyResult r;
  std::string trim_line;
};

Outcome IdentifyFile(const fs::path& file) {
  Outcome run{LoadIdentifyInput(file.string()), {}, ""};
  IdentifyOptions options;
  options.file = file.string();
  StageRecorder stages;
  run.r = Identify(run.in, options, stages);
  for (const auto& [stage, detail] : stages.stages)
    if (stage == "trim") run.trim_line = detail;
  return run;
}

void Print(const char* what, const Outcome& run) {
  std::printf("%-22s T = %.3f s, w =", what, run.in.problem.llp.duration);
  for (double w : run.r.weights) std::printf(" %.4f", w);
  std::printf(", RMSD %.3f mm\n", run.r.rmsd_mm);
}

// Whether b lies in a's 95 % region, direction by direction (printed).
bool WithinIntervals(const Outcome& a, const Outcome& b) {
  bool inside = true;
  for (const WeightDirection& d : a.r.weight_uncertainty.directions) {
    double delta = 0.0;
    for (std::size_t i = 0; i < d.direction.size(); ++i)
      delta += d.direction[i] * (b.r.weights[i] - a.r.weights[i]);
    std::printf("  %s: difference %.4f, half-width %.4f\n", d.text.c_str(), delta, d.half_width);
    inside = inside && std::abs(delta) <= d.half_width;
  }
  return inside;
}

class TrimIdentify : public ::testing::TestWithParam<std::string> {};

TEST_P(TrimIdentify, PaddedRecordingIdentifiesTheWeightsOfTheMotionAlone) {
  const std::string distance = GetParam();
  WriteRecording(Folder() / "motion.csv", 0);
  WriteRecording(Folder() / "padded.csv", kPad);
  const Outcome motion =
      IdentifyFile(WriteProblem("motion-" + distance + ".yaml", "motion.csv", "", distance));
  const Outcome trimmed =
      IdentifyFile(WriteProblem("trimmed-" + distance + ".yaml", "padded.csv", "speed", distance));
  const Outcome untrimmed =
      IdentifyFile(WriteProblem("untrimmed-" + distance + ".yaml", "padded.csv", "", distance));
  std::printf("distance %s:\n", distance.c_str());
  Print("motion alone:", motion);
  Print("padded, trim: speed:", trimmed);
  Print("padded, no trim:", untrimmed);
  ASSERT_TRUE(motion.r.converged) << motion.r.report.message;
  ASSERT_TRUE(trimmed.r.converged) << trimmed.r.report.message;
  ASSERT_TRUE(motion.r.weight_uncertainty.ok) << motion.r.weight_uncertainty.error;
  EXPECT_FALSE(motion.in.trimmed);
  ASSERT_TRUE(trimmed.in.trimmed);

  // The window: the 15 padded samples at each end, give or take the samples the reach spends
  // within the speed's noise (≈ 25 mm/s at 50 Hz with the 0.1 s window) and half a window:
  // ±3 samples (0.06 s).
  const problems::MotionWindow& w = trimmed.in.window;
  std::printf("window: %.3f .. %.3f s, dropped %zu + %zu of %zu, threshold %.4f m/s\n", w.onset_t,
              w.offset_t, w.dropped_before(), w.dropped_after(), w.samples, w.threshold);
  EXPECT_NEAR(static_cast<double>(w.dropped_before()), kPad, 3.0);
  EXPECT_NEAR(static_cast<double>(w.dropped_after()), kPad, 3.0);
  EXPECT_EQ(trimmed.in.recording.t.size(), w.last - w.first + 1);
  EXPECT_NEAR(trimmed.in.problem.llp.duration, w.offset_t - w.onset_t, 1e-12);
  EXPECT_NE(trimmed.trim_line.find("samples dropped before"), std::string::npos);
  EXPECT_TRUE(motion.trim_line.empty());

  std::printf("trimmed against the motion alone's 95 %% region:\n");
  EXPECT_TRUE(WithinIntervals(motion, trimmed));
  std::printf("untrimmed against the motion alone's 95 %% region:\n");
  // Measured, not asserted: the path distance compares shapes only, and this reach's three
  // terms all scale as T⁻⁵ on a horizontal arm, so here the rest itself costs little (the
  // untrimmed weights differ by 0.002 along the best direction).
  WithinIntervals(motion, untrimmed);
}

// The default distance (path). Under distance: time the window's error (−0.06 s of 1 s here,
// the samples the reach spends within the speed's noise) moves the weights out of the region
// (−0.31 against ±0.08 along the best direction, measured): not a property this rule has.
INSTANTIATE_TEST_SUITE_P(Distances, TrimIdentify, ::testing::Values("path"));

TEST(TrimIdentifyErrors, MalformedTrimIsALocatedError) {
  WriteRecording(Folder() / "padded.csv", kPad);
  auto error = [](const fs::path& file) {
    try {
      LoadIdentifyInput(file.string());
    } catch (const dsl::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string range =
      error(WriteProblem("fraction.yaml", "padded.csv", "{ rule: speed, fraction: 1.5 }"));
  EXPECT_NE(range.find("fraction.yaml:15:"), std::string::npos) << range;
  EXPECT_NE(range.find("identify.trim.fraction: must be in (0, 1)"), std::string::npos) << range;
  const std::string word = error(WriteProblem("word.yaml", "padded.csv", "velocity"));
  EXPECT_NE(word.find("word.yaml:15:"), std::string::npos) << word;
  EXPECT_NE(word.find("expected off, speed or a map"), std::string::npos) << word;
  const std::string key = error(WriteProblem("key.yaml", "padded.csv", "{ threshold: 0.05 }"));
  EXPECT_NE(key.find("threshold"), std::string::npos) << key;
  // A recording that never moves: its first sample repeated.
  {
    std::ofstream out(Folder() / "still.csv");
    out << "t,hand_x,hand_y,hand_z\n";
    for (int k = 0; k < 60; ++k) out << 0.02 * k << ",0.1,0.35,0\n";
  }
  const std::string still = error(WriteProblem("still.yaml", "still.csv", "speed"));
  EXPECT_NE(still.find("still.yaml:15:"), std::string::npos) << still;
  EXPECT_NE(still.find("the hand never moves"), std::string::npos) << still;
}

}  // namespace
}  // namespace invoc::pipeline
