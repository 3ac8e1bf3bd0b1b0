#include "problems/tracking_source.h"

#include <filesystem>

namespace invoc::problems {

std::vector<NamedRecording> LoadTrackingSource(const TrackingSourceOptions& o) {
  std::vector<NamedRecording> out;
  if (o.format == TrackingFormat::kTumKitchen) {
    for (TrackedSegment& s : LoadTumKitchen(o.folder, o.tum))
      out.push_back({s.name, std::move(s.recording)});
    return out;
  }
  for (const std::string& f : o.files) {
    const Trajectory t = o.format == TrackingFormat::kColumns ? ReadMappedCsv(f, o.columns)
                                                              : ReadTrajectoryCsv(f);
    if (t.t.empty() && o.rate <= 0)
      throw DataError(f, 0, "no time column: give the source's rate (Hz)");
    models::Recording r = t.ToRecording(o.rate);
    if (o.rate > 0 && !t.t.empty()) r = Resample(r, o.rate);
    out.push_back({std::filesystem::path(f).stem().string(), std::move(r)});
  }
  return out;
}

}  // namespace invoc::problems
