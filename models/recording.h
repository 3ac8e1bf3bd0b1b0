// A recorded motion, the value every recording source produces and every identification
// consumes. Low in the layer graph (models/), so that the sources in problems/ need nothing of
// the formulations in formulation/.
#ifndef INVOC_MODELS_RECORDING_H_
#define INVOC_MODELS_RECORDING_H_

#include <array>
#include <vector>

namespace invoc::models {

/// A recorded motion: times (s) and positions (m, model base frame). `elbow` may be empty.
struct Recording {
  std::vector<double> t;
  std::vector<std::array<double, 3>> hand;
  std::vector<std::array<double, 3>> elbow;
  /// Samples of the still hand (and elbow) just before and just after the motion, where the
  /// source knows them (the TUM loader's rest frames): the smoothing fit takes them as further
  /// samples of its end values (formulation/recording_smoothing.h). Not compared otherwise.
  std::vector<std::array<double, 3>> hand_before, hand_after, elbow_before, elbow_after;
};

}  // namespace invoc::models

#endif  // INVOC_MODELS_RECORDING_H_
