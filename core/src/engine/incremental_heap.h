// The priority queue U of LPA* and D* Lite: a binary min-heap of keys with
// every cell's position in the heap kept in a side array, so a cell's key can
// be changed (U.Update) or the cell taken out (U.Remove) in O(log n).
//
// Order: smaller k1; then, in the default (deep) mode, underconsistent
// vertices before overconsistent ones, underconsistent by smaller k2 and
// overconsistent by larger k2; in the classic mode smaller k2 whatever the
// kind. Then smaller stamp: the time the entry got its current key, so exact
// ties are served FIFO.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/planner.h"

namespace replan::incremental {

class IndexedHeap {
 public:
  static constexpr int32_t kAbsent = -1;

  struct Entry {
    double k1;
    double k2;
    uint32_t stamp;
    uint32_t cell : 31;
    uint32_t over : 1;  // overconsistent (rhs < g)
  };

  // Empties the heap for cells [0, cells) (fewer than 2^31).
  void reset(size_t cells, bool deep) {
    heap_.clear();
    pos_.assign(cells, kAbsent);
    nextStamp_ = 0;
    deep_ = deep;
  }

  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  bool contains(uint32_t cell) const { return pos_[cell] != kAbsent; }
  uint32_t top() const { return heap_.front().cell; }
  const Entry& topEntry() const { return heap_.front(); }
  // [inf; inf] when empty, as U.TopKey() in the papers.
  Key topKey() const { return heap_.empty() ? Key{} : Key{heap_.front().k1, heap_.front().k2}; }
  const Entry& entryOf(uint32_t cell) const { return heap_[static_cast<size_t>(pos_[cell])]; }
  Key keyOf(uint32_t cell) const { return {entryOf(cell).k1, entryOf(cell).k2}; }
  const std::vector<Entry>& entries() const { return heap_; }

  void push(uint32_t cell, Key k, bool over) {
    heap_.push_back({});
    siftUp(heap_.size() - 1, {k.k1, k.k2, stamp(), cell, over});
  }

  // New key for a cell in the heap.
  void update(uint32_t cell, Key k, bool over) {
    const size_t at = static_cast<size_t>(pos_[cell]);
    const Entry e{k.k1, k.k2, stamp(), cell, over};
    if (before(e, heap_[at])) siftUp(at, e);
    else siftDown(at, e);
  }

  void remove(uint32_t cell) {
    const size_t at = static_cast<size_t>(pos_[cell]);
    pos_[cell] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (at == heap_.size()) return;
    if (before(last, heap_[at])) siftUp(at, last);
    else siftDown(at, last);
  }

  // Recomputes every key with keyFn(cell) and rebuilds the heap (stamps, and
  // so the FIFO order of ties, are kept); onChanged(cell, key) for every key
  // that changed. Returns how many did.
  template <class KeyFn, class OnChanged>
  size_t rekeyAll(KeyFn&& keyFn, OnChanged&& onChanged) {
    size_t changed = 0;
    for (Entry& e : heap_) {
      const Key k = keyFn(e.cell);
      if (k.k1 == e.k1 && k.k2 == e.k2) continue;
      ++changed;
      e.k1 = k.k1;
      e.k2 = k.k2;
      onChanged(uint32_t(e.cell), k);
    }
    if (changed == 0) return 0;
    for (size_t i = heap_.size() / 2; i-- > 0;) siftDown(i, heap_[i]);
    return changed;
  }

 private:
  bool before(const Entry& a, const Entry& b) const {
    if (a.k1 != b.k1) return a.k1 < b.k1;
    if (deep_) {
      if (a.over != b.over) return !a.over;
      if (a.k2 != b.k2) return a.over ? a.k2 > b.k2 : a.k2 < b.k2;
    } else if (a.k2 != b.k2) {
      return a.k2 < b.k2;
    }
    return a.stamp < b.stamp;
  }

  uint32_t stamp() {
    if (nextStamp_ == std::numeric_limits<uint32_t>::max()) renumberStamps();
    return nextStamp_++;
  }

  // Stamps 0..n-1 in the old order: same relative order, so no re-heaping.
  void renumberStamps() {
    std::vector<uint32_t> order(heap_.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return heap_[a].stamp < heap_[b].stamp; });
    for (uint32_t i = 0; i < order.size(); ++i) heap_[order[i]].stamp = i;
    nextStamp_ = static_cast<uint32_t>(order.size());
  }

  void place(size_t at, const Entry& e) {
    heap_[at] = e;
    pos_[e.cell] = static_cast<int32_t>(at);
  }

  // Moves the hole at `at` up until e fits there.
  void siftUp(size_t at, const Entry& e) {
    while (at > 0) {
      const size_t parent = (at - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(at, heap_[parent]);
      at = parent;
    }
    place(at, e);
  }

  void siftDown(size_t at, const Entry e) {
    const size_t n = heap_.size();
    for (;;) {
      size_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], e)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, e);
  }

  std::vector<Entry> heap_;
  std::vector<int32_t> pos_;
  uint32_t nextStamp_ = 0;
  bool deep_ = true;
};

}  // namespace replan::incremental
