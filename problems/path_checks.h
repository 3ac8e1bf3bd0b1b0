// Questions about paths named in input files, answered without throwing or blocking. The
// std::filesystem forms without an error_code throw filesystem_error for names the system
// refuses — a name longer than PATH_MAX (ENAMETOOLONG, found by source_file_fuzz), a component
// that is not a folder (ENOTDIR), a loop of links (ELOOP) — so a malformed path in a YAML file
// escaped the loaders' located errors. Here every such path simply does not exist, and the
// caller's message ("no such file 'NAME'", with its line) says so. A name with a NUL byte (a
// YAML "\0" escape) does not exist either: the system would read it cut short at the NUL.
//
// Opening is the other trap: open(2) of a FIFO blocks until a writer appears — forever, when
// none does — so a problem file naming a FIFO (or a FIFO planted at a name a file names) would
// hang invoc. OpenInputFile opens with O_NONBLOCK and refuses what is not a regular file or a
// character device before anything is read.
#ifndef INVOC_PROBLEMS_PATH_CHECKS_H_
#define INVOC_PROBLEMS_PATH_CHECKS_H_

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace invoc::problems {

/// True if the name contains a NUL byte (never a real file name).
inline bool HasNulByte(const std::filesystem::path& path) noexcept {
  return path.native().find('\0') != std::string::npos;
}

/// True if `path` names an existing regular file (after links); false for anything else,
/// including names the system refuses.
inline bool IsRegularFile(const std::filesystem::path& path) noexcept {
  if (HasNulByte(path)) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

/// True if `path` names anything that exists; false otherwise, including refused names.
inline bool PathExists(const std::filesystem::path& path) noexcept {
  if (HasNulByte(path)) return false;
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

/// "" when `path` is a regular file, else why not, for a message after the name: "no such
/// file", "is a directory", "is a FIFO (named pipe), not a regular file", "is a socket, not a
/// regular file", "is a device, not a regular file". Paths taken from input files must be
/// regular files: a device or FIFO there is never what a recording or a model is.
inline std::string NotRegularFileReason(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (HasNulByte(path)) return "no such file (the name contains a NUL byte)";
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s)) return "no such file";
  switch (s.type()) {
    case fs::file_type::regular: return "";
    case fs::file_type::directory: return "is a directory, not a file";
    case fs::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case fs::file_type::socket: return "is a socket, not a regular file";
    default: return "is a device, not a regular file";
  }
}

/// Opens `path` read-only without blocking on a FIFO: returns a file descriptor in blocking
/// mode (the caller closes it), or −1 with `*reason` set ("no such file", "is a FIFO (named
/// pipe), not a regular file", "is a directory, not a file", "cannot open the file: " and the
/// system's reason).
/// Regular files and character devices (/dev/zero: the caller bounds what it reads) pass.
inline int OpenInputFile(const std::filesystem::path& path, std::string* reason) {
  if (HasNulByte(path)) {
    *reason = "no such file (the name contains a NUL byte)";
    return -1;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    // The commonest mistake (a typo in the name, the wrong folder) said plainly.
    *reason = errno == ENOENT ? std::string("no such file")
                              : std::string("cannot open the file: ") + std::strerror(errno);
    return -1;
  }
  struct stat st {};
  const char* refused = nullptr;
  if (::fstat(fd, &st) != 0)
    refused = "cannot read the file";
  else if (S_ISDIR(st.st_mode))
    refused = "is a directory, not a file";
  else if (S_ISFIFO(st.st_mode))
    refused = "is a FIFO (named pipe), not a regular file";
  else if (S_ISSOCK(st.st_mode))
    refused = "is a socket, not a regular file";
  else if (!S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode))
    refused = "is a device, not a regular file";
  if (refused) {
    ::close(fd);
    *reason = refused;
    return -1;
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

/// OpenInputFile as a check before a stream opens the same name: "" when it may be opened.
inline std::string InputFileRefusal(const std::filesystem::path& path) {
  std::string reason;
  const int fd = OpenInputFile(path, &reason);
  if (fd < 0) return reason;
  ::close(fd);
  return "";
}

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_PATH_CHECKS_H_
