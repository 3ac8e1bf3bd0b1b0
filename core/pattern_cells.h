// A sparsity pattern condensed to what a spy plot draws (report/spy_plot.h): the entries binned
// into square cells of span × span entries, span = ⌈max(rows, cols) / max_cells⌉, each non-empty
// cell with its count. A pattern of r × c with max(r, c) ≤ max_cells keeps one cell per entry.
// Its size is bounded by max_cells² cells whatever the pattern's nnz, so that `invoc sparsity`
// (pipeline/sparsity.h) keeps this per case instead of the full patterns until it writes the
// plots. With `mirror` (a lower triangle shown as the full symmetric matrix) an off-diagonal
// entry (i, j) counts in its cell and in the cell of (j, i).
#ifndef INVOC_CORE_PATTERN_CELLS_H_
#define INVOC_CORE_PATTERN_CELLS_H_

#include <cstddef>
#include <vector>

#include "core/sparsity.h"

namespace invoc::core {

/// The spy plots' resolution: at most this many cells along a side.
constexpr int kSpyCells = 300;

struct PatternCells {
  struct Cell {
    int row = 0;    ///< cell row: entries [row·span, (row + 1)·span)
    int col = 0;
    int count = 0;  ///< entries in the cell (mirrored ones included)
  };
  int rows = 0, cols = 0;  ///< of the pattern
  std::size_t nnz = 0;     ///< of the pattern as given (a lower triangle's, when mirrored)
  bool mirrored = false;
  int span = 1;
  std::vector<Cell> cells;  ///< the non-empty cells, ordered by (row, col)
};

/// Bins `pattern` (see the file comment); max_cells < 1 is taken as 1.
PatternCells CondensePattern(const Sparsity& pattern, bool mirror, int max_cells = kSpyCells);

}  // namespace invoc::core

#endif  // INVOC_CORE_PATTERN_CELLS_H_
