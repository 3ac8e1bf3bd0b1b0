// Inverse kinematics: joint angles from tracked point positions (hand, elbow, shoulder, ...) by
// bounded least squares,
//
//   min_q  Σ_k w_k ‖p_Bk(q) − t_k‖² + ρ ‖q − q_ref‖²   s.t.  lower ≤ q ≤ upper,
//
// solved by a projected Levenberg–Marquardt iteration on a compiled Function of p(q) and its
// exact Jacobian (no NLP solver: only solvers/ may use Ipopt). The small ρ (default 1e-8 m²/rad²)
// fixes joints the points do not see (e.g. forearm pronation when the hand point is the wrist
// centre) at q_ref. Several starts are tried; the best is returned.
#ifndef INVOC_MODELS_INVERSE_KINEMATICS_H_
#define INVOC_MODELS_INVERSE_KINEMATICS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/function.h"
#include "models/arm_model.h"

namespace invoc::models {

struct IkOptions {
  std::vector<double> initial_guess;  ///< q_ref and first start; empty: mid-range (0 if unbounded)
  std::vector<double> weights;        ///< w_k per point; empty: all 1
  double regularization = 1e-8;       ///< ρ
  int max_iterations = 200;           ///< per start
  int starts = 8;                     ///< the initial guess plus (starts − 1) seeded random starts
  double tolerance = 1e-14;           ///< stop when the cost (m²) falls below this
};

struct IkResult {
  std::vector<double> q;    ///< within the limits
  double rms_error = 0.0;   ///< √(Σ_k ‖p_k − t_k‖² / K) (m), without the regularisation
  int iterations = 0;       ///< over all starts
};

class InverseKinematics {
 public:
  /// Compiles p(q) and ∂p/∂q of the given named points. Throws std::invalid_argument for an
  /// unknown point.
  InverseKinematics(const ArmModel& model, const std::vector<std::string>& points);

  /// Targets t_k (m, in B), one per point in constructor order.
  IkResult Solve(const std::vector<Eigen::Vector3d>& targets, const IkOptions& options = {}) const;

 private:
  ArmModel model_;
  std::vector<std::string> points_;
  core::Function fn_;  // (q) → (p stacked, J row-major 3K × n)
};

}  // namespace invoc::models

#endif  // INVOC_MODELS_INVERSE_KINEMATICS_H_
