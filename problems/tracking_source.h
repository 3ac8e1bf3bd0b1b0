// The `tracking` problem source: recorded motions from trajectory CSV files, generic CSV files
// through a column map, or a TUM Kitchen folder (segmented into reaches). The options are plain
// values; dsl/source_loader.h fills them from the YAML `source:` block.
#ifndef INVOC_PROBLEMS_TRACKING_SOURCE_H_
#define INVOC_PROBLEMS_TRACKING_SOURCE_H_

#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "problems/trajectory_csv.h"
#include "problems/tum_kitchen.h"

namespace invoc::problems {

enum class TrackingFormat {
  kTrajectoryCsv,  ///< trajectory.csv files (hand_x… or x,y,z; t optional)
  kColumns,        ///< any CSV through `columns`
  kTumKitchen,     ///< a TUM Kitchen folder: poses.csv + labels.csv
};

struct TrackingSourceOptions {
  TrackingFormat format = TrackingFormat::kTrajectoryCsv;
  std::vector<std::string> files;  ///< CSV formats: one recorded motion per file
  std::string folder;              ///< TUM Kitchen
  ColumnMap columns;               ///< kColumns
  TumKitchenOptions tum;           ///< kTumKitchen (its `rate` resamples)
  /// CSV formats: the sampling rate (Hz) of files without a time column; > 0 also resamples
  /// files with one to this rate. 0: keep the samples (a file without t is then an error).
  double rate = 0.0;
};

/// A recorded motion with a name (file stem, or the TUM segment's "<first>-<last>").
struct NamedRecording {
  std::string name;
  models::Recording recording;
};

/// Loads every motion of the source, in file / segment order. DataError for bad data.
std::vector<NamedRecording> LoadTrackingSource(const TrackingSourceOptions& options);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_TRACKING_SOURCE_H_
