#include "replan/edit_history.h"

#include <algorithm>
#include <utility>

namespace replan {

GridSnapshot::GridSnapshot(const Grid& g)
    : width_(g.width()), height_(g.height()), connectivity_(g.connectivity()),
      bits_((static_cast<size_t>(g.cellCount()) + 63) / 64, 0) {
  const std::vector<uint8_t>& cells = g.blockedBits();
  for (size_t c = 0; c < cells.size(); ++c) bits_[c / 64] |= uint64_t{cells[c] != 0} << (c % 64);
  if (!g.unitCosts()) {
    costs_.resize(cells.size());
    for (Cell c = 0; c < g.cellCount(); ++c) costs_[static_cast<size_t>(c)] = g.cost(c);
  }
}

Grid GridSnapshot::grid() const {
  Grid g(width_, height_, connectivity_);
  for (Cell c = 0; c < g.cellCount(); ++c)
    if ((bits_[static_cast<size_t>(c) / 64] >> (c % 64)) & 1u) g.setBlocked(c, true);
  for (size_t c = 0; c < costs_.size(); ++c) g.setCost(static_cast<Cell>(c), costs_[c]);
  return g;
}

size_t Edit::bytes() const {
  size_t n = sizeof(Edit) + label.capacity() + cells.capacity() * sizeof(CellChange);
  if (gridBefore) n += gridBefore->bytes();
  if (gridAfter) n += gridAfter->bytes();
  if (costsBefore) n += sizeof(TerrainCosts);
  if (costsAfter) n += sizeof(TerrainCosts);
  return n;
}

bool Edit::empty() const {
  return cells.empty() && !startAfter && !goalAfter && !gridAfter && !costsAfter;
}

std::vector<Cell> applyEdit(const Edit& e, EditSide side, Grid& grid) {
  std::vector<Cell> changed;
  const bool after = side == EditSide::After;
  const std::optional<GridSnapshot>& snapshot = after ? e.gridAfter : e.gridBefore;
  if (snapshot) {
    Grid replacement = snapshot->grid();
    const bool sameSize = replacement.width() == grid.width() && replacement.height() == grid.height();
    for (Cell c = 0; sameSize && c < grid.cellCount(); ++c)
      if (grid.blocked(c) != replacement.blocked(c)) changed.push_back(c);
    grid = std::move(replacement);
    if (!sameSize)
      for (Cell c = 0; c < grid.cellCount(); ++c) changed.push_back(c);
  }
  for (const CellChange& ch : e.cells) {
    if (ch.cell < 0 || ch.cell >= grid.cellCount()) continue;
    const uint8_t want = after ? ch.costAfter : ch.costBefore;
    if (grid.cost(ch.cell) != want) {
      grid.setCost(ch.cell, want);
      changed.push_back(ch.cell);
    }
  }
  return changed;
}

void EditHistory::begin(std::string label) {
  stroke_ = Edit{};
  stroke_->label = std::move(label);
  strokeIndex_.clear();
}

void EditHistory::record(Cell c, bool before, bool after) { recordCost(c, before ? 0 : 1, after ? 0 : 1); }

void EditHistory::recordCost(Cell c, uint8_t before, uint8_t after) {
  if (!stroke_) return;
  const auto [at, fresh] = strokeIndex_.try_emplace(c, stroke_->cells.size());
  if (!fresh) {
    stroke_->cells[at->second].after = after == 0;
    stroke_->cells[at->second].costAfter = after;
    return;
  }
  stroke_->cells.push_back({c, before == 0, after == 0, before, after});
}

bool EditHistory::commit() {
  if (!stroke_) return false;
  Edit e = std::move(*stroke_);
  stroke_.reset();
  strokeIndex_.clear();
  e.cells.shrink_to_fit();
  std::erase_if(e.cells, [](const CellChange& ch) { return ch.costBefore == ch.costAfter; });
  if (e.empty()) return false;
  push(std::move(e));
  return true;
}

void EditHistory::push(Edit e) {
  if (e.empty()) return;
  for (const Edit& r : redo_) bytes_ -= r.bytes();
  redo_.clear();
  bytes_ += e.bytes();
  undo_.push_back(std::move(e));
  trim();
}

// The oldest undo entries go first; the newest edit always stays, even alone
// over the byte cap, so the last action can be undone.
void EditHistory::trim() {
  while (undo_.size() > 1 && (undo_.size() > limit_ || bytes_ > maxBytes_)) {
    bytes_ -= undo_.front().bytes();
    undo_.pop_front();
    ++dropped_;
  }
  while (!redo_.empty() && bytes_ > maxBytes_) {  // redo entries beyond the cap: the farthest first
    bytes_ -= redo_.front().bytes();
    redo_.pop_front();
    ++dropped_;
  }
}

std::optional<Edit> EditHistory::undo() {
  if (undo_.empty()) return std::nullopt;
  Edit e = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back(e);
  return e;
}

std::optional<Edit> EditHistory::redo() {
  if (redo_.empty()) return std::nullopt;
  Edit e = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back(e);
  return e;
}

void EditHistory::clear() {
  undo_.clear();
  redo_.clear();
  stroke_.reset();
  bytes_ = 0;
}

}  // namespace replan
