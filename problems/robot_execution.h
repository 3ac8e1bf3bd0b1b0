// From a solved robot OCP to what a joint controller sees: the reference trajectory sampled at
// the controller rate, a simulation of its execution, and the figures a transfer reports.
//
// Interpolation between nodes. The transcription's node values (q, q̇, q̈, q⃛)ₖ are samples of
// one smooth joint trajectory (the scheme's defects tie them together to O(h²)). On interval
// [tₖ, tₖ₊₁] the reference is the degree-7 Hermite polynomial that takes the node values of q,
// q̇, q̈ and q⃛ at both ends: it reproduces every node value of the transcription exactly, is C³
// across nodes (q⃛ continuous, as the trapezoidal scheme's q⃛ is a continuous piecewise-linear
// control), and reproduces any polynomial trajectory of degree ≤ 7 exactly (so the cubic-in-q,
// linear-in-q⃛ pieces of the trapezoidal scheme and the minimum-jerk quintic alike). After T the
// reference stays at the goal.
//
// Execution. A per-joint P controller on the velocity interface, discrete at the controller
// rate with a zero-order hold: q̇_cmd,j = sat_v(kp (q_ref(t_j) − q_j)), q_{j+1} = q_j + Δt q̇_cmd,j,
// sat_v clipping each joint to ±its velocity limit. For a ramp the lag tends to 1/kp.
#ifndef INVOC_PROBLEMS_ROBOT_EXECUTION_H_
#define INVOC_PROBLEMS_ROBOT_EXECUTION_H_

#include <vector>

#include <Eigen/Core>

#include "models/arm_functions.h"

namespace invoc::problems {

/// Node values of a joint trajectory: [node][joint].
struct NodeTrajectory {
  std::vector<double> t;
  std::vector<std::vector<double>> q, qd, qdd, qddd;
};

/// Splits the transcription's node vectors z = (q, q̇, q̈, [F], q⃛, [Ḟ]) of an n-joint arm with m
/// muscle pairs (formulation/reaching_problem.h's layout).
NodeTrajectory SplitNodes(const std::vector<double>& t, const std::vector<std::vector<double>>& z,
                          int n, int m = 0);

/// A trajectory sampled on a uniform grid: [sample][joint].
struct SampledTrajectory {
  double dt = 0.0;
  std::vector<double> t;
  std::vector<std::vector<double>> q, qd;
};

/// The size of one transfer's execution, in doubles (a product of user numbers cannot overflow
/// there): samples of the reference at `rate` over `duration` (⌈T·rate⌉ + 1) and of the
/// executed trajectory (+ ⌈settle·rate⌉), the peak bytes of both with their hand paths, and the
/// steps of the simulation, the lag search (1000 delays × samples × joints) and the geometric
/// path deviation (samples²).
struct ExecutionEstimate {
  double reference_samples = 0, executed_samples = 0, bytes = 0, steps = 0;
};
ExecutionEstimate EstimateExecution(double duration, double settle, double rate, int joints);
/// Bytes per sample of a SampledTrajectory of `joints` joints (t, q and q̇ as vectors of
/// vectors, with the slack of push_back's doubling).
double SampledTrajectoryBytesPerSample(int joints);

/// The degree-7 Hermite reference (above) at t_j = j/rate, j = 0 … ⌈T·rate⌉ (the last sample at
/// or after T, at the goal). Throws std::invalid_argument for rate ≤ 0 or fewer than two nodes,
/// core::WorkBudgetError before allocating when the samples exceed the memory budget.
SampledTrajectory SampleReference(const NodeTrajectory& nodes, double rate);

/// q, q̇, q̈ of the reference at one time t (clamped to [t₀, T]); for tests and plots.
void EvaluateReference(const NodeTrajectory& nodes, double t, std::vector<double>* q,
                       std::vector<double>* qd, std::vector<double>* qdd = nullptr);

struct ControllerOptions {
  double kp = 20.0;                     ///< 1/s, per joint
  std::vector<double> velocity_limit;   ///< rad/s per joint; empty: no saturation
  double settle = 1.0;                  ///< s simulated after the reference has stopped
};

/// The executed trajectory on the reference's grid, extended by `settle` (q̇ is the command).
/// core::WorkBudgetError before allocating when the samples exceed the memory budget.
SampledTrajectory SimulatePController(const SampledTrajectory& reference,
                                      const ControllerOptions& options);

/// Positions of `point` (m, base frame) at every sample.
std::vector<Eigen::Vector3d> PointPath(const models::ArmFunctions& arm, const std::string& point,
                                       const std::vector<std::vector<double>>& q);

/// Max and RMS of a set of distances (m).
struct Deviation {
  double max = 0.0, rms = 0.0;
};

/// Distance of each point of `b` from the polyline `a` (geometric, not at equal times).
Deviation PathDeviation(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b);

/// |a_j − b_j| at equal samples; a shorter `a` is held at its last point.
Deviation TimeDeviation(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b);

/// Max distance of a path's points from the straight line through its first and last point,
/// divided by that line's length.
double RelativeLineDeviation(const std::vector<Eigen::Vector3d>& path);

/// Per joint: the smallest distance to the lower and upper joint limits (rad) and to the
/// velocity limit (rad/s) over a sampled trajectory; negative where a limit is violated.
struct LimitMargins {
  std::vector<double> lower, upper, velocity;
  double min_joint() const;     ///< min over joints of lower and upper
  double min_velocity() const;  ///< min over joints of velocity
};
LimitMargins ComputeLimitMargins(const SampledTrajectory& s, const std::vector<double>& lower,
                                 const std::vector<double>& upper,
                                 const std::vector<double>& velocity_limit);

/// The controller's lag. `delay_s` is the least-squares delay d minimising
/// Σ_j ‖q_exec(t_j) − q_ref(t_j − d)‖² over d ∈ [0, max_delay] (0.5 ms grid, q_ref linear between
/// samples and held outside); `t95_lag_s` the difference of the times at which executed and
/// reference hand reach 95 % of the way from start to goal (projected on the start–goal line).
struct ControllerLag {
  double delay_s = 0.0;
  double t95_lag_s = 0.0;
};
ControllerLag ComputeLag(const SampledTrajectory& reference, const SampledTrajectory& executed,
                         const std::vector<Eigen::Vector3d>& reference_hand,
                         const std::vector<Eigen::Vector3d>& executed_hand,
                         double max_delay = 0.5);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_ROBOT_EXECUTION_H_
