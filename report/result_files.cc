#include "report/result_files.h"

#include <signal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "report/svg_plot.h"
#include "core/atomic_file.h"
#include "formulation/motion_resample.h"

namespace invoc::report {
namespace {

void AppendNumber(std::string* out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  *out += buf;
}

}  // namespace

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

namespace {

namespace fs = std::filesystem;

/// Whether `name` is `<one of names>.tmp.<pid>[.<suffix>]` with `pid` no longer a process.
bool IsStaleTemporaryOf(const std::string& name, const std::set<std::string>& names) {
  static const std::string kTmp = ".tmp.";
  for (std::size_t at = name.find(kTmp); at != std::string::npos; at = name.find(kTmp, at + 1)) {
    if (names.count(name.substr(0, at)) == 0) continue;
    std::string digits = name.substr(at + kTmp.size());
    digits = digits.substr(0, digits.find('.'));
    if (digits.empty() || digits.size() > 10 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
  }
  return false;
}

/// Removes the `<name>.tmp.<pid>[.<suffix>]` siblings of `targets` left by writers that were
/// killed (their pid is no longer a process), in one scan of each folder however many targets
/// (a clustering writes a file per cluster). A live pid's temporary is another writer's and is
/// left alone. fs::remove on a planted symlink removes the link, never its target.
void RemoveStaleTemporaries(const std::vector<fs::path>& targets) {
  std::map<fs::path, std::set<std::string>> folders;
  for (const fs::path& t : targets)
    folders[t.has_parent_path() ? t.parent_path() : fs::path(".")].insert(t.filename().string());
  for (const auto& [dir, names] : folders) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (!IsStaleTemporaryOf(it->path().filename().string(), names)) continue;
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

/// The inputs of this command (ProtectInputFile).
std::vector<fs::path>& ProtectedInputs() {
  static std::vector<fs::path> inputs;
  return inputs;
}

/// A temporary written in full (core::WriteTemporary) and the file it becomes.
struct Temporary {
  fs::path path;
  fs::path target;
};

void PrepareFolder(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create folder " + path.parent_path().string() + ": " +
                             ec.message());
}

}  // namespace

void ProtectInputFile(const fs::path& input) {
  std::error_code ec;
  if (fs::exists(input, ec)) ProtectedInputs().push_back(input);
}

void CheckNotAnInput(const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  for (const fs::path& input : ProtectedInputs())
    if (fs::equivalent(target, input, ec))
      throw std::runtime_error("refusing to write " + target.string() + ": it is " +
                               input.string() +
                               ", an input of this command; choose another --out");
}

void WriteFileAtomically(const fs::path& path, const std::string& contents) {
  WriteFilesTogether(path.has_parent_path() ? path.parent_path() : fs::path(),
                     {{path.filename().string(), contents}});
}

void WriteFilesTogether(const fs::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<fs::path> targets;
  for (const auto& [name, contents] : files) targets.push_back(dir / name);
  if (targets.empty()) return;
  PrepareFolder(targets.front());
  for (const fs::path& target : targets) CheckNotAnInput(target);
  RemoveStaleTemporaries(targets);
  std::vector<Temporary> written;
  try {
    for (std::size_t i = 0; i < files.size(); ++i)
      written.push_back({core::WriteTemporary(targets[i], files[i].second), targets[i]});
  } catch (...) {
    for (const Temporary& t : written) {
      std::error_code ignored;
      fs::remove(t.path, ignored);
    }
    throw;
  }
  // Everything is on disk: the renames, the last file last (the commit point). A rename can
  // still fail (a new directory entry may need a block: ENOSPC). Then the files of this set
  // already renamed are removed again, and the last file (result.json) is still the previous
  // one: its manifest, which names the companions' sizes and hashes, shows that they are gone
  // rather than pairing it with this run's companions.
  for (std::size_t i = 0; i < written.size(); ++i) {
    try {
      core::CommitTemporary(written[i].path, written[i].target);
    } catch (...) {
      std::error_code ignored;
      for (std::size_t k = 0; k < i; ++k) fs::remove(written[k].target, ignored);
      for (std::size_t k = i + 1; k < written.size(); ++k) fs::remove(written[k].path, ignored);
      throw;
    }
  }
}

void WriteResultSet(const fs::path& dir,
                    std::vector<std::pair<std::string, std::string>> companions,
                    const nlohmann::json& result, const std::string& name) {
  nlohmann::json with_manifest = result;
  AddFileManifest(&with_manifest, companions);
  companions.emplace_back(name, JsonText(with_manifest));
  WriteFilesTogether(dir, companions);
}

void AddFileManifest(nlohmann::json* result,
                     const std::vector<std::pair<std::string, std::string>>& companions) {
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [name, contents] : companions)
    files[name] = {{"bytes", contents.size()}, {"fnv1a64", core::Fnv1a64Hex(contents)}};
  (*result)["files"] = files;
}

nlohmann::json ResultJson(const solvers::SolveReport& report,
                          const std::vector<std::string>& term_names,
                          const std::vector<double>& weights, const ResultTiming& timing) {
  nlohmann::json j;
  j["status"] = report.status;
  j["message"] = report.message;
  j["objective"] = Finite(report.objective);
  nlohmann::json w = nlohmann::json::object();
  for (std::size_t i = 0; i < term_names.size() && i < weights.size(); ++i)
    w[term_names[i]] = weights[i];
  j["weights"] = w;
  j["iterations"] = report.iterations;
  // Which point the trajectory files show: the solver's last iterate (the solution when solved),
  // or the initial guess when the solver returned none.
  j["point"] = report.last_iterate ? "last_iterate" : "initial_guess";
  j["timing"] = {{"total_s", timing.total_s},
                 {"setup_s", timing.setup_s},
                 {"solver_s", timing.solver_s},
                 {"function_evaluations_s", timing.function_evaluations_s}};
  j["nlp"] = {{"variables", report.nlp.variables},
              {"constraints", report.nlp.constraints},
              {"jacobian_nnz", report.nlp.jacobian_nnz},
              {"hessian_nnz", report.nlp.hessian_nnz}};
  j["constraint_violation"] = Finite(report.constraint_violation);
  return j;
}

std::string JsonText(const nlohmann::json& j) { return j.dump(2) + "\n"; }

std::string TrajectoryCsv(const formulation::Motion& motion, const std::vector<std::string>& joints) {
  const auto hand = motion.points.find("hand");
  const auto elbow = motion.points.find("elbow");
  const std::size_t rows = motion.t.size();
  // The contract's columns first, under their names (readers find them so: t in s, q in rad,
  // positions in m); then every further quantity the motion has, its unit in the name.
  std::string out = "t";
  for (const std::string& name : joints) out += ",q_" + name;
  if (hand != motion.points.end()) out += ",hand_x,hand_y,hand_z";
  if (elbow != motion.points.end()) out += ",elbow_x,elbow_y,elbow_z";
  std::vector<const std::vector<std::vector<double>>*> blocks;
  auto add = [&](const std::vector<std::vector<double>>& values,
                 const std::vector<std::string>& names, const std::string& prefix,
                 const std::string& unit) {
    if (values.size() != rows || names.empty()) return;
    for (const auto& row : values)
      if (row.size() != names.size()) return;
    for (const std::string& name : names) out += "," + prefix + name + "[" + unit + "]";
    blocks.push_back(&values);
  };
  add(motion.qd, joints, "qd_", "rad/s");
  add(motion.qdd, joints, "qdd_", "rad/s^2");
  add(motion.qddd, joints, "qddd_", "rad/s^3");
  add(motion.tau, joints, "tau_", "Nm");
  add(motion.forces, motion.muscle_names, "F_", "N");
  add(motion.force_rates, motion.muscle_names, "Fd_", "N/s");
  // Point velocities and speeds |ṗ|.
  std::vector<std::vector<std::vector<double>>> velocity_blocks;
  for (const char* point : {"hand", "elbow"}) {
    const auto it = motion.point_velocities.find(point);
    if (it == motion.point_velocities.end() || it->second.size() != rows) continue;
    std::vector<std::vector<double>> v;
    for (const auto& p : it->second) {
      if (p.size() != 3) break;
      v.push_back({p[0], p[1], p[2], std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])});
    }
    if (v.size() != rows) continue;
    const std::string name = point;
    out += "," + name + "_vx[m/s]," + name + "_vy[m/s]," + name + "_vz[m/s]," + name +
           "_speed[m/s]";
    velocity_blocks.push_back(std::move(v));
  }
  out += '\n';
  for (std::size_t k = 0; k < rows; ++k) {
    AppendNumber(&out, motion.t[k]);
    for (double q : motion.q[k]) out += ',', AppendNumber(&out, q);
    if (hand != motion.points.end())
      for (double p : hand->second[k]) out += ',', AppendNumber(&out, p);
    if (elbow != motion.points.end())
      for (double p : elbow->second[k]) out += ',', AppendNumber(&out, p);
    for (const auto* b : blocks)
      for (double v : (*b)[k]) out += ',', AppendNumber(&out, v);
    for (const auto& v : velocity_blocks)
      for (double x : v[k]) out += ',', AppendNumber(&out, x);
    out += '\n';
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> TrajectoryFiles(
    const formulation::Motion& motion, const std::vector<std::string>& joints, double resample_dt) {
  std::vector<std::pair<std::string, std::string>> files = {
      {"trajectory.csv", TrajectoryCsv(motion, joints)}};
  if (resample_dt > 0)
    files.emplace_back("trajectory_uniform.csv",
                       TrajectoryCsv(formulation::ResampleMotion(motion, resample_dt), joints));
  return files;
}

namespace {

using Path = std::vector<std::array<double, 3>>;

Path PathOf(const std::vector<std::vector<double>>& rows) {
  Path p;
  for (const auto& r : rows)
    if (r.size() == 3) p.push_back({r[0], r[1], r[2]});
  return p;
}

/// One path of a panel: its legend label and its look.
struct StyledPath {
  std::string label;
  Path path;
  std::string color;
  bool dashed = false, markers = false;
};

/// |dp/dt| by finite differences (central inside, one-sided at the ends), as HandSpeed.
std::vector<double> PathSpeed(const std::vector<double>& t, const Path& p) {
  const std::size_t n = std::min(p.size(), t.size());
  std::vector<double> v(n, 0.0);
  if (n < 2) return v;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 == n ? k : k + 1;
    const double dt = t[hi] - t[lo];
    double s = 0.0;
    for (int a = 0; a < 3; ++a) s += std::pow((p[hi][a] - p[lo][a]) / dt, 2);
    v[k] = std::sqrt(s);
  }
  return v;
}

}  // namespace

std::vector<double> HandSpeed(const formulation::Motion& motion) {
  const auto it = motion.points.find("hand");
  if (it == motion.points.end()) return {};
  return PathSpeed(motion.t, PathOf(it->second));
}

std::vector<std::array<int, 2>> PathPlanes(
    const std::vector<std::vector<std::array<double, 3>>>& paths) {
  // A coordinate that stays within 1e-9 m over every path is the normal of the motion's plane
  // (a planar model moves in z = const): only the plane of the other two is drawn.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
  for (const auto& path : paths)
    for (const auto& p : path)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  std::vector<int> varying;
  for (int a = 0; a < 3; ++a)
    if (!(hi[a] - lo[a] <= 1e-9)) varying.push_back(a);
  if (varying.size() == 2) return {{varying[0], varying[1]}};
  return {{0, 1}, {0, 2}, {1, 2}};
}

namespace {

/// The path panels of `point`: each plane of PathPlanes, the paths, the straight line from the
/// first path's start to its end (dashed grey), and start (green) and goal (black) markers.
void AddPathPanels(SvgFigure* fig, const std::string& point,
                   const std::vector<StyledPath>& paths) {
  static const char* const kAxis[] = {"x", "y", "z"};
  std::vector<Path> all;
  for (const auto& p : paths) all.push_back(p.path);
  for (const auto& plane : PathPlanes(all)) {
    const int a = plane[0], b = plane[1];
    LinePlot plot(point + " path, " + kAxis[a] + "–" + kAxis[b], std::string(kAxis[a]) + " (m)",
                  std::string(kAxis[b]) + " (m)");
    plot.set_equal_aspect(true);
    for (const StyledPath& sp : paths) {
      PlotSeries s;
      s.name = sp.label;
      s.color = sp.color;
      s.dashed = sp.dashed;
      s.markers = sp.markers;
      for (const auto& p : sp.path) s.x.push_back(p[a]), s.y.push_back(p[b]);
      plot.AddSeries(std::move(s));
    }
    const Path* first = nullptr;
    for (const auto& sp : paths)
      if (!sp.path.empty()) {
        first = &sp.path;
        break;
      }
    if (first) {
      const auto& p0 = first->front();
      const auto& p1 = first->back();
      PlotSeries line;
      line.name = "straight line";
      line.color = "#999999";
      line.dashed = true;
      line.x = {p0[a], p1[a]};
      line.y = {p0[b], p1[b]};
      plot.AddSeries(std::move(line));
      PlotSeries start, goal;
      start.name = "start", goal.name = "goal";
      start.color = "#2ca02c", goal.color = "#000000";
      start.line = goal.line = false;
      start.x = {p0[a]}, start.y = {p0[b]};
      goal.x = {p1[a]}, goal.y = {p1[b]};
      plot.AddSeries(std::move(start));
      plot.AddSeries(std::move(goal));
    }
    fig->Add(std::move(plot));
  }
}

const char* const kMotionColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"};

}  // namespace

std::string HandFigureSvg(const std::vector<std::pair<std::string, formulation::Motion>>& motions,
                          const std::string& title) {
  std::vector<StyledPath> paths;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const auto it = motions[i].second.points.find("hand");
    if (it == motions[i].second.points.end()) continue;
    paths.push_back({motions[i].first, PathOf(it->second), kMotionColors[i % 4]});
  }
  SvgFigure fig(2);
  fig.set_title(title);
  AddPathPanels(&fig, "hand", paths);
  LinePlot speed("hand speed", "t (s)", "speed (m/s)");
  for (std::size_t i = 0; i < motions.size(); ++i) {
    PlotSeries s;
    s.name = motions[i].first;
    s.color = kMotionColors[i % 4];
    s.x = motions[i].second.t;
    s.y = HandSpeed(motions[i].second);
    speed.AddSeries(std::move(s));
  }
  fig.Add(std::move(speed));
  return fig.Render();
}

std::string PathsFigureSvg(const models::Recording& recorded, const formulation::Motion& computed,
                           const std::string& title) {
  SvgFigure fig(3, 380, 360);
  fig.set_title(title);
  auto add_row = [&](const std::string& point, const Path& data) {
    std::vector<StyledPath> paths = {{"recorded", data, "#333333", true, false}};
    const auto it = computed.points.find(point);
    if (it != computed.points.end())
      paths.push_back({"identified", PathOf(it->second), "#d62728", false, true});
    AddPathPanels(&fig, point, paths);
  };
  add_row("hand", recorded.hand);
  if (!recorded.elbow.empty() && computed.points.count("elbow")) add_row("elbow", recorded.elbow);
  // The speed profiles (the bell shape of reaching), recorded against identified.
  for (const char* point : {"hand", "elbow"}) {
    const Path& data = std::string(point) == "hand" ? recorded.hand : recorded.elbow;
    const auto it = computed.points.find(point);
    if (data.empty() || it == computed.points.end()) continue;
    LinePlot speed(std::string(point) + " speed", "t (s)", "speed (m/s)");
    PlotSeries rec, comp;
    rec.name = "recorded", comp.name = "identified";
    rec.color = "#333333", comp.color = "#d62728";
    rec.dashed = true;
    rec.x = recorded.t, rec.y = PathSpeed(recorded.t, data);
    rec.x.resize(rec.y.size());
    comp.x = computed.t, comp.y = PathSpeed(computed.t, PathOf(it->second));
    comp.x.resize(comp.y.size());
    speed.AddSeries(std::move(rec));
    speed.AddSeries(std::move(comp));
    fig.Add(std::move(speed));
  }
  return fig.Render();
}

std::string SingleTermsSvg(const std::vector<std::string>& terms,
                           const std::vector<double>& rmsd_mm, double identified_rmsd_mm,
                           const std::string& title) {
  BarChart chart("RMSD of single terms and the identified combination", "RMSD (mm)");
  for (std::size_t i = 0; i < terms.size() && i < rmsd_mm.size(); ++i)
    chart.AddBar(terms[i], rmsd_mm[i], "#1f77b4");
  chart.AddBar("identified", identified_rmsd_mm, "#d62728");
  SvgFigure fig(1, std::max(420.0, 90.0 * (terms.size() + 1) + 80.0), 380);
  fig.set_title(title);
  fig.Add(std::move(chart));
  return fig.Render();
}

}  // namespace invoc::report
