// Helpers shared by the models tests: loading shipped models and random states in range.
#ifndef INVOC_TESTS_MODELS_TEST_UTIL_H_
#define INVOC_TESTS_MODELS_TEST_UTIL_H_

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dsl/model_loader.h"
#include "models/arm_model.h"

namespace invoc::models::testing {

inline ArmModel LoadShipped(const std::string& name) {
  return dsl::LoadModelFile(std::string(INVOC_MODEL_DIR) + "/" + name + ".yaml");
}

/// Uniform q inside the model's limits (or [−π, π] where unbounded), shrunk by `margin` rad.
inline std::vector<double> RandomInRange(const ArmModel& m, std::mt19937* rng, double margin = 0) {
  std::vector<double> q;
  for (int i : m.ActiveJoints()) {
    const double lo = std::max(m.joints[i].lower, -M_PI) + margin;
    const double hi = std::min(m.joints[i].upper, M_PI) - margin;
    q.push_back(std::uniform_real_distribution<double>(lo, hi)(*rng));
  }
  return q;
}

inline std::vector<double> RandomVector(int n, double scale, std::mt19937* rng) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(std::uniform_real_distribution<double>(-scale, scale)(*rng));
  return v;
}

/// max_i |a_i − b_i| / max(1, max_i |b_i|): relative to the vector's scale, not per entry (a
/// torque that happens to cross zero would make a per-entry ratio meaningless).
inline double MaxRelativeError(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, err = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    err = std::max(err, std::abs(a[i] - b[i]));
  }
  return err / std::max(scale, 1e-300);
}

}  // namespace invoc::models::testing

#endif  // INVOC_TESTS_MODELS_TEST_UTIL_H_
