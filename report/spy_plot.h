// SVG spy plots of sparsity patterns: one panel per pattern, non-zeros binned into at most
// core::kSpyCells × core::kSpyCells cells (core/pattern_cells.h) (a cell is exact — one entry — for patterns up to that size;
// larger ones shade each cell by its fill), block boundaries drawn as lines with their names.
// Plain SVG, no dependency; for `invoc sparsity`.
#ifndef INVOC_REPORT_SPY_PLOT_H_
#define INVOC_REPORT_SPY_PLOT_H_

#include <string>
#include <vector>

#include "core/pattern_cells.h"

namespace invoc::report {

/// A named range [begin, end) of rows or columns, drawn as a boundary line and a label.
struct SpyGroup {
  std::string name;
  int begin = 0;
  int end = 0;
};

struct SpyPanel {
  std::string title;
  /// The pattern binned into cells (core::CondensePattern, at most core::kSpyCells a side;
  /// mirrored: a lower triangle drawn as the full matrix).
  core::PatternCells cells;
  std::vector<SpyGroup> row_groups, col_groups;
};

/// A complete SVG document with the panels side by side.
std::string SpyFigureSvg(const std::vector<SpyPanel>& panels, const std::string& title);

}  // namespace invoc::report

#endif  // INVOC_REPORT_SPY_PLOT_H_
