#include "dsl/yaml_error.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "dsl/yaml_guard.h"

namespace invoc::dsl {
namespace {
/// Control bytes (not newline, tab) as \xNN, at most 1000 characters: a message quoting junk or a
/// megabyte-long key from a hostile file stays one readable line.
std::string Printable(const std::string& s) {
  static const char* kHex = "0123456789abcdef";
  constexpr std::size_t kMax = 1000;
  std::string out;
  for (const char ch : s) {
    if (out.size() >= kMax) return out + "...";
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

std::string Format(const std::string& file, int line, int column, const std::string& message) {
  std::ostringstream os;
  os << Printable(file);
  if (line > 0) os << ':' << line << ':' << column;
  os << ": " << message;
  return os.str();
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

// InputError (dsl/input_error.h) is defined here, next to its formatting: input_error.h is the
// yaml-free declaration the layers above dsl/ include.
const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalid: return "invalid";
    case ErrorCode::kSyntax: return "syntax";
    case ErrorCode::kUnknownKey: return "unknown-key";
    case ErrorCode::kMissingKey: return "missing-key";
    case ErrorCode::kBadType: return "bad-type";
    case ErrorCode::kOutOfRange: return "out-of-range";
    case ErrorCode::kUnknownName: return "unknown-name";
    case ErrorCode::kBuild: return "build";
  }
  return "invalid";
}

InputError::InputError(std::string file, int line, int column, std::string message,
                       ErrorCode code, std::string key)
    : std::runtime_error(Format(file, line, column, Printable(message))),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(Printable(message)),
      code_(code),
      key_(std::move(key)) {}

InputError ErrorAt(const std::string& file, const YAML::Mark& mark, const std::string& message,
                   ErrorCode code, const std::string& key) {
  if (mark.line < 0) return InputError(file, 0, 0, message, code, key);
  return InputError(file, mark.line + 1, mark.column + 1, message, code, key);
}

InputError ErrorAt(const std::string& file, const YAML::Node& node, const std::string& message,
                   ErrorCode code, const std::string& key) {
  return ErrorAt(file, node.IsDefined() ? node.Mark() : YAML::Mark::null_mark(), message, code,
                 key);
}

std::string KeyPath(const std::string& where, const std::string& key) {
  if (where.empty() || where.find(' ') != std::string::npos) return key;
  return key.empty() ? where : where + "." + key;
}

int EditDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: insertions, deletions, substitutions and adjacent transpositions.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                          d[i - 1][j - 1] + (a[i - 1] != b[j - 1] ? 1 : 0)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string ClosestMatch(const std::string& key, const std::vector<std::string>& allowed) {
  // No typo is hundreds of characters long; and EditDistance is O(|key| · |name|) in time and
  // memory, too much for a megabyte-long key from a hostile file.
  if (key.size() > 256) return std::string();
  std::string best;
  int best_d = 1 << 30;
  for (const std::string& a : allowed) {
    const int d = Lower(a) == Lower(key) ? 0 : EditDistance(key, a);
    if (d < best_d) best_d = d, best = a;
  }
  const int max_d = std::max<int>(1, static_cast<int>(key.size()) / 3);
  return best_d <= max_d ? best : std::string();
}

std::string DidYouMean(const std::string& key, const std::vector<std::string>& allowed) {
  const std::string m = ClosestMatch(key, allowed);
  return m.empty() ? std::string() : "; did you mean '" + m + "'?";
}

YAML::Node LoadYamlString(const std::string& text, const std::string& file_label) {
  CheckYamlText(text, file_label);  // size, duplicate keys, nesting, alias expansion
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ErrorAt(file_label, e.mark, e.msg, ErrorCode::kSyntax);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  return LoadYamlString(ReadInputFile(path), path);
}

void CheckMapKeys(const std::string& file, const YAML::Node& node, const std::string& where,
                  const std::vector<std::string>& allowed) {
  if (!node.IsMap())
    throw ErrorAt(file, node, where + ": expected a map", ErrorCode::kBadType, KeyPath(where, ""));
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw ErrorAt(file, kv.first,
                    "unknown key '" + key + "' in " + where + DidYouMean(key, allowed),
                    ErrorCode::kUnknownKey, KeyPath(where, key));
  }
}

YAML::Node RequireKey(const std::string& file, const YAML::Node& node, const std::string& where,
                      const std::string& key) {
  YAML::Node v = node[key];
  if (!v.IsDefined() || v.IsNull())
    throw ErrorAt(file, node, where + ": missing '" + key + "'", ErrorCode::kMissingKey,
                  KeyPath(where, key));
  return v;
}

}  // namespace invoc::dsl
