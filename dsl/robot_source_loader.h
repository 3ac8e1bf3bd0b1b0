// Transfer files (docs/transfer.md): what `invoc transfer` resolves from a parsed problem file
// before it solves (the robot, start, goal, map and initial duration) and the robot's forward
// problem. The blocks themselves are parsed by dsl/robot_source_parser.h (included here, so
// that a caller of this header sees both). The resolved task is a value of its own,
// dsl/transfer_task.h.
#ifndef INVOC_DSL_ROBOT_SOURCE_LOADER_H_
#define INVOC_DSL_ROBOT_SOURCE_LOADER_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "costs/cost_registry.h"
#include "formulation/reaching_problem.h"
#include "dsl/problem_loader.h"
#include "dsl/robot_source_parser.h"
#include "dsl/transfer_task.h"
#include "models/arm_model.h"
#include "problems/robot_source.h"

namespace invoc::dsl {

/// A problems::RobotSourceError placed at the option it names (or the source block).
InputError RobotSourceErrorAt(const ProblemSpec& spec, const problems::RobotSourceError& e);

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
