#include "costs/cost_registry.h"

#include <sstream>
#include <stdexcept>

namespace invoc::costs {

double TermOptions::Number(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) throw std::out_of_range("no numeric option '" + key + "'");
  return it->second;
}

const std::string& TermOptions::String(const std::string& key) const {
  auto it = strings_.find(key);
  if (it == strings_.end()) throw std::out_of_range("no string option '" + key + "'");
  return it->second;
}

const std::vector<OptionSpec>& CostRegistry::CommonOptions() {
  static const std::vector<OptionSpec> common = {
      {"weight", "number", "1/n",
       "weight w of the term; for solve the weight used, for identify the initial weight "
       "(default: equal weights 1/n over the n listed terms)"},
      {"reference", "number", "auto",
       "normalisation: the term enters as w * (integral of the term) / reference. 'auto' "
       "(default) takes the integral over the reference motion of the task: the joint-space "
       "minimum-jerk interpolation between the start and goal postures over the duration"},
  };
  return common;
}

void CostRegistry::Register(CostTermInfo info) {
  if (Find(info.name)) throw std::logic_error("cost term registered twice: " + info.name);
  terms_.push_back(std::move(info));
}

const CostTermInfo* CostRegistry::Find(const std::string& name) const {
  for (const CostTermInfo& t : terms_)
    if (t.name == name) return &t;
  return nullptr;
}

std::vector<std::string> CostRegistry::Names() const {
  std::vector<std::string> names;
  for (const CostTermInfo& t : terms_) names.push_back(t.name);
  return names;
}

std::vector<OptionSpec> CostRegistry::AllOptions(const std::string& name) const {
  const CostTermInfo* t = Find(name);
  if (!t) throw std::out_of_range("unknown cost term '" + name + "'");
  std::vector<OptionSpec> all = CommonOptions();
  all.insert(all.end(), t->options.begin(), t->options.end());
  return all;
}

TermOptions CostRegistry::Defaults(const std::string& name) const {
  const CostTermInfo* t = Find(name);
  if (!t) throw std::out_of_range("unknown cost term '" + name + "'");
  TermOptions opts;
  for (const OptionSpec& o : t->options) {
    if (o.type == "number") opts.SetNumber(o.key, std::stod(o.default_value));
    else opts.SetString(o.key, o.default_value);
  }
  return opts;
}

const CostRegistry& CostRegistry::Builtin() {
  static const CostRegistry registry = [] {
    CostRegistry r;
    RegisterBuiltinCosts(&r);
    return r;
  }();
  return registry;
}

std::string CostRegistry::Describe() const {
  std::ostringstream os;
  for (const CostTermInfo& t : terms_) {
    os << t.name << "\n    " << t.doc << "\n";
    for (const OptionSpec& o : AllOptions(t.name))
      os << "    " << o.key << " (" << o.type << ", default " << o.default_value << "): " << o.doc
         << "\n";
  }
  return os.str();
}

void RegisterBuiltinCosts(CostRegistry* registry) {
  registry->Register(HandJerkTerm());
  registry->Register(PlanarHandJerkTerm());
  registry->Register(JointJerkTerm());
  registry->Register(TorqueChangeTerm());
  registry->Register(JointAccelerationTerm());
  registry->Register(EffortTerm());
  registry->Register(MuscleForceTerm());
  registry->Register(MuscleForceChangeTerm());
  registry->Register(GeodesicTerm());
  registry->Register(AbsoluteWorkTerm());
  registry->Register(ElbowJerkTerm());
  registry->Register(DurationTerm());
}

Expr SquaredNorm(const ExprVector& v) {
  Expr s(0.0);
  for (const Expr& x : v) s += square(x);
  return s;
}

}  // namespace invoc::costs
