// Identification methods by name (CasADi's plugins-by-name as the model): `kkt`, `nested`,
// `nested-gradient`, and any a program or a test registers. Each method declares its options
// (name, type, default, range, doc) and makes a MethodSession for a loaded problem; a session
// solves the inverse problem from a start and returns a MethodResult — weights, the lower-level
// solution, status, iterations, and its own figures as plain data. identify, sweep and the
// kitchen pipeline all reach a method through MakeMethodSession, the one dispatch point.
//
// Adding a method: one file (pipeline/methods/<name>_method.cc with a function returning its
// MethodInfo) and one registration line in BuiltinMethods() of method_registry.cc (plus the file
// in pipeline/CMakeLists.txt). A program may instead call RegisterMethod at run time
// (tests/pipeline/test_method.h does).
//
// A session is built once per problem and may be solved many times (a sweep's worker re-starts
// the same KKT NLP for every run); each Solve is a function of its start alone.
#ifndef INVOC_PIPELINE_METHOD_REGISTRY_H_
#define INVOC_PIPELINE_METHOD_REGISTRY_H_

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp.h"
#include "dsl/problem_loader.h"
#include "formulation/identify_problem.h"
#include "pipeline/observer.h"
#include "solvers/ipopt_solver.h"

namespace invoc::pipeline {

// ---- options ------------------------------------------------------------------------------

enum class OptionType { kInteger, kNumber, kText };

/// "integer", "number", "text".
const char* OptionTypeName(OptionType type);

/// One option's value: a number (integers are whole numbers) or a text.
struct OptionValue {
  bool is_text = false;
  double number = 0.0;
  std::string text;
  OptionValue() = default;
  OptionValue(double v) : number(v) {}                       // NOLINT(runtime/explicit)
  OptionValue(int v) : number(v) {}                          // NOLINT(runtime/explicit)
  OptionValue(const char* v) : is_text(true), text(v) {}     // NOLINT(runtime/explicit)
  OptionValue(std::string v) : is_text(true), text(std::move(v)) {}  // NOLINT
};

/// Option name → value. What a caller passes holds only the options it sets; after
/// ResolveMethodOptions it holds every option of the method (defaults filled in).
using MethodOptions = std::map<std::string, OptionValue>;

/// One row of a method's option table.
struct MethodOption {
  std::string name;  ///< as in the identify block where it has a key there (identify.<name>)
  OptionType type = OptionType::kNumber;
  OptionValue default_value;
  /// Numbers and integers: the closed range [min, max] (±infinity: unbounded).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// Texts: the allowed values; empty: any text. The default is allowed even when not listed
  /// (e.g. "" for "the method's default").
  std::vector<std::string> choices;
  std::string doc;
};

// ---- what a method produces ---------------------------------------------------------------

/// A method-specific figure for result.json: a number, a whole number, a text or null. `name`
/// is the JSON key; a dot nests ("lower_level.status" is {"lower_level": {"status": ...}}).
struct MethodFigure {
  enum class Kind { kNumber, kInteger, kText, kNull };
  std::string name;
  Kind kind = Kind::kNull;
  double number = 0.0;
  long long integer = 0;
  std::string text;
};

class MethodFigures {
 public:
  void Number(const std::string& name, double v);
  void Integer(const std::string& name, long long v);
  void Text(const std::string& name, const std::string& v);
  void Null(const std::string& name);
  /// The figure of that name, or nullptr.
  const MethodFigure* Find(const std::string& name) const;
  const std::vector<MethodFigure>& list() const { return list_; }

 private:
  void Put(MethodFigure f);
  std::vector<MethodFigure> list_;
};

struct MethodResult {
  /// The solve as the contract keys report it (status, message, iterations, objective, nlp
  /// sizes): the KKT NLP's report for kkt; for the nested methods the inner solve at the
  /// returned weights with the outer loop's status, message, evaluations and objective.
  solvers::SolveReport report;
  bool converged = false;        ///< what the exit status 0 means for this method
  std::vector<double> weights;   ///< the identified weights; empty: the method produced none
  std::vector<double> x;         ///< the lower-level solution at `weights`; empty: none
  std::vector<double> lambda;    ///< its multipliers (may be empty)
  /// The last lower-level iterate known when `x` is empty (kkt: the lower-level solve at the
  /// start); empty: none (then the lower level's initial guess is reported).
  std::vector<double> x_last;
  double setup_s = 0.0;          ///< set-up inside the method (kkt: building the KKT NLP)
  double solver_s = 0.0;         ///< time in the solvers
  double function_evaluations_s = 0.0;
  MethodFigures figures;         ///< method-specific keys of result.json
  /// What the method found doubtful about its own answer (biactive pairs, a re-solve that
  /// moved): each joins the result's warnings.
  std::vector<std::string> warnings;
  /// Not empty: the method's options cannot be used (e.g. an NLopt algorithm the method cannot
  /// run); the text begins with the option's key ("identify.nlopt_algorithm: ..."). The caller
  /// places it at the file's identify block.
  std::string option_error;
};

// ---- a method -----------------------------------------------------------------------------

/// A method prepared for one problem.
class MethodSession {
 public:
  virtual ~MethodSession();
  /// The NLP the method's solver iterates on (kkt: the KKT NLP, built now if not yet; nested:
  /// the lower level), for reports of its size.
  virtual const core::Nlp& nlp() = 0;
  /// Solves from `start` (weights on the simplex). Events go to `observer`. Never throws for
  /// solver outcomes: they are statuses in the result.
  virtual MethodResult Solve(const std::vector<double>& start, Observer& observer) = 0;
};

/// What a method is given: the problem (owned by the caller, outlives the session), the
/// lower level's Ipopt options (from the file's solver block) and its options, resolved.
struct MethodContext {
  formulation::IdentifyProblem* problem = nullptr;
  solvers::IpoptSolverOptions solver_options;
  MethodOptions options;
};

struct MethodInfo {
  std::string name;
  std::string doc;  ///< one line for `invoc list methods`
  std::vector<MethodOption> options;
  /// What MethodResult::report.iterations counts, for the terminal ("iterations",
  /// "evaluations").
  std::string count_word = "iterations";
  /// The method's solver iterates on the lower level itself (no KKT NLP): result.json's "nlp"
  /// then gives the lower level's sizes.
  bool solves_lower_level = false;
  std::function<std::unique_ptr<MethodSession>(const MethodContext&)> make;
};

// ---- the registry -------------------------------------------------------------------------

/// Adds a method. Throws std::invalid_argument for an empty or taken name, a missing factory,
/// or an option table whose default breaks its own range.
void RegisterMethod(MethodInfo info);
/// The method of that name, or nullptr.
const MethodInfo* FindMethod(const std::string& name);
/// Every registered method's name, the built-in ones first in their order.
std::vector<std::string> MethodNames();

/// Checks `given` against the method's option table and fills in defaults. Throws
/// std::invalid_argument naming the method and option for an unknown method or option, a text
/// for a number (or the reverse), a fraction for an integer, a value out of range or not among
/// the choices.
MethodOptions ResolveMethodOptions(const std::string& method, const MethodOptions& given);

/// The options of `method` that the identify block sets (nlopt_algorithm, max_evaluations,
/// max_time where the method declares them), as the command line has always passed them:
/// max_time ≤ 0 means none and is passed as 0.
MethodOptions MethodOptionsFromSpec(const std::string& method, const dsl::IdentifySpec& identify);

/// The one dispatch point: method `name`'s session for `problem`, its options resolved
/// (ResolveMethodOptions; throws as it does).
std::unique_ptr<MethodSession> MakeMethodSession(const std::string& name,
                                                 formulation::IdentifyProblem& problem,
                                                 const solvers::IpoptSolverOptions& solver_options,
                                                 const MethodOptions& options);

/// Typed reads of a resolved option (throw std::out_of_range when absent).
double OptionNumber(const MethodOptions& options, const std::string& name);
int OptionInteger(const MethodOptions& options, const std::string& name);
const std::string& OptionText(const MethodOptions& options, const std::string& name);

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_METHOD_REGISTRY_H_
