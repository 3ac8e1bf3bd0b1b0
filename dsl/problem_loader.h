// Problem files (YAML) → dsl::ProblemSpec → formulation::ReachingSpec and solver options.
//
// The keys are the contract of docs/dsl.md ("Keys"); their table is
// dsl/problem_schema.h and every key is documented in docs/dsl.md. A file is validated as a whole
// before anything is built: unknown keys (with "did you mean"), types, enumerations (with the
// allowed values), cost-term names and options against the cost registry's tables. Every error a
// user can cause is a dsl::InputError "FILE:LINE:COL: message".
//
//   ProblemSpec spec = LoadProblemFile("examples/reach-minjerk.yaml");
//   models::ArmModel model = LoadProblemModel(spec);
//   CheckAgainstModel(spec, model);                     // optional: term options vs. the model
//   formulation::ReachingSpec reaching = MakeReachingSpec(spec, model);
//   solvers::IpoptSolverOptions solver = MakeSolverOptions(spec);
#ifndef INVOC_DSL_PROBLEM_LOADER_H_
#define INVOC_DSL_PROBLEM_LOADER_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/transcription.h"
#include "costs/cost_registry.h"
#include "formulation/reaching_problem.h"
#include "dsl/model_loader.h"
#include "dsl/yaml_error.h"
#include "models/arm_model.h"
#include "problems/robot_source.h"
#include "solvers/ipopt_solver.h"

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
  std::string point = "hand";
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
  std::string human_model = "human-arm";  ///< for the human reach (default scale)
  std::string base_link, tip_link, elbow_link;  ///< a URDF robot's chain and elbow link
  std::map<std::string, Location> where;  ///< option key (RobotSourceError::key) → place
};

/// The `transfer:` block: duration search, controller and safety margins.
struct TransferSpec {
  double rate = 100.0;            ///< Hz, controller rate of the sampled reference
  double kp = 20.0;               ///< 1/s, P gain of the simulated joint controller
  double duration_factor = 1.25;  ///< growth of T per round of the duration search
  double max_duration = 30.0;     ///< s
  double velocity_margin = 0.01;  ///< accept when peak |q̇|/limit < 1 − margin
  double joint_margin = 0.1;      ///< deg: the OCP's joint ranges shrunk by this at both ends
  double settle = 1.0;            ///< s simulated after the reference has stopped
  Location where;
};

/// The `source:` block (identify, transfer). Only `tracking` so far.
struct SourceSpec {
  std::string kind;      ///< "tracking"
  std::string file;      ///< path resolved against the problem file's folder
  std::string format = "csv";
  std::optional<ColumnMapSpec> columns;  ///< nullopt: the trajectory.csv column names
  std::string length_unit = "m";         ///< m | cm | mm (column-mapped files)
  std::string time_unit = "s";           ///< s | ms (column-mapped files)
  double rate = 0.0;                     ///< Hz for files without a time column; 0: not given
  Location where;
  Location file_where;  ///< the `file` value
  std::optional<RobotSourceSpec> robot;  ///< kinds robot and icub (transfer)
};

/// The `identify:` block.
struct IdentifySpec {
  std::string method = "kkt";     ///< kkt | nested | nested-gradient
  std::string distance = "path";  ///< path | time
  bool match_elbow = false;
  std::string nlopt_algorithm;    ///< "" : the method's default
  int max_evaluations = 300;
  double max_time = -1.0;  ///< nested methods: wall-clock limit of the outer loop (s); < 0: none
  /// "costs" (the costs' weights), "equal", or "map" (initial_weight_map, others 0).
  std::string initial_weights = "costs";
  std::map<std::string, double> initial_weight_map;
  int path_fit_degree = 12;
  Location where;
  /// Polynomial smoothing of the recording before it is compared and before start and goal are
  /// taken from it (formulation/recording_smoothing.h): degree d (0: none), rest ends.
  int smoothing = 10;
  bool smoothing_rest_ends = true;
};

/// The `solver:` block.
struct SolverSpec {
  std::map<std::string, std::string> ipopt;  ///< passed through as text
  int max_iter = -1;                         ///< < 0: Ipopt's default
  double max_cpu_time = -1.0;                ///< < 0: Ipopt's default
  double max_wall_time = -1.0;               ///< s, per solve; < 0: none
  int print_level = 0;
};

/// A parsed, validated problem file. Plain values: nothing is built yet.
struct ProblemSpec {
  std::string file;       ///< the file as named (for messages)
  std::string directory;  ///< its folder; relative paths in the file are resolved against it
  std::string description;

  std::string model;       ///< name or path as written
  std::string model_path;  ///< resolved model file
  ParameterOverrides parameters;
  std::map<std::string, Location> parameter_locations;
  Location model_where;

  int intervals = 50;
  core::Scheme scheme = core::Scheme::kTrapezoidal;
  std::optional<double> duration;  ///< s; required for solve
  Location discretization_where;
  Location intervals_where;  ///< the `intervals` value (unset: the default N)

  std::optional<EndpointSpec> start, goal;
  Location task_where;

  std::vector<CostSpec> costs;
  double regularization = 1e-4;
  bool joint_bounds = true;
  bool velocity_bounds = true;
  SolverSpec solver;
  std::optional<SourceSpec> source;
  std::optional<IdentifySpec> identify;
  std::optional<TransferSpec> transfer;

  Location root_where;

  /// The weight of each term: as given, or 1/n for a term without one.
  std::vector<double> Weights() const;
  /// An InputError at a location of this file.
  InputError ErrorAt(const Location& where, const std::string& message) const;
};

/// Reads and validates a problem file.
ProblemSpec LoadProblemFile(const std::string& path,
                            const costs::CostRegistry& registry = costs::CostRegistry::Builtin());

/// LoadProblemFile of a file already read (`root`, as LoadYamlFile gave it for `path`).
ProblemSpec ParseProblemFile(const std::string& path, const YAML::Node& root,
                             const costs::CostRegistry& registry = costs::CostRegistry::Builtin());

/// Parses problem YAML text; errors name `file_label`, relative paths resolve against
/// `directory`.
ProblemSpec ParseProblem(const std::string& yaml_text, const std::string& file_label,
                         const std::string& directory,
                         const costs::CostRegistry& registry = costs::CostRegistry::Builtin());

/// Loads the model with the file's parameter overrides. An unknown parameter name is an
/// InputError at its key in the problem file ("did you mean" among the model's parameters);
/// errors inside the model file name the model file.
models::ArmModel LoadProblemModel(const ProblemSpec& spec);

/// The memory of the NLP of `intervals` intervals of `model` and of Ipopt's factorisation
/// (bytes): the estimate CheckAgainstModel holds against the budget at the intervals key.
double EstimateNlpBytes(int intervals, const models::ArmModel& model);

/// Checks what needs the model: the number of joint angles of q endpoints, point names, and each
/// term's options (by building its integrand: a muscle term on a model without muscles, an
/// unknown point). Throws InputError at the offending place.
void CheckAgainstModel(const ProblemSpec& spec, const models::ArmModel& model,
                       const costs::CostRegistry& registry = costs::CostRegistry::Builtin());

/// The forward problem of a file. Requires `task` (start and goal) and `discretization.duration`
/// (InputError otherwise) and checks joint-angle counts and point names against the model.
formulation::ReachingSpec MakeReachingSpec(const ProblemSpec& spec, models::ArmModel model);

/// The initial weights of identification (identify.initial_weights, default "costs"),
/// normalised to sum 1, in the order of `spec.costs`. InputError where they sum to zero.
std::vector<double> InitialWeights(const ProblemSpec& spec);

/// A `solver.ipopt` map (`where` names it in messages): each key a known Ipopt option and each
/// value a valid setting (solvers::CheckIpoptOption), so that the solve cannot refuse later; an
/// option that names a file (`output_file`, `option_file_name`) is refused at its key.
std::map<std::string, std::string> ParseIpoptOptions(const std::string& file,
                                                     const YAML::Node& node,
                                                     const std::string& where);

/// Ipopt options of the file's `solver:` block (print_level, max_iter, max_cpu_time,
/// max_wall_time, ipopt map).
solvers::IpoptSolverOptions MakeSolverOptions(const ProblemSpec& spec);

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PROBLEM_LOADER_H_
