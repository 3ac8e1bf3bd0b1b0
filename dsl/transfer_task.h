// What a transfer file resolves to before a transfer solves (docs/transfer.md): the robot, its
// task (start, goal, map), the `transfer` block and the initial duration. A value type of the
// file language, produced by dsl::ResolveTransferTask (dsl/robot_source_loader.h) and taken by
// pipeline::Transfer (pipeline/transfer.h).
#ifndef INVOC_DSL_TRANSFER_TASK_H_
#define INVOC_DSL_TRANSFER_TASK_H_

#include "dsl/problem_spec.h"
#include "models/arm_model.h"
#include "problems/robot_source.h"

namespace invoc::dsl {

/// What `invoc transfer` resolves from a file before it solves. `invoc validate` runs the
/// resolution on transfer files too, so that what validate accepts transfer does not refuse.
struct TransferTask {
  models::ArmModel robot;  ///< the OCP's robot: the model's joint ranges shrunk by joint_margin
  problems::RobotTask task;
  TransferSpec transfer;  ///< the file's `transfer` block, or the defaults
  double initial_duration = 0.0;  ///< s: discretization.duration, else the human reach's
};

}  // namespace invoc::dsl

#endif  // INVOC_DSL_TRANSFER_TASK_H_
