#include "report/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "report/result_files.h"

namespace invoc::report {

namespace fs = std::filesystem;

namespace {

/// The pid recorded in a lock file, or "" (unreadable, or written by a writer that was killed
/// between taking the lock and writing it). Bounded: a lock file is a few bytes.
std::string HolderPid(int fd) {
  char buf[32] = {};
  const ssize_t k = ::pread(fd, buf, sizeof buf - 1, 0);
  if (k <= 0) return "";
  std::string s(buf, static_cast<std::size_t>(k));
  s = s.substr(0, s.find_first_not_of("0123456789"));
  return s;
}

}  // namespace

OutputFolder::OutputFolder(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec) throw OutputFolderError("cannot create folder " + path_.string() + ": " + ec.message());
  if (!fs::is_directory(path_, ec))
    throw OutputFolderError("cannot create folder " + path_.string() + ": Not a directory");
  const fs::path lock = path_ / kLockFileName;
  // O_NOFOLLOW: a symlink planted at the lock's name is refused, not followed (the pid is
  // written into the file). Not O_EXCL: the file stays after a run (removing it on exit would
  // race with a second writer that opened it already) and is reused.
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw OutputFolderError("cannot lock output folder " + path_.string() + ": " +
                            lock.filename().string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string pid = HolderPid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw OutputFolderError("output folder " + path_.string() + " is in use by another invoc" +
                              (pid.empty() ? std::string() : " (pid " + pid + ")") +
                              "; wait for it to finish or choose another --out");
    throw OutputFolderError("cannot lock output folder " + path_.string() + ": " +
                            std::strerror(error));
  }
  // The holder's pid, for a second writer's message. Its write is not essential: a failure
  // (a full disk) only leaves the message without a pid.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t k = ::pwrite(fd_, pid.data(), pid.size(), 0);
    (void)k;
  }
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void ProtectInputs(const fs::path& dir, const std::vector<fs::path>& given,
                   const std::vector<std::string>& outputs) {
  std::error_code ec;
  std::vector<fs::path> inputs;
  for (const fs::path& input : given) {
    if (input.empty()) continue;
    if (!fs::is_directory(input, ec)) {
      inputs.push_back(input);
      continue;
    }
    // A folder read as a whole (TUM Kitchen): the files in it, bounded (a tracking folder has a
    // handful; a huge folder is not scanned past the bound).
    int count = 0;
    for (fs::directory_iterator it(input, ec), end; !ec && it != end && count < 10000;
         it.increment(ec), ++count)
      if (it->is_regular_file(ec)) inputs.push_back(it->path());
  }
  for (const fs::path& input : inputs) {
    if (input.empty() || !fs::exists(input, ec)) continue;
    ProtectInputFile(input);
    for (const std::string& name : outputs) {
      const fs::path target = dir / name;
      if (fs::exists(target, ec) && fs::equivalent(target, input, ec))
        throw OutputFolderError("refusing to write " + target.string() + ": it is " +
                                input.string() +
                                ", an input of this command, which the output would overwrite; "
                                "choose another --out");
    }
  }
}

void CheckNotAnotherCommandsResults(const std::string& command, const fs::path& dir) {
  std::ifstream in(dir / "result.json");
  if (!in) return;
  // Only a result.json that says which command wrote it counts: anything else is not ours.
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("command") || !j["command"].is_string()) return;
  const std::string other = j["command"].get<std::string>();
  if (other == command) return;
  throw OutputFolderError((dir / "result.json").string() + " holds the results of 'invoc " +
                          other + "'; 'invoc " + command +
                          "' does not overwrite them: choose another --out (e.g. " +
                          (dir.parent_path() / (dir.filename().string() + "-" + command))
                              .string() +
                          ") or remove that folder");
}

std::unique_ptr<OutputFolder> LockOutputFolder(const std::string& command, const fs::path& dir,
                                               const std::vector<fs::path>& inputs,
                                               const std::vector<std::string>& outputs) {
  ProtectInputs(dir, inputs, outputs);
  auto folder = std::make_unique<OutputFolder>(dir);
  CheckNotAnotherCommandsResults(command, dir);
  return folder;
}

std::vector<fs::path> InputFilesOf(const dsl::ProblemSpec& spec) {
  std::vector<fs::path> files;
  auto add = [&](const std::string& f) {
    if (!f.empty()) files.emplace_back(f);
  };
  add(spec.file);
  add(spec.model_path);
  if (spec.source) {
    add(spec.source->file);
    if (spec.source->robot) add(spec.source->robot->weights_file);
  }
  return files;
}

std::vector<fs::path> InputFilesOf(const problems::TrackingSourceOptions& source) {
  std::vector<fs::path> files(source.files.begin(), source.files.end());
  if (!source.folder.empty()) files.emplace_back(source.folder);
  return files;
}

}  // namespace invoc::report
