#include "core/sparsity.h"

#include <algorithm>
#include <stdexcept>

namespace invoc::core {

Sparsity::Sparsity(int rows, int cols, std::vector<Entry> entries)
    : rows_(rows), cols_(cols), entries_(std::move(entries)) {
  for (const Entry& e : entries_) {
    if (e.row < 0 || e.row >= rows_ || e.col < 0 || e.col >= cols_)
      throw std::out_of_range("Sparsity: entry (" + std::to_string(e.row) + ", " +
                              std::to_string(e.col) + ") outside " + std::to_string(rows_) +
                              " x " + std::to_string(cols_));
  }
  std::sort(entries_.begin(), entries_.end());
  entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
}

Sparsity Sparsity::Dense(int rows, int cols) {
  std::vector<Entry> e;
  e.reserve(static_cast<std::size_t>(rows) * cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) e.push_back({i, j});
  return Sparsity(rows, cols, std::move(e));
}

Sparsity Sparsity::DenseLower(int n) {
  std::vector<Entry> e;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) e.push_back({i, j});
  return Sparsity(n, n, std::move(e));
}

long Sparsity::Find(int row, int col) const {
  Entry key{row, col};
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key);
  if (it == entries_.end() || !(*it == key)) return -1;
  return static_cast<long>(it - entries_.begin());
}

Sparsity Sparsity::Union(const Sparsity& o) const {
  if (rows_ != o.rows_ || cols_ != o.cols_)
    throw std::invalid_argument("Sparsity::Union: shapes differ");
  std::vector<Entry> e;
  std::set_union(entries_.begin(), entries_.end(), o.entries_.begin(), o.entries_.end(),
                 std::back_inserter(e));
  return Sparsity(rows_, cols_, std::move(e));
}

Sparsity Sparsity::Shifted(int rows, int cols, int r0, int c0) const {
  std::vector<Entry> e;
  e.reserve(entries_.size());
  for (const Entry& x : entries_) e.push_back({x.row + r0, x.col + c0});
  return Sparsity(rows, cols, std::move(e));
}

std::string Sparsity::Spy() const {
  std::string s;
  for (int i = 0; i < rows_; ++i) {
    for (int j = 0; j < cols_; ++j) s += Contains(i, j) ? '*' : '.';
    s += '\n';
  }
  return s;
}

}  // namespace invoc::core
