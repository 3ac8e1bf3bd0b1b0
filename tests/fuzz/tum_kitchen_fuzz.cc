// Fuzz target: the TUM Kitchen loader (problems/tum_kitchen.h). The input is poses.csv, then
// optionally a line "#labels" and labels.csv; the folder is loaded with label segmentation (when
// there are labels) and with speed segmentation, frames kept and resampled.
#include <cstring>
#include <string>

#include "problems/tum_kitchen.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::string kSeparator = "\n#labels\n";
  const std::size_t cut = text.find(kSeparator);
  const std::string poses = text.substr(0, cut);
  fuzz::WriteFile("poses.csv", poses.data(), poses.size());
  const std::string labels_path = (fuzz::TempDir() / "labels.csv").string();
  if (cut != std::string::npos) {
    const std::string labels = text.substr(cut + kSeparator.size());
    fuzz::WriteFile("labels.csv", labels.data(), labels.size());
  } else {
    std::filesystem::remove(labels_path);
  }
  const std::string folder = fuzz::TempDir().string();
  problems::TumKitchenOptions o;
  fuzz::ExpectOnlyInputErrors([&] { problems::LoadTumKitchen(folder, o); });
  o.segmentation = problems::Segmentation::kSpeed;
  o.rate = 0.0;  // the frames as tracked
  fuzz::ExpectOnlyInputErrors([&] { problems::LoadTumKitchen(folder, o); });
  return 0;
}
