// Recorded trajectories from CSV files: the trajectory.csv layout that `invoc solve` writes (and
// `tracking` and `invoc dtw` read), and any other CSV through a column map.
//
// trajectory.csv (docs/cli.md, "Contracts"): a header row; position columns `hand_x,hand_y,hand_z` where
// present, else `x,y,z` (m, model base frame); `t` (s) optional; `q_<joint>` columns optional
// (start and goal postures); `elbow_x,elbow_y,elbow_z` optional. Columns in any order.
#ifndef INVOC_PROBLEMS_TRAJECTORY_CSV_H_
#define INVOC_PROBLEMS_TRAJECTORY_CSV_H_

#include <array>
#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "problems/csv_reader.h"
#include "problems/dtw.h"

namespace invoc::problems {

/// A trajectory as read: everything in SI units and the file's frame.
struct Trajectory {
  std::vector<double> t;                 ///< s; empty when the file has no time column
  Path3 hand;                            ///< m
  Path3 elbow;                           ///< m; empty when absent
  std::vector<std::string> joint_names;  ///< from the q_<joint> columns, in file order
  std::vector<std::vector<double>> q;    ///< [sample][joint] (rad); empty when absent

  /// The recording for identification: `t` as read, or k / rate when the file has none.
  /// Throws std::invalid_argument if there is no time column and rate ≤ 0.
  models::Recording ToRecording(double rate = 0.0) const;
};

/// No arm reaches 20 m from its base (at the shoulder or the robot's base); a human hand in mm
/// read as m is 300–800 "m" away.
inline constexpr double kModelFrameMaxReach = 20.0;  // m

/// Reads a trajectory.csv (layout above). DataError "FILE:LINE: …" for a missing position
/// column, a row with the wrong number of fields, a non-numeric or non-finite value, or
/// decreasing times. The file is streamed: only the used columns are kept. The positions are
/// in a model's base frame, so a hand farther than `max_reach` metres from it is refused as a
/// wrong unit; `max_reach` 0 skips that check (a file compared without a model, `invoc dtw`).
Trajectory ReadTrajectoryCsv(const std::string& path, double max_reach = kModelFrameMaxReach);

/// The columns of a generic CSV file.
struct ColumnMap {
  std::string time;                  ///< "" : no time column
  std::array<std::string, 3> hand;   ///< required
  std::array<std::string, 3> elbow;  ///< all "" : no elbow
  /// Length unit of the position columns: metres per file unit (0.001 for mm).
  double length_scale = 1.0;
  /// Seconds per unit of the time column (0.001 for ms).
  double time_scale = 1.0;
  char delimiter = ',';
};

/// "m" → 1, "mm" → 0.001, "cm" → 0.01; std::invalid_argument otherwise.
double LengthScale(const std::string& unit);

/// Reads any CSV with a header through `map`; errors as ReadTrajectoryCsv.
Trajectory ReadMappedCsv(const std::string& path, const ColumnMap& map);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_TRAJECTORY_CSV_H_
