// Fuzz target: the cluster file (dsl/source_loader.h, `invoc cluster`) — parsed, and its
// tracking source loaded: the fuzzed options drive the TUM loader's segmentation and resampling
// on data/synthetic-kitchen. Paths resolve against examples/.
#include <string>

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
  return 0;
}
