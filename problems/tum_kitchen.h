// The TUM Kitchen Data Set layout (Tenorth, Bandouch, Beetz 2009; docs/sources.md): a folder with
//
//   poses.csv   instance, time, then <JOINT>X, <JOINT>Y, <JOINT>Z per joint (mm, world frame,
//               z up) — read by name from the header, in any column order;
//   labels.csv  instance, lefthand, righthand, trunk — the activity label of each frame
//               (optional: without it the reaches are found by hand speed).
//
// Each reaching motion becomes a models::Recording of the hand (and elbow) in the model's base
// frame B (docs/models.md, "Conventions": origin at the shoulder joint centre, x forward, y left, z up):
//
//   p_B(t) = R_ψ (p_W(t) − s̄_W),   R_ψ = rotation about z by −ψ,
//
// with s̄_W the shoulder point — by default its per-axis median over the segment, or that of
// each frame (TumKitchenOptions::shoulder_origin) — and ψ the subject's heading: the direction of
// x_B = y_B × z, where y_B is the horizontal part of (left shoulder − right shoulder), averaged
// over the segment (or a fixed heading given in the options). Times restart at 0 and are
// resampled to a uniform rate by linear interpolation.
#ifndef INVOC_PROBLEMS_TUM_KITCHEN_H_
#define INVOC_PROBLEMS_TUM_KITCHEN_H_

#include <optional>
#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "problems/dtw.h"

namespace invoc::problems {

enum class Segmentation {
  kAuto,    ///< labels where labels.csv exists, else speed
  kLabels,  ///< runs of frames whose right-hand label is `label` (case-insensitive)
  kSpeed,   ///< runs of frames where the smoothed hand speed exceeds `speed_low`
};
Segmentation ParseSegmentation(const std::string& name);  ///< auto | labels | speed

/// Where the origin of frame B is taken from within a segment.
enum class ShoulderOrigin {
  kFrame,   ///< s_W(t) of each frame: follows trunk motion, adds the shoulder's tracker noise
            ///< to every hand sample (σ√2 per axis for equal noise)
  kMean,    ///< the mean of s_W over the segment: noise σ/√n, a constant offset
  kMedian,  ///< the per-axis median over the segment: as kMean, robust to outlier frames
};
ShoulderOrigin ParseShoulderOrigin(const std::string& name);  ///< frame | mean | median

struct TumKitchenOptions {
  std::string poses_file = "poses.csv";    ///< relative to the folder
  std::string labels_file = "labels.csv";  ///< relative to the folder; may be absent
  /// Joint names of the header (columns <NAME>X/Y/Z). Defaults are the data set's right-arm
  /// names: HAR hand (wrist), UAR forearm (its proximal end: the elbow), SBR right shoulder
  /// girdle, SBL left shoulder girdle (for the heading; "" uses `heading_deg`).
  std::string hand_joint = "HAR";
  std::string elbow_joint = "UAR";  ///< "" : no elbow
  std::string shoulder_joint = "SBR";
  std::string left_shoulder_joint = "SBL";
  /// Fixed heading ψ (degrees, about world z, 0: the subject faces world +x); nullopt: from
  /// the shoulders (needs left_shoulder_joint), else 0.
  std::optional<double> heading_deg;
  double length_scale = 0.001;  ///< metres per file unit (the data set is in mm)
  double time_scale = 1.0;      ///< seconds per unit of the `time` column
  Segmentation segmentation = Segmentation::kAuto;
  std::string label = "Reaching";
  std::string label_column = "righthand";
  /// Speed segmentation (m/s, on the hand speed smoothed over `smoothing` frames): a segment is
  /// a maximal run above speed_low that reaches speed_high.
  double speed_low = 0.05;
  double speed_high = 0.20;
  int smoothing = 5;
  double min_duration = 0.25;  ///< s; shorter segments are dropped
  /// The shoulder barely moves during a reach, so a per-segment origin (median) keeps the
  /// shoulder marker's noise out of the arm's motion.
  ShoulderOrigin shoulder_origin = ShoulderOrigin::kMedian;
  /// s: the frames up to this long before and after a segment, while the hand stays within 1 cm
  /// of the segment's edge frame (the hand at rest), become the recording's rest samples
  /// (models::Recording::hand_before/after): the smoothing fit estimates start and goal from them
  /// too. 0: none.
  double rest_window = 0.2;
  double rate = 50.0;          ///< Hz of the resampled recordings; ≤ 0 keeps the frames
};

/// One reaching motion.
struct TrackedSegment {
  std::string name;         ///< "<first instance>-<last instance>"
  long first_instance = 0;  ///< instance numbers of the first and last frame
  long last_instance = 0;
  double start_time = 0.0;  ///< s, data-set clock
  models::Recording recording;  ///< frame B, t from 0, uniform rate
  Path3 shoulder;              ///< s_W at the recording's samples (m, world), as tracked
  Point3 origin{};             ///< the origin used (m, world): s̄_W, or the first frame's s_W
  double heading_deg = 0.0;    ///< ψ used
};

/// Loads and segments a folder. DataError "FILE:LINE: …" for a malformed row, a missing column
/// (with the header's names), non-increasing time, or a folder without poses.csv.
std::vector<TrackedSegment> LoadTumKitchen(const std::string& folder,
                                           const TumKitchenOptions& options = {});

/// Linear resampling of a recording to t = 0, 1/rate, … ≤ t_end (rate > 0); times shifted to
/// start at 0. Elbow resampled alongside when present.
models::Recording Resample(const models::Recording& r, double rate);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_TUM_KITCHEN_H_
