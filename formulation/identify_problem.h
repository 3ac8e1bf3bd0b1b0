// The inverse problem: which convex combination of cost terms reproduces a recorded reach?
//
// The lower level is a ReachingProblem (with its limits only if asked: see core/kkt.h); the upper level
// minimises the mean squared distance, in mm², between recorded and computed points (hand, and
// optionally elbow), over (w, X, λ) subject to the lower level's KKT conditions.
//
// distance = time: node k (time t_k) is compared with the recording at the same normalised
//   time, d² = 10⁶/M Σ_k ‖p(q_k) − P_data(t_k/T)‖².
// distance = path: both paths are parametrised by normalised arc length. The computed path's
//   cumulative chord lengths are upper-level variables S_k with S_0 = 0 and
//   S_{k+1} − S_k − √(‖p_{k+1} − p_k‖² + ε²) = 0 (smoothed chord, ε = 1e-6 m); node k is compared
//   with P(S_k / S_N), where P(σ) is a smooth Chebyshev least-squares fit of the recorded path
//   against its own normalised arc length (degree 12: a reach is smooth; the fit's residual is
//   reported). Equal path length, as in the paper.
#ifndef INVOC_FORMULATION_IDENTIFY_PROBLEM_H_
#define INVOC_FORMULATION_IDENTIFY_PROBLEM_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/kkt.h"
#include "models/recording.h"
#include "formulation/reaching_problem.h"

namespace invoc::formulation {

using models::Recording;

enum class Distance { kPath, kTime };
Distance ParseDistance(const std::string& name);
const char* DistanceName(Distance d);

/// A prior p(w) on the weights for a MAP estimate (docs/method.md, "MAP estimate"). Under white
/// tracker noise σ (mm) per coordinate, −log L = n D / (2σ²) with D the mean squared distance
/// (mm²) and n = nodes × matched points, so the MAP estimate minimises
///   D + (2σ²/n) (−log p(w)):
/// gaussian N(mean, sd² I): + (σ²/(n sd²)) ‖w − mean‖²; dirichlet(α), α_i ≥ 1:
/// − (2σ²/n) Σ (α_i − 1) log w_i. kind "" (the default): none, the maximum likelihood estimate.
struct WeightPrior {
  std::string kind;           ///< "" | "gaussian" | "dirichlet"
  std::vector<double> mean;   ///< gaussian: one per term, on the simplex
  double sd = 0.0;            ///< gaussian
  std::vector<double> alpha;  ///< dirichlet: one per term, ≥ 1
  double noise_mm = 0.0;      ///< σ (mm), > 0 with a prior
};

/// "maximum likelihood", or "MAP (gaussian prior mean [0.5, 0.5], sd 0.1)" /
/// "MAP (dirichlet prior alpha [2, 3])".
std::string PriorLabel(const WeightPrior& prior);
/// The Hessian of −log p(w) (unscaled, diagonal for both kinds): 1/sd² or (α_i − 1)/w_i².
/// Empty without a prior.
std::vector<double> NegLogPriorHessian(const WeightPrior& prior, const std::vector<double>& w);

struct IdentifySpec {
  ReachingSpec llp;      ///< model, candidate terms (weights = initial weights), task, grid
  Recording data;
  Distance distance = Distance::kPath;
  bool use_elbow = false;
  int fit_degree = 12;   ///< Chebyshev degree of the path fit
  /// Keep the lower level's limits (llp.joint_bounds, velocity_bounds, limits): the KKT NLP is
  /// then an MPCC (core/kkt.h). false: every limit is dropped, the paper's problem, and the
  /// identified motion is only checked against the model's limits afterwards.
  bool lower_level_limits = false;
  /// Free end postures (docs/method.md, "Free end postures"): > 0, the start posture and a
  /// joint-angle goal are not fixed at those of llp but chosen by the upper level within
  /// ± this tolerance (rad) per joint: KKT upper-level offsets δ in the start and goal rows,
  /// q_0 = q_start + δ_0, q_N = q_goal + δ_N. 0: fixed. The kkt method only.
  double free_ends_tolerance = 0.0;
  /// A prior on the weights (MAP instead of maximum likelihood); the kkt method only.
  WeightPrior prior;
};

class IdentifyProblem {
 public:
  /// Throws std::invalid_argument for a recording with fewer than 4 samples or mismatched
  /// columns, or elbow matching without elbow data or an elbow point.
  explicit IdentifyProblem(const IdentifySpec& spec);

  ReachingProblem& reaching() { return *reaching_; }
  const IdentifySpec& spec() const { return spec_; }

  /// Builds the single-level NLP, starting from a lower-level solution (x, λ and, with limits,
  /// the bound multipliers z_L, z_U; empty: zeros) at the initial weights. Finalized and ready
  /// to solve; with limits, its complementarity products are relaxed to τ = 0 until the caller
  /// sets τ (core::SetComplementarityRelaxation).
  std::shared_ptr<core::BlockNlp> BuildKkt(const std::vector<double>& llp_x,
                                           const std::vector<double>& llp_lambda,
                                           const std::vector<double>& z_lower = {},
                                           const std::vector<double>& z_upper = {});
  const core::KktLayout& layout() const { return layout_; }
  /// The KKT NLP's initial point for a start — BuildKkt's, and the kkt method's at every later
  /// start of the same NLP (a sweep re-uses one per worker), so that a solve is a function of
  /// its start alone: the weights `w`, the lower-level x, λ and bound multipliers, the arc
  /// lengths S_k of x's paths (distance path) and free-end offsets δ = 0. Sets x0 only.
  void SetKktStart(core::BlockNlp* kkt, const std::vector<double>& w,
                   const std::vector<double>& llp_x, const std::vector<double>& llp_lambda,
                   const std::vector<double>& z_lower = {},
                   const std::vector<double>& z_upper = {}) const;

  /// The pieces of BuildKkt, for a KKT NLP that holds this problem's lower level among others
  /// (formulation/joint_identify_problem.h): the upper-level variables (arc lengths S_k, path
  /// distance) and constraints it needs; its distance blocks, with its lower-level variables
  /// starting at `x_offset`, its own variables at `extra_offset` and rows at `extra_row`, the
  /// mean squared distance (mm²) multiplied by `scale`; and the initial S_k from llp_x.
  int num_extra_variables() const;
  int num_extra_constraints() const;
  void AddDistanceBlocks(core::BlockNlp* kkt, int x_offset, int extra_offset, int extra_row,
                         double scale);
  void InitExtraVariables(core::BlockNlp* kkt, const std::vector<double>& llp_x,
                          int extra_offset) const;

  /// Free end postures: the number of offsets δ (start joints, then a joint goal's; 0 when
  /// fixed), the offsets at a KKT solution vector, and the lower level's end postures set to
  /// those of a KKT solution (the lower level whose KKT conditions it meets: the re-solve,
  /// limits and reports then see them) or back to the resolved ones (BuildKkt does this first).
  int num_free_end_offsets() const { return static_cast<int>(free_end_rows_.size()); }
  std::vector<double> EndOffsets(const std::vector<double>& kkt_x) const;
  void SetEndPostures(const std::vector<double>& kkt_x);
  void ResetEndPostures();

  /// Weights from a KKT solution vector.
  std::vector<double> Weights(const std::vector<double>& kkt_x) const;
  /// Lower-level solution vector from a KKT solution vector.
  std::vector<double> LlpSolution(const std::vector<double>& kkt_x) const;
  /// RMSD (mm) between the recording and a computed motion, under the chosen distance
  /// (computed directly from the motion, independently of the NLP's blocks), over the motion's
  /// nodes — uniform in time: distance time compares node k with the recording at the same
  /// normalised time, distance path with the recording's arc-length fit at the node's normalised
  /// arc length. result.json's rmsd_mm and rmsd_time_mm (docs/method.md, "RMSD").
  double RmsdMm(const Motion& motion) const;
  /// The same paths compared uniformly in arc length: M = 200 points at σⱼ = (j + ½)/M of each
  /// path's normalised arc length (the motion's nodes by Catmull–Rom; the recording's fit),
  /// whatever the distance. A purely geometric figure: every millimetre of path weighs the
  /// same, where the node RMSD weighs the slow ends (many nodes) more. rmsd_arclength_mm.
  double RmsdArcLengthMm(const Motion& motion) const;
  /// The upper-level objective D(x) — the same mean squared distance (mm²) as the KKT objective
  /// blocks — of a lower-level solution vector x, and its gradient ∂D/∂x if `gradient` is not
  /// null. For the nested methods.
  double Distance(const std::vector<double>& llp_x, std::vector<double>* gradient) const;
  /// The prior's term of the KKT objective, (2σ²/n)(−log p(w)) up to a constant in w (0 without
  /// a prior), and its gradient in w when asked.
  double PriorTerm(const std::vector<double>& w, std::vector<double>* gradient) const;
  /// 2σ²/n: the prior's scale against D (n = nodes × matched points).
  double PriorScale() const;
  /// Max |residual| (mm) of the smooth fit of the recorded hand path.
  double fit_residual_mm() const { return fit_residual_mm_; }

 private:
  /// x0's arc lengths S_k of llp_x's matched paths at `extra_offset` (distance path; else none).
  void SetArcLengthStart(std::vector<double>* x0, const std::vector<double>& llp_x,
                         int extra_offset) const;
  /// The prior's blocks on the KKT NLP's weight variables (objective rows; none without one).
  void AddPriorBlocks(core::BlockNlp* kkt) const;
  void AddTimeDistance(core::BlockNlp* kkt, const std::string& point,
                       const std::vector<std::array<double, 3>>& data, double coef, int x_offset);
  void AddPathDistance(core::BlockNlp* kkt, const std::string& point,
                       const std::vector<std::array<double, 3>>& data, double coef, int x_offset,
                       int s0, int row0);

  // Compiled distance pieces per matched point, for Distance(): node (q[, S_k, S_N]; params) →
  // (d², ∇d²) and, for the path distance, chord (q_a, q_b) → (c, ∇c).
  struct PointDistance {
    std::string point;
    core::Function node, chord;
    std::vector<std::vector<double>> node_params;  // per node
  };
  void BuildDistanceFunctions();

  IdentifySpec spec_;
  std::unique_ptr<ReachingProblem> reaching_;
  std::vector<PointDistance> distances_;
  core::KktLayout layout_;
  double fit_residual_mm_ = 0.0;
  std::vector<int> free_end_rows_;  ///< llp rows of q_0 − q_start, then q_N − q_goal
  int free_end_offset_ = -1;        ///< KKT variable of the first δ
};

/// Chebyshev least-squares fit of a 3-D path against its normalised arc length σ ∈ [0, 1]:
/// coefficients c[axis][j] of P_axis(σ) = Σ_j c_j T_j(2σ − 1). `residual_mm` receives the max
/// fit error.
std::array<std::vector<double>, 3> FitPathByArcLength(
    const std::vector<std::array<double, 3>>& path, int degree, double* residual_mm);
/// Normalised cumulative chord lengths of a path (0 … 1).
std::vector<double> NormalizedArcLength(const std::vector<std::array<double, 3>>& path);

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_IDENTIFY_PROBLEM_H_
