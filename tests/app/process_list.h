// The processes of a test's `invoc`, from /proc: its children (a sweep's worker processes) and
// whether a pid still runs. Header-only, for the CLI tests that kill workers or parents
// (tests/app/sweep_cli_test.cc, tests/faults/faults_cli_test.cc).
#ifndef INVOC_TESTS_APP_PROCESS_LIST_H_
#define INVOC_TESTS_APP_PROCESS_LIST_H_

#include <sys/types.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace invoc::testing {

/// /proc/<pid>/stat's state and parent ("pid (comm) state ppid …"; comm may hold spaces and
/// parentheses, so the fields are counted after the last ')'). False when there is no such pid.
inline bool ProcessStat(const std::filesystem::path& proc_entry, std::string* state, long* ppid) {
  std::ifstream in(proc_entry / "stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream rest(stat.substr(close + 1));
  return static_cast<bool>(rest >> *state >> *ppid);
}

/// The pids whose parent is `parent`.
inline std::vector<pid_t> ChildrenOf(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string state;
    long ppid = 0;
    if (ProcessStat(entry.path(), &state, &ppid) && ppid == parent)
      children.push_back(std::stoi(name));
  }
  return children;
}

/// Whether `pid` runs: it exists and is not a zombie waiting for its reaper.
inline bool Alive(pid_t pid) {
  std::string state;
  long ppid = 0;
  return ProcessStat("/proc/" + std::to_string(pid), &state, &ppid) && state != "Z" &&
         state != "X";
}

}  // namespace invoc::testing

#endif  // INVOC_TESTS_APP_PROCESS_LIST_H_
