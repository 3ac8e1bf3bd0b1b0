// Compiled numeric evaluation of an arm's kinematics and dynamics (core::Function tapes), for
// tools, tests and initial guesses. Immutable after construction; the evaluation methods allocate
// (they use Function's convenience call), so keep them out of solver callbacks — use the
// Function objects with a Workspace there.
#ifndef INVOC_MODELS_ARM_FUNCTIONS_H_
#define INVOC_MODELS_ARM_FUNCTIONS_H_

#include <string>
#include <vector>

#include "core/function.h"
#include "models/arm_model.h"

namespace invoc::models {

class ArmFunctions {
 public:
  /// Builds and compiles FK of all named points, ID, M and b. Throws std::invalid_argument if the
  /// model is invalid.
  explicit ArmFunctions(const ArmModel& model);

  const ArmModel& model() const { return model_; }

  /// fk: (q) → (p_BP stacked over model.points, 3 per point).
  const core::Function& fk() const { return fk_; }
  /// id: (q, q̇, q̈) → (τ).
  const core::Function& id() const { return id_; }
  /// mass: (q) → (M row-major); bias: (q, q̇) → (b).
  const core::Function& mass() const { return mass_; }
  const core::Function& bias() const { return bias_; }

  /// Positions (m, in B) of all points, 3 per point, in model.points order.
  std::vector<double> PointPositions(const std::vector<double>& q) const;
  /// Position of one point; throws std::invalid_argument for an unknown name.
  std::vector<double> PointPosition(const std::string& point, const std::vector<double>& q) const;
  /// τ = ID(q, q̇, q̈) (N m).
  std::vector<double> InverseDynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                      const std::vector<double>& qdd) const;
  /// M(q), row-major.
  std::vector<double> MassMatrix(const std::vector<double>& q) const;
  /// b(q, q̇) = C q̇ + g.
  std::vector<double> BiasTorques(const std::vector<double>& q,
                                  const std::vector<double>& qd) const;

 private:
  void CheckLength(const std::vector<double>& v, const char* what) const;

  ArmModel model_;
  core::Function fk_, id_, mass_, bias_;
};

}  // namespace invoc::models

#endif  // INVOC_MODELS_ARM_FUNCTIONS_H_
