// report/spy_plot.h: what the SVG of a binned pattern shows, counted in the document — one
// <rect> per non-empty cell besides the page's and the panel's frames, the subtitle's size and
// non-zeros, opaque cells at one entry a cell and fill-shaded ones when a cell covers several.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/pattern_cells.h"
#include "report/spy_plot.h"

namespace invoc::report {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SpyPlot, OneRectPerCellAndTheSubtitleOfThePattern) {
  // The lower triangle of a 3 × 3 tridiagonal matrix: (0,0) (1,0) (1,1) (2,1) (2,2); mirrored,
  // the full matrix's 7 entries — 7 cells of one entry each, drawn opaque.
  const core::Sparsity lower(3, 3, {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}});
  SpyPanel panel;
  panel.title = "Hessian";
  panel.cells = core::CondensePattern(lower, true);
  panel.row_groups = panel.col_groups = {{"x", 0, 2}, {"y", 2, 3}};
  const std::string svg = SpyFigureSvg({panel}, "a title & more");
  // The page's background and the panel's frame, then the cells.
  EXPECT_EQ(Count(svg, "<rect"), 2 + 7) << svg;
  EXPECT_EQ(Count(svg, "fill-opacity=\"1.00\""), 7);
  EXPECT_NE(svg.find("3 × 3, 5 non-zeros (lower triangle, drawn mirrored)"), std::string::npos);
  EXPECT_NE(svg.find("a title &amp; more"), std::string::npos);  // escaped for XML
  // A boundary line where group y begins (both directions), none at 0; the names as labels.
  EXPECT_EQ(Count(svg, "<line"), 2);
  EXPECT_NE(svg.find(">y</text>"), std::string::npos);
}

TEST(SpyPlot, ACellOfSeveralEntriesIsShadedByItsFill) {
  // 600 × 600, one entry per row on the diagonal: span 2, each diagonal cell holds 2 of its 4
  // places — opacity 0.3 + 0.7 · 2/4 = 0.65 — and there are 300 of them.
  std::vector<core::Sparsity::Entry> diagonal;
  for (int i = 0; i < 600; ++i) diagonal.push_back({i, i});
  SpyPanel panel;
  panel.cells = core::CondensePattern(core::Sparsity(600, 600, diagonal), false);
  const std::string svg = SpyFigureSvg({panel}, "");
  EXPECT_EQ(Count(svg, "fill-opacity=\"0.65\""), 300);
  EXPECT_EQ(Count(svg, "<rect"), 2 + 300);
  EXPECT_NE(svg.find("600 × 600, 600 non-zeros<"), std::string::npos);
}

}  // namespace
}  // namespace invoc::report
