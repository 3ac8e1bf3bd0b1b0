// The identification use case as one library call: the convex combination of a problem's cost
// terms whose optimal motion reproduces a recording best (docs/method.md, "The upper level"),
// from a loaded identify input (pipeline/identify_input.h). Identify solves with the input's
// method through the method registry (pipeline/method_registry.h), then computes what the
// solution means: the RMSD to the recording, the joints that leave their ranges, the
// identifiability report at the solution and each single term's own optimum (w = eᵢ) and RMSD.
// JointIdentify (pipeline/joint_identify.h) does the same for several recordings at once.
//
// Never prints and never writes files: progress goes to the Observer, everything else is in the
// IdentifyResult (report/identify_result.h writes result.json and the figures from it).
#ifndef INVOC_PIPELINE_IDENTIFY_H_
#define INVOC_PIPELINE_IDENTIFY_H_

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "formulation/identifiability.h"
#include "formulation/motion_limits.h"
#include "formulation/reaching_problem.h"
#include "pipeline/identify_input.h"
#include "pipeline/method_registry.h"
#include "pipeline/observer.h"
#include "pipeline/weight_uncertainty.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

struct IdentifyOptions {
  std::string file;            ///< the file the input came from (result.json, titles, messages)
  std::string recording_name;  ///< what the recording is; empty: the input's source file
  std::string method;          ///< empty: the input's identify.method
  /// Method options on top of those of the identify block (MethodOptionsFromSpec); checked
  /// against the method's table (an unknown option or a value out of range throws
  /// std::invalid_argument).
  MethodOptions method_options;
  /// A parametric bootstrap of the weights after the identification (pipeline/weight_bootstrap.h;
  /// needs the linearised region); none when empty.
  std::optional<BootstrapOptions> bootstrap;
  /// When the command began, for timing.total_s (loading included).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// Wall-clock split (s).
struct IdentifyTiming {
  double total_s = 0.0;                 ///< from IdentifyOptions::started to the end
  double setup_s = 0.0;                 ///< the problem's and the method's set-up
  double solver_s = 0.0;                ///< in the solvers
  double function_evaluations_s = 0.0;
  double identifiability_s = 0.0;
  double single_terms_s = 0.0;
  double weight_uncertainty_s = 0.0;   ///< the weights' confidence region
  double bootstrap_s = 0.0;            ///< the parametric bootstrap (when asked for)
};

struct IdentifyResult {
  std::string file;            ///< IdentifyOptions::file
  std::string recording_name;  ///< the recording's name
  std::string method;          ///< the method used
  std::string count_word;      ///< what report.iterations counts ("iterations", "evaluations")
  bool solves_lower_level = false;  ///< the method iterates on the lower level (no KKT NLP)

  /// status, message, iterations (or evaluations), objective, NLP sizes and the returned point's
  /// kind, as the method reported them; status is "interrupted" when a signal stopped a solve
  /// that had not converged.
  solvers::SolveReport report;
  bool converged = false;      ///< the method's own sense of success (exit status 0)

  std::vector<std::string> terms;
  std::vector<double> initial_weights;
  std::vector<double> weights;  ///< identified (the initial weights where the method gave none)
  std::vector<double> x;        ///< the lower-level point the motion comes from
  formulation::Motion motion;   ///< the identified motion
  std::vector<double> start_q, goal_q;

  double rmsd_mm = 0.0;          ///< recording vs motion under the input's distance
  /// The RMSD's two definitions (docs/method.md, "RMSD"): over the nodes, uniform in time
  /// (= rmsd_mm), and uniformly in arc length (IdentifyProblem::RmsdArcLengthMm).
  double rmsd_time_mm = 0.0, rmsd_arclength_mm = 0.0;
  double fit_residual_mm = 0.0;  ///< of the smooth fit of the recorded path
  std::vector<double> single_term_rmsd_mm;      ///< per term, NaN where its solve gave no point
  std::vector<std::string> single_term_status;  ///< per term
  std::vector<double> term_values;              ///< normalised term values at x
  std::vector<double> references;               ///< the terms' normalisation references
  MethodFigures method_figures;                 ///< the method's own keys (method_registry.h)
  solvers::NlpSize lower_nlp;                   ///< sizes of the lower-level NLP

  /// The identified motion against every limit of the model and the file (active, violated,
  /// whether the lower level kept it); range_warnings are its violations.
  formulation::LimitCheck limits;
  std::vector<std::string> range_warnings;      ///< limits the motion breaks
  std::vector<std::string> method_warnings;     ///< the method's doubts (MethodResult::warnings)
  formulation::IdentifiabilityReport identifiability;
  bool identifiability_ok = true;  ///< false: the analysis failed (its reason in warnings)
  /// The weights' linearised confidence region under the tracker noise (identify.noise, or
  /// estimated): ok = false with its reason when it could not be computed.
  WeightUncertainty weight_uncertainty;
  /// The bootstrap cloud when IdentifyOptions::bootstrap asked for one and the region was
  /// available (else bootstrap_error says why not).
  std::optional<WeightBootstrap> bootstrap;
  std::string bootstrap_error;
  /// range_warnings, then the identifiability report's warnings (each also sent to
  /// Observer::OnWarning).
  std::vector<std::string> warnings;

  IdentifyTiming timing;
};

/// Identifies the weights. Events: OnStage "identify" (model, intervals, method — the header
/// line), "recording" and "initial weights" after the set-up, the method's own ("kkt",
/// "nested", "evaluation"), each Ipopt iteration of the method's solve, and OnWarning for each
/// warning. Throws dsl::InputError (FILE:LINE:COL) for input the problem or the method's options
/// reject, std::invalid_argument for an unknown method or a bad method option of
/// `options.method_options`. Solver failures are statuses in the result.
IdentifyResult Identify(const IdentifyInput& input, const IdentifyOptions& options,
                        Observer& observer = SilentObserver());

/// formulation::AnalyzeIdentifiability at the solution, never throwing: a failed analysis gives
/// an empty report with the reason as a warning and *ok = false.
formulation::IdentifiabilityReport IdentifiabilityOrWarning(core::BlockNlp& llp,
                                                            const std::vector<double>& x,
                                                            const std::vector<double>& weights,
                                                            const std::vector<std::string>& terms,
                                                            bool* ok);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_IDENTIFY_H_
