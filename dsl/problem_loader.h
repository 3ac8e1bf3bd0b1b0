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
#include "dsl/problem_spec.h"
#include "dsl/yaml_error.h"
#include "models/arm_model.h"
#include "problems/robot_source.h"
#include "solvers/ipopt_solver.h"

namespace invoc::dsl {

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
/// The Ipopt options a warm start (ProblemSpec::warm_start, --warm-start) adds where the file's
/// solver.ipopt does not set them: a barrier parameter and bound push near a solution's.
const std::map<std::string, std::string>& WarmStartIpoptOptions();

}  // namespace invoc::dsl

#endif  // INVOC_DSL_PROBLEM_LOADER_H_
