// Running the built `invoc` (INVOC_EXE) from a test as a user would: one helper for every
// tests/app/*_cli_test.cc. stdout and stderr go to files in a folder of the test's (a pipe
// could fill up and block a long run), and are read back afterwards.
#ifndef INVOC_TESTS_APP_CLI_RUNNER_H_
#define INVOC_TESTS_APP_CLI_RUNNER_H_

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../asan_build.h"

namespace invoc::testing {

namespace fs = std::filesystem;

/// The repository root (INVOC_SOURCE_DIR). Inline, so that it is initialised before the
/// namespace-scope constants of a test file that are built from it.
inline const std::string kSourceDir = INVOC_SOURCE_DIR;

struct CliRun {
  int status = -1;  ///< exit status; −1 when killed by a signal
  int signal = 0;   ///< the signal that ended it, 0 if it exited
  std::string out, err;
};

/// The whole file as text ("" when it cannot be read).
std::string Slurp(const fs::path& path);

/// Writes `text` to `path` as is (binary), creating its folders; a failed write fails the test.
/// Returns `path`.
fs::path WriteFile(const fs::path& path, const std::string& text);

/// `"<INVOC_EXE>" <args>`: args are shell words as typed (quote paths yourself, Quote() helps).
std::string InvocCommand(const std::string& args);

/// A path in double quotes for a shell command line.
std::string Quote(const fs::path& path);

/// Runs a shell command line in `dir` (a folder that exists), capturing stdout and stderr in
/// dir/stdout.txt and dir/stderr.txt.
CliRun Shell(const std::string& command, const fs::path& dir);

/// Runs invoc with `args` (Shell(InvocCommand(args), dir)).
CliRun Invoc(const std::string& args, const fs::path& dir);

/// Starts invoc with `args` in the background (its own process group, output in dir/stdout.txt
/// and dir/stderr.txt) and returns its pid; WaitInvoc collects it.
pid_t SpawnInvoc(const std::string& args, const fs::path& dir);
CliRun WaitInvoc(pid_t pid, const fs::path& dir);


/// The resource bounds of a hostile-input run (docs/robustness.md): a runaway, not a timing.
/// RLIMIT_AS is not set in ASan builds, whose shadow memory reserves terabytes of address
/// space; the peak RSS is reported in every build so that a test can bound it there too.
/// The CPU bound is 10 s; AddressSanitizer and UndefinedBehaviorSanitizer run the same
/// program 2-3 times slower, so the sanitized build (scripts/ci-sanitize.sh) allows 30 s.
struct Bounds {
#ifdef INVOC_TEST_ASAN
  long cpu_seconds = 30;          ///< RLIMIT_CPU: SIGXCPU ends the child past it
#else
  long cpu_seconds = 10;          ///< RLIMIT_CPU: SIGXCPU ends the child past it
#endif
  long address_space = 2L << 30;  ///< RLIMIT_AS, bytes
};

/// An `invoc` run under Bounds: exit status or signal, its output and its peak RSS.
struct BoundedRun : CliRun {
  long max_rss = 0;  ///< bytes
};

/// Whether this test binary was built with AddressSanitizer.
bool BuiltWithAsan();

/// Runs invoc with `args` (argv words, no shell) in `dir` (its working directory) under
/// `bounds`; stdout and stderr go to dir/stdout.txt and dir/stderr.txt.
BoundedRun InvocBounded(const std::vector<std::string>& args, const fs::path& dir,
                        const Bounds& bounds = {});

/// A fresh folder under the temporary directory named after the running test and the process
/// (CTest may run two tests of one executable at once), removed on destruction.
class TestFolder {
 public:
  TestFolder();
  ~TestFolder();
  TestFolder(const TestFolder&) = delete;
  TestFolder& operator=(const TestFolder&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

}  // namespace invoc::testing

#endif  // INVOC_TESTS_APP_CLI_RUNNER_H_
