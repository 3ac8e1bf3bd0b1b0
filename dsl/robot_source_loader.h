// Transfer files (docs/transfer.md): the `source: robot:` / `source: icub:` block, the
// `transfer:` block, URDF robots (`model: robot.urdf` with `source.robot.base_link/tip_link`) and
// identified weights read from an identify result.json (JSON is YAML, so yaml-cpp reads it and
// its errors carry FILE:LINE:COL like any other).
#ifndef INVOC_DSL_ROBOT_SOURCE_LOADER_H_
#define INVOC_DSL_ROBOT_SOURCE_LOADER_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "costs/cost_registry.h"
#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "models/arm_model.h"
#include "problems/robot_source.h"

namespace invoc::dsl {

/// Parses `source.<kind>` (kind robot or icub). Weights from `weights:` (a result.json path or
/// a map term: weight) are written into `costs`: a listed term takes its identified weight, an
/// identified term not listed is added with default options; a listed term without an
/// identified weight is an error at its key.
RobotSourceSpec ParseRobotSource(const std::string& file, const std::string& directory,
                                 const std::string& kind, const YAML::Node& node,
                                 const costs::CostRegistry& registry,
                                 std::vector<CostSpec>* costs);

/// Parses the `transfer:` block (ranges in docs/dsl.md) and checks its controller samples at the
/// longest duration, max_duration, with CheckTransferBudget.
TransferSpec ParseTransferBlock(const std::string& file, const YAML::Node& node);

/// Joints assumed when a transfer's samples are estimated before the robot is loaded: the most
/// active joints any model may have (models/arm_model.h), so that a transfer `validate` accepts
/// is not refused later by the run's own check with the robot's count (the iCub arm has 4-7).
inline constexpr int kNominalTransferJoints = models::kMaxActiveJoints;

/// Upper bound of source.robot.human.duration (s), as of discretization.duration.
inline constexpr double kMaxHumanDuration = 3600.0;

/// Throws an InputError at `at` (the transfer block's rate, settle or max_duration key when it
/// is a map, else the node itself) when the transfer's execution at `duration` s
/// (problems::EstimateExecution) exceeds the memory or work budget (core/work_budget.h); the
/// message names the keys that shrink it (`remedy`, by default the transfer block's) and
/// --max-memory / --max-work.
void CheckTransferBudget(const std::string& file, const YAML::Node& at, const TransferSpec& t,
                         double duration, const std::string& remedy = "");

/// True for a path ending in ".urdf".
bool IsUrdfPath(const std::string& path);

/// The robot of a file whose `model` is a URDF: the chain source.robot.base_link → tip_link,
/// point `hand` at the tip link's origin and `elbow` at elbow_link's (if given). InputError at
/// `model` or at the source when the links are missing or wrong.
models::ArmModel LoadUrdfRobot(const ProblemSpec& spec);

/// The human model named by source.robot.human.model (for its reach).
models::ArmModel LoadHumanModel(const ProblemSpec& spec);

/// A problems::RobotSourceError placed at the option it names (or the source block).
InputError RobotSourceErrorAt(const ProblemSpec& spec, const problems::RobotSourceError& e);

/// What `invoc transfer` resolves from a file before it solves. `invoc validate` runs it on
/// transfer files too, so that what validate accepts transfer does not refuse.
struct TransferTask {
  models::ArmModel robot;  ///< the OCP's robot: the model's joint ranges shrunk by joint_margin
  problems::RobotTask task;
  TransferSpec transfer;  ///< the file's `transfer` block, or the defaults
  double initial_duration = 0.0;  ///< s: discretization.duration, else the human reach's
};

/// Loads the robot (checking the file against it), resolves start, goal and map
/// (problems::ResolveRobotTask: the start within the ranges, the goal inside the workspace and
/// reachable) and the initial duration; the transfer's samples at the human reach's duration
/// checked against the budget (CheckTransferBudget's estimate) at human.duration or human.file.
/// InputError at the option concerned; a file without a
/// robot source is an error at its root.
TransferTask ResolveTransferTask(const ProblemSpec& spec);

/// The robot's forward problem for a resolved task and a duration: the file's terms and
/// discretisation on `robot`, start q = task.start_q, goal = the task's hand position.
formulation::ReachingSpec MakeTransferReachingSpec(const ProblemSpec& spec, models::ArmModel robot,
                                             const problems::RobotTask& task, double duration);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_ROBOT_SOURCE_LOADER_H_
