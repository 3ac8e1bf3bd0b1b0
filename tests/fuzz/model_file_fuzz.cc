// Fuzz target: the model-file loader (dsl/model_loader.h): YAML, the schema, arithmetic
// expressions over parameters, and the model's own validation.
#include <string>

#include "dsl/model_loader.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  invoc::fuzz::ExpectOnlyInputErrors([&] { invoc::dsl::ParseModel(text, "fuzz.yaml"); });
  return 0;
}
