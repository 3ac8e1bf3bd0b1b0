// Placeholder for `invoc model` until app/cmd_model.cc (the models developer's) exists;
// app/CMakeLists.txt compiles this file only when cmd_model.cc is absent.
#include <string>
#include <vector>

#include "app/command.h"

namespace invoc::app {

void RegisterModelCommand(CommandRegistry& registry) {
  std::string& name = registry.Options<std::string>();
  CLI::App* cmd = registry.AddNotYetAvailable("model", "print a model summary, forward "
                                                       "kinematics or inverse dynamics");
  cmd->add_option("MODEL", name, "a model name from models/data/ or a model file")->required();
  cmd->footer("--fk q1,q2,... prints each named point as 'name x y z'; --id --q ... --qd ... "
              "--qdd ... prints the inverse-dynamics torques, one per line. Exit status: 0 "
              "success, 2 bad input.");
}

}  // namespace invoc::app
