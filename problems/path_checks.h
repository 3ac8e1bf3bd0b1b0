// Questions about paths named in input files, answered without throwing. The std::filesystem
// forms without an error_code throw filesystem_error for names the system refuses — a name
// longer than PATH_MAX (ENAMETOOLONG, found by source_file_fuzz), a component that is not a
// folder (ENOTDIR), a loop of links (ELOOP) — so a malformed path in a YAML file escaped the
// loaders' located errors. Here every such path simply does not exist, and the caller's message
// ("no such file 'NAME'", with its line) says so.
#ifndef INVOC_PROBLEMS_PATH_CHECKS_H_
#define INVOC_PROBLEMS_PATH_CHECKS_H_

#include <filesystem>
#include <system_error>

namespace invoc::problems {

/// True if `path` names an existing regular file (after links); false for anything else,
/// including names the system refuses.
inline bool IsRegularFile(const std::filesystem::path& path) noexcept {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

/// True if `path` names anything that exists; false otherwise, including refused names.
inline bool PathExists(const std::filesystem::path& path) noexcept {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_PATH_CHECKS_H_
