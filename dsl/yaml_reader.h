// Typed scalar access to YAML nodes with errors at the node (dsl::InputError FILE:LINE:COL):
// the reader of the cluster, synthetic-set and tracking keys (dsl/source_loader.cc,
// dsl/source_registry.cc). Internal to dsl/.
#ifndef INVOC_DSL_YAML_READER_H_
#define INVOC_DSL_YAML_READER_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dsl/yaml_error.h"
#include "problems/dtw.h"
#include "problems/path_checks.h"

namespace invoc::dsl {

/// Typed scalar access with errors at the node.
class NodeReader {
 public:
  NodeReader(std::string file, std::string directory)
      : file_(std::move(file)), dir_(std::move(directory)) {}

  const std::string& file() const { return file_; }

  void Keys(const YAML::Node& n, const std::string& where, const std::vector<std::string>& ok) {
    CheckMapKeys(file_, n, where, ok);
  }
  double Number(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw ErrorAt(file_, n, where + ": expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw ErrorAt(file_, n, where + ": expected a number, got '" + n.Scalar() + "'");
    }
    // yaml-cpp reads .inf and .nan; no option of these files means either.
    if (!std::isfinite(v))
      throw ErrorAt(file_, n, where + ": expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }
  double Positive(const YAML::Node& n, const std::string& where) const {
    const double v = Number(n, where);
    if (!(v > 0)) throw ErrorAt(file_, n, where + ": must be > 0");
    return v;
  }
  double NonNegative(const YAML::Node& n, const std::string& where) const {
    const double v = Number(n, where);
    if (!(v >= 0)) throw ErrorAt(file_, n, where + ": must be >= 0");
    return v;
  }
  int Integer(const YAML::Node& n, const std::string& where) const {
    const double v = Number(n, where);
    // Range first: casting a double outside int's range is undefined behaviour.
    if (!(std::fabs(v) <= 1e9) || v != std::floor(v))
      throw ErrorAt(file_, n,
                    where + ": expected an integer (|n| <= 1e9), got '" + n.Scalar() + "'");
    return static_cast<int>(v);
  }
  /// An integer in [lo, hi] (docs/sources.md lists each key's range).
  int IntegerIn(const YAML::Node& n, const std::string& where, int lo, int hi) const {
    const int v = Integer(n, where);
    if (v < lo || v > hi)
      throw ErrorAt(file_, n, where + ": must be in " + std::to_string(lo) + ".." +
                                  std::to_string(hi) + ", got " + n.Scalar());
    return v;
  }
  /// A number in (0, hi] or [0, hi] (rates, durations).
  double PositiveUpTo(const YAML::Node& n, const std::string& where, double hi,
                      const std::string& unit) const {
    return AtMost(Positive(n, where), n, where, hi, unit);
  }
  double NonNegativeUpTo(const YAML::Node& n, const std::string& where, double hi,
                         const std::string& unit) const {
    return AtMost(NonNegative(n, where), n, where, hi, unit);
  }
  double AtMost(double v, const YAML::Node& n, const std::string& where, double hi,
                const std::string& unit) const {
    if (v > hi)
      throw ErrorAt(file_, n, where + ": at most " + Short(hi) + " " + unit + ", got " + n.Scalar());
    return v;
  }
  static std::string Short(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  /// A random seed: an integer in 0..2^53 (every such double is exact).
  std::uint64_t Seed(const YAML::Node& n, const std::string& where) const {
    const double v = NonNegative(n, where);
    if (v > 9007199254740992.0 || v != std::floor(v))
      throw ErrorAt(file_, n,
                    where + ": expected an integer in 0..2^53, got '" + n.Scalar() + "'");
    return static_cast<std::uint64_t>(v);
  }
  bool Bool(const YAML::Node& n, const std::string& where) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      throw ErrorAt(file_, n, where + ": expected true or false");
    }
  }
  std::string String(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) throw ErrorAt(file_, n, where + ": expected a string");
    return n.Scalar();
  }
  std::string Enum(const YAML::Node& n, const std::string& where,
                   const std::vector<std::string>& allowed) const {
    const std::string v = String(n, where);
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ErrorAt(file_, n, where + ": unknown value '" + v + "' (allowed: " + list + ")" +
                                DidYouMean(v, allowed));
  }
  std::vector<double> Numbers(const YAML::Node& n, const std::string& where,
                              std::size_t size = 0) const {
    if (!n.IsSequence()) throw ErrorAt(file_, n, where + ": expected a list of numbers");
    if (size && n.size() != size)
      throw ErrorAt(file_, n, where + ": expected " + std::to_string(size) + " numbers, got " +
                                  std::to_string(n.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(Number(n[i], where + "[" + std::to_string(i) + "]"));
    return v;
  }
  problems::Point3 Point(const YAML::Node& n, const std::string& where) const {
    const auto v = Numbers(n, where, 3);
    return {v[0], v[1], v[2]};
  }
  /// A path relative to the file's folder that must name a regular file (`folder` false) or a
  /// folder: a FIFO or device there would block or never end a read.
  std::string Path(const YAML::Node& n, const std::string& where, bool folder) const {
    const std::string s = String(n, where);
    namespace fs = std::filesystem;
    const fs::path p = fs::path(s).is_absolute() ? fs::path(s) : fs::path(dir_) / s;
    if (folder) {
      std::error_code ec;
      if (problems::HasNulByte(p) || !fs::is_directory(p, ec) || ec)
        throw ErrorAt(file_, n, where + ": no such folder '" + s + "'");
    } else if (const std::string why = problems::NotRegularFileReason(p); !why.empty()) {
      throw ErrorAt(file_, n, where + (why == "no such file" ? ": no such file '" + s + "'"
                                                             : ": '" + s + "' " + why));
    }
    return p.lexically_normal().string();
  }

 private:
  std::string file_, dir_;
};

}  // namespace invoc::dsl

#endif  // INVOC_DSL_YAML_READER_H_
