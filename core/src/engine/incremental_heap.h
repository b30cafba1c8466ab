// The priority queue U of LPA* and D* Lite: a binary min-heap of integer
// keys; every cell's position in the heap lives in its CellState, so a key can
// be changed (U.Update) or a cell taken out (U.Remove) in O(log n).
//
// Order: smaller k1; then, in the default (deep) mode, underconsistent
// vertices before overconsistent ones, underconsistent by smaller k2 and
// overconsistent by larger k2; in the classic mode smaller k2 whatever the
// kind. Then smaller stamp: the time the entry got its current key, so exact
// ties are served FIFO. The first two levels are folded into one 128-bit
// comparison (k1, k2x): k2x is k2, or in deep mode for an overconsistent
// vertex its top bit set and the rest of k2 inverted.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/fixed_cost.h"

namespace replan::incremental {

// g, rhs and the heap position of one cell, valid when stamp matches the
// planner's epoch.
struct CellState {
  search::FixedCost g;
  search::FixedCost rhs;
  int32_t heapPos;
  uint32_t stamp;
};
static_assert(sizeof(CellState) == 24);

struct HeapKey {
  uint64_t k1;
  uint64_t k2;  // min(g, rhs)
  friend bool operator==(const HeapKey&, const HeapKey&) = default;
};

class IndexedHeap {
 public:
  static constexpr int32_t kAbsent = -1;
  static constexpr uint64_t kTop = uint64_t{1} << 63;

  struct Entry {
    uint64_t k1;
    uint64_t k2x;
    uint32_t stamp;
    uint32_t cell : 31;
    uint32_t over : 1;  // overconsistent (rhs < g)
  };

  void reset(bool deep) {
    heap_.clear();
    nextStamp_ = 0;
    deep_ = deep;
  }

  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  uint32_t top() const { return heap_.front().cell; }
  const Entry& topEntry() const { return heap_.front(); }
  const Entry& entryAt(int32_t pos) const { return heap_[static_cast<size_t>(pos)]; }
  const std::vector<Entry>& entries() const { return heap_; }
  HeapKey keyOf(const Entry& e) const { return {e.k1, e.over && deep_ ? ~e.k2x & ~kTop : e.k2x}; }
  // The entry a cell with this key would get (for "same key?" tests).
  uint64_t k2xFor(HeapKey k, bool over) const { return over && deep_ ? kTop | (~k.k2 & ~kTop) : k.k2; }

  void push(CellState* st, uint32_t cell, HeapKey k, bool over) {
    heap_.push_back({});
    siftUp(st, heap_.size() - 1, {k.k1, k2xFor(k, over), stamp(st), cell, over});
  }

  // New key for a cell in the heap.
  void update(CellState* st, uint32_t cell, HeapKey k, bool over) {
    const size_t at = static_cast<size_t>(st[cell].heapPos);
    const Entry e{k.k1, k2xFor(k, over), stamp(st), cell, over};
    if (before(e, heap_[at])) siftUp(st, at, e);
    else siftDown(st, at, e);
  }

  void remove(CellState* st, uint32_t cell) {
    const size_t at = static_cast<size_t>(st[cell].heapPos);
    st[cell].heapPos = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (at == heap_.size()) return;
    if (before(last, heap_[at])) siftUp(st, at, last);
    else siftDown(st, at, last);
  }

  // remove(top()), bottom-up: the hole walks down along the smaller children
  // to a leaf (one comparison per level), then the last entry is sifted up
  // from there, which is usually short.
  void popTop(CellState* st) {
    st[heap_.front().cell].heapPos = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return;
    size_t at = 0;
    for (;;) {
      size_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n) child += before(heap_[child + 1], heap_[child]);
      place(st, at, heap_[child]);
      at = child;
    }
    siftUp(st, at, last);
  }

  // Takes every cell out (their heapPos), keeping the allocation.
  void clear(CellState* st) {
    for (const Entry& e : heap_) st[e.cell].heapPos = kAbsent;
    heap_.clear();
  }

  // Recomputes every key with keyFn(cell) and rebuilds the heap (stamps, and
  // so the FIFO order of ties, are kept); onChanged(cell, key) for every key
  // that changed. Returns how many did.
  template <class KeyFn, class OnChanged>
  size_t rekeyAll(CellState* st, KeyFn&& keyFn, OnChanged&& onChanged) {
    size_t changed = 0;
    for (Entry& e : heap_) {
      const HeapKey k = keyFn(uint32_t(e.cell));
      const uint64_t k2x = k2xFor(k, e.over);
      if (k.k1 == e.k1 && k2x == e.k2x) continue;
      ++changed;
      e.k1 = k.k1;
      e.k2x = k2x;
      onChanged(uint32_t(e.cell), k);
    }
    if (changed == 0) return 0;
    for (size_t i = heap_.size() / 2; i-- > 0;) siftDown(st, i, heap_[i]);
    return changed;
  }

  static bool before(const Entry& a, const Entry& b) {
    using u128 = unsigned __int128;
    const u128 ka = (u128(a.k1) << 64) | a.k2x, kb = (u128(b.k1) << 64) | b.k2x;
    return (ka < kb) | ((ka == kb) & (a.stamp < b.stamp));
  }

 private:
  uint32_t stamp(CellState* st) {
    if (nextStamp_ == std::numeric_limits<uint32_t>::max()) renumberStamps(st);
    return nextStamp_++;
  }

  // Stamps 0..n-1 in the old order: same relative order, so no re-heaping.
  void renumberStamps(CellState*) {
    std::vector<uint32_t> order(heap_.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return heap_[a].stamp < heap_[b].stamp; });
    for (uint32_t i = 0; i < order.size(); ++i) heap_[order[i]].stamp = i;
    nextStamp_ = static_cast<uint32_t>(order.size());
  }

  void place(CellState* st, size_t at, const Entry& e) {
    heap_[at] = e;
    st[e.cell].heapPos = static_cast<int32_t>(at);
  }

  // Moves the hole at `at` up until e fits there.
  void siftUp(CellState* st, size_t at, const Entry& e) {
    while (at > 0) {
      const size_t parent = (at - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(st, at, heap_[parent]);
      at = parent;
    }
    place(st, at, e);
  }

  void siftDown(CellState* st, size_t at, const Entry e) {
    const size_t n = heap_.size();
    for (;;) {
      size_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n) child += before(heap_[child + 1], heap_[child]);
      if (!before(heap_[child], e)) break;
      place(st, at, heap_[child]);
      at = child;
    }
    place(st, at, e);
  }

  std::vector<Entry> heap_;
  uint32_t nextStamp_ = 0;
  bool deep_ = true;
};

}  // namespace replan::incremental
