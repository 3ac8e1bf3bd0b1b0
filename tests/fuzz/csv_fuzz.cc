// Fuzz target: the CSV loaders (problems/csv_reader.h, problems/trajectory_csv.h) — one input as
// a trajectory.csv, as a column-mapped file in mm and ms (',' and ';'), and resampled the way a
// tracking source does. Resample's documented std::length_error (more than 10^7 samples) is an
// expected outcome too.
#include <stdexcept>
#include <string>

#include "problems/trajectory_csv.h"
#include "problems/tum_kitchen.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace invoc;
  const std::string path =
      fuzz::WriteFile("fuzz.csv", reinterpret_cast<const char*>(data), size);
  auto resample = [](const problems::Trajectory& t) {
    try {
      problems::Resample(t.ToRecording(50.0), 50.0);
    } catch (const std::length_error&) {
    }
  };
  fuzz::ExpectOnlyInputErrors([&] { resample(problems::ReadTrajectoryCsv(path)); });
  for (const char delimiter : {',', ';'}) {
    problems::ColumnMap map;
    map.time = "t";
    map.hand = {"x", "y", "z"};
    map.elbow = {"ex", "ey", "ez"};
    map.length_scale = 0.001;
    map.time_scale = 0.001;
    map.delimiter = delimiter;
    fuzz::ExpectOnlyInputErrors([&] { resample(problems::ReadMappedCsv(path, map)); });
    map.elbow = {"", "", ""};
    map.time = "";
    fuzz::ExpectOnlyInputErrors([&] { problems::ReadMappedCsv(path, map); });
  }
  return 0;
}
