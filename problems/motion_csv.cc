#include "problems/motion_csv.h"

#include <algorithm>

#include "problems/csv_reader.h"

namespace invoc::problems {
namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

// The columns prefix<name>[unit] (or prefix<name>) of every name; empty when the file has none of
// them; DataError at the header when it has some only.
std::vector<int> Block(const CsvReader& csv, const std::string& prefix, const std::string& unit,
                       const std::vector<std::string>& names, const char* what) {
  std::vector<int> cols;
  std::vector<std::string> missing;
  for (const std::string& n : names) {
    int c = csv.Column(prefix + n + "[" + unit + "]");
    if (c < 0) c = csv.Column(prefix + n);
    cols.push_back(c);
    if (c < 0) missing.push_back(prefix + n + "[" + unit + "]");
  }
  if (missing.size() == names.size()) return {};
  if (!missing.empty())
    throw DataError(csv.path(), 1, std::string("the ") + what + " columns are incomplete: " +
                                       Join(missing) + " missing (give all or none)");
  return cols;
}

}  // namespace

formulation::Motion ReadMotionCsv(const std::string& path, const std::vector<std::string>& joints,
                                  const std::vector<std::string>& muscles) {
  CsvReader csv(path);
  const int t_col = csv.RequireColumn("t");
  // The file's joints: its q_ columns, each one of the model's.
  std::vector<std::string> file_joints;
  for (const std::string& h : csv.header())
    if (h.rfind("q_", 0) == 0) file_joints.push_back(h.substr(2));
  for (const std::string& j : file_joints)
    if (std::find(joints.begin(), joints.end(), j) == joints.end())
      throw DataError(path, 1, "column q_" + j + ": the model has no joint '" + j +
                                   "' (its active joints: " + Join(joints) +
                                   "); is this the trajectory of another arm?");
  std::vector<int> q_cols;
  for (const std::string& j : joints) {
    const int c = csv.Column("q_" + j);
    if (c < 0)
      throw DataError(path, 1, "no column q_" + j + " (the model's active joints: " +
                                   Join(joints) + "; the file's q_ columns: " +
                                   Join(file_joints) + ")");
    q_cols.push_back(c);
  }
  const std::vector<int> qd = Block(csv, "qd_", "rad/s", joints, "joint velocity");
  const std::vector<int> qdd = Block(csv, "qdd_", "rad/s^2", joints, "joint acceleration");
  const std::vector<int> qddd = Block(csv, "qddd_", "rad/s^3", joints, "joint jerk");
  const std::vector<int> forces =
      muscles.empty() ? std::vector<int>{} : Block(csv, "F_", "N", muscles, "muscle force");
  formulation::Motion m;
  m.muscle_names = muscles;
  auto row = [&](const std::vector<int>& cols, std::vector<std::vector<double>>* out) {
    if (cols.empty()) return;
    std::vector<double> v;
    for (int c : cols) v.push_back(csv.Number(c));
    out->push_back(std::move(v));
  };
  while (csv.Next()) {
    const double t = csv.Number(t_col);
    if (!m.t.empty() && !(t > m.t.back()))
      throw DataError(path, csv.line(),
                      "column t: the times must increase (" + std::to_string(t) + " s after " +
                          std::to_string(m.t.back()) + " s)");
    m.t.push_back(t);
    row(q_cols, &m.q);
    row(qd, &m.qd);
    row(qdd, &m.qdd);
    row(qddd, &m.qddd);
    row(forces, &m.forces);
  }
  if (m.t.size() < 2)
    throw DataError(path, csv.line(), "an initial guess needs at least two rows, got " +
                                          std::to_string(m.t.size()));
  return m;
}

}  // namespace invoc::problems
