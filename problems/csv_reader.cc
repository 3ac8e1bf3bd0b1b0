#include "problems/csv_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "problems/path_checks.h"

namespace invoc::problems {
namespace {

std::string Location(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

std::string Trim(const std::string& s, std::size_t b, std::size_t e) {
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  if (e - b >= 2 && s[b] == '"' && s[e - 1] == '"') ++b, --e;
  return s.substr(b, e - b);
}

bool Blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

/// Levenshtein distance, for "did you mean" on column names.
int Distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string Printable(const std::string& s, std::size_t max) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= max) return out + "...";
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

DataError::DataError(std::string file, int line, std::string message)
    : std::runtime_error(Location(file, line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

std::string ToLower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

CsvReader::CsvReader(const std::string& path, char delimiter, long max_rows)
    : path_(path),
      delimiter_(delimiter),
      max_rows_(max_rows),
      in_(nullptr) {
  // Checked before the stream opens it: opening a FIFO would block until a writer appears
  // (problems/path_checks.h).
  const std::string refused = InputFileRefusal(path);
  if (!refused.empty()) throw DataError(path, 0, refused);
  in_ = std::make_unique<std::ifstream>(path, std::ios::binary);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw DataError(path, 0, "is a directory, not a file");
  if (!*in_) throw DataError(path, 0, "cannot open the file");
  while (ReadLine()) {
    ++line_;
    if (Blank(buffer_)) continue;
    Split(buffer_);
    header_ = fields_;
    header_line_ = line_;
    std::set<std::string> seen;
    for (const std::string& h : header_) {
      if (h.empty()) throw DataError(path, line_, "empty column name in the header");
      if (!seen.insert(h).second)
        throw DataError(path, line_, "duplicate column '" + Printable(h) + "' in the header");
    }
    return;
  }
  throw DataError(path, 0, "empty file (expected a header row)");
}

void CsvReader::Split(const std::string& line) {
  fields_.clear();
  std::size_t b = 0;
  for (;;) {
    const std::size_t e = line.find(delimiter_, b);
    fields_.push_back(Trim(line, b, e == std::string::npos ? line.size() : e));
    if (e == std::string::npos) break;
    b = e + 1;
  }
}

int CsvReader::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  int found = -1;
  const std::string lower = ToLower(name);
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (ToLower(header_[i]) == lower) {
      if (found >= 0) return -1;  // ambiguous
      found = static_cast<int>(i);
    }
  return found;
}

int CsvReader::RequireColumn(const std::string& name) const {
  const int c = Column(name);
  if (c >= 0) return c;
  std::string list, best;
  int best_d = 1 << 30;
  for (const std::string& h : header_) {
    list += (list.empty() ? "" : ", ") + Printable(h, 30);
    const int d = Distance(ToLower(h), ToLower(name));
    if (d < best_d) best_d = d, best = h;
  }
  if (header_.size() > 12) list = std::to_string(header_.size()) + " columns";
  std::string hint;
  if (!best.empty() && best_d <= std::max<int>(1, name.size() / 3))
    hint = "; did you mean '" + Printable(best) + "'?";
  throw DataError(path_, header_line_, "no column '" + name + "' (" + list + ")" + hint);
}

bool CsvReader::ReadLine() {
  // As std::getline (false only when nothing at all was extracted), but a line may not grow
  // beyond kMaxLineBytes: memory stays bounded whatever the file holds.
  buffer_.clear();
  std::streambuf* sb = in_->rdbuf();
  bool extracted = false;
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) return extracted;
    extracted = true;
    if (c == '\n') return true;
    if (buffer_.size() >= kMaxLineBytes)
      throw DataError(path_, line_ + 1,
                      "line longer than " + std::to_string(kMaxLineBytes >> 20) +
                          " MiB (binary data, not a CSV text file?)");
    buffer_.push_back(static_cast<char>(c));
  }
}

bool CsvReader::Next() {
  while (ReadLine()) {
    ++line_;
    if (Blank(buffer_)) continue;
    if (++rows_ > max_rows_)
      throw DataError(path_, line_,
                      "more than " + std::to_string(max_rows_) +
                          " data rows (the limit of one recording; split the file)");
    Split(buffer_);
    if (fields_.size() != header_.size())
      throw DataError(path_, line_,
                      "expected " + std::to_string(header_.size()) + " fields (as the header), got " +
                          std::to_string(fields_.size()));
    return true;
  }
  return false;
}

double CsvReader::Number(int column) const {
  const std::string& s = fields_[column];
  double v = 0.0;
  const char* first = s.data();
  if (!s.empty() && s[0] == '+') ++first;
  const auto r = std::from_chars(first, s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw DataError(path_, line_,
                    "column '" + Printable(header_[column]) + "': expected a number, got '" +
                        Printable(s) + "'");
  if (!std::isfinite(v))
    throw DataError(path_, line_,
                    "column '" + Printable(header_[column]) + "': non-finite value '" +
                        Printable(s) + "' (remove or interpolate tracker dropouts first)");
  return v;
}

}  // namespace invoc::problems
