// The transfer use case (docs/transfer.md): the forward problem re-solved with (identified)
// weights on a robot arm for a start and goal on the robot, given directly or mapped from a
// human reach. The duration grows from the initial one until the joint velocity limits hold on
// the output sampled at the controller rate (solvers/transfer.h); the reference is then executed
// by a simulated per-joint P controller, and the result carries the motions, the deviations of
// the execution from the plan and the margins to the model's limits.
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

/// Nothing to choose yet: the file's `transfer:` block and solver options decide the run.
/// A struct so that options can be added without changing the call.
struct TransferOptions {};

/// Wall-clock split of a transfer (s).
struct TransferTiming {
  double total_s = 0.0;   ///< Transfer() itself, from set-up to the figures
  double setup_s = 0.0;   ///< building the ReachingProblem of every round
  double solver_s = 0.0;  ///< Ipopt's own work in the last round
  double function_evaluations_s = 0.0;  ///< of the last round
  double rounds_s = 0.0;  ///< the sum of the rounds' solve-and-check times
};

struct TransferResult {
  /// The last round's solver status, or "velocity_limits_not_met" (solved, but no duration up
  /// to max_duration met the limits) or "limits_violated" (solved within the velocity limits on
  /// the OCP's grid, but the sampled reference leaves the model's own joint or velocity ranges).
  std::string status;
  std::string message;  ///< the duration search's sentence
  /// Solved, the velocity limits met and the reference within the model's limits: exit 0.
  bool ok() const { return search.report.solved() && search.success && within_limits; }

  /// Rounds, final duration, success, and the last round's SolveReport (search.report).
  solvers::DurationSearchResult search;
  double initial_duration = 0.0;                 ///< s
  int iterations_total = 0;                      ///< Ipopt iterations over all rounds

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

  TransferTiming timing;
  std::vector<std::string> warnings;  ///< also sent to Observer::OnWarning
};

/// Runs the transfer. Progress: OnStage("transfer", header) once the first round's problem is
/// built (header: "robot R, N intervals (scheme), start T = … s, terms: …", the goal, and the
/// head of the rounds' table, as lines),
/// OnIteration for every Ipopt iteration (false stops the round with "user_stop"), OnRun after
/// every round of the duration search (index = round − 1, total 0: unknown in advance; detail
/// the round's terminal row), OnWarning when the limits are not met. A failed solve is a status.
/// Throws dsl::InputError when the problem cannot be built at the initial duration (an error of
/// the file's source: at its location), core::WorkBudgetError when the samples exceed the
/// memory budget.
TransferResult Transfer(const TransferInput& input, const TransferOptions& options,
                        Observer& observer);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_TRANSFER_H_
