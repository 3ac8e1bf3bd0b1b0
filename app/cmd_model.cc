// invoc model NAME|FILE: a model summary (joints, limits, masses, points); --fk q1,q2,... prints
// each named point as "name x y z" (m, model base frame); --id --q ... --qd ... --qdd ... prints
// the inverse-dynamics torques (N m), one per line in joint order. q, q̇, q̈ are comma-separated
// over the model's active joints (rad, rad/s, rad/s²). Bad input: message on stderr, exit 2.
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/command.h"
#include "dsl/input_error.h"
#include "models/arm_functions.h"
#include "pipeline/model_query.h"

namespace invoc::app {
namespace {

struct ModelOptions {
  std::string model;
  std::string fk;
  bool id = false;
  std::string q, qd, qdd;
  std::vector<std::string> parameters;  // name=value overrides
};

int RunModel(const ModelOptions& o) {
  try {
    const models::ArmModel model =
        pipeline::LoadModelWithOverrides(o.model, pipeline::ParseParameterOverrides(o.parameters));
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
      const auto q = pipeline::ParseJointValues(o.fk, "--fk", n, model);
      const auto p = f.PointPositions(q);
      for (std::size_t k = 0; k < model.points.size(); ++k) {
        std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g\n", model.points[k].name.c_str(),
                      p[3 * k], p[3 * k + 1], p[3 * k + 2]);
        std::cout << line;
      }
      return kExitSuccess;
    }
    const auto q = pipeline::ParseJointValues(o.q, "--q", n, model);
    const auto qd = pipeline::ParseJointValues(o.qd, "--qd", n, model);
    const auto qdd = pipeline::ParseJointValues(o.qdd, "--qdd", n, model);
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
