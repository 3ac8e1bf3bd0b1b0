// The derivative check of a problem file (`invoc check FILE [--kkt]`): the exact gradient,
// constraint Jacobian and Lagrangian Hessian of its forward NLP — and with kkt of the KKT
// single-level reformulation that identify solves — against central finite differences and the
// declared sparsity patterns (core/derivative_check.h). Never prints.
#ifndef INVOC_PIPELINE_DERIVATIVE_CHECK_H_
#define INVOC_PIPELINE_DERIVATIVE_CHECK_H_

#include <memory>
#include <string>
#include <vector>

#include "core/derivative_check.h"
#include "core/nlp.h"
#include "formulation/reaching_problem.h"

namespace invoc::pipeline {

/// The start x0 shifted by pseudo-random amounts in [0.05, 0.3] (a fixed seed), to stay off
/// special values (zeros, active bounds) where a wrong derivative can look right.
std::vector<double> CheckPoint(const core::Nlp& nlp);

/// The forward problem a file's check runs on. An identify file (an `identify` block, or a
/// recorded source): its lower level with start, goal and duration from the recording exactly
/// as pipeline::LoadIdentifyInput resolves them — the problem whose KKT conditions identify
/// solves, with its limits when identify keeps them. Any other file: its forward problem. With
/// `kkt` and a lower level without limits, the joint, velocity and motion limits are dropped
/// (the KKT NLP of identify is then no MPCC). Throws dsl::InputError, problems::DataError (an
/// identify file's recording) or std::invalid_argument (a problem that cannot be built).
std::unique_ptr<formulation::ReachingProblem> MakeCheckedProblem(const std::string& file,
                                                                 bool kkt);

struct NlpDerivativeCheck {
  int variables = 0, constraints = 0;
  int complementarity_pairs = 0;  ///< the KKT NLP's: > 0 it is an MPCC
  core::DerivativeCheckReport report;
};

/// Checks the problem's forward NLP at CheckPoint.
NlpDerivativeCheck CheckForwardDerivatives(formulation::ReachingProblem& problem,
                                           const core::DerivativeCheckOptions& options);

/// Checks the problem's KKT reformulation (third derivatives of the lower level in its Hessian)
/// at the forward check's point, multipliers 0.1 and the problem's weights.
NlpDerivativeCheck CheckKktDerivatives(formulation::ReachingProblem& problem,
                                       const core::DerivativeCheckOptions& options);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_DERIVATIVE_CHECK_H_
