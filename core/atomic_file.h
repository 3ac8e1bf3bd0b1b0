// Writing a file so that a reader never finds a part of it: an exclusively created temporary in
// the same folder, written in full and fsync'd, then renamed over the target. The one primitive
// under the solving commands' result files (report/result_files.h) and a sweep's journal
// (solvers/sweep.h), with the content fingerprint both record (FNV-1a).
#ifndef INVOC_CORE_ATOMIC_FILE_H_
#define INVOC_CORE_ATOMIC_FILE_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace invoc::core {

/// write(2) of all of `data` to `fd`, retried after EINTR and short writes: 0, or the errno of
/// the failure (EIO for a write that wrote nothing without an error).
int WriteFully(int fd, const std::string& data);

/// Creates `target.tmp.<pid>.<8 random hex>` with O_CREAT|O_EXCL|O_NOFOLLOW|O_CLOEXEC — a
/// file or symlink planted at the name is never opened, let alone followed (another random name
/// is tried, 16 in all) — and writes `contents` to it with write(2) and fsync(2), so that after
/// a crash of the machine, not only of the process, the rename below publishes the whole file.
/// Returns the temporary's path. Throws std::runtime_error naming the path and the system's
/// reason (every write, fsync and close checked; the temporary removed).
std::filesystem::path WriteTemporary(const std::filesystem::path& target,
                                     const std::string& contents);

/// Renames `temporary` over `target` (a symlink at `target` is replaced, not followed). On
/// failure removes the temporary and throws std::runtime_error.
void CommitTemporary(const std::filesystem::path& temporary,
                     const std::filesystem::path& target);

/// WriteTemporary, then CommitTemporary: `target` is the old file or the whole new one.
void ReplaceFileAtomically(const std::filesystem::path& target, const std::string& contents);

/// FNV-1a, 64 bits: a content fingerprint (not a cryptographic hash), fed in pieces.
class Fnv1a64 {
 public:
  void Update(const void* data, std::size_t size);
  /// The hash as 16 hex digits.
  std::string Hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

/// Fnv1a64 of `data`, as 16 hex digits.
std::string Fnv1a64Hex(const std::string& data);
/// Fnv1a64 of a file's content read in chunks (a recording may be large), or "" when it cannot
/// be read.
std::string Fnv1a64HexOfFile(const std::filesystem::path& path);

}  // namespace invoc::core

#endif  // INVOC_CORE_ATOMIC_FILE_H_
