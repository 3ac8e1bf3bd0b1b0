#include "pipeline/model_query.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "dsl/problem_loader.h"

namespace invoc::pipeline {

dsl::ParameterOverrides ParseParameterOverrides(const std::vector<std::string>& parameters) {
  dsl::ParameterOverrides overrides;
  for (const std::string& p : parameters) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--param: expected NAME=VALUE, got '" + p + "'");
    std::size_t used = 0;
    const std::string value = p.substr(eq + 1);
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (value.empty() || used != value.size())
      throw std::invalid_argument("--param " + p + ": value is not a number");
    overrides[p.substr(0, eq)] = v;
  }
  return overrides;
}

std::vector<double> ParseJointValues(const std::string& text, const char* what, int n,
                                     const models::ArmModel& model) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size())
      throw std::invalid_argument(std::string(what) + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (static_cast<int>(out.size()) != n) {
    std::string names;
    for (const auto& j : model.ActiveJointNames()) names += (names.empty() ? "" : ", ") + j;
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(n) +
                                " values (model " + model.name + ": " + names + "), got " +
                                std::to_string(out.size()));
  }
  return out;
}

models::ArmModel LoadModelWithOverrides(const std::string& name,
                                        const dsl::ParameterOverrides& overrides) {
  const std::string path = dsl::ResolveModelPath(name);
  if (overrides.empty()) return dsl::LoadModelFile(path);
  const models::ArmModel plain = dsl::LoadModelFile(path);  // errors of the file itself
  try {
    return dsl::LoadModelFile(path, overrides);
  } catch (const dsl::InputError& e) {
    const std::string culprit = dsl::OverrideCulprit(path, overrides);
    if (e.message().rfind("unknown parameter", 0) == 0)
      throw std::invalid_argument("--param " + culprit + ": " + e.message());
    throw std::invalid_argument(
        "--param " + (culprit.empty() ? std::string("values") : culprit) + " makes model " +
        plain.name + " invalid: " + e.message() +
        (e.line() > 0 ? " (" + e.file() + ":" + std::to_string(e.line()) + ":" +
                            std::to_string(e.column()) + ")"
                      : std::string()));
  }
}

}  // namespace invoc::pipeline
