// The registry of identification methods (see method_registry.h).
#include "pipeline/method_registry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "pipeline/methods/builtin_methods.h"

namespace invoc::pipeline {
namespace {

/// The built-in methods, in the order `invoc list methods` shows them. A new method: one line.
std::vector<MethodInfo> BuiltinMethods() {
  return {
      KktMethod(),
      NestedMethod(/*use_gradient=*/false),
      NestedMethod(/*use_gradient=*/true),
  };
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Range(const MethodOption& o) {
  return "[" + (std::isinf(o.min) ? std::string("-inf") : Number(o.min)) + ", " +
         (std::isinf(o.max) ? std::string("inf") : Number(o.max)) + "]";
}

/// Why `v` is not a value of option `o` ("" when it is).
std::string Check(const MethodOption& o, const OptionValue& v) {
  if (o.type == OptionType::kText) {
    if (!v.is_text) return "must be a text, not the number " + Number(v.number);
    if (o.choices.empty() || (o.default_value.is_text && v.text == o.default_value.text) ||
        std::find(o.choices.begin(), o.choices.end(), v.text) != o.choices.end())
      return "";
    std::string list;
    for (const std::string& c : o.choices) list += (list.empty() ? "" : ", ") + c;
    return "'" + v.text + "' is not one of " + list;
  }
  if (v.is_text)
    return std::string("must be ") + (o.type == OptionType::kInteger ? "an integer" : "a number") +
           ", not the text '" + v.text + "'";
  if (std::isnan(v.number)) return "must be a number, not NaN";
  if (o.type == OptionType::kInteger && v.number != std::floor(v.number))
    return "must be a whole number, not " + Number(v.number);
  if (!(v.number >= o.min && v.number <= o.max))
    return Number(v.number) + " is out of range " + Range(o);
  return "";
}

void CheckTable(const MethodInfo& info) {
  for (const MethodOption& o : info.options) {
    const std::string why = Check(o, o.default_value);
    if (!why.empty())
      throw std::invalid_argument("method " + info.name + ": the default of option " + o.name +
                                  " " + why);
  }
}

class Registry {
 public:
  static Registry& Get() {
    static Registry registry;
    return registry;
  }
  void Add(MethodInfo info) {
    if (info.name.empty()) throw std::invalid_argument("RegisterMethod: a method needs a name");
    if (!info.make)
      throw std::invalid_argument("RegisterMethod: method " + info.name + " has no factory");
    CheckTable(info);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : methods_)
      if (m->name == info.name)
        throw std::invalid_argument("RegisterMethod: a method named " + info.name +
                                    " is already registered");
    methods_.push_back(std::make_unique<MethodInfo>(std::move(info)));
  }
  const MethodInfo* Find(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : methods_)
      if (m->name == name) return m.get();
    return nullptr;
  }
  std::vector<std::string> Names() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> v;
    for (const auto& m : methods_) v.push_back(m->name);
    return v;
  }

 private:
  Registry() {
    for (MethodInfo& m : BuiltinMethods()) Add(std::move(m));
  }
  std::mutex mutex_;
  // Pointers, so that a MethodInfo* stays valid when later registrations grow the list.
  std::vector<std::unique_ptr<MethodInfo>> methods_;
};

const MethodInfo& Require(const std::string& name) {
  const MethodInfo* info = FindMethod(name);
  if (info) return *info;
  std::string list;
  for (const std::string& n : MethodNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown identification method '" + name + "' (known: " + list +
                              ")");
}

}  // namespace

const char* OptionTypeName(OptionType type) {
  switch (type) {
    case OptionType::kInteger: return "integer";
    case OptionType::kNumber: return "number";
    case OptionType::kText: return "text";
  }
  return "?";
}

void MethodFigures::Put(MethodFigure f) {
  for (MethodFigure& g : list_)
    if (g.name == f.name) {
      g = std::move(f);
      return;
    }
  list_.push_back(std::move(f));
}
void MethodFigures::Number(const std::string& name, double v) {
  MethodFigure f;
  f.name = name;
  f.kind = MethodFigure::Kind::kNumber;
  f.number = v;
  Put(std::move(f));
}
void MethodFigures::Integer(const std::string& name, long long v) {
  MethodFigure f;
  f.name = name;
  f.kind = MethodFigure::Kind::kInteger;
  f.integer = v;
  Put(std::move(f));
}
void MethodFigures::Text(const std::string& name, const std::string& v) {
  MethodFigure f;
  f.name = name;
  f.kind = MethodFigure::Kind::kText;
  f.text = v;
  Put(std::move(f));
}
void MethodFigures::Null(const std::string& name) {
  MethodFigure f;
  f.name = name;
  Put(std::move(f));
}
const MethodFigure* MethodFigures::Find(const std::string& name) const {
  for (const MethodFigure& f : list_)
    if (f.name == name) return &f;
  return nullptr;
}

MethodSession::~MethodSession() = default;

void RegisterMethod(MethodInfo info) { Registry::Get().Add(std::move(info)); }
const MethodInfo* FindMethod(const std::string& name) { return Registry::Get().Find(name); }
std::vector<std::string> MethodNames() { return Registry::Get().Names(); }

MethodOptions ResolveMethodOptions(const std::string& method, const MethodOptions& given) {
  const MethodInfo& info = Require(method);
  MethodOptions resolved;
  for (const auto& entry : given) {
    // Not a structured binding: C++17 lambdas cannot capture one (clang refuses it).
    const std::string& name = entry.first;
    const auto& value = entry.second;
    const auto o = std::find_if(info.options.begin(), info.options.end(),
                                [&](const MethodOption& x) { return x.name == name; });
    if (o == info.options.end()) {
      std::string list;
      for (const MethodOption& x : info.options) list += (list.empty() ? "" : ", ") + x.name;
      throw std::invalid_argument("method " + method + ": unknown option '" + name + "' (" +
                                  (list.empty() ? "it has none" : "known: " + list) + ")");
    }
    const std::string why = Check(*o, value);
    if (!why.empty())
      throw std::invalid_argument("method " + method + ": option " + name + " " + why);
    resolved[name] = value;
  }
  for (const MethodOption& o : info.options)
    if (!resolved.count(o.name)) resolved[o.name] = o.default_value;
  return resolved;
}

MethodOptions MethodOptionsFromSpec(const std::string& method, const dsl::IdentifySpec& id) {
  const MethodInfo& info = Require(method);
  MethodOptions o;
  for (const MethodOption& option : info.options) {
    if (option.name == "nlopt_algorithm") o[option.name] = id.nlopt_algorithm;
    else if (option.name == "max_evaluations") o[option.name] = id.max_evaluations;
    else if (option.name == "max_time") o[option.name] = id.max_time > 0 ? id.max_time : 0.0;
  }
  return o;
}

std::unique_ptr<MethodSession> MakeMethodSession(const std::string& name,
                                                 formulation::IdentifyProblem& problem,
                                                 const solvers::IpoptSolverOptions& solver_options,
                                                 const MethodOptions& options) {
  const MethodInfo& info = Require(name);
  MethodContext context;
  context.problem = &problem;
  context.solver_options = solver_options;
  context.options = ResolveMethodOptions(name, options);
  return info.make(context);
}

double OptionNumber(const MethodOptions& options, const std::string& name) {
  return options.at(name).number;
}
int OptionInteger(const MethodOptions& options, const std::string& name) {
  return static_cast<int>(options.at(name).number);
}
const std::string& OptionText(const MethodOptions& options, const std::string& name) {
  return options.at(name).text;
}

}  // namespace invoc::pipeline
