// A streaming reader of comma-separated files with a header row, and the error every data
// loader of problems/ throws: "FILE:LINE: message" (1-based line; 0 omits it), so that a
// malformed row of a million-line file names its line instead of crashing.
//
//   CsvReader csv("poses.csv");
//   const int x = csv.RequireColumn("HARX");
//   while (csv.Next()) double v = csv.Number(x);   // throws DataError for "abc", "nan", "inf"
#ifndef INVOC_PROBLEMS_CSV_READER_H_
#define INVOC_PROBLEMS_CSV_READER_H_

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace invoc::problems {

/// An error in a data file: what() is "FILE:LINE: message" ("FILE: message" for line 0).
class DataError : public std::runtime_error {
 public:
  DataError(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// Bounds of a data file (docs/formats.md, "Input limits"). A recording of 10^6 rows is ~3 h at
/// 100 Hz and ~60 MB in memory; DTW on two of them is already 10^12 cells. A line of 1 MiB is
/// ~30000 numeric fields: longer means binary data, not CSV.
inline constexpr long kDefaultMaxRows = 1000000;
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

class CsvReader {
 public:
  /// Opens `path` and reads the header row (the first non-empty line). Throws DataError for an
  /// unreadable or empty file, or duplicate column names. `delimiter` separates fields.
  /// Next() throws DataError at the first data row beyond `max_rows`.
  explicit CsvReader(const std::string& path, char delimiter = ',',
                     long max_rows = kDefaultMaxRows);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }

  /// Index of a column: exact name, else the unique case-insensitive match; −1 if absent.
  int Column(const std::string& name) const;
  /// Column(name), or DataError "no column 'x' (columns: …); did you mean 'y'?" at the header.
  int RequireColumn(const std::string& name) const;

  /// Reads the next non-empty row; false at the end. Throws DataError when the row's number of
  /// fields differs from the header's, the line is longer than kMaxLineBytes, or the row is the
  /// (max_rows + 1)-th.
  bool Next();
  /// 1-based line number of the current row (of the header before the first Next()).
  int line() const { return line_; }

  /// The text of field `column` of the current row (surrounding blanks and quotes removed).
  const std::string& Text(int column) const { return fields_[column]; }
  /// The field as a finite number; DataError "column 'x': expected a number, got 'abc'" (also
  /// for nan and inf: a tracker's dropout must be handled before, not propagate).
  double Number(int column) const;

 private:
  void Split(const std::string& line);
  /// std::getline into buffer_, bounded by kMaxLineBytes.
  bool ReadLine();

  std::string path_;
  char delimiter_;
  long max_rows_, rows_ = 0;
  int header_line_ = 1;
  std::unique_ptr<std::ifstream> in_;
  std::vector<std::string> header_, fields_;
  std::string buffer_;
  int line_ = 0;
};

/// Lower-case copy (ASCII).
std::string ToLower(std::string s);

/// `s` for an error message: control bytes as \xNN, cut to `max` characters with "...", so that
/// binary junk in a file still gives a one-line readable message.
std::string Printable(const std::string& s, std::size_t max = 60);

}  // namespace invoc::problems

#endif  // INVOC_PROBLEMS_CSV_READER_H_
