// Undo/redo of world edits: painted cells, moved start/goal, and whole-grid
// replacements (new grid, generators, opening a file). The history only
// records; the caller applies an edit's before/after state to its world, so
// the same history serves a plain grid and a running navigator.
//
// Memory is bounded twice: by a number of edits and by bytes (grid snapshots
// are bit-packed, 1 bit per cell); the oldest edits go first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "replan/grid.h"
#include "replan/terrain_costs.h"

namespace replan {

struct CellChange {
  Cell cell = kNoCell;
  bool before = false;  // blocked before the edit
  bool after = false;   // blocked after it
  // Terrain cost (Grid::cost, 0 = blocked) before and after: what applyEdit
  // restores, so a wall painted over terrain undoes back to that terrain.
  uint8_t costBefore = 1;
  uint8_t costAfter = 1;
};

// A whole grid in 1 bit per cell, plus a byte per cell only when it has
// terrain costs: what a grid replacement keeps for undo.
class GridSnapshot {
 public:
  GridSnapshot(const Grid& g);  // NOLINT: implicit, so an Edit takes a Grid
  Grid grid() const;
  int width() const { return width_; }
  int height() const { return height_; }
  size_t bytes() const { return bits_.size() * sizeof(uint64_t) + costs_.size(); }

 private:
  int width_, height_;
  Connectivity connectivity_;
  std::vector<uint64_t> bits_;
  std::vector<uint8_t> costs_;  // empty on unit-cost grids
};

struct Edit {
  std::string label;                 // "paint", "erase", "move goal", ...
  std::vector<CellChange> cells;     // each cell at most once
  std::optional<Point> startBefore, startAfter;
  std::optional<Point> goalBefore, goalAfter;
  std::optional<GridSnapshot> gridBefore, gridAfter;  // whole-world replacement
  // The map letters of the terrain costs, when the edit changed them (the
  // caller keeps the table; applyEdit leaves it alone).
  std::optional<TerrainCosts> costsBefore, costsAfter;
  bool empty() const;
  // What the edit holds in memory, roughly (for the history's byte cap).
  size_t bytes() const;
};

// The side of an edit to apply: Undo restores `before`, Redo applies `after`.
enum class EditSide : bool { Before, After };

// Applies the cell changes and grid of one side to `grid` (start/goal are the
// caller's: read them from the edit). Returns the cells whose cost changed
// (a blocked bit is a cost: 0).
std::vector<Cell> applyEdit(const Edit& e, EditSide side, Grid& grid);

class EditHistory {
 public:
  static constexpr size_t kDefaultMaxBytes = size_t{256} << 20;
  explicit EditHistory(size_t limit = 500, size_t maxBytes = kDefaultMaxBytes) : limit_(limit), maxBytes_(maxBytes) {}

  // A stroke: begin, record every cell as it changes, commit. Recording the
  // same cell twice keeps its first `before` and last `after`; cells whose
  // before == after are dropped on commit; an empty stroke is not stored.
  void begin(std::string label);
  void record(Cell c, bool before, bool after);
  // The same with terrain costs (0 = blocked); record() is recordCost with 0 / 1.
  void recordCost(Cell c, uint8_t before, uint8_t after);
  bool inStroke() const { return stroke_.has_value(); }
  // Stores the stroke (if not empty) and clears the redo list. Returns true if stored.
  bool commit();
  void cancel() {
    stroke_.reset();
    strokeIndex_.clear();
  }

  // A complete edit at once (start/goal moves, grid replacements).
  void push(Edit e);

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  // The edit to reverse (apply its Before side), moved onto the redo list;
  // nullopt if none.
  std::optional<Edit> undo();
  // The edit to re-apply (its After side), moved back onto the undo list.
  std::optional<Edit> redo();
  const Edit* peekUndo() const { return undo_.empty() ? nullptr : &undo_.back(); }
  const Edit* peekRedo() const { return redo_.empty() ? nullptr : &redo_.back(); }
  size_t undoCount() const { return undo_.size(); }
  size_t redoCount() const { return redo_.size(); }
  // Bytes held by the undo and redo lists (Edit::bytes()).
  size_t bytes() const { return bytes_; }
  // Oldest edits dropped by the caps since the last call (for a status note).
  size_t takeDropped() { return std::exchange(dropped_, 0); }
  void clear();

 private:
  void trim();

  size_t limit_;
  size_t maxBytes_;
  size_t bytes_ = 0;
  size_t dropped_ = 0;
  std::deque<Edit> undo_;
  std::deque<Edit> redo_;
  std::optional<Edit> stroke_;
  std::unordered_map<Cell, size_t> strokeIndex_;  // cell -> its entry in stroke_->cells
};

}  // namespace replan
