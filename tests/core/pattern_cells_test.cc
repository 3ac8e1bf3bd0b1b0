// core::CondensePattern (core/pattern_cells.h): the spy plots' binning, against counts worked
// out by hand for dense and diagonal patterns.
#include <gtest/gtest.h>

#include <vector>

#include "core/pattern_cells.h"

namespace invoc::core {
namespace {

long Total(const PatternCells& c) {
  long n = 0;
  for (const PatternCells::Cell& e : c.cells) n += e.count;
  return n;
}

TEST(PatternCells, APatternWithinTheCellsKeepsOneCellPerEntry) {
  const Sparsity p(3, 5, {{0, 4}, {2, 1}, {1, 1}});
  const PatternCells c = CondensePattern(p, false);
  EXPECT_EQ(c.span, 1);
  EXPECT_EQ(c.rows, 3);
  EXPECT_EQ(c.cols, 5);
  EXPECT_EQ(c.nnz, 3u);
  ASSERT_EQ(c.cells.size(), 3u);
  // Ordered by (row, col), one entry each.
  EXPECT_EQ(c.cells[0].row, 0);
  EXPECT_EQ(c.cells[0].col, 4);
  EXPECT_EQ(c.cells[1].row, 1);
  EXPECT_EQ(c.cells[2].row, 2);
  for (const auto& e : c.cells) EXPECT_EQ(e.count, 1);
}

TEST(PatternCells, ADenseLowerTriangleBinsIntoFullAndTriangularCells) {
  // 600 × 600 at 300 cells a side: span 2. A cell below the diagonal holds its 2 × 2 = 4
  // entries; a diagonal cell the lower 3 of its 4. Mirrored, the diagonal cell's one strict
  // entry counts twice (4), and above the diagonal every cell receives the 4 transposed ones.
  const Sparsity lower = Sparsity::DenseLower(600);
  const PatternCells c = CondensePattern(lower, false, 300);
  EXPECT_EQ(c.span, 2);
  EXPECT_EQ(c.nnz, 600u * 601u / 2u);
  EXPECT_EQ(c.cells.size(), 300u * 301u / 2u);
  for (const auto& e : c.cells) {
    ASSERT_GE(e.row, e.col);
    ASSERT_EQ(e.count, e.row == e.col ? 3 : 4) << e.row << "," << e.col;
  }
  EXPECT_EQ(Total(c), static_cast<long>(c.nnz));

  const PatternCells m = CondensePattern(lower, true, 300);
  EXPECT_TRUE(m.mirrored);
  EXPECT_EQ(m.nnz, c.nnz);  // the pattern's own count, not the drawn one
  EXPECT_EQ(m.cells.size(), 300u * 300u);
  for (const auto& e : m.cells) ASSERT_EQ(e.count, 4);
  // The full symmetric matrix: every one of its 600² entries drawn once.
  EXPECT_EQ(Total(m), 600L * 600L);
}

TEST(PatternCells, TheSpanRoundsUpAndTakesTheLongerSide) {
  // 10 × 901 at 300 cells: ⌈901 / 300⌉ = 4; the diagonal (i, i), i < 10, falls into the cells
  // (0, 0), (1, 1), (2, 2): entries 0–3, 4–7 and 8–9.
  std::vector<Sparsity::Entry> diagonal;
  for (int i = 0; i < 10; ++i) diagonal.push_back({i, i});
  const PatternCells c = CondensePattern(Sparsity(10, 901, diagonal), false, 300);
  EXPECT_EQ(c.span, 4);
  ASSERT_EQ(c.cells.size(), 3u);
  EXPECT_EQ(c.cells[0].count, 4);
  EXPECT_EQ(c.cells[1].count, 4);
  EXPECT_EQ(c.cells[2].count, 2);
  EXPECT_EQ(c.cells[2].row, 2);
  EXPECT_EQ(c.cells[2].col, 2);
  // A resolution below 1 is one cell a side of the whole matrix.
  const PatternCells one = CondensePattern(Sparsity(10, 901, diagonal), false, 0);
  EXPECT_EQ(one.span, 901);
  ASSERT_EQ(one.cells.size(), 1u);
  EXPECT_EQ(one.cells[0].count, 10);
}

}  // namespace
}  // namespace invoc::core
