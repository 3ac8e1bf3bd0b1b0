// The plain values of a parsed problem file (dsl::ProblemSpec and its blocks). Nothing here
// reads YAML or builds anything: the parser (dsl/problem_loader.h), the robot-source block
// parser (dsl/robot_source_parser.h) and the source registry (dsl/source_registry.h) all
// produce or read these values, so each of them includes this header rather than one another
// (the problem_loader <-> robot_source_loader include cycle of issue 14). The defaults of the
// scalar members are the schema's (dsl/problem_schema.h), written there once.
#ifndef INVOC_DSL_PROBLEM_SPEC_H_
#define INVOC_DSL_PROBLEM_SPEC_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "dsl/model_loader.h"
#include "dsl/input_error.h"
#include "dsl/problem_schema.h"
#include "formulation/reaching_problem.h"
#include "problems/motion_onset.h"
#include "problems/robot_source.h"
#include "problems/tum_kitchen.h"

namespace invoc::dsl {

/// A place in the problem file (1-based; 0: unknown), for errors found after parsing.
struct Location {
  int line = 0;
  int column = 0;
};

/// Start or goal of the task: joint angles, or a position of a named point.
struct EndpointSpec {
  std::vector<double> q;         ///< rad, active joints in model order; empty for a position
  std::vector<double> position;  ///< m, base frame; empty for joint angles
  std::string point = DefaultString("task.start.point");
  Location where;    ///< the endpoint's map
  Location values;   ///< the q or position list
  bool is_position() const { return q.empty(); }
};

/// One cost term as the file gives it.
struct CostSpec {
  std::string name;
  costs::TermOptions options;     ///< term options, registry defaults filled in
  std::optional<double> weight;   ///< nullopt: the default 1/n
  std::optional<double> reference;  ///< nullopt: 'auto'
  Location where;  ///< the term's key (or list entry)
  /// A user-defined term's integrand (dsl/node_expression.h); "": the registry's term `name`.
  std::string expression;
  Location expression_where;  ///< the expression's first character
  /// A user-defined term's `at` (fraction of the duration, in [0, 1]): evaluated at the node
  /// nearest to at·T instead of integrated (formulation::TermChoice::at); −1: integrated.
  double at = -1.0;
};

/// One `bounds.expressions` entry: lower <= expression <= upper at every node (equal: both), or
/// only at `at` (a via-point) or over the window [from, to] (fractions of the duration).
struct ExpressionConstraintSpec {
  std::string name;
  std::string expression;
  double lower = DefaultNumber("bounds.expressions.lower");
  double upper = DefaultNumber("bounds.expressions.upper");
  /// `equal: [a, b, c]`: a vector expression equal to these, one equality per component.
  std::vector<double> equal_vector;
  double at = -1.0;             ///< ≥ 0: a point constraint at at·T (the nearest node)
  double from = DefaultNumber("bounds.expressions.from");  ///< a window [from·T, to·T]
  double to = DefaultNumber("bounds.expressions.to");
  Location where;             ///< the entry's map
  Location expression_where;  ///< the expression's first character
};

/// The column map of a generic CSV file (`source.tracking.columns`).
struct ColumnMapSpec {
  std::string time;                ///< "" : no time column
  std::vector<std::string> hand;   ///< 3 names
  std::vector<std::string> elbow;  ///< 3 names, or empty
  Location where;
};

/// The `source: robot:` / `source: icub:` block of a transfer file (dsl/robot_source_loader.h).
struct RobotSourceSpec {
  problems::RobotSourceOptions options;
  std::string weights_file;               ///< identify result.json the weights came from, or ""
  std::string human_model = DefaultString("source.robot.human.model");  ///< the default scale's
  std::string base_link, tip_link, elbow_link;  ///< a URDF robot's chain and elbow link
  std::map<std::string, Location> where;  ///< option key (RobotSourceError::key) → place
};

/// The `transfer:` block: duration, controller and safety margins.
struct TransferSpec {
  double rate = DefaultNumber("transfer.rate");  ///< Hz, controller rate of the sampled reference
  double kp = DefaultNumber("transfer.kp");      ///< 1/s, P gain of the simulated joint controller
  /// `duration: free` (default) or `fixed`
  bool free_duration = DefaultString("transfer.duration") == "free";
  double time_weight = DefaultNumber("transfer.time_weight");  ///< w_T of the cost of time
  double max_duration = DefaultNumber("transfer.max_duration");  ///< s
  /// The OCP's velocity bounds: limit × (1 − margin).
  double velocity_margin = DefaultNumber("transfer.velocity_margin");
  /// deg: the OCP's joint ranges shrunk by this at both ends.
  double joint_margin = DefaultNumber("transfer.joint_margin");
  double settle = DefaultNumber("transfer.settle");  ///< s simulated after the reference stops
  Location where;
};

/// The `source:` block (identify, transfer): `tracking` (dsl/source_registry.h), robot, icub.
struct SourceSpec {
  std::string kind;      ///< "tracking"
  std::string file;      ///< path resolved against the problem file's folder
  std::string format = DefaultString("source.tracking.format");
  std::optional<ColumnMapSpec> columns;  ///< nullopt: the trajectory.csv column names
  std::string length_unit = DefaultString("source.tracking.length_unit");  ///< m | cm | mm
  std::string time_unit = DefaultString("source.tracking.time_unit");      ///< s | ms
  double rate = 0.0;                     ///< Hz for files without a time column; 0: not given
  Location where;
  Location file_where;  ///< the `file` value
  /// format tum-kitchen: the TUM keys (docs/sources.md; poses_file is `file`'s name, labels.csv
  /// next to it) and which of the file's reaches is the recording: `segment`, an index from 0
  /// or a segment name "<first>-<last>" ("": the file must hold exactly one reach).
  problems::TumKitchenOptions tum;
  std::string segment;
  Location segment_where;
  std::optional<RobotSourceSpec> robot;  ///< kinds robot and icub (transfer)
};

/// The `identify:` block.
struct IdentifySpec {
  std::string method = DefaultString("identify.method");      ///< kkt | nested | nested-gradient
  std::string distance = DefaultString("identify.distance");  ///< path | time
  bool match_elbow = DefaultBool("identify.match_elbow");
  /// Whether the lower level keeps the file's `bounds` (an MPCC); unset: when the file has a
  /// `bounds` block. false with a `bounds` block: the limits are only checked afterwards.
  std::optional<bool> lower_level_limits;
  std::string nlopt_algorithm;    ///< "" : the method's default
  int max_evaluations = DefaultInteger("identify.max_evaluations");
  double max_time = -1.0;  ///< nested methods: wall-clock limit of the outer loop (s); < 0: none
  /// "costs" (the costs' weights), "equal", or "map" (initial_weight_map, others 0).
  std::string initial_weights = DefaultString("identify.initial_weights");
  std::map<std::string, double> initial_weight_map;
  int path_fit_degree = DefaultInteger("identify.path_fit_degree");
  Location where;
  /// Polynomial smoothing of the recording before it is compared and before start and goal are
  /// taken from it (formulation/recording_smoothing.h): degree d (0: none), rest ends.
  int smoothing = DefaultInteger("identify.smoothing");
  bool smoothing_rest_ends = DefaultBool("identify.smoothing_rest_ends");
  /// identify.single_terms: solve each candidate term alone for the single-term RMSDs (Fig. 7 of
  /// the paper, single_terms.svg); false skips those K forward solves.
  bool single_terms = DefaultBool("identify.single_terms");
  /// identify.noise: tracker noise σ per coordinate (mm) for the weights' confidence region
  /// (pipeline/weight_uncertainty.h); 0: not given (estimated).
  double noise_hand_mm = 0.0;
  double noise_elbow_mm = 0.0;
  /// identify.trim: onset and offset found from the hand speed (problems/motion_onset.h) and the
  /// samples outside them dropped before anything else; false (the default): the whole recording.
  bool trim = DefaultBool("identify.trim");
  problems::MotionOnsetOptions trim_options;
  Location trim_where;
  /// identify.free_ends: {tolerance: rad}: start and goal postures chosen by the upper level
  /// within ± tolerance of those stated (formulation::IdentifySpec::free_ends_tolerance); 0: fixed.
  double free_ends_tolerance = 0.0;
  Location free_ends_where;
  /// identify.prior: a prior on the weights for a MAP estimate instead of the maximum
  /// likelihood one (docs/method.md, "MAP estimate"); kind "" (the default): none. gaussian:
  /// N(prior_mean, prior_sd² I); dirichlet: Dir(prior_alpha), every α_i ≥ 1. Needs noise_hand_mm.
  std::string prior_kind;
  std::vector<double> prior_mean;
  double prior_sd = 0.0;
  std::vector<double> prior_alpha;
  Location prior_where;
};

/// The `solver:` block.
struct SolverSpec {
  std::map<std::string, std::string> ipopt;  ///< passed through as text
  int max_iter = -1;                         ///< < 0: Ipopt's default
  double max_cpu_time = -1.0;                ///< < 0: Ipopt's default
  double max_wall_time = -1.0;               ///< s, per solve; < 0: none
  int print_level = DefaultInteger("solver.print_level");
};

/// A parsed, validated problem file. Plain values: nothing is built yet.
struct ProblemSpec {
  std::string file;       ///< the file as named (for messages)
  std::string directory;  ///< its folder; relative paths in the file are resolved against it
  std::string description;

  std::string model;       ///< name or path as written
  std::string model_path;  ///< resolved model file
  /// `model: {urdf, base_link, tip_link, elbow_link}`: the URDF chain ("" with the other forms,
  /// where a URDF's chain comes from source.robot).
  std::string urdf_base_link, urdf_tip_link, urdf_elbow_link;
  ParameterOverrides parameters;
  std::map<std::string, Location> parameter_locations;
  Location model_where;

  int intervals = DefaultInteger("discretization.intervals");
  core::Scheme scheme = core::ParseScheme(DefaultString("discretization.scheme"));
  std::optional<double> duration;  ///< s; required for solve (free: the initial T)
  /// `discretization.duration: {free: true, min, max, initial}`: T a decision variable.
  bool duration_free = false;
  double duration_min = 0.0, duration_max = 0.0;  ///< s, with duration_free
  Location duration_where;
  Location discretization_where;
  Location intervals_where;  ///< the `intervals` value (unset: the default N)

  std::optional<EndpointSpec> start, goal;
  Location task_where;

  std::vector<CostSpec> costs;
  double regularization = DefaultNumber("regularization");
  bool joint_bounds = DefaultBool("bounds.joints");
  bool velocity_bounds = DefaultBool("bounds.velocities");
  formulation::MotionLimits limits;  ///< the rest of the `bounds` block
  std::vector<ExpressionConstraintSpec> constraint_expressions;  ///< `bounds.expressions`
  /// `initial_guess: FILE` (resolved; a trajectory.csv or a result folder holding one), or the
  /// CLI's --warm-start RESULT (docs/dsl.md, "Initial guesses"); "": the minimum-jerk guess.
  std::string initial_guess;
  Location initial_guess_where;                 ///< the key's value (0: from the command line)
  std::string initial_guess_from = "initial_guess";  ///< for messages: the key or "--warm-start"
  /// --warm-start: also start Ipopt's barrier near its end (MakeSolverOptions).
  bool warm_start = false;
  bool has_bounds = false;           ///< the file has a `bounds` block (identify: keep limits)
  Location bounds_where;
  SolverSpec solver;
  std::optional<SourceSpec> source;
  std::optional<IdentifySpec> identify;
  std::optional<TransferSpec> transfer;

  Location root_where;

  /// The weight of each term: as given, or 1/n for a term without one.
  std::vector<double> Weights() const;
  /// An InputError at a location of this file.
  InputError ErrorAt(const Location& where, const std::string& message,
                     ErrorCode code = ErrorCode::kInvalid, const std::string& key = std::string()) const;
  /// Where the key of dotted path `key` is in this file: an endpoint's map (task.start...,
  /// task.goal...), a cost term's key (costs.NAME...), a section's or value's place
  /// (discretization.intervals, discretization.duration, discretization, task, bounds,
  /// initial_guess, model, parameters.NAME, source, identify); else, and where the file does
  /// not have the key, the file's root.
  Location WhereOf(const std::string& key) const;
  /// An InputError at WhereOf(key), carrying `key` (kBuild: a problem that cannot be built).
  InputError ErrorAtKey(const std::string& key, const std::string& message,
                        ErrorCode code = ErrorCode::kBuild) const;
};

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PROBLEM_SPEC_H_
