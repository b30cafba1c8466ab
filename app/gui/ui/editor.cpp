#include "editor.h"

#include <algorithm>
#include <cstdlib>

namespace replan::ui {

Editor::Editor(Document& doc, Hooks hooks, Notes notes)
    : doc_(doc), hooks_(std::move(hooks)), notes_(std::move(notes)) {}

void Editor::markEdited() {
  doc_.dirty = true;
  doc_.touch();
  ++serial_;
}

void Editor::noteDroppedHistory() {
  if (const size_t n = doc_.history.takeDropped())
    notes_.inform("undo history: dropped the " + std::to_string(n) + " oldest edit" + (n == 1 ? "" : "s") +
                  " to stay within " + std::to_string(EditHistory::kDefaultMaxBytes >> 20) + " MB");
}

bool Editor::canBlock(Point p) const {
  if (p == doc_.start || p == doc_.goal) return false;
  return !hooks_.refuses(p);
}

void Editor::setCell(Point p, uint8_t cost) {
  if (!doc_.grid.inBounds(p) || doc_.grid.cost(p) == cost) return;
  if (cost == 0 && !canBlock(p)) return;
  const Cell c = doc_.grid.index(p);
  doc_.history.recordCost(c, doc_.grid.cost(c), cost);
  doc_.grid.setCost(c, cost);
  hooks_.costChanged(p, cost);
  markEdited();
}

void Editor::paintBrush(Point center, uint8_t cost, int brush) {
  const int b = std::max(1, brush);
  const int x0 = center.x - (b - 1) / 2, y0 = center.y - (b - 1) / 2;
  for (int y = y0; y < y0 + b; ++y)
    for (int x = x0; x < x0 + b; ++x) setCell({x, y}, cost);
}

void Editor::paintLine(Point from, Point to, uint8_t cost, int brush) {
  int x = from.x, y = from.y;
  const int dx = std::abs(to.x - x), dy = -std::abs(to.y - y);
  const int sx = x < to.x ? 1 : -1, sy = y < to.y ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    paintBrush({x, y}, cost, brush);
    if (x == to.x && y == to.y) break;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x += sx; }
    if (e2 <= dx) { err += dx; y += sy; }
  }
}

size_t Editor::applyCells(const Edit& e, EditSide side) {
  const bool after = side == EditSide::After;
  size_t skipped = 0;
  for (const CellChange& ch : e.cells) {
    const uint8_t want = after ? ch.costAfter : ch.costBefore;
    const Point p = doc_.grid.point(ch.cell);
    if (want == 0 && !canBlock(p)) {
      ++skipped;
      continue;
    }
    if (doc_.grid.cost(ch.cell) == want) continue;
    doc_.grid.setCost(ch.cell, want);
    hooks_.costChanged(p, want);
  }
  return skipped;
}

}  // namespace replan::ui
