// Open lists of the best-first search engine (best_first_search.h): a FIFO
// queue for BFS, a stack for DFS and a binary min-heap with decrease-key for
// the others.
#pragma once

#include <cstdint>
#include <vector>

namespace replan::search {

// Priority of an open cell: smaller f first, then smaller tg (g, or ~g for
// the larger-g tie-break), then smaller seq (insertion order, FIFO). All are
// integers (fixed_cost.h), compared without branches.
struct OpenEntry {
  uint64_t f;
  uint64_t tg;
  uint32_t seq;
  int32_t cell;
};

inline bool before(const OpenEntry& a, const OpenEntry& b) {
  using u128 = unsigned __int128;
  const u128 ka = (u128(a.f) << 64) | a.tg, kb = (u128(b.f) << 64) | b.tg;
  return (ka < kb) | ((ka == kb) & (a.seq < b.seq));
}

// Binary min-heap over OpenEntry with decrease-key: every move writes the
// entry's position into nodes[cell].heapIndex, which update() uses to
// re-prioritise in place. Measured against lazy deletion (update() pushing a
// second entry, stale ones skipped at the top): A* on den520d/brc202d did
// about 11 vs 7.5 M expansions/s: A* there generates ~1.8 entries per
// expansion, nearly half of them re-prioritisations, and the lazy heap grows
// and pops accordingly.
class IndexedHeap {
 public:
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  const OpenEntry& top() const { return heap_.front(); }
  const std::vector<OpenEntry>& entries() const { return heap_; }

  template <class Node>
  void push(const OpenEntry& e, Node* nodes) {
    heap_.push_back(e);
    siftUp(heap_.size() - 1, e, nodes);
  }

  template <class Node>
  void update(const OpenEntry& e, Node* nodes) {
    const size_t pos = static_cast<size_t>(nodes[e.cell].heapIndex);
    if (before(e, heap_[pos])) siftUp(pos, e, nodes);
    else siftDown(pos, e, nodes);
  }

  // Bottom-up: the hole left by the top walks down along the smaller children
  // to a leaf (one comparison per level), then the last entry is sifted up
  // from there, which is usually short. Keys are unique (seq), so the order
  // of pops does not depend on the heap's shape.
  template <class Node>
  void pop(Node* nodes) {
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return;
    size_t pos = 0;
    for (;;) {
      size_t child = 2 * pos + 1;
      if (child >= n) break;
      if (child + 1 < n) child += before(heap_[child + 1], heap_[child]);
      place(pos, heap_[child], nodes);
      pos = child;
    }
    siftUp(pos, last, nodes);
  }

 private:
  template <class Node>
  void place(size_t pos, const OpenEntry& e, Node* nodes) {
    heap_[pos] = e;
    nodes[e.cell].heapIndex = static_cast<int32_t>(pos);
  }

  // Moves the hole at pos up until e fits, then stores e there.
  template <class Node>
  void siftUp(size_t pos, const OpenEntry& e, Node* nodes) {
    while (pos > 0) {
      const size_t parent = (pos - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(pos, heap_[parent], nodes);
      pos = parent;
    }
    place(pos, e, nodes);
  }

  template <class Node>
  void siftDown(size_t pos, const OpenEntry& e, Node* nodes) {
    const size_t n = heap_.size();
    for (;;) {
      size_t child = 2 * pos + 1;
      if (child >= n) break;
      if (child + 1 < n) child += before(heap_[child + 1], heap_[child]);
      if (!before(heap_[child], e)) break;
      place(pos, heap_[child], nodes);
      pos = child;
    }
    place(pos, e, nodes);
  }

  std::vector<OpenEntry> heap_;
};

// DFS: the cell generated last leaves first; each cell enters once per search.
class LifoStack {
 public:
  void clear() { cells_.clear(); }
  bool empty() const { return cells_.empty(); }
  int32_t top() const { return cells_.back(); }
  void push(int32_t cell) { cells_.push_back(cell); }
  void pop() { cells_.pop_back(); }
  const int32_t* begin() const { return cells_.data(); }
  const int32_t* end() const { return cells_.data() + cells_.size(); }

 private:
  std::vector<int32_t> cells_;
};

// BFS: cells in generation order; each cell enters once per search.
class FifoQueue {
 public:
  void clear() { cells_.clear(); head_ = 0; }
  bool empty() const { return head_ == cells_.size(); }
  int32_t top() const { return cells_[head_]; }
  void push(int32_t cell) { cells_.push_back(cell); }
  void pop() { ++head_; }
  // Cells still queued, oldest first.
  const int32_t* begin() const { return cells_.data() + head_; }
  const int32_t* end() const { return cells_.data() + cells_.size(); }

 private:
  std::vector<int32_t> cells_;
  size_t head_ = 0;
};

}  // namespace replan::search
