// The `invoc` command line: one subcommand per file (app/cmd_<name>.cc), each contributing a
// registration function `Register<Name>Command(CommandRegistry&)`; the list of registrations is
// RegisterAllCommands in app/commands.cc, the one place to add a command.
//
// A registration function adds a CLI11 subcommand with its options and a run function that
// returns the process exit status. CLI11 binds options to addresses, so option values live in
// storage the registry owns (`registry.Options<T>()`), valid as long as the registry. Parsing
// happens once in main(); afterwards the registry calls the run function of the chosen
// subcommand.
//
//   void RegisterDtwCommand(CommandRegistry& registry) {
//     DtwOptions& opts = registry.Options<DtwOptions>();
//     CLI::App* cmd = registry.Add("dtw", "DTW distance of two trajectory CSV files",
//                                  [&opts] { return RunDtw(opts); });
//     cmd->add_option("A", opts.a, "first trajectory CSV")->required();
//     ...
//   }
#ifndef INVOC_APP_COMMAND_H_
#define INVOC_APP_COMMAND_H_

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace invoc::app {

/// Exit statuses of every command (docs/cli.md, "Exit statuses").
inline constexpr int kExitSuccess = 0;       ///< success
inline constexpr int kExitNotConverged = 1;  ///< the solver did not converge (results written)
inline constexpr int kExitBadInput = 2;      ///< bad input: a file or an option

/// The subcommands of one `invoc` invocation and the function that runs each.
class CommandRegistry {
 public:
  /// A run function returns the exit status. Errors in user data should be reported to stderr
  /// and answered with kExitBadInput; a std::exception escaping it is reported by main() and
  /// also gives kExitBadInput.
  using RunFunction = std::function<int()>;

  explicit CommandRegistry(CLI::App* app) : app_(app) {}

  /// The top-level CLI11 application (for global options).
  CLI::App* app() { return app_; }

  /// Adds subcommand `name`; `run` is called after parsing when this subcommand was chosen.
  /// Returns the subcommand, for adding its options.
  CLI::App* Add(const std::string& name, const std::string& description, RunFunction run);

  /// A default-constructed T owned by the registry, for a command's option values.
  template <typename T>
  T& Options() {
    auto p = std::make_shared<T>();
    storage_.push_back(p);
    return *p;
  }

  /// After app()->parse(): runs the chosen subcommand and returns its exit status. Without a
  /// subcommand, prints the help and returns kExitBadInput.
  int RunParsed() const;

 private:
  struct Entry {
    CLI::App* command;
    RunFunction run;
  };
  CLI::App* app_;
  std::vector<Entry> entries_;
  std::vector<std::shared_ptr<void>> storage_;
};

// One registration function per subcommand file (app/cmd_<name>.cc).
void RegisterSolveCommand(CommandRegistry& registry);
void RegisterIdentifyCommand(CommandRegistry& registry);
void RegisterTransferCommand(CommandRegistry& registry);
void RegisterClusterCommand(CommandRegistry& registry);
void RegisterSweepCommand(CommandRegistry& registry);
void RegisterSparsityCommand(CommandRegistry& registry);
void RegisterValidateCommand(CommandRegistry& registry);
void RegisterListCommand(CommandRegistry& registry);
void RegisterModelCommand(CommandRegistry& registry);
void RegisterCheckCommand(CommandRegistry& registry);
void RegisterDtwCommand(CommandRegistry& registry);
void RegisterSynthCommand(CommandRegistry& registry);
void RegisterPipelineCommand(CommandRegistry& registry);

/// Registers every subcommand above, in the order `invoc --help` lists them.
void RegisterAllCommands(CommandRegistry& registry);

}  // namespace invoc::app

#endif  // INVOC_APP_COMMAND_H_
