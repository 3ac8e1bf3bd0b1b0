// Shared by the fuzz targets of tests/fuzz (docs/robustness.md). A target feeds one input to a
// loader and returns normally for every *expected* error — the loaders' documented exceptions,
// dsl::InputError and problems::DataError, which the CLI prints as FILE:LINE[:COL] and exits 2
// on. Anything else is a finding: a crash or sanitizer report, an exception of another type
// (it escapes LLVMFuzzerTestOneInput and aborts), an allocation beyond -rss_limit_mb /
// -malloc_limit_mb (a size taken from the input), or an input slower than -timeout.
#ifndef INVOC_TESTS_FUZZ_FUZZ_UTIL_H_
#define INVOC_TESTS_FUZZ_FUZZ_UTIL_H_

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/input_error.h"
#include "problems/csv_reader.h"

namespace invoc::fuzz {

/// A directory of this process's own (fuzzing with -fork or -jobs runs several processes).
inline const std::filesystem::path& TempDir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                              ("invoc-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `size` bytes to TempDir()/name and returns the path.
inline std::string WriteFile(const std::string& name, const char* data, std::size_t size) {
  const std::filesystem::path p = TempDir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  return p.string();
}

/// Runs f; the loaders' documented errors are the expected outcome of a bad input.
template <class F>
void ExpectOnlyInputErrors(F&& f) {
  try {
    f();
  } catch (const dsl::InputError&) {
  } catch (const problems::DataError&) {
  }
}

}  // namespace invoc::fuzz

#endif  // INVOC_TESTS_FUZZ_FUZZ_UTIL_H_
