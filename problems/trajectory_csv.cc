#include "problems/trajectory_csv.h"

#include <stdexcept>

namespace invoc::problems {
namespace {

Trajectory ReadColumns(CsvReader& csv, int t_col, const std::array<int, 3>& hand,
                       const std::array<int, 3>& elbow, const std::vector<int>& q_cols,
                       double length_scale, double time_scale) {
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

costs::Recording Trajectory::ToRecording(double rate) const {
  costs::Recording r;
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

Trajectory ReadTrajectoryCsv(const std::string& path) {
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
  Trajectory out = ReadColumns(csv, csv.Column("t"), hand, elbow, q_cols, 1.0, 1.0);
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
  return ReadColumns(csv, t_col, hand, elbow, {}, map.length_scale, map.time_scale);
}

}  // namespace invoc::problems
