// The transfer use case (docs/transfer.md): the forward problem re-solved with (identified)
// weights on a robot arm for a start and goal on the robot, given directly or mapped from a
// human reach — in one solve, with the robot's joint ranges, joint velocity limits (× (1 −
// velocity_margin), room for the sampled output between the nodes), torque limits where the
// model has them and the file's `bounds` as constraints, and the duration T either free (a
// variable in [min, max], costed by the time weight: w_T T / T₀ added to the file's terms) or
// fixed. The reference is then executed by a simulated per-joint P controller, and the result
// carries the motions, the limit that binds, the deviations of the execution from the plan and
// the margins to the model's limits.
//
// Never prints, never writes files: report/transfer_result.h turns a TransferResult into
// result.json, the CSVs and transfer.svg; app/cmd_transfer.cc is the command line around both.
#ifndef INVOC_PIPELINE_TRANSFER_H_
#define INVOC_PIPELINE_TRANSFER_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsl/problem_loader.h"
#include "dsl/robot_source_loader.h"
#include "formulation/reaching_problem.h"
#include "pipeline/observer.h"
#include "problems/robot_execution.h"
#include "problems/robot_source.h"
#include "solvers/ipopt_solver.h"
#include "solvers/transfer.h"

namespace invoc::pipeline {

/// A loaded transfer: the problem file (with any command-line limits applied) and its resolved
/// robot task (dsl::ResolveTransferTask: robot, start, goal, map, initial duration).
struct TransferInput {
  dsl::ProblemSpec spec;
  dsl::TransferTask task;
};

/// Resolves the task of a loaded problem file — the same resolution as `invoc validate`.
/// Throws dsl::InputError at the option concerned.
TransferInput LoadTransferInput(dsl::ProblemSpec spec);

/// Overrides of the file's `transfer:` block (the command line's --duration, --time-weight).
struct TransferOptions {
  double fixed_duration = 0.0;  ///< s; > 0: T fixed at this value
  double time_weight = -1.0;    ///< ≥ 0: replaces transfer.time_weight
};

/// How close the motion comes to one kind of limit: the tightest joint and its ratio — |q̇|/limit
/// (velocity), |τ|/limit (torque), or for a joint range 1 − (distance to the nearer end)/(half
/// the range), 1 at an end (position).
struct LimitCloseness {
  std::string kind;   ///< "velocity", "position", "torque"
  std::string joint;  ///< "" when the model has no such limit
  double ratio = 0.0;
  double value = 0.0, limit = 0.0;  ///< rad/s, rad or N m: the peak and the limit it meets
};

/// Wall-clock split of a transfer (s).
struct TransferTiming {
  double total_s = 0.0;   ///< Transfer() itself, from set-up to the figures
  double setup_s = 0.0;   ///< building the ReachingProblem of every round
  double solver_s = 0.0;  ///< Ipopt's own work in the last round
  double function_evaluations_s = 0.0;  ///< of the last round
  double rounds_s = 0.0;  ///< the sum of the rounds' solve-and-check times
};

struct TransferResult {
  /// The solver's status, or "limits_violated" (solved on the OCP's grid, but the sampled
  /// reference leaves the model's own joint or velocity ranges).
  std::string status;
  /// One sentence: the duration and the limit that binds, or why there is no motion within the
  /// limits (naming the limit the solver's last iterate breaks most).
  std::string message;
  /// Solved and the reference within the model's limits: exit 0.
  bool ok() const { return search.report.solved() && search.success && within_limits; }

  /// The one solve as a search of one round (the result files' `duration_rounds`): duration,
  /// success (solved within the limits) and its SolveReport (search.report).
  solvers::DurationSearchResult search;
  double initial_duration = 0.0;                 ///< s, T₀: the initial T and the time cost's scale
  bool free_duration = true;                     ///< T a variable of the solve
  double duration_min = 0.0, duration_max = 0.0; ///< s, its bounds (free)
  double time_weight = 0.0;                      ///< w_T (free), the `duration` term's weight
  int iterations_total = 0;                      ///< Ipopt iterations

  /// The tightest limit of each kind on the sampled reference (torque: at the nodes), and the
  /// one that binds: the closest of them when its ratio is ≥ 0.98, else kind "none" (the cost of
  /// time, or T's bound, set the duration; `duration_bound` says which bound T sits on).
  std::vector<LimitCloseness> closeness;
  LimitCloseness binding;
  std::string duration_bound;  ///< "min", "max" or "" (inside, or fixed)

  std::string robot;                      ///< the robot model's name
  std::vector<std::string> joints;        ///< active joint names
  std::vector<double> velocity_limits;    ///< rad/s per active joint
  std::vector<double> start_q, goal_q;    ///< rad, the OCP's end postures
  std::vector<std::string> term_names;    ///< the OCP's cost terms
  std::vector<double> weights;            ///< the file's weights, per term
  std::vector<double> term_values;        ///< normalised term values at the solution
  problems::RobotTask task;               ///< start, goal, map, human path
  dsl::TransferSpec transfer;             ///< rate, kp, settle, ... as used

  formulation::Motion motion;                     ///< the OCP's nodes
  problems::SampledTrajectory reference;          ///< at the controller rate
  problems::SampledTrajectory executed;           ///< the simulated P controller's
  std::vector<Eigen::Vector3d> reference_hand;    ///< m, the tracked point per sample
  std::vector<Eigen::Vector3d> executed_hand;

  problems::Deviation path_deviation, time_deviation;  ///< m
  problems::ControllerLag lag;
  problems::LimitMargins reference_margins, executed_margins;  ///< against the model's ranges
  bool within_limits = false;
  double planned_goal_error = 0.0;   ///< m, |reference hand at the end − goal|
  double executed_goal_error = 0.0;  ///< m, after settling

  TransferTiming timing;  ///< rounds_s: the one solve
  std::vector<std::string> warnings;  ///< also sent to Observer::OnWarning
};

/// Runs the transfer. Progress: OnStage("transfer", header) once the problem is built (header:
/// "robot R, N intervals (scheme), T free in [a, b] s from T0 (time weight w) | T = … s fixed,
/// terms: …", the goal, and the head of the table, as lines), OnIteration for every Ipopt
/// iteration (false stops the solve with "user_stop"), OnRun after the solve (index 0, total 1;
/// detail the table's row), OnWarning when the limits are not met. A failed solve is a status.
/// Throws dsl::InputError when the problem cannot be built at the initial duration (an error of
/// the file's source: at its location), core::WorkBudgetError when the samples exceed the
/// memory budget.
TransferResult Transfer(const TransferInput& input, const TransferOptions& options,
                        Observer& observer);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_TRANSFER_H_
