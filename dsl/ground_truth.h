// The ground_truth.json of `invoc synth` (report/synth_result.h writes it): each segment's
// motion type and each type's hidden cost weights. Read here, in the layer that reads input
// files, for the kitchen pipeline's comparison (pipeline/kitchen_pipeline.h).
#ifndef INVOC_DSL_GROUND_TRUTH_H_
#define INVOC_DSL_GROUND_TRUTH_H_

#include <map>
#include <string>
#include <vector>

namespace invoc::dsl {

/// A ground_truth.json of `invoc synth`: each segment's type and each type's hidden weights.
struct GroundTruth {
  std::map<std::string, std::string> type_of;  ///< segment name -> type
  std::vector<std::string> segment_types;      ///< in segment order
  std::map<std::string, std::map<std::string, double>> weights;  ///< type -> term -> weight
};

/// Reads a ground_truth.json. Throws dsl::InputError "PATH: …" for a file that cannot be read,
/// is not JSON, or lacks the types' weights or the segments' types.
GroundTruth ReadGroundTruth(const std::string& path);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_GROUND_TRUTH_H_
