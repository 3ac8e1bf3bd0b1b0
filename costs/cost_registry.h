// Cost terms by name, each with a documented option table (key, type, default, doc). dsl/
// validates a problem file's `costs:` entries against these tables before anything is built;
// `invoc list costs` prints them; docs/dsl.md is checked against them by a test.
//
// Every term is a node-local integrand ℓ(s, u) ≥ 0 of the reaching problem; the lower-level cost
// is Σᵢ wᵢ σᵢ ∫ ℓᵢ dt with σᵢ = 1 / (reference value of ∫ ℓᵢ dt) (see costs/normalization.h).
#ifndef INVOC_COSTS_COST_REGISTRY_H_
#define INVOC_COSTS_COST_REGISTRY_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/expr.h"
#include "costs/arm_symbols.h"

namespace invoc::costs {

/// One option of a term: key, type ("number", "string", "axes"), default (as text) and doc.
struct OptionSpec {
  std::string key;
  std::string type;
  std::string default_value;
  std::string doc;
};

/// Option values of one configured term, defaults filled in.
class TermOptions {
 public:
  void SetNumber(const std::string& key, double v) { numbers_[key] = v; }
  void SetString(const std::string& key, const std::string& v) { strings_[key] = v; }
  /// Throws std::out_of_range naming the key if it is absent.
  double Number(const std::string& key) const;
  const std::string& String(const std::string& key) const;
  bool Has(const std::string& key) const {
    return numbers_.count(key) > 0 || strings_.count(key) > 0;
  }

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> strings_;
};

/// A registered cost term.
struct CostTermInfo {
  std::string name;
  std::string doc;
  std::vector<OptionSpec> options;  ///< term-specific options (the common ones are added)
  /// Builds the integrand ℓ(s, u). Throws std::invalid_argument for options that do not fit the
  /// model (an unknown point, an axis letter other than x, y, z).
  std::function<Expr(ArmSymbols&, const TermOptions&)> integrand;
};

class CostRegistry {
 public:
  /// Options every term has: weight and reference (normalisation).
  static const std::vector<OptionSpec>& CommonOptions();

  /// Adds a term; throws std::logic_error for a duplicate name.
  void Register(CostTermInfo info);
  /// The term or nullptr.
  const CostTermInfo* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  /// All options of a term: common ones first.
  std::vector<OptionSpec> AllOptions(const std::string& name) const;
  /// Options with their defaults, for a term's name. Throws std::out_of_range if unknown.
  TermOptions Defaults(const std::string& name) const;

  /// The registry with every built-in term.
  static const CostRegistry& Builtin();

  /// Plain-text table of every term and its options (`invoc list costs`).
  std::string Describe() const;

 private:
  std::vector<CostTermInfo> terms_;
};

/// Registers the built-in terms, one line per term (no static initialisers).
void RegisterBuiltinCosts(CostRegistry* registry);

// One function per built-in term, each in its own file costs/<name>.cc.
CostTermInfo HandJerkTerm();
CostTermInfo PlanarHandJerkTerm();
CostTermInfo JointJerkTerm();
CostTermInfo TorqueChangeTerm();
CostTermInfo JointAccelerationTerm();
CostTermInfo EffortTerm();
CostTermInfo MuscleForceTerm();
CostTermInfo MuscleForceChangeTerm();
CostTermInfo GeodesicTerm();
CostTermInfo AbsoluteWorkTerm();
CostTermInfo ElbowJerkTerm();
CostTermInfo DurationTerm();

/// ‖v‖² of a vector of expressions.
Expr SquaredNorm(const ExprVector& v);

}  // namespace invoc::costs

#endif  // INVOC_COSTS_COST_REGISTRY_H_
