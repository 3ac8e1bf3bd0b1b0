// A motion read back from a trajectory.csv (docs/cli.md, "Contracts") for an initial guess
// (docs/dsl.md, "Initial guesses"): the time, the joint angles and, where the file has them, the
// joint velocities to jerks and the muscle pairs' net forces, for one model's joints and muscles.
//
//   t                              s, strictly increasing (required)
//   q_<joint>                      rad, one per active joint of the model (required)
//   qd_<joint>[rad/s], qdd_<joint>[rad/s^2], qddd_<joint>[rad/s^3]   optional, all joints or none
//   F_<pair>[N]                    optional, all muscle pairs or none
//
// (the unit suffix may be left out). Other columns (hand_x, tau_…, speeds) are ignored, except a
// q_ column of a joint the model does not have: that is the trajectory of another arm.
#ifndef INVOC_PROBLEMS_MOTION_CSV_H_
#define INVOC_PROBLEMS_MOTION_CSV_H_

#include <string>
#include <vector>

#include "formulation/reaching_problem.h"

namespace invoc::problems {

/// Reads `path` for a model with active joints `joints` and muscle pairs `muscles`. Throws
/// DataError "FILE:LINE: …" (problems/csv_reader.h) for a missing t or q_ column (naming the
/// model's joints and the file's q_ columns), a q_ column of a joint the model lacks, a
/// derivative or force block given for some joints only, a non-numeric field, times that do not
/// increase, or fewer than two rows. The motion's members other than t, q, qd, qdd, qddd,
/// forces and muscle_names stay empty; a block the file lacks stays empty.
formulation::Motion ReadMotionCsv(const std::string& path, const std::vector<std::string>& joints,
                                  const std::vector<std::string>& muscles);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_MOTION_CSV_H_
