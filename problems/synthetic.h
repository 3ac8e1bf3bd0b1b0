// Synthetic kitchen-like demonstrations with known answers (docs/sources.md, "The synthetic-set file"): several motion
// types (reaching up into a cupboard, forward to a table, down into a drawer, …), each the
// optimal motion of the arm model under hidden cost weights of its own, for starts, goals and
// durations that vary per subject, then time-warped, placed in the world as a tracked subject
// would stand, disturbed by Gaussian tracker noise and written in the TUM Kitchen layout
// (problems/tum_kitchen.h) so that the tracking loader reads it back.
//
// Per demonstration:
//   q_start = q̄_start + U(−δq, δq),  p_goal = p̄_goal(type) + U(−δp, δp) (frame B),
//   T = T̄(type) (1 + U(−δT, δT)),  motion = argmin Σ wᵢ(type) Jᵢ (forward solve),
//   time warp: recorded sample at t reads the motion at T w(t/T), w(s) = s − (a/π) sin(π s),
//     a ∈ U(−A, A) (w is monotone for |a| < 1 and keeps both ends),
//   world: p_W = s_W + R_z(ψ) p_B + ν,  ν ~ N(0, σ²) per coordinate (mm),
// with one shoulder position s_W and heading ψ per subject.
//
// problems/ includes no solver: the forward solve is a callback (app/cmd_synth.cc passes Ipopt).
#ifndef INVOC_PROBLEMS_SYNTHETIC_H_
#define INVOC_PROBLEMS_SYNTHETIC_H_

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/nlp.h"
#include "formulation/reaching_problem.h"
#include "problems/dtw.h"

namespace invoc::problems {

/// One motion type: hidden weights (term name → weight) and its nominal goal and duration.
struct MotionType {
  std::string name;
  std::vector<std::pair<std::string, double>> weights;
  Point3 goal{0.3, -0.1, 0.0};  ///< p̄_goal, hand, frame B (m)
  double duration = 1.0;        ///< T̄ (s)
};

struct SyntheticSpec {
  models::ArmModel model;
  std::vector<MotionType> types;
  std::vector<double> start_q;  ///< q̄_start (rad, active joints)
  double start_spread = 0.05;   ///< δq (rad)
  double goal_spread = 0.03;    ///< δp (m, per axis)
  double duration_spread = 0.1; ///< δT (relative)
  double time_warp = 0.3;       ///< A (0 ≤ A < 1)
  int subjects = 3;
  int repetitions = 1;          ///< demonstrations per subject and type
  int intervals = 40;           ///< N of each forward solve
  double regularization = 1e-4; ///< ε of the forward solves (ReachingSpec)
  double rate = 25.0;           ///< tracker frame rate (Hz)
  double noise_mm = 2.0;        ///< σ (mm)
  double rest = 0.4;            ///< s of standing still before and after each reach
  Point3 shoulder{1.5, 2.0, 1.4};  ///< mean s_W (m)
  double position_spread = 0.4;    ///< per-subject horizontal offset of s_W, U(±) (m)
  double heading_spread_deg = 180; ///< ψ ~ U(±) (degrees)
  /// Column names of the written joints (tum_kitchen.h defaults).
  std::string hand_joint = "HAR", elbow_joint = "UAR", shoulder_joint = "SBR",
              left_shoulder_joint = "SBL";
  double shoulder_width = 0.35;  ///< m: SBL is at (0, width, 0) in frame B
  std::uint64_t seed = 1;
};

/// The truth about one demonstration.
struct SyntheticSegment {
  int type = 0;  ///< index into SyntheticSpec::types
  int subject = 0, repetition = 0;
  std::vector<double> start_q;
  Point3 goal{};
  double duration = 0.0, warp = 0.0;
  long first_instance = 0, last_instance = 0;  ///< the frames labelled Reaching
  Point3 shoulder_w{};
  double heading_deg = 0.0;
  std::string solver_status;  ///< from the callback's report, "" if it gave none
};

/// Frames in the TUM layout (world, mm) with the right-hand label of each.
struct SyntheticSet {
  std::vector<std::string> joints;        ///< column groups <J>X,<J>Y,<J>Z, in order
  std::vector<double> time;               ///< s
  std::vector<std::vector<Point3>> poses; ///< [frame][joint] (mm)
  std::vector<std::string> labels;        ///< right-hand label per frame
  std::vector<SyntheticSegment> segments;
};

/// Solves a forward problem; returns the solution vector (empty: failed) and may write a
/// status word.
using ForwardSolve = std::function<std::vector<double>(core::Nlp& nlp, std::string* status)>;

/// The size of a set, in doubles (no overflow): demonstrations (subjects × repetitions ×
/// types, one forward solve each), frames (per demonstration the walk back, the two rests and
/// the reach at its longest duration, at the tracker rate) and the peak bytes of the frames
/// with the text of poses.csv and labels.csv.
struct SyntheticEstimate {
  double demonstrations = 0, frames = 0, bytes = 0;
};
SyntheticEstimate EstimateSynthetic(const SyntheticSpec& spec);
/// Most demonstrations (forward solves) of one set: at ~0.1 s a solve, about 20 minutes.
inline constexpr double kMaxDemonstrations = 1e4;

/// Generates the set (deterministic for spec.seed and a deterministic solver). Throws
/// std::invalid_argument for an inconsistent spec, std::runtime_error when a solve fails,
/// core::WorkBudgetError (before the first solve) beyond kMaxDemonstrations or the memory
/// budget.
SyntheticSet GenerateSynthetic(const SyntheticSpec& spec, const ForwardSolve& solve);

/// Writes poses.csv and labels.csv into `folder` (created), atomically per file.
void WriteTumKitchen(const SyntheticSet& set, const std::string& folder);
/// The texts of poses.csv and labels.csv (name, text), for a caller that writes them itself
/// (invoc synth: together, through exclusively created temporaries, report/result_files.h).
std::vector<std::pair<std::string, std::string>> TumKitchenFiles(const SyntheticSet& set);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_SYNTHETIC_H_
