// Fuzz target: the problem-source files (dsl/source_loader.h, dsl/pipeline_loader.h) — one input
// read as a cluster file (and its tracking source loaded: the fuzzed options drive the TUM
// loader's segmentation and resampling on data/synthetic-kitchen), as a pipeline file (which
// loads its `problem:` file) and as a synthetic-set file. Paths resolve against examples/.
#include <string>

#include "dsl/pipeline_loader.h"
#include "dsl/source_loader.h"
#include "problems/tracking_source.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string dir = std::string(INVOC_SOURCE_DIR) + "/examples";
  fuzz::ExpectOnlyInputErrors([&] {
    const dsl::ClusterFileSpec spec = dsl::ParseClusterFile(text, "fuzz.yaml", dir);
    problems::LoadTrackingSource(spec.tracking);
  });
  fuzz::ExpectOnlyInputErrors([&] { dsl::ParsePipelineFile(text, "fuzz.yaml", dir); });
  // LoadSynthFile reads a path; the file sits in TempDir(), so its relative paths fail cleanly.
  const std::string synth = fuzz::WriteFile("synth.yaml", text.data(), text.size());
  fuzz::ExpectOnlyInputErrors([&] { dsl::LoadSynthFile(synth); });
  return 0;
}
