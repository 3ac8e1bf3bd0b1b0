// problems/csv_reader.h on small files written here: the header and rows as a spreadsheet
// would read them, and each refusal located at the line a text editor shows (1-based, blank
// lines counted).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "problems/csv_reader.h"

namespace invoc::problems {
namespace {

namespace fs = std::filesystem;

/// Writes `text` to a file of the test's own and returns its path.
std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() /
                     ("invoc_csv_" + std::to_string(::getpid()) + "_" + name + ".csv");
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// The DataError of `f`, or a failure.
template <typename F>
DataError ErrorOf(F f) {
  try {
    f();
  } catch (const DataError& e) {
    return e;
  }
  ADD_FAILURE() << "no DataError";
  return DataError("", 0, "");
}

TEST(CsvReader, ReadsFieldsTrimmedAndUnquotedSkippingBlankLines) {
  const std::string path = Write("ok", "t, \"hand x\" ,HY\r\n\n0,1.5, -2\n  \n+3,4e-3,\"5\"\n");
  CsvReader csv(path);
  ASSERT_EQ(csv.header().size(), 3u);
  EXPECT_EQ(csv.header()[1], "hand x");
  EXPECT_EQ(csv.Column("hand x"), 1);
  EXPECT_EQ(csv.Column("hy"), 2);  // the unique case-insensitive match
  EXPECT_EQ(csv.Column("z"), -1);
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 3);  // line 2 is blank
  EXPECT_EQ(csv.Number(0), 0.0);
  EXPECT_EQ(csv.Number(1), 1.5);
  EXPECT_EQ(csv.Number(2), -2.0);
  ASSERT_TRUE(csv.Next());
  EXPECT_EQ(csv.line(), 5);
  EXPECT_EQ(csv.Number(0), 3.0);  // a leading '+' as a spreadsheet writes it
  EXPECT_EQ(csv.Number(1), 4e-3);
  EXPECT_EQ(csv.Text(2), "5");
  EXPECT_FALSE(csv.Next());
  fs::remove(path);
}

TEST(CsvReader, AColumnNameDifferingOnlyInCaseIsAmbiguousWhenTwoMatch) {
  const std::string path = Write("case", "x,X,y\n1,2,3\n");
  CsvReader csv(path);
  EXPECT_EQ(csv.Column("X"), 1);   // exact wins
  EXPECT_EQ(csv.Column("Y"), 2);
  const std::string path2 = Write("case2", "ab,AB\n1,2\n");
  CsvReader two(path2);
  EXPECT_EQ(two.Column("Ab"), -1);  // two case-insensitive matches: neither
  fs::remove(path);
  fs::remove(path2);
}

TEST(CsvReader, AMissingColumnNamesTheColumnsAndTheNearestName) {
  const std::string path = Write("miss", "time,HARX,HARY\n0,1,2\n");
  CsvReader csv(path);
  const DataError e = ErrorOf([&] { csv.RequireColumn("HARZ"); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("no column 'HARZ'"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("time, HARX, HARY"), std::string::npos) << e.what();
  // One substitution from HARX (and HARY): within 4/3 → 1 edit, a hint.
  EXPECT_NE(e.message().find("did you mean 'HAR"), std::string::npos) << e.what();
  const DataError far = ErrorOf([&] { csv.RequireColumn("elbow"); });
  EXPECT_EQ(far.message().find("did you mean"), std::string::npos) << far.what();
  fs::remove(path);
}

TEST(CsvReader, BadRowsAndValuesAreLocatedAtTheirLine) {
  const std::string path = Write("bad", "a,b\n1,2\n\n3\n");
  CsvReader csv(path);
  ASSERT_TRUE(csv.Next());
  const DataError fields = ErrorOf([&] { csv.Next(); });
  EXPECT_EQ(fields.line(), 4);
  EXPECT_NE(fields.message().find("expected 2 fields"), std::string::npos) << fields.what();
  EXPECT_EQ(std::string(fields.what()), path + ":4: " + fields.message());

  const std::string values = Write("values", "a,b,c,d\nabc,nan,inf,1x\n");
  CsvReader v(values);
  ASSERT_TRUE(v.Next());
  for (int c = 0; c < 4; ++c) {
    const DataError e = ErrorOf([&] { v.Number(c); });
    EXPECT_EQ(e.line(), 2) << c;
    EXPECT_NE(e.message().find("column '" + v.header()[c] + "'"), std::string::npos) << e.what();
  }
  fs::remove(path);
  fs::remove(values);
}

TEST(CsvReader, TheRowLimitAndTheFileItselfAreRefused) {
  const std::string path = Write("rows", "a\n1\n2\n3\n");
  CsvReader csv(path, ',', 2);
  ASSERT_TRUE(csv.Next());
  ASSERT_TRUE(csv.Next());
  const DataError e = ErrorOf([&] { csv.Next(); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.message().find("more than 2 data rows"), std::string::npos) << e.what();

  const std::string empty = Write("empty", "\n \n");
  EXPECT_NE(ErrorOf([&] { CsvReader r(empty); }).message().find("empty file"), std::string::npos);
  const std::string dup = Write("dup", "a,b,a\n");
  const DataError d = ErrorOf([&] { CsvReader r(dup); });
  EXPECT_EQ(d.line(), 1);
  EXPECT_NE(d.message().find("duplicate column 'a'"), std::string::npos) << d.what();
  EXPECT_EQ(ErrorOf([&] { CsvReader r(fs::temp_directory_path().string()); }).line(), 0);
  const std::string semi = Write("semi", "a;b\n1;2\n");
  CsvReader s(semi, ';');
  ASSERT_TRUE(s.Next());
  EXPECT_EQ(s.Number(1), 2.0);
  for (const std::string& p : {path, empty, dup, semi}) fs::remove(p);
}

}  // namespace
}  // namespace invoc::problems
