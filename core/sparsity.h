// Structural sparsity patterns: the positions that may be non-zero, as sorted coordinate lists.
#ifndef INVOC_CORE_SPARSITY_H_
#define INVOC_CORE_SPARSITY_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace invoc::core {

/// A rows × cols pattern with entries sorted row-major and unique.
class Sparsity {
 public:
  struct Entry {
    int row;
    int col;
    bool operator<(const Entry& o) const { return row != o.row ? row < o.row : col < o.col; }
    bool operator==(const Entry& o) const { return row == o.row && col == o.col; }
  };

  Sparsity() = default;
  /// Sorts and deduplicates; throws std::out_of_range for an entry outside the shape.
  Sparsity(int rows, int cols, std::vector<Entry> entries);

  static Sparsity Dense(int rows, int cols);
  /// Lower triangle (row ≥ col) of a dense square matrix.
  static Sparsity DenseLower(int n);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  std::size_t nnz() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }
  /// Index of (row, col) in entries(), or -1.
  long Find(int row, int col) const;
  bool Contains(int row, int col) const { return Find(row, col) >= 0; }

  /// The pattern of the union, for equal shapes.
  Sparsity Union(const Sparsity& o) const;
  /// This pattern's entries placed at (row + r0, col + c0) in a rows × cols pattern.
  Sparsity Shifted(int rows, int cols, int r0, int c0) const;

  /// ASCII spy plot ('*' non-zero, '.' zero) for small patterns, for messages and tests.
  std::string Spy() const;

  bool operator==(const Sparsity& o) const {
    return rows_ == o.rows_ && cols_ == o.cols_ && entries_ == o.entries_;
  }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_SPARSITY_H_
