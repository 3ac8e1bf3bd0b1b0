// Weights with error bars: the linearised confidence region of identified weights under tracker
// noise (docs/method.md, "Confidence region of the weights").
//
// Residuals r(w) (mm) are the matched points' computed positions minus the recording's at the
// nodes, under the identification's distance (time: the recording at the node's normalised time;
// path: the smooth fit of the recorded path at the computed path's normalised arc length), hand
// then elbow, node by node, x y z. The identification minimises ‖r‖²; linearised at ŵ,
//
//   J = ∂r/∂w = ∂r/∂x · ∂x*/∂w   (∂x*/∂w from solvers/lower_level_sensitivity.h),
//
// on the simplex's tangent space (B: k × (k−1) orthonormal, Σ = 0): J_T = J B. The recording's
// noise ε (σ per coordinate, white) reaches the residuals through the (linear or linearised)
// map G from raw samples to the compared reference (smoothing, interpolation or path fit), so
//
//   Cov(δŵ_T) = A G diag(σ²) Gᵀ Aᵀ,   A = (J_TᵀJ_T)⁻¹ J_Tᵀ,
//
// which is σ² (J_TᵀJ_T)⁻¹ when G = I (white noise at the nodes). Its eigen-directions u_j are
// the identifiable combinations of the terms, uᵀw = uᵀŵ ± z s_j (z = 1.96 for 95 %), with the
// RMSD change ‖J_T u‖/√M per unit weight along u (M nodes × matched points).
#ifndef INVOC_PIPELINE_WEIGHT_UNCERTAINTY_H_
#define INVOC_PIPELINE_WEIGHT_UNCERTAINTY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "formulation/identify_problem.h"
#include "models/recording.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

struct WeightUncertaintyOptions {
  /// Tracker noise σ per coordinate (mm) of hand and elbow; ≤ 0: estimated (see
  /// WeightUncertainty::noise_source).
  double hand_noise_mm = 0.0;
  double elbow_noise_mm = 0.0;
  /// How the compared recording came from the raw one (formulation/recording_smoothing.h): the
  /// degree used (0: none) and rest ends.
  int smoothing_degree = 0;
  bool smoothing_rest_ends = true;
  double z = 1.959963984540054;  ///< the normal quantile of the intervals (95 %)
  /// A direction warns when its interval (2 z s) spans more than this fraction of the simplex's
  /// width along it (max uᵢ − min uᵢ).
  double warn_fraction = 0.2;
  solvers::IpoptSolverOptions solver;  ///< the lower-level re-solve at ŵ (for its multipliers)
  /// A MAP estimate's prior (formulation::WeightPrior): the diagonal Hessian H of −log p at ŵ
  /// (formulation::NegLogPriorHessian); the region is then the Laplace posterior's,
  /// Cov = (Cov_lik⁻¹ + Bᵀ H B)⁻¹ on the tangent space. Empty: the likelihood's.
  std::vector<double> prior_hessian;
};

/// One eigen-direction of the covariance: an identifiable (or not) combination of the terms.
struct WeightDirection {
  std::vector<double> direction;  ///< unit, Σ = 0, one entry per term
  double value = 0.0;             ///< uᵀŵ
  double sd = 0.0;                ///< its standard deviation
  double half_width = 0.0;        ///< z · sd
  double rmsd_mm_per_unit = 0.0;  ///< RMSD change (mm) per unit weight along u
  double simplex_width = 0.0;     ///< max uᵢ − min uᵢ
  bool identifiable = true;       ///< 2 · half_width ≤ warn_fraction · simplex_width
  std::string text;               ///< "0.71 hand_jerk - 0.71 torque_change = 0.12 ± 0.9"
};

struct WeightUncertainty {
  bool ok = false;
  std::string error;  ///< why the region could not be computed (ok == false)
  std::vector<std::string> terms;
  std::vector<double> weights;  ///< ŵ
  /// "file" (noise given) or "smoothing residual" / "identification residual" (estimated).
  std::string noise_source;
  /// "likelihood" (the ML estimate's sampling covariance) or "posterior (Laplace)" (with a prior).
  std::string covariance_of = "likelihood";
  double hand_noise_mm = 0.0, elbow_noise_mm = 0.0;  ///< σ used
  int noise_dof = 0;                                 ///< degrees of freedom of an estimate
  double z = 0.0;
  double warn_fraction = 0.0;
  std::vector<std::vector<double>> covariance;  ///< k × k, weight coordinates (rank k − 1)
  std::vector<double> weight_half_width;        ///< z √Cov_ii per term
  std::vector<WeightDirection> directions;      ///< best determined first
  /// √(λ_max/λ_min) of J_TᵀJ_T: the identifiability report's condition number in mm.
  double condition_number = 0.0;
  /// RMSD change (mm) per unit weight along the identifiability report's weak direction (its
  /// figure in this metric); NaN when none was given.
  double weak_direction_rmsd_mm_per_unit = 0.0;
  std::string sensitivity_message;  ///< the lower level's active set (and one-sidedness)
  bool one_sided = false;           ///< weakly active constraints: the linearisation is one-sided
  std::vector<std::string> warnings;
  int residuals = 0;       ///< entries of r
  int noise_samples = 0;   ///< raw coordinates propagated (columns of G)
  double seconds = 0.0;
};

/// The region at ŵ. `x` is the identified lower-level point (the re-solve's warm start);
/// `recording` the recording before smoothing; `weak_direction` optional (the identifiability
/// report's, in term coordinates), for its RMSD per unit weight. Never throws for numerical
/// failures: ok = false with `error`.
WeightUncertainty AnalyzeWeightUncertainty(formulation::IdentifyProblem& problem,
                                           const models::Recording& recording,
                                           const std::vector<double>& weights,
                                           const std::vector<double>& x,
                                           const WeightUncertaintyOptions& options,
                                           const std::vector<double>& weak_direction = {});

/// One recording of a joint identification (pipeline/joint_identify.h): its problem, its
/// recording before smoothing, its part of the identified lower-level point and its options.
struct WeightUncertaintyMember {
  formulation::IdentifyProblem* problem = nullptr;
  const models::Recording* recording = nullptr;
  std::vector<double> x;
  WeightUncertaintyOptions options;
};

/// The region of a joint identification and each recording's own.
struct JointWeightUncertainty {
  /// The joint estimate's: it minimises Σ_j c_j ‖r_j‖² (c_j = 1 / (nodes × points) of recording
  /// j), so M = Σ_j c_j J_Tjᵀ J_Tj and Cov = M⁻¹ (Σ_j c_j² J_Tjᵀ G_j Σ_j G_jᵀ J_Tj) M⁻¹ —
  /// σ² (Σ_j J_TjᵀJ_Tj)⁻¹ for equal grids and white noise: information adds. Noise: each
  /// recording's own σ (given or from its smoothing; the figure shown is their RMS), or one σ
  /// pooled from all the identification residuals.
  WeightUncertainty joint;
  /// Recording j alone at the joint weights: J_j and its noise only.
  std::vector<WeightUncertainty> members;
};

/// The joint region and each recording's at the joint weights ŵ (one lower-level re-solve per
/// recording, warm-started at its x). Never throws for numerical failures: joint.ok = false with
/// the failing recording's reason.
JointWeightUncertainty AnalyzeJointWeightUncertainty(
    const std::vector<WeightUncertaintyMember>& members, const std::vector<double>& weights,
    const std::vector<double>& weak_direction = {});

/// The parametric bootstrap's options and cloud (pipeline/weight_bootstrap.h).
struct BootstrapOptions {
  int replicas = 100;
  std::uint64_t seed = 1;  ///< replica r draws from std::mt19937_64(seed + r)
  int jobs = 1;            ///< worker processes (1: the replicas run in this process)
  /// The replicas' journal (a sweep's results.jsonl, solvers/sweep.h); "" for none. With
  /// `resume`, the replicas it holds are kept and the rest run.
  std::string journal;
  bool resume = false;
  /// Run the replicas on the MPI ranks (the process was started by mpirun:
  /// solvers::SweepMpiLaunched): rank 0 hands them out and writes the journal, ranks 1…K−1
  /// identify them (`jobs` is then ignored). Every rank must call with the same identification.
  bool mpi = false;
};

struct WeightBootstrap {
  int replicas = 0;
  int converged = 0;                         ///< replicas whose identification converged
  std::vector<std::vector<double>> weights;  ///< per converged replica
  std::vector<double> mean;
  std::vector<std::vector<double>> covariance;  ///< k × k, of the converged replicas
  /// Per direction of the linearised region (IdentifyResult::weight_uncertainty.directions):
  /// the cloud's standard deviation along it, and its ratio to the linearised sd.
  std::vector<double> direction_sd;
  std::vector<double> sd_ratio;
  std::uint64_t seed = 1;
  int jobs = 1;
  bool interrupted = false;  ///< Ctrl-C stopped it before every replica ran
  int resumed = 0;           ///< replicas read back from the journal
  std::string mode = "processes";  ///< "processes" (forked workers) or "mpi" (ranks)
  /// false on MPI ranks other than 0: they ran replicas but hold no cloud (write nothing).
  bool root = true;
  double total_s = 0.0;
};

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_WEIGHT_UNCERTAINTY_H_
