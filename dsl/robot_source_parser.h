// The blocks of a transfer file (docs/transfer.md) as plain values: the `source: robot:` /
// `source: icub:` block, the `transfer:` block, URDF robots (`model: robot.urdf` with
// `source.robot.base_link/tip_link`) and identified weights read from an identify result.json
// (JSON is YAML, so yaml-cpp reads it and its errors carry FILE:LINE:COL like any other).
// The problem parser (dsl/problem_loader.cc) calls these; the transfer task built from them is
// dsl/robot_source_loader.h, which uses the problem loader in turn — this header depends on
// dsl/problem_spec.h only, so the two loaders no longer include each other.
#ifndef INVOC_DSL_ROBOT_SOURCE_PARSER_H_
#define INVOC_DSL_ROBOT_SOURCE_PARSER_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "costs/cost_registry.h"
#include "dsl/problem_spec.h"
#include "dsl/yaml_error.h"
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

/// The budget message for the transfer's execution at `duration` s (problems::EstimateExecution
/// at kNominalTransferJoints), or "" within the budget; `remedy` names the keys that shrink it.
std::string TransferBudgetExcess(const TransferSpec& t, double duration,
                                 const std::string& remedy);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_ROBOT_SOURCE_PARSER_H_
