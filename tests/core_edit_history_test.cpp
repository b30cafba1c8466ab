#include <catch2/catch.hpp>

#include <malloc.h>

#include "replan/edit_history.h"

using namespace replan;

TEST_CASE("a stroke undoes and redoes its cells") {
  Grid g(5, 5);
  EditHistory h;
  h.begin("paint");
  for (int x = 0; x < 3; ++x) {
    const Cell c = g.index(x, 2);
    h.record(c, g.blocked(c), true);
    g.setBlocked(c, true);
  }
  REQUIRE(h.commit());
  REQUIRE(g.blockedCount() == 3);
  auto e = h.undo();
  REQUIRE(e);
  REQUIRE(applyEdit(*e, EditSide::Before, g).size() == 3);
  REQUIRE(g.blockedCount() == 0);
  REQUIRE(!h.canUndo());
  REQUIRE(h.canRedo());
  e = h.redo();
  REQUIRE(e);
  applyEdit(*e, EditSide::After, g);
  REQUIRE(g.blockedCount() == 3);
  REQUIRE(g.blocked(2, 2));
}

TEST_CASE("a cell painted then erased in one stroke is dropped, empty strokes are not stored") {
  EditHistory h;
  h.begin("paint");
  h.record(4, false, true);
  h.record(4, true, false);
  REQUIRE(!h.commit());
  REQUIRE(!h.canUndo());
  h.begin("paint");
  REQUIRE(!h.commit());
  REQUIRE(h.undoCount() == 0);
}

TEST_CASE("recording the same cell twice keeps the first before and the last after") {
  EditHistory h;
  h.begin("paint");
  h.record(7, false, true);
  h.record(7, true, true);
  REQUIRE(h.commit());
  REQUIRE(h.peekUndo()->cells.size() == 1);
  REQUIRE(h.peekUndo()->cells[0].before == false);
  REQUIRE(h.peekUndo()->cells[0].after == true);
}

TEST_CASE("a new edit clears the redo list, the limit drops the oldest") {
  EditHistory h(3);
  for (int i = 0; i < 5; ++i) {
    Edit e;
    e.label = "move goal";
    e.goalBefore = Point{i, 0};
    e.goalAfter = Point{i + 1, 0};
    h.push(e);
  }
  REQUIRE(h.undoCount() == 3);
  REQUIRE(h.undo()->goalBefore == Point{4, 0});
  REQUIRE(h.canRedo());
  Edit e;
  e.startBefore = Point{0, 0};
  e.startAfter = Point{1, 1};
  h.push(e);
  REQUIRE(!h.canRedo());
  REQUIRE(h.undoCount() == 3);
}

TEST_CASE("grid replacements restore the old grid, also of another size") {
  Grid g(4, 4);
  g.setBlocked(Point{1, 1}, true);
  Edit e;
  e.label = "new grid";
  e.gridBefore = g;
  e.gridAfter = Grid(8, 3, Connectivity::Four);
  EditHistory h;
  h.push(e);
  applyEdit(e, EditSide::After, g);
  REQUIRE(g.width() == 8);
  REQUIRE(g.connectivity() == Connectivity::Four);
  const auto undone = h.undo();
  applyEdit(*undone, EditSide::Before, g);
  REQUIRE(g.width() == 4);
  REQUIRE(g.blocked(1, 1));
  REQUIRE(g.blockedCount() == 1);
}

TEST_CASE("undo on an empty history returns nothing") {
  EditHistory h;
  REQUIRE(!h.undo());
  REQUIRE(!h.redo());
}

namespace {
// Bytes malloc has handed out (small blocks and mmapped large ones); 0 where
// malloc is not glibc's (the sanitizer build), which only weakens the check.
size_t heapInUse() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
}  // namespace

TEST_CASE("undo history at 2048x2048 stays within its byte cap, dropping the oldest edits") {
  constexpr size_t kCap = size_t{64} << 20;
  Grid a(2048, 2048), b(2048, 2048);
  for (Cell c = 0; c < a.cellCount(); c += 7) a.setBlocked(c, true);
  for (Cell c = 0; c < b.cellCount(); c += 5) b.setBlocked(c, true);
  const size_t before = heapInUse();
  EditHistory h(500, kCap);
  size_t dropped = 0;
  for (int i = 0; i < 100; ++i) {  // 100 "new grid" edits, each before+after: 2 x 512 KB bit-packed
    Edit e;
    e.label = "new grid";
    e.gridBefore = i % 2 ? b : a;
    e.gridAfter = i % 2 ? a : b;
    h.push(std::move(e));
    dropped += h.takeDropped();
    REQUIRE(h.bytes() <= kCap);
  }
  CHECK(h.undoCount() < 100);
  CHECK(dropped == 100 - h.undoCount());
  CHECK(h.undoCount() >= 60);  // 1 MB each: the cap holds about 64 of them
  // What the history says it holds is what it holds.
  CHECK(heapInUse() - before <= kCap + (size_t{4} << 20));
  // The newest edit undoes to the exact grid.
  Grid g = a;
  applyEdit(*h.undo(), EditSide::Before, g);
  CHECK(g.blockedBits() == b.blockedBits());
  CHECK(EditHistory::kDefaultMaxBytes == size_t{256} << 20);
}

TEST_CASE("one edit larger than the byte cap is kept, so the last action can be undone") {
  EditHistory h(500, 1000);
  Edit big;
  big.gridBefore = Grid(256, 256);
  big.gridAfter = Grid(256, 256);
  Edit small;
  small.goalBefore = Point{0, 0};
  small.goalAfter = Point{1, 0};
  h.push(small);
  h.push(big);
  CHECK(h.undoCount() == 1);
  CHECK(h.takeDropped() == 1);
  CHECK(h.undo()->gridBefore.has_value());
  CHECK(!h.canUndo());
}

TEST_CASE("a long stroke records each cell once, keeping its first before and last after") {
  EditHistory h;
  h.begin("paint");
  for (int round = 0; round < 3; ++round)
    for (Cell c = 0; c < 20000; ++c) h.record(c, round == 0 ? false : true, round != 1);
  REQUIRE(h.commit());
  const Edit* e = h.peekUndo();
  REQUIRE(e->cells.size() == 20000);
  CHECK(e->cells[123].before == false);
  CHECK(e->cells[123].after == true);
}

TEST_CASE("a grid replacement of a terrain map undoes to the same costs") {
  Grid g(6, 4);
  g.setCost(Point{1, 1}, 7);
  g.setCost(Point{2, 1}, 255);
  g.setBlocked(Point{3, 2}, true);
  REQUIRE(!g.unitCosts());
  Edit e;
  e.gridBefore = g;
  e.gridAfter = Grid(6, 4);
  Grid now = Grid(6, 4);
  applyEdit(e, EditSide::Before, now);
  REQUIRE(now == g);
  for (Cell c = 0; c < g.cellCount(); ++c) REQUIRE(now.cost(c) == g.cost(c));
  CHECK(GridSnapshot(Grid(2048, 2048)).bytes() == 2048 * 2048 / 8);  // unit costs: bits only
}

TEST_CASE("a stroke over terrain keeps each cell's cost: undo gives the terrain back, not plain ground") {
  Grid g(6, 1);
  g.setCost(1, 5);
  g.setCost(2, 3);
  EditHistory h;
  h.begin("paint");
  for (Cell c = 0; c < 3; ++c) {
    h.recordCost(c, g.cost(c), 0);
    g.setCost(c, 0);
  }
  h.recordCost(4, g.cost(4), 7);  // a terrain brush cell in the same stroke
  g.setCost(4, 7);
  REQUIRE(h.commit());
  const auto e = h.undo();
  REQUIRE(e);
  CHECK(applyEdit(*e, EditSide::Before, g).size() == 4);
  CHECK(g.cost(0) == 1);
  CHECK(g.cost(1) == 5);
  CHECK(g.cost(2) == 3);
  CHECK(g.cost(4) == 1);
  applyEdit(*e, EditSide::After, g);
  CHECK(g.blocked(1));
  CHECK(g.cost(4) == 7);
  // A cell painted and painted back within the stroke is no change.
  h.begin("paint");
  h.recordCost(5, 1, 4);
  h.recordCost(5, 4, 1);
  REQUIRE_FALSE(h.commit());
}
