// Fuzz target: the pipeline file (dsl/pipeline_loader.h, `invoc pipeline`) — its cluster part,
// `problem:` (the problem file it names is loaded) and `ground_truth:`. Paths resolve against
// examples/. (Until the cluster and synthetic-set files got targets of their own this was
// source_file_fuzz, which read one input as all three; its regressions replay here.)
#include <string>

#include "dsl/pipeline_loader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string dir = std::string(INVOC_SOURCE_DIR) + "/examples";
  fuzz::ExpectOnlyInputErrors([&] { dsl::ParsePipelineFile(text, "fuzz.yaml", dir); });
  return 0;
}
