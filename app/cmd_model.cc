// invoc model NAME|FILE: a model summary (joints, limits, masses, points); --fk q1,q2,... prints
// each named point as "name x y z" (m, model base frame); --id --q ... --qd ... --qdd ... prints
// the inverse-dynamics torques (N m), one per line in joint order. q, q̇, q̈ are comma-separated
// over the model's active joints (rad, rad/s, rad/s²). Bad input: message on stderr, exit 2.
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/command.h"
#include "dsl/model_loader.h"
#include "dsl/yaml_error.h"
#include "models/arm_functions.h"

namespace invoc::app {
namespace {

struct ModelOptions {
  std::string model;
  std::string fk;
  bool id = false;
  std::string q, qd, qdd;
  std::vector<std::string> parameters;  // name=value overrides
};

/// "0.1,0.2,-0.3" → numbers; exactly `n` of them or std::invalid_argument.
std::vector<double> ParseList(const std::string& text, const char* what, int n,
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

/// The model with the --param overrides. An error that only the overrides cause (a negative
/// mass) is reported as the flag's, not at a line of the model file the user did not write.
models::ArmModel LoadWithOverrides(const ModelOptions& o,
                                   const dsl::ParameterOverrides& overrides) {
  const std::string path = dsl::ResolveModelPath(o.model);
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

int RunModel(const ModelOptions& o) {
  try {
    dsl::ParameterOverrides overrides;
    for (const std::string& p : o.parameters) {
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
    const models::ArmModel model = LoadWithOverrides(o, overrides);
    const int n = model.dof();
    if (!o.fk.empty() && o.id)
      throw std::invalid_argument("give either --fk or --id, not both");
    if (!o.id && (!o.q.empty() || !o.qd.empty() || !o.qdd.empty()))
      throw std::invalid_argument("--q, --qd and --qdd belong to --id");
    if (o.fk.empty() && !o.id) {
      std::cout << model.Summary();
      return kExitSuccess;
    }
    const models::ArmFunctions f(model);
    char line[256];
    if (!o.fk.empty()) {
      const auto q = ParseList(o.fk, "--fk", n, model);
      const auto p = f.PointPositions(q);
      for (std::size_t k = 0; k < model.points.size(); ++k) {
        std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g\n", model.points[k].name.c_str(),
                      p[3 * k], p[3 * k + 1], p[3 * k + 2]);
        std::cout << line;
      }
      return kExitSuccess;
    }
    const auto q = ParseList(o.q, "--q", n, model);
    const auto qd = ParseList(o.qd, "--qd", n, model);
    const auto qdd = ParseList(o.qdd, "--qdd", n, model);
    for (double t : f.InverseDynamics(q, qd, qdd)) {
      std::snprintf(line, sizeof line, "%.17g\n", t + 0.0);  // no "-0"
      std::cout << line;
    }
    return kExitSuccess;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "invoc model: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace

void RegisterModelCommand(CommandRegistry& registry) {
  ModelOptions& o = registry.Options<ModelOptions>();
  CLI::App* cmd = registry.Add("model",
                               "print a model summary, forward kinematics or inverse dynamics",
                               [&o] { return RunModel(o); });
  cmd->add_option("MODEL", o.model, "a model name from models/data/ or a model file")->required();
  cmd->add_option("--fk", o.fk, "q1,q2,...: print each named point as 'name x y z' (m)");
  cmd->add_flag("--id", o.id, "print the inverse-dynamics torques (N m), one per line");
  cmd->add_option("--q", o.q, "joint angles (rad), comma-separated, for --id");
  cmd->add_option("--qd", o.qd, "joint velocities (rad/s), for --id");
  cmd->add_option("--qdd", o.qdd, "joint accelerations (rad/s^2), for --id");
  cmd->add_option("--param", o.parameters, "NAME=VALUE parameter override (repeatable)");
  cmd->footer(
      "Joint values are over the model's active joints, in order. Exit status: 0 success, 2 bad "
      "input (errors on stderr, model-file errors as FILE:LINE:COL: message).");
}

}  // namespace invoc::app
