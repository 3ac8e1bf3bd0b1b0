// Problem sources by name (issue 14, "Registries"): every kind of recorded or described motion
// invoc reads — trajectory CSV, generic CSV through a column map, TUM Kitchen, the synthetic
// set, the cluster file, the robot and iCub transfer sources — with the one function that turns
// a problem file's `source:` into a recording (LoadSourceRecording). `invoc identify`, `invoc
// sweep` and `invoc sparsity` all take their recording from it, so that every format the schema
// accepts for `source.tracking.format` (dsl/problem_schema.h) is read by every command that
// takes a recording; `invoc list sources` prints the table. Adding a format is one loader
// function and one entry in SourceRegistry::Builtin().
#ifndef INVOC_DSL_SOURCE_REGISTRY_H_
#define INVOC_DSL_SOURCE_REGISTRY_H_

#include <functional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dsl/problem_spec.h"
#include "models/recording.h"
#include "problems/trajectory_csv.h"
#include "problems/tum_kitchen.h"

namespace invoc::dsl {

class NodeReader;  // dsl/yaml_reader.h

/// The recorded motion of a problem file's source.
struct SourceRecording {
  problems::Trajectory trajectory;  ///< as read (joint columns, elbow); a TUM reach: t, hand, elbow
  models::Recording recording;      ///< for identification (base frame B, s, m)
  std::string name;                 ///< the file's stem, or the TUM segment "<first>-<last>"
};

/// One registered source.
struct SourceInfo {
  std::string name;     ///< "trajectory-csv", "csv-columns", "tum-kitchen", "synthetic", ...
  std::string written;  ///< how a file selects it, e.g. "source.tracking: {format: csv, columns}"
  std::string commands; ///< the commands that read it
  std::string doc;      ///< one line
  /// The recording of a problem file whose source is this one; empty for sources that are not a
  /// single recording (a cluster file's many, a synthetic set, a robot task).
  std::function<SourceRecording(const ProblemSpec&)> load;
};

class SourceRegistry {
 public:
  /// The sources invoc ships (docs/sources.md, docs/dsl.md).
  static const SourceRegistry& Builtin();

  void Add(SourceInfo info);  ///< std::invalid_argument for a name already taken
  const SourceInfo* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  const std::vector<SourceInfo>& All() const { return sources_; }

 private:
  std::vector<SourceInfo> sources_;
};

/// The registry name of a parsed `source:` block: tracking gives "trajectory-csv",
/// "csv-columns" or "tum-kitchen" by its format and column map; robot and icub their kind.
std::string SourceName(const SourceSpec& source);

/// The one resolution path of a problem file's recording: the registered loader of its source.
/// InputError at the file's root without a source, at the source for a source that is not a
/// recording; the loaders' errors are problems::DataError "FILE:LINE: …" for the data and
/// InputError "FILE:LINE:COL: …" for the problem file's keys (rate, segment, file).
SourceRecording LoadSourceRecording(const ProblemSpec& spec,
                                    const SourceRegistry& registry = SourceRegistry::Builtin());

/// The keys of a TUM Kitchen source (docs/sources.md, "tracking": joints, heading, length_unit,
/// time_unit, segmentation, label, label_column, speed, min_duration, shoulder_origin,
/// rest_window, rate) of the map `t`, named `where` in messages, into `options`. The one parser
/// of these keys: cluster and pipeline files (dsl/source_loader.cc) and a problem file's
/// `source.tracking` (dsl/problem_loader.cc) both call it. Does not check for unknown keys.
void ParseTumKitchenKeys(NodeReader& reader, const YAML::Node& t, const std::string& where,
                         problems::TumKitchenOptions* options);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_SOURCE_REGISTRY_H_
