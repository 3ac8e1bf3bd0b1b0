#include "core/pattern_cells.h"

#include <algorithm>
#include <map>
#include <utility>

namespace invoc::core {

PatternCells CondensePattern(const Sparsity& pattern, bool mirror, int max_cells) {
  PatternCells out;
  out.rows = pattern.rows();
  out.cols = pattern.cols();
  out.nnz = pattern.nnz();
  out.mirrored = mirror;
  const int extent = std::max({1, out.rows, out.cols});
  const int cells = std::max(1, max_cells);
  out.span = std::max(1, (extent + cells - 1) / cells);
  std::map<std::pair<int, int>, int> count;
  for (const Sparsity::Entry& e : pattern.entries()) {
    ++count[{e.row / out.span, e.col / out.span}];
    if (mirror && e.row != e.col) ++count[{e.col / out.span, e.row / out.span}];
  }
  out.cells.reserve(count.size());
  for (const auto& [rc, n] : count) out.cells.push_back({rc.first, rc.second, n});
  return out;
}

}  // namespace invoc::core
