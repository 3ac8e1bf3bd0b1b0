// A flat open-addressing map from DAG nodes to small integers (positions in a topological order,
// registers), for the set-up passes: differentiation, compilation. Internal to core/.
//
// Node ids are unique and dense in creation order, so the key's hash is a Fibonacci hash of the
// id; slots are one contiguous array probed linearly, which keeps a pass over a few thousand nodes
// in cache where std::unordered_map allocated one heap node per entry.
#ifndef INVOC_CORE_NODE_MAP_H_
#define INVOC_CORE_NODE_MAP_H_

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/expr.h"

namespace invoc::core::internal {

class NodeMap {
 public:
  /// A map sized for about `expected` entries (it grows as needed).
  explicit NodeMap(std::size_t expected = 16) { Reserve(expected); }

  /// The value stored for n, or -1.
  int Find(const Node* n) const {
    for (std::size_t s = Slot(n);; s = (s + 1) & mask_) {
      if (slots_[s].node == n) return slots_[s].value;
      if (slots_[s].node == nullptr) return -1;
    }
  }
  bool Contains(const Node* n) const { return Find(n) >= 0; }

  /// Stores n → value (value ≥ 0) unless n is present; returns false if it was.
  bool Insert(const Node* n, int value) {
    if (2 * (size_ + 1) > slots_.size()) Grow();
    for (std::size_t s = Slot(n);; s = (s + 1) & mask_) {
      if (slots_[s].node == n) return false;
      if (slots_[s].node == nullptr) {
        slots_[s] = {n, value};
        ++size_;
        return true;
      }
    }
  }

  /// Stores n → value, replacing any value n had.
  void Assign(const Node* n, int value) {
    if (2 * (size_ + 1) > slots_.size()) Grow();
    for (std::size_t s = Slot(n);; s = (s + 1) & mask_) {
      if (slots_[s].node == n) {
        slots_[s].value = value;
        return;
      }
      if (slots_[s].node == nullptr) {
        slots_[s] = {n, value};
        ++size_;
        return;
      }
    }
  }

  std::size_t size() const { return size_; }

 private:
  struct Entry {
    const Node* node;
    int value;
  };

  std::size_t Slot(const Node* n) const {
    return static_cast<std::size_t>((n->id * 0x9E3779B97F4A7C15ULL) >> shift_) & mask_;
  }
  void Reserve(std::size_t expected) {
    std::size_t cap = 16;
    int bits = 4;
    while (cap < 2 * expected) {
      cap *= 2;
      ++bits;
    }
    slots_.assign(cap, Entry{nullptr, -1});
    mask_ = cap - 1;
    shift_ = 64 - bits;
    size_ = 0;
  }
  void Grow() {
    std::vector<Entry> old;
    old.swap(slots_);
    Reserve(old.size());  // doubles: Reserve picks cap ≥ 2 × the old capacity
    for (const Entry& e : old)
      if (e.node) Insert(e.node, e.value);
  }

  std::vector<Entry> slots_;
  std::size_t mask_ = 0;
  int shift_ = 0;
  std::size_t size_ = 0;
};

/// All nodes reachable from the roots, sorted by increasing id (a topological order); `index`
/// receives each node's position in the result.
inline std::vector<const Node*> ReachableSorted(const std::vector<const Node*>& roots,
                                                NodeMap* index) {
  std::vector<const Node*> stack(roots), out;
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (!index->Insert(n, 0)) continue;
    out.push_back(n);
    if (n->a) stack.push_back(n->a);
    if (n->b) stack.push_back(n->b);
  }
  std::sort(out.begin(), out.end(), [](const Node* x, const Node* y) { return x->id < y->id; });
  for (std::size_t p = 0; p < out.size(); ++p) index->Assign(out[p], static_cast<int>(p));
  return out;
}

}  // namespace invoc::core::internal

#endif  // INVOC_CORE_NODE_MAP_H_
