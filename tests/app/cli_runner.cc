#include "cli_runner.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace invoc::testing {

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path WriteFile(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) ADD_FAILURE() << "could not write " << path;
  return path;
}

std::string Quote(const fs::path& path) { return "\"" + path.string() + "\""; }

std::string InvocCommand(const std::string& args) {
  return std::string("\"") + INVOC_EXE + "\" " + args;
}

namespace {

CliRun Collect(int raw, const fs::path& dir) {
  CliRun r;
  if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) r.signal = WTERMSIG(raw);
  r.out = Slurp(dir / "stdout.txt");
  r.err = Slurp(dir / "stderr.txt");
  return r;
}

std::string Redirected(const std::string& command, const fs::path& dir) {
  return command + " >" + Quote(dir / "stdout.txt") + " 2>" + Quote(dir / "stderr.txt");
}

}  // namespace

CliRun Shell(const std::string& command, const fs::path& dir) {
  const int raw = std::system(Redirected(command, dir).c_str());
  // system() runs `sh -c`: a child killed by a signal shows as sh's exit status 128 + signal.
  CliRun r = Collect(raw, dir);
  if (r.status > 128 && r.status < 128 + 65) r.signal = r.status - 128, r.status = -1;
  return r;
}

CliRun Invoc(const std::string& args, const fs::path& dir) {
  return Shell(InvocCommand(args), dir);
}

pid_t SpawnInvoc(const std::string& args, const fs::path& dir) {
  // exec: the shell is replaced by invoc, so the pid is invoc's own (a signal reaches it).
  const std::string command = "exec " + Redirected(InvocCommand(args), dir);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

CliRun WaitInvoc(pid_t pid, const fs::path& dir) {
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  return Collect(raw, dir);
}

bool BuiltWithAsan() {
#ifdef INVOC_TEST_ASAN
  return true;
#else
  return false;
#endif
}

BoundedRun InvocBounded(const std::vector<std::string>& args, const fs::path& dir,
                        const Bounds& bounds) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  std::vector<char*> argv{const_cast<char*>(INVOC_EXE)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit cpu{static_cast<rlim_t>(bounds.cpu_seconds),
                     static_cast<rlim_t>(bounds.cpu_seconds)};
    ::setrlimit(RLIMIT_CPU, &cpu);
    if (!BuiltWithAsan()) {
      const rlimit as{static_cast<rlim_t>(bounds.address_space),
                      static_cast<rlim_t>(bounds.address_space)};
      ::setrlimit(RLIMIT_AS, &as);
    }
    if (::chdir(dir.c_str()) != 0 || !std::freopen(err.c_str(), "w", stderr) ||
        !std::freopen(out.c_str(), "w", stdout))
      ::_exit(127);
    ::execv(INVOC_EXE, argv.data());
    ::_exit(127);
  }
  int raw = 0;
  rusage usage{};
  while (::wait4(pid, &raw, 0, &usage) < 0 && errno == EINTR) {
  }
  BoundedRun r;
  static_cast<CliRun&>(r) = Collect(raw, dir);
  r.max_rss = usage.ru_maxrss * 1024L;
  return r;
}

TestFolder::TestFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "test";
  for (char& c : name)
    if (c == '/') c = '_';
  path_ = fs::temp_directory_path() / ("invoc_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TestFolder::~TestFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace invoc::testing
