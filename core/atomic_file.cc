#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>
#include <stdexcept>
#include <system_error>

namespace invoc::core {

namespace fs = std::filesystem;

int WriteFully(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t k = ::write(fd, data.data() + done, data.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) return errno;
    if (k == 0) return EIO;
    done += static_cast<std::size_t>(k);
  }
  return 0;
}

namespace {

/// 32 random bits for a temporary's name: unguessable, so a name cannot be planted ahead.
unsigned long long RandomSuffix() {
  static std::mutex mutex;
  static std::mt19937_64 rng(std::random_device{}() ^
                             (static_cast<std::uint64_t>(::getpid()) << 32));
  std::lock_guard<std::mutex> lock(mutex);
  return static_cast<unsigned long long>(rng() & 0xffffffffull);
}

}  // namespace

fs::path WriteTemporary(const fs::path& target, const std::string& contents) {
  fs::path path;
  int fd = -1;
  // O_EXCL: never open what exists at the name (a planted file, a planted symlink — O_EXCL
  // fails on a symlink even to a missing target — or another writer's temporary); O_NOFOLLOW
  // says the same for the last component explicitly.
  for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
    char suffix[24];
    std::snprintf(suffix, sizeof suffix, ".%08llx", RandomSuffix());
    path = target;
    path += ".tmp." + std::to_string(::getpid()) + suffix;
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST)
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  if (fd < 0)
    throw std::runtime_error("cannot write " + target.string() +
                             ": every temporary name tried exists (files planted in the folder?)");
  int error = WriteFully(fd, contents);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    std::error_code ignored;
    fs::remove(path, ignored);
    throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(error));
  }
  return path;
}

void CommitTemporary(const fs::path& temporary, const fs::path& target) {
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + target.string() +
                             ": " + ec.message());
  }
}

void ReplaceFileAtomically(const fs::path& target, const std::string& contents) {
  CommitTemporary(WriteTemporary(target, contents), target);
}

void Fnv1a64::Update(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ull;
}

std::string Fnv1a64::Hex() const {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

std::string Fnv1a64Hex(const std::string& data) {
  Fnv1a64 h;
  h.Update(data.data(), data.size());
  return h.Hex();
}

std::string Fnv1a64HexOfFile(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rbe");
  if (!f) return "";
  Fnv1a64 h;
  unsigned char chunk[1 << 16];
  for (std::size_t k; (k = std::fread(chunk, 1, sizeof chunk, f)) > 0;) h.Update(chunk, k);
  std::fclose(f);
  return h.Hex();
}

}  // namespace invoc::core
