#include "problems/trajectory_csv.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace invoc::problems {
namespace {

/// Plausibility bounds that catch a wrong unit (docs/formats.md, "Input limits"). Human hand
/// speeds in reaching peak near 1–2 m/s, a fast robot arm's near 10 m/s: 100 m/s is far above
/// both and far below positions in mm read as m (×1000: 1000+ m/s); cm read as m (×100) is
/// caught at fast peaks only. Tracking runs at ≥ 1 Hz, so a step over 2 s is a time column in
/// ms read as s (a 100 Hz file gives 10 "s").
constexpr double kMaxHandSpeed = 100.0;  // m/s
constexpr double kMaxTimeStep = 2.0;     // s

std::string Num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

double Distance(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// The unit checks of one new sample (after the previous one, if any).
void CheckPlausible(const CsvReader& csv, const Trajectory& t, double max_reach) {
  const Point3& p = t.hand.back();
  const double r = Distance(p, Point3{0.0, 0.0, 0.0});
  if (max_reach > 0 && r > max_reach)
    throw DataError(csv.path(), csv.line(),
                    "hand " + Num(r) + " m from the model's base: no arm reaches " +
                        Num(max_reach) + " m; are the positions in mm or cm?");
  if (t.t.size() < 2 || t.hand.size() < 2) return;
  const double dt = t.t.back() - t.t[t.t.size() - 2];
  if (dt > kMaxTimeStep)
    throw DataError(csv.path(), csv.line(),
                    Num(dt) + " s after the previous row: tracking samples are at most " +
                        Num(kMaxTimeStep) + " s apart; is the time column in ms? (time_unit: ms)");
  if (!(dt > 0)) return;  // repeated time stamps are allowed
  const double v = Distance(p, t.hand[t.hand.size() - 2]) / dt;
  if (v > kMaxHandSpeed)
    throw DataError(csv.path(), csv.line(),
                    "the hand moves at " + Num(v) + " m/s from the previous row (limit " +
                        Num(kMaxHandSpeed) +
                        " m/s for any arm); are the positions in mm or cm? (length_unit)");
}

Trajectory ReadColumns(CsvReader& csv, int t_col, const std::array<int, 3>& hand,
                       const std::array<int, 3>& elbow, const std::vector<int>& q_cols,
                       double length_scale, double time_scale, double max_reach) {
  Trajectory out;
  const bool has_elbow = elbow[0] >= 0;
  while (csv.Next()) {
    if (t_col >= 0) {
      const double t = time_scale * csv.Number(t_col);
      if (!out.t.empty() && t < out.t.back())
        throw DataError(csv.path(), csv.line(),
                        "time goes backwards (" + std::to_string(t) + " s after " +
                            std::to_string(out.t.back()) + " s)");
      out.t.push_back(t);
    }
    Point3 p;
    for (int k = 0; k < 3; ++k) p[k] = length_scale * csv.Number(hand[k]);
    out.hand.push_back(p);
    CheckPlausible(csv, out, max_reach);
    if (has_elbow) {
      for (int k = 0; k < 3; ++k) p[k] = length_scale * csv.Number(elbow[k]);
      out.elbow.push_back(p);
    }
    if (!q_cols.empty()) {
      std::vector<double> q(q_cols.size());
      for (std::size_t j = 0; j < q_cols.size(); ++j) q[j] = csv.Number(q_cols[j]);
      out.q.push_back(std::move(q));
    }
  }
  if (out.hand.empty()) throw DataError(csv.path(), csv.line(), "no data rows after the header");
  return out;
}

/// The three columns prefix_x, prefix_y, prefix_z, or −1s when any is missing.
std::array<int, 3> Triple(const CsvReader& csv, const std::string& prefix) {
  std::array<int, 3> c{csv.Column(prefix + "x"), csv.Column(prefix + "y"),
                       csv.Column(prefix + "z")};
  if (c[0] < 0 || c[1] < 0 || c[2] < 0) return {-1, -1, -1};
  return c;
}

}  // namespace

models::Recording Trajectory::ToRecording(double rate) const {
  models::Recording r;
  if (!t.empty()) {
    r.t = t;
  } else {
    if (rate <= 0.0)
      throw std::invalid_argument("the trajectory has no time column; give a sampling rate");
    for (std::size_t k = 0; k < hand.size(); ++k) r.t.push_back(k / rate);
  }
  r.hand = hand;
  r.elbow = elbow;
  return r;
}

Trajectory ReadTrajectoryCsv(const std::string& path, double max_reach) {
  CsvReader csv(path);
  std::array<int, 3> hand = Triple(csv, "hand_");
  if (hand[0] < 0) hand = Triple(csv, "");
  if (hand[0] < 0) {
    // Name the first missing column of the preferred layout, with a did-you-mean.
    for (const char* c : {"hand_x", "hand_y", "hand_z"}) csv.RequireColumn(c);
  }
  const std::array<int, 3> elbow = Triple(csv, "elbow_");
  std::vector<int> q_cols;
  Trajectory names;
  for (std::size_t i = 0; i < csv.header().size(); ++i) {
    const std::string& h = csv.header()[i];
    if (h.size() > 2 && h.compare(0, 2, "q_") == 0) {
      q_cols.push_back(static_cast<int>(i));
      names.joint_names.push_back(h.substr(2));
    }
  }
  Trajectory out = ReadColumns(csv, csv.Column("t"), hand, elbow, q_cols, 1.0, 1.0, max_reach);
  out.joint_names = std::move(names.joint_names);
  return out;
}

double LengthScale(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  throw std::invalid_argument("unknown length unit '" + unit + "' (allowed: m, cm, mm)");
}

Trajectory ReadMappedCsv(const std::string& path, const ColumnMap& map) {
  CsvReader csv(path, map.delimiter);
  const int t_col = map.time.empty() ? -1 : csv.RequireColumn(map.time);
  std::array<int, 3> hand, elbow{-1, -1, -1};
  for (int k = 0; k < 3; ++k) hand[k] = csv.RequireColumn(map.hand[k]);
  if (!map.elbow[0].empty())
    for (int k = 0; k < 3; ++k) elbow[k] = csv.RequireColumn(map.elbow[k]);
  // A mapped file may be in any frame (a lab's origin): no reach bound, only the speed.
  return ReadColumns(csv, t_col, hand, elbow, {}, map.length_scale, map.time_scale, 0.0);
}

}  // namespace invoc::problems
