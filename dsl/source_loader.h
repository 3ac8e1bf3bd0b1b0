// YAML files of the problem sources (docs/sources.md): the cluster file of `invoc cluster`
// (a `tracking` source and clustering options) and the synthetic-set file of `invoc synth`.
// Every error a user can cause is a dsl::InputError "FILE:LINE:COL: message", unknown keys
// with "did you mean".
//
// Cluster file — either form:
//   source: { tracking: {...} }              source:
//   cluster: { k: 3, method: kmeans, ... }     cluster: { tracking: {...}, k: 3, ... }
#ifndef INVOC_DSL_SOURCE_LOADER_H_
#define INVOC_DSL_SOURCE_LOADER_H_

#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "problems/clustering.h"
#include "problems/synthetic.h"
#include "problems/tracking_source.h"

namespace invoc::dsl {

/// An `invoc cluster` file.
struct ClusterFileSpec {
  std::string file, directory;
  std::string title;                        ///< `title:` or the file name
  problems::TrackingSourceOptions tracking;
  problems::ClusterOptions cluster;
  double representative_rate = 50.0;        ///< Hz of the representatives' recordings
  YAML::Mark budget_mark;  ///< the `window` key, else the cluster options: CheckClusterBudget
};

/// An `invoc synth` file: the set's description and the forward solver's Ipopt options.
struct SynthFileSpec {
  std::string file, directory;
  problems::SyntheticSpec spec;
  std::map<std::string, std::string> ipopt;  ///< solver.ipopt, passed through
  int max_iter = 500;
};

/// Parses a `tracking:` map (keys in docs/sources.md); paths resolve against `directory`.
problems::TrackingSourceOptions ParseTrackingSource(const std::string& file,
                                                    const std::string& directory,
                                                    const YAML::Node& node);

ClusterFileSpec LoadClusterFile(const std::string& path);
/// `extra_keys`: further top-level keys to accept (and leave to the caller), e.g. the pipeline
/// file's `problem` and `ground_truth`.
ClusterFileSpec ParseClusterFile(const std::string& yaml_text, const std::string& file_label,
                                 const std::string& directory,
                                 const std::vector<std::string>& extra_keys = {});

/// Checks the clustering of `paths` (the recordings the source gave) against the work budget
/// (core/work_budget.h) before any DTW runs: an InputError at the file's `window` key (or its
/// cluster options) that names the keys that shrink the work and --max-memory / --max-work.
void CheckClusterBudget(const ClusterFileSpec& spec, const std::vector<problems::Path3>& paths);

/// Loads the model too (the file's `model:`, default human-arm).
SynthFileSpec LoadSynthFile(const std::string& path);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_SOURCE_LOADER_H_
