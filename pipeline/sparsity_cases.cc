#include "pipeline/sparsity_cases.h"

#include <sstream>
#include <stdexcept>

namespace invoc::pipeline {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// The integers of --vary intervals=…; throws std::invalid_argument.
std::vector<int> ParseIntervals(const std::vector<std::string>& values) {
  std::vector<int> ns;
  for (const std::string& s : values) {
    std::size_t pos = 0;
    int n = 0;
    try {
      n = std::stoi(s, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (pos != s.size() || n < 1)
      throw std::invalid_argument("--vary intervals: '" + s + "' is not an integer ≥ 1");
    ns.push_back(n);
  }
  return ns;
}

}  // namespace

std::vector<SparsityCase> SparsityCasesFromVary(const std::vector<std::string>& vary, int intervals,
                                                core::Scheme scheme) {
  std::vector<int> ns = {intervals};
  std::vector<core::Scheme> schemes = {scheme};
  for (const std::string& v : vary) {
    const auto eq = v.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--vary " + v + ": expected KEY=V1,V2,… (intervals, scheme)");
    const std::string key = v.substr(0, eq);
    const auto values = Split(v.substr(eq + 1), ',');
    if (values.empty()) throw std::invalid_argument("--vary " + v + ": no values");
    if (key == "intervals") {
      ns = ParseIntervals(values);
    } else if (key == "scheme") {
      schemes.clear();
      for (const std::string& s : values) schemes.push_back(core::ParseScheme(s));
    } else {
      throw std::invalid_argument("--vary: unknown key '" + key + "' (intervals, scheme)");
    }
  }
  std::vector<SparsityCase> cases;
  for (core::Scheme s : schemes)
    for (int n : ns) cases.push_back({n, s});
  return cases;
}

}  // namespace invoc::pipeline
