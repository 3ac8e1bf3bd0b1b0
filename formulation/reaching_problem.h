// The lower-level problem of invoc: the optimal reaching motion of an arm under a weighted sum
// of cost terms, transcribed into a node-structured NLP (core/transcription.h).
//
//   node state s = (q, q̇, q̈[, F]), control u = (q⃛[, Ḟ]), ṡ = (q̇, q̈, q⃛[, Ḟ])
//   path constraint (with muscles):  A(q) F − ID(q, q̇, q̈) = 0
//   start: q = q_start, q̇ = q̈ = 0;   goal: q = q_goal or p_hand(q) = p_goal, q̇ = q̈ = 0
//   cost:  Σᵢ wᵢ ∫ ℓᵢ dt / refᵢ  +  ε ∫ (‖q⃛‖²/ref_q⃛ + ‖F‖²/ref_F + ‖Ḟ‖²/ref_Ḟ) dt
//
// refᵢ normalises term i: by default its integral over the *reference motion* of the task, the
// joint-space minimum-jerk interpolation q(t) = q₀ + (q₁ − q₀)(10s³ − 15s⁴ + 6s⁵), s = t/T,
// from the start posture to the posture that inverse kinematics gives for the goal hand position
// (seeded at the start posture), with F = A⁺ ID. It depends only on the model, the duration, the
// start posture and the goal hand position — what a recording fixes too — so weights identified
// from a solved motion's recording come back unscaled. The ε terms regularise the modes that no
// cost term sees (redundant muscle forces, the alternating mode of Ḟ, the joint null space of a
// hand-only cost); docs/method.md ("Regularisation") says why the default ε is 1e-4.
#ifndef INVOC_FORMULATION_REACHING_PROBLEM_H_
#define INVOC_FORMULATION_REACHING_PROBLEM_H_

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/transcription.h"
#include "costs/arm_symbols.h"
#include "costs/cost_registry.h"
#include "models/arm_functions.h"
#include "models/arm_model.h"

namespace invoc::formulation {

/// A configured term: registry name, options, weight and optional fixed reference value.
struct TermChoice {
  std::string name;
  costs::TermOptions options;
  double weight = 1.0;
  std::optional<double> reference;  ///< nullopt: 'auto' (the reference motion)
  /// A user-defined term (docs/dsl.md, "Expressions"): its integrand, built from the node's
  /// symbols; empty: the registry's term `name`.
  std::function<core::Expr(costs::ArmSymbols&)> integrand = {};
  /// ≥ 0: a point term (docs/dsl.md, "Terms at a time"), evaluated at the node nearest to at·T
  /// (a fraction of the duration, snapped as ExpressionLimit::at) instead of integrated; its
  /// 'auto' reference is its value there on the reference motion. −1: integrated.
  double at = -1.0;
};

/// Start or goal: joint angles (rad, active joints) or a position of `point` (m, base frame).
struct Endpoint {
  std::vector<double> q;
  std::vector<double> position;
  std::string point = "hand";
  bool is_position() const { return q.empty(); }
};

/// The postures a ReachingProblem starts from, resolved by ResolveReachPostures.
struct ReachPostures {
  std::vector<double> start_q, goal_q;
  /// The reference motion's end posture: goal_q for a position goal, else the IK posture of the
  /// joint goal's point position (seeded at start_q), see BuildReferenceMotion.
  std::vector<double> reference_goal_q;
};

/// A half-space the named point must stay in: normal · p(q) ≥ offset (m) at every node.
struct PlaneLimit {
  std::string point = "hand";
  std::array<double, 3> normal{0.0, 0.0, 1.0};  ///< unit length
  double offset = 0.0;
};

/// A constraint written as an expression (docs/dsl.md, `bounds.expressions`): at every node
/// lower ≤ g(s, u) ≤ upper, an equality where lower == upper; each finite side is one one-sided
/// path inequality (core/transcription.h), an equality one path constraint. With `at` (a
/// via-point) or a window [from, to] it holds only at the nodes ExpressionLimitNodes gives, as
/// node constraints (core/transcription.h). Times are fractions of the duration T.
struct ExpressionLimit {
  std::string name;
  std::function<core::Expr(costs::ArmSymbols&)> expression;
  double lower = -core::kInf, upper = core::kInf;
  double at = -1.0;             ///< ≥ 0: only at the node nearest to at·T (snapped)
  double from = 0.0, to = 1.0;  ///< the window [from·T, to·T]: the nodes inside it
  bool everywhere() const { return at < 0.0 && from <= 0.0 && to >= 1.0; }
};

/// The nodes (0…N) at which `limit` holds: every node; for `at` the node round(at·N) (the time
/// snapped to the nearest node); for a window the nodes k with from·N ≤ k ≤ to·N (to 1e-9).
/// Throws std::invalid_argument naming the limit when a window holds no node.
std::vector<int> ExpressionLimitNodes(const ExpressionLimit& limit, int intervals);

/// The symbol `t` (s, the time at a node) of expressions (dsl/node_expression.h): one symbol for
/// every problem, which ReachingProblem hands to the transcription (OcpSpec::time).
const core::Expr& NodeTime();

/// Limits of the motion beyond the model's ranges and velocity limits. Per-joint vectors have
/// one entry per active joint (+∞: none for that joint) or are empty.
struct MotionLimits {
  std::vector<double> velocity;      ///< |q̇ᵢ| (rad/s), replacing the model's; empty: the model's
  std::vector<double> acceleration;  ///< |q̈ᵢ| (rad/s²) as bounds; empty: none
  bool torques = false;              ///< |τᵢ| ≤ limit as path inequalities (τ = ID(q, q̇, q̈))
  std::vector<double> torque;        ///< |τᵢ| (N m), replacing the model's; empty: the model's
  std::vector<PlaneLimit> planes;
  std::vector<ExpressionLimit> expressions;
  /// The velocity and torque limit of joint i that applies (the override, else the model's).
  double VelocityLimit(const models::ArmModel& model, int i) const;
  double TorqueLimit(const models::ArmModel& model, int i) const;
};

struct Motion;

struct ReachingSpec {
  models::ArmModel model;
  std::vector<TermChoice> terms;
  Endpoint start, goal;
  double duration = 1.0;  ///< s; with free_duration the initial T (and the reference motion's)
  /// The final time T a decision variable in [duration_min, duration_max] (core/transcription.h,
  /// "Free final time"); the normalisation's references stay those of the reference motion over
  /// `duration`, constants, so the objective's dependence on T is the terms' own.
  bool free_duration = false;
  double duration_min = 0.0, duration_max = core::kInf;
  int intervals = 50;
  core::Scheme scheme = core::Scheme::kTrapezoidal;
  double regularization = 1e-4;  ///< ε, relative to each regularised quantity's reference
  bool joint_bounds = true;      ///< model joint ranges as bounds on q
  bool velocity_bounds = true;   ///< model velocity limits as bounds on q̇
  /// Further limits of the motion (docs/dsl.md, `bounds`), on top of the two above.
  MotionLimits limits;
  /// The postures of start and goal if already resolved (dsl::MakeReachingSpec resolves them to
  /// locate an unreachable goal at its key): ReachingProblem then skips its inverse kinematics.
  /// It checks them against model, start and goal first and resolves afresh if they do not fit,
  /// so a caller that changes those need not reset this (but may, to save the check).
  std::optional<ReachPostures> postures;
  /// An initial guess (docs/dsl.md, "Initial guesses"): a motion whose times cover the grid
  /// [0, duration], interpolated onto the nodes (formulation/motion_resample.h, MotionAt): t and
  /// q required; qd, qdd, qddd and forces where present, else central differences of the level
  /// above on the grid (forces: A⁺ ID as for the reference motion); Ḟ by differences of F.
  /// Null: the minimum-jerk motion.
  std::shared_ptr<const Motion> initial_guess;
};

/// A motion sampled at the nodes: times, joint angles and each named point's positions, and —
/// where the motion comes from a solution (ReachingProblem::Extract) — the rest of the node:
/// joint velocities to jerks, the torques τ = ID(q, q̇, q̈) of the model's inverse dynamics
/// (equal to A(q) F with muscles, the path constraint), the muscle pairs' net forces F and their
/// rates Ḟ (the control), and each
/// point's velocity ṗ = J_p(q) q̇. A motion built from a recording fills only t, q and points;
/// every other member is then empty (writers skip empty members).
struct Motion {
  std::vector<double> t;                                            ///< s
  std::vector<std::vector<double>> q;                               ///< [k][joint] (rad)
  std::map<std::string, std::vector<std::vector<double>>> points;  ///< name → [k][xyz] (m)
  std::vector<std::vector<double>> qd, qdd, qddd;  ///< [k][joint] (rad/s, rad/s², rad/s³)
  std::vector<std::vector<double>> tau;            ///< [k][joint] (N m)
  std::vector<std::string> muscle_names;           ///< the model's muscle pairs, in order
  std::vector<std::vector<double>> forces;         ///< [k][pair] signed net force F (N)
  std::vector<std::vector<double>> force_rates;    ///< [k][pair] their rates Ḟ (N/s)
  std::map<std::string, std::vector<std::vector<double>>> point_velocities;  ///< [k][xyz] (m/s)
};

/// Resolves start, goal and reference end postures (inverse kinematics of position endpoints,
/// joint-count checks). Throws std::invalid_argument as the ReachingProblem constructor does
/// ("task.goal: hand position (…) m is out of reach …"). Needs neither the compiled arm nor the
/// transcription (a joint goal's point is placed by evaluating the symbolic kinematics once):
/// dsl::MakeReachingSpec runs it, so that what `invoc validate` accepts the solve can build,
/// and stores the result in ReachingSpec::postures for the solve to reuse.
ReachPostures ResolveReachPostures(const ReachingSpec& spec);

class ReachingProblem {
 public:
  /// Builds the symbols, the transcription, the normalisation and the initial guess. Throws
  /// std::invalid_argument with a readable message for an unknown term, a wrong number of joint
  /// angles, or a goal that inverse kinematics cannot reach.
  explicit ReachingProblem(const ReachingSpec& spec,
                           const costs::CostRegistry& registry = costs::CostRegistry::Builtin());

  core::Transcription& transcription() { return *transcription_; }
  const core::Transcription& transcription() const { return *transcription_; }
  const ReachingSpec& spec() const { return spec_; }
  const models::ArmFunctions& arm() const { return *arm_; }
  std::vector<std::string> term_names() const;

  /// Resolved start and goal postures (goal: the inverse-kinematics posture for a hand goal).
  const std::vector<double>& start_q() const { return start_q_; }
  const std::vector<double>& goal_q() const { return goal_q_; }
  /// Reference value refᵢ of each term (its integral over the reference motion, or as given).
  const std::vector<double>& references() const { return references_; }
  /// The reference motion's node values (for a hand goal also the initial guess).
  const std::vector<std::vector<double>>& reference_nodes() const { return reference_nodes_; }

  /// Changes the weights (no recompilation).
  void SetWeights(const std::vector<double>& w) { transcription_->SetWeights(w); }
  /// The lower level's rows q_0,i − q_start,i = 0, one per active joint, and for a joint-angle
  /// goal q_N,i − q_goal,i = 0 (empty for a position goal): the rows that free end postures
  /// (formulation/identify_problem.h) relax.
  std::vector<int> StartPostureRows() const;
  std::vector<int> GoalPostureRows() const;
  /// Sets the start posture and, for a joint-angle goal, the goal posture of the lower level
  /// (parameters of its blocks: nothing is recompiled); start_q() and goal_q() keep the
  /// resolved ones. `goal_q` is ignored for a position goal.
  void SetEndPostures(const std::vector<double>& start_q, const std::vector<double>& goal_q);
  /// The motion of a solution vector x: every member of Motion at the nodes. Compiles the point
  /// velocities' function on each call (a few milliseconds): call it once per solution.
  Motion Extract(const double* x) const;
  /// The final time at x (the variable T with a free duration, else spec().duration).
  double Duration(const double* x) const { return transcription_->Duration(x); }
  /// Each term's normalised integral ∫ ℓᵢ dt / refᵢ at x.
  std::vector<double> NormalizedTermValues(const double* x) const;

 private:
  void ResolveEndpoints();
  /// Whether given postures are those of spec_'s start and goal on spec_'s model (0.1 mm).
  bool PosturesFit(const ReachPostures& p) const;
  void BuildReferenceMotion();
  /// Node values of the joint-space minimum-jerk motion from start_q_ to q_end, F = A⁺ ID.
  std::vector<std::vector<double>> MinimumJerkNodes(const std::vector<double>& q_end) const;
  /// Node values of spec_.initial_guess on the grid (see ReachingSpec::initial_guess).
  std::vector<std::vector<double>> GuessNodes(const Motion& guess) const;
  /// Fills F = A⁺ ID(q, q̇, q̈) (when `forces`) and Ḟ by differences of F in node values.
  void FillMuscleForces(std::vector<std::vector<double>>* nodes, bool forces) const;

  ReachingSpec spec_;
  std::unique_ptr<models::ArmFunctions> arm_;
  std::unique_ptr<costs::ArmSymbols> symbols_;
  std::unique_ptr<core::Transcription> transcription_;
  std::vector<double> start_q_, goal_q_, reference_goal_q_, references_;
  std::vector<std::vector<double>> reference_nodes_, guess_nodes_;
};

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_REACHING_PROBLEM_H_
