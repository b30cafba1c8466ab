// The cells a pane highlights as "changed": each cell once, in cell order
// (so the same changes give the same list however they were batched), until
// the client clears them (after drawing a frame, or before the next step).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "replan/grid.h"
#include "replan/planner.h"

namespace replan::session {

// True for the events that change how their cell is drawn: its colour (open,
// closed, scanned by a jump, meeting cell) or its numbers (g, h, rhs). The
// others only name a cell (where a search starts, where its path ends).
constexpr bool eventChangesCell(EventType t) {
  return t == EventType::Expanded || t == EventType::Generated || t == EventType::HeuristicUpdated ||
         t == EventType::Scanned || t == EventType::FrontiersMet;
}

class ChangedCells {
 public:
  explicit ChangedCells(int cellCount = 0) : marked_(static_cast<size_t>(cellCount > 0 ? cellCount : 0), 0) {}

  void add(Cell c) {
    if (c < 0 || static_cast<size_t>(c) >= marked_.size() || marked_[static_cast<size_t>(c)]) return;
    marked_[static_cast<size_t>(c)] = 1;
    sorted_ = sorted_ && (cells_.empty() || cells_.back() < c);
    cells_.push_back(c);
  }
  void clear() {
    for (Cell c : cells_) marked_[static_cast<size_t>(c)] = 0;
    cells_.clear();
    sorted_ = true;
  }
  const std::vector<Cell>& cells() const {
    if (!sorted_) {
      std::sort(cells_.begin(), cells_.end());
      sorted_ = true;
    }
    return cells_;
  }

 private:
  mutable std::vector<Cell> cells_;
  mutable bool sorted_ = true;
  std::vector<uint8_t> marked_;
};

}  // namespace replan::session
