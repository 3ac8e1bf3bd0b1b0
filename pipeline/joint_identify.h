// One weight vector from several recordings at once (formulation/joint_identify_problem.h): the
// kitchen pipeline's `identify_from: members` identifies each cluster from all its members
// jointly, one KKT lower-level block per member (each with its own duration, start and goal
// from its own smoothed recording), instead of from the medoid alone. The method is kkt (the
// joint problem stacks KKT blocks; the registry's methods work on one IdentifyProblem).
//
// Never prints, never writes files (report::WriteJointIdentifyResult in
// report/identify_result.h writes them).
#ifndef INVOC_PIPELINE_JOINT_IDENTIFY_H_
#define INVOC_PIPELINE_JOINT_IDENTIFY_H_

#include <chrono>
#include <string>
#include <vector>

#include "formulation/identifiability.h"
#include "formulation/reaching_problem.h"
#include "pipeline/identify_input.h"
#include "pipeline/observer.h"
#include "pipeline/weight_uncertainty.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

struct JointIdentifyOptions {
  std::string file;                  ///< the pipeline file (result.json, titles)
  std::vector<std::string> names;    ///< the members' recordings' names, one per input
  int representative = 0;            ///< the member whose motion is written and drawn
  /// When the command began, for timing.total_s.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct JointMember {
  std::string name;
  formulation::Motion motion;  ///< its identified motion
  double rmsd_mm = 0.0;        ///< over the nodes, uniform in time (docs/method.md, "RMSD")
  double rmsd_arclength_mm = 0.0;  ///< uniformly in arc length
  std::vector<double> start_q, goal_q;
  /// This recording alone at the joint weights (its J and noise only): the region the joint one
  /// is compared with.
  WeightUncertainty weight_uncertainty;
};

struct JointIdentifyResult {
  std::string file;
  std::vector<std::string> names;
  int representative = 0;
  solvers::SolveReport report;       ///< the joint KKT NLP's
  bool converged = false;
  std::string lower_status;          ///< the stacked lower level's solve at the initial weights
  int lower_iterations = 0;
  double lower_total_s = 0.0;
  double kkt_setup_s = 0.0;
  double stationarity_residual = 0.0;  ///< NaN: no KKT solution
  std::vector<std::string> terms;
  std::vector<double> initial_weights, weights;
  std::vector<JointMember> members;
  double rmsd_mm = 0.0;                ///< RMS over the members' nodes
  std::vector<double> single_term_rmsd_mm;  ///< per term, RMS over the members
  formulation::IdentifiabilityReport identifiability;
  bool identifiability_ok = true;
  /// The joint estimate's linearised region (J stacked over the members; AnalyzeJointWeight-
  /// Uncertainty): ok = false with its reason when it could not be computed.
  WeightUncertainty weight_uncertainty;
  double weight_uncertainty_s = 0.0;
  std::vector<std::string> warnings;
  double setup_s = 0.0, solver_s = 0.0, function_evaluations_s = 0.0, total_s = 0.0;
};

/// `inputs` from MakeIdentifyInput, one per member. Throws std::invalid_argument for no members
/// or names that do not match, dsl::InputError for input the problem rejects. Warnings go to
/// `observer` as well.
JointIdentifyResult JointIdentify(const std::vector<IdentifyInput>& inputs,
                                  const JointIdentifyOptions& options,
                                  Observer& observer = SilentObserver());

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_JOINT_IDENTIFY_H_
