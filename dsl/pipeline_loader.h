// The file of `invoc pipeline` (docs/sources.md, "The pipeline file"): a tracking source and the
// clustering options, exactly as in a cluster file, plus the identify problem every cluster's
// representative is identified with and, optionally, the ground truth of a synthetic set:
//
//   title: synthetic kitchen pipeline
//   source: { tracking: { format: tum-kitchen, folder: ../data/synthetic-kitchen } }
//   cluster: { k: 3, method: kmedoids, window: 20 }    # method defaults to kmedoids here
//   problem: kitchen-identify.yaml     # model, discretization, costs, identify, solver; no source
//   ground_truth: ../data/synthetic-kitchen/ground_truth.json   # optional
//   identify_from: members    # members (default: all members jointly) | medoid
//
// Paths resolve against the file's folder. Every error is a dsl::InputError FILE:LINE:COL (the
// problem file's own errors name that file).
#ifndef INVOC_DSL_PIPELINE_LOADER_H_
#define INVOC_DSL_PIPELINE_LOADER_H_

#include <string>

#include "dsl/problem_loader.h"
#include "dsl/source_loader.h"

namespace invoc::dsl {

struct PipelineFileSpec {
  std::string file, directory;
  std::string title;
  ClusterFileSpec cluster;   ///< source and cluster options (k-medoids unless `method` is given)
  ProblemSpec problem;       ///< the `problem:` file, parsed and validated
  std::string problem_file;  ///< resolved path
  std::string ground_truth;  ///< resolved path of a ground_truth.json; "" when not given
  /// "members": each cluster identified from all its members jointly (one KKT lower-level block
  /// per member, identify method kkt); "medoid": from the cluster's representative alone.
  std::string identify_from = "members";
};

PipelineFileSpec LoadPipelineFile(const std::string& path);
PipelineFileSpec ParsePipelineFile(const std::string& yaml_text, const std::string& file_label,
                                   const std::string& directory);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PIPELINE_LOADER_H_
