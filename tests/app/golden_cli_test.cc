// Golden outputs (issue 14): the command line gives the same results as before the re-cut.
// Every case of tests/data/golden/cases.txt — each example through its command, solver
// failures, and ~55 bad inputs of the hostile catalogue — is run with the built `invoc`, and its
// exit status, result files and messages are compared with tests/data/golden/expected/, which
// scripts/capture-golden.sh captured from the binary of f7d661f (the commit before the re-cut).
// The expectations' only reason is that behaviour: a difference here is a change of behaviour,
// to be fixed or, when deliberate, re-captured and said so.
//
// What is compared, and how closely:
// - the exit status: exactly;
// - stdout/stderr where a case names them (messages of bad input, validate, dtw, model --fk):
//   exactly, after replacing the case's output folder by OUT and the repository root by SRC;
// - JSON files: every key but the timings and the file manifest (volatile-keys.txt), the same
//   keys on both sides; strings, booleans and integers (iterations, sizes, counts, statuses)
//   exactly; floating-point numbers within |a − b| ≤ 1e-8·max(|a|, |b|) + 1e-12;
// - CSV files: cell by cell, numbers as above, other cells exactly.
// Why these tolerances: the binary of f7d661f is not bitwise reproducible run to run on this
// machine (human-arm solves, identifications and the pipeline differ in the last bits). Over 6 runs
// of the numeric cases and 36 of the five that vary (scripts/capture-golden.sh with
// GOLDEN_EXPECTED=…), every number that
// changed by more than 1e-12 changed by at most 2.0e-9 relative (solve-minjerk's trajectory.csv,
// the goal's shoulder rotation, a direction the hand-only cost leaves to the 1e-4
// regularisation); below 1e-12 absolute the changes are round-off of round-off-sized values
// (constraint violations of 1e-16, a forearm angle of 1e-27), hence the absolute term. 1e-8
// relative is 5 times the largest measured spread and still far below every printed or
// meaningful digit (Ipopt's tolerances are 1e-8 and 1e-10), so a changed formula, default or
// iteration shows while a reordered floating-point sum does not. Integers are compared exactly;
// the few numbers measured not to reproduce at that level (transfer-cupboard's infeasible,
// not accepted first round and its goal residuals of 5e-8 mm) have their own measured
// tolerances in tests/data/golden/tolerances.txt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using invoc::testing::CliRun;
using invoc::testing::kSourceDir;
using invoc::testing::Quote;
using invoc::testing::Slurp;
using invoc::testing::TestFolder;
using nlohmann::json;

constexpr double kRelative = 1e-8;
constexpr double kAbsolute = 1e-12;
constexpr int kMaxReported = 20;  // mismatches listed per file

const fs::path kGolden = fs::path(kSourceDir) / "tests/data/golden";

struct Case {
  std::string name;
  std::vector<std::string> compare;  ///< stdout, stderr, or files relative to OUT
  std::vector<std::string> words;    ///< invoc's arguments with SRC, IN, OUT unexpanded
};

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

std::vector<Case> ReadCases() {
  std::vector<Case> cases;
  std::istringstream in(Slurp(kGolden / "cases.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Case c;
    std::string compare;
    words >> c.name >> compare;
    if (compare != "-") c.compare = Split(compare, ',');
    for (std::string w; words >> w;) c.words.push_back(w);
    cases.push_back(c);
  }
  return cases;
}

/// Relative tolerances of the numbers not reproducible run to run (tolerances.txt), by
/// "CASE FILE PATH".
std::map<std::string, double> LooseNumbers() {
  std::map<std::string, double> loose;
  std::istringstream in(Slurp(kGolden / "tolerances.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string c, file, path;
    double rel = 0;
    if (words >> c >> file >> path >> rel) loose[c + " " + file + " " + path] = rel;
  }
  return loose;
}

std::set<std::string> VolatileKeys() {
  std::set<std::string> keys;
  std::istringstream in(Slurp(kGolden / "volatile-keys.txt"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') keys.insert(line);
  return keys;
}

void ReplaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
    s.replace(at, from.size(), to);
}

/// The capture's normalisation: the output folder reads OUT, the repository SRC.
std::string Normalized(std::string s, const fs::path& out) {
  ReplaceAll(s, out.string(), "OUT");
  ReplaceAll(s, kSourceDir, "SRC");
  return s;
}

json NormalizedJson(const json& v, const fs::path& out, const std::set<std::string>& drop) {
  if (v.is_object()) {
    json o = json::object();
    for (auto it = v.begin(); it != v.end(); ++it)
      if (!drop.count(it.key())) o[it.key()] = NormalizedJson(it.value(), out, drop);
    return o;
  }
  if (v.is_array()) {
    json a = json::array();
    for (const json& x : v) a.push_back(NormalizedJson(x, out, drop));
    return a;
  }
  if (v.is_string()) return Normalized(v.get<std::string>(), out);
  return v;
}

bool Close(double a, double b, double relative = kRelative) {
  if (a == b) return true;  // equal infinities too
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b)) + kAbsolute;
}

/// Differences of `actual` from `expected`, one line each, at most kMaxReported.
class Mismatches {
 public:
  void Add(const std::string& where, const std::string& what) {
    if (count_++ < kMaxReported) text_ += "  " + where + ": " + what + "\n";
  }
  bool empty() const { return count_ == 0; }
  std::string str() const {
    return text_ + (count_ > kMaxReported
                        ? "  … and " + std::to_string(count_ - kMaxReported) + " more\n"
                        : "");
  }

 private:
  int count_ = 0;
  std::string text_;
};

std::string Short(const json& v) {
  std::string s = v.dump();
  return s.size() > 120 ? s.substr(0, 120) + "…" : s;
}

/// `loose`: the tolerances.txt entries of this file, by path.
void CompareJson(const json& e, const json& a, const std::string& where,
                 const std::map<std::string, double>& loose, Mismatches& m) {
  const auto tolerance = loose.find(where);
  const bool both_numbers = e.is_number() && a.is_number();
  if (!both_numbers && e.type() != a.type()) {
    m.Add(where, "expected " + Short(e) + ", got " + Short(a));
  } else if (e.is_object()) {
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (!a.contains(it.key())) m.Add(where + "." + it.key(), "missing");
      else CompareJson(it.value(), a[it.key()], where + "." + it.key(), loose, m);
    }
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!e.contains(it.key())) m.Add(where + "." + it.key(), "not expected: " + Short(*it));
  } else if (e.is_array()) {
    if (e.size() != a.size())
      m.Add(where, std::to_string(e.size()) + " elements expected, got " +
                       std::to_string(a.size()));
    for (std::size_t i = 0; i < std::min(e.size(), a.size()); ++i)
      CompareJson(e[i], a[i], where + "[" + std::to_string(i) + "]", loose, m);
  } else if (both_numbers && tolerance != loose.end()) {  // measured not reproducible
    if (!Close(e.get<double>(), a.get<double>(), tolerance->second))
      m.Add(where, "expected " + Short(e) + ", got " + Short(a) + " (tolerance " +
                       std::to_string(tolerance->second) + ", tolerances.txt)");
  } else if (both_numbers && (e.is_number_float() || a.is_number_float())) {
    if (!Close(e.get<double>(), a.get<double>()))
      m.Add(where, "expected " + Short(e) + ", got " + Short(a));
  } else if (e != a) {  // integers, strings, booleans, null: exactly
    m.Add(where, "expected " + Short(e) + ", got " + Short(a));
  }
}

/// A whole cell that is a number (strtod consumed all of it).
bool Number(const std::string& cell, double& x) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

/// Cell by cell. The actual file may have columns after the expected ones, when its header
/// starts with the expected header: trajectory.csv gained q̇ … speeds after the contract's
/// columns (issue 18; checked by tests/formulation/motion_test.cc), and those first columns
/// must still be what they were.
void CompareCsv(const std::string& e, const std::string& a, Mismatches& m) {
  const std::vector<std::string> el = Split(e, '\n'), al = Split(a, '\n');
  if (el.size() != al.size())
    m.Add("lines", std::to_string(el.size()) + " expected, got " + std::to_string(al.size()));
  std::size_t extra = 0;  // trailing columns of the actual file beyond the expected header
  if (!el.empty() && !al.empty()) {
    const std::vector<std::string> eh = Split(el[0], ','), ah = Split(al[0], ',');
    if (ah.size() > eh.size() && std::equal(eh.begin(), eh.end(), ah.begin()))
      extra = ah.size() - eh.size();
  }
  for (std::size_t i = 0; i < std::min(el.size(), al.size()); ++i) {
    const std::vector<std::string> ec = Split(el[i], ',');
    std::vector<std::string> ac = Split(al[i], ',');
    if (extra > 0 && ac.size() == ec.size() + extra) ac.resize(ec.size());
    const std::string line = "line " + std::to_string(i + 1);
    if (ec.size() != ac.size()) {
      m.Add(line, "expected '" + el[i].substr(0, 100) + "', got '" + al[i].substr(0, 100) + "'");
      continue;
    }
    for (std::size_t j = 0; j < ec.size(); ++j) {
      double x = 0, y = 0;
      const bool same = Number(ec[j], x) && Number(ac[j], y) ? Close(x, y) : ec[j] == ac[j];
      if (!same)
        m.Add(line + " column " + std::to_string(j + 1), "expected " + ec[j] + ", got " + ac[j]);
    }
  }
}

// gtest prints a failed test's parameter: the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class GoldenCli : public ::testing::TestWithParam<Case> {};

TEST_P(GoldenCli, SameOutputsAsBeforeTheReCut) {
  const Case& c = GetParam();
  TestFolder dir;
  const fs::path cwd = dir / "cwd", out = dir / "out";
  fs::create_directories(cwd);
  const fs::path expected = kGolden / "expected" / c.name;
  ASSERT_TRUE(fs::is_directory(expected))
      << "no expectations for " << c.name << ": run scripts/capture-golden.sh";

  std::string command = "cd " + Quote(cwd) + " && " + invoc::testing::InvocCommand("");
  for (std::string w : c.words) {
    ReplaceAll(w, "IN", (kGolden / "inputs").string());
    ReplaceAll(w, "SRC", kSourceDir);
    ReplaceAll(w, "OUT", out.string());
    command += " " + Quote(w);
  }
  const CliRun r = invoc::testing::Shell(command + " </dev/null", dir.path());
  SCOPED_TRACE(command + "\nstderr: " + r.err.substr(0, 2000));
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(std::to_string(r.status) + "\n", Slurp(expected / "status")) << "exit status";

  const std::set<std::string> drop = VolatileKeys();
  const std::map<std::string, double> all_loose = LooseNumbers();
  for (const std::string& item : c.compare) {
    std::string stored = item;
    ReplaceAll(stored, "/", "__");
    const std::string want = Slurp(expected / stored);
    const bool stream = item == "stdout" || item == "stderr";
    const fs::path from = out / item;
    if (!stream && !fs::exists(from)) {
      ADD_FAILURE() << item << " was not written";
      continue;
    }
    const std::string got = Normalized(stream ? (item == "stdout" ? r.out : r.err) : Slurp(from),
                                       out);
    Mismatches m;
    if (stream) {
      EXPECT_EQ(got, want) << item;
      continue;
    }
    if (item.size() > 5 && item.substr(item.size() - 5) == ".json") {
      std::map<std::string, double> loose;  // this file's entries, by path
      const std::string prefix = c.name + " " + item + " ";
      for (const auto& [key, rel] : all_loose)
        if (key.compare(0, prefix.size(), prefix) == 0) loose[key.substr(prefix.size())] = rel;
      CompareJson(NormalizedJson(json::parse(want), out, drop),
                  NormalizedJson(json::parse(got), out, drop), "", loose, m);
    } else {
      CompareCsv(want, got, m);
    }
    EXPECT_TRUE(m.empty()) << item << " differs from the capture of f7d661f:\n" << m.str();
  }
}

std::string TestName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenCli, ::testing::ValuesIn(ReadCases()), TestName);

}  // namespace
