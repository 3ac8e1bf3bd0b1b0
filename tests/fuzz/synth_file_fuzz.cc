// Fuzz target: the synthetic-set file (dsl/source_loader.h, `invoc synth`) — parsed and its
// model loaded. LoadSynthFile reads a path: the input is written to TempDir(), so its relative
// paths fail cleanly and shipped model names resolve.
#include <string>

#include "dsl/source_loader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string synth =
      fuzz::WriteFile("synth.yaml", reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] { dsl::LoadSynthFile(synth); });
  return 0;
}
