// Screen <-> cell mapping of a grid pane. ViewState is what a client keeps
// between frames (zoom, pan); GridTransform is derived from it and the pane's
// rectangle every frame and answers the geometry questions (painting, hover).
#pragma once

#include <imgui.h>

#include <optional>
#include <vector>

#include "replan/grid.h"

namespace replan::render {

struct Rect {
  ImVec2 min{0, 0};
  ImVec2 max{0, 0};
  float width() const { return max.x - min.x; }
  float height() const { return max.y - min.y; }
  bool contains(ImVec2 p) const { return p.x >= min.x && p.y >= min.y && p.x < max.x && p.y < max.y; }
};

struct ViewState {
  float zoom = 1.0f;     // 1 = the whole grid fits the rectangle
  ImVec2 pan{0, 0};      // screen pixels added to the fitted origin
};

struct GridTransform {
  float cellSize = 1.0f;  // pixels per cell side
  ImVec2 origin{0, 0};    // screen position of the top-left corner of cell (0,0)
  int gridWidth = 0;
  int gridHeight = 0;

  // Fits a w x h grid centred in `area` (whole-pixel cell sizes when that
  // loses at most 15% of the size, for crisp cells), then applies the view's
  // zoom and pan.
  static GridTransform fit(const Rect& area, int w, int h, const ViewState& view = {});

  ImVec2 cellMin(Point p) const { return {origin.x + p.x * cellSize, origin.y + p.y * cellSize}; }
  ImVec2 cellMax(Point p) const { return {origin.x + (p.x + 1) * cellSize, origin.y + (p.y + 1) * cellSize}; }
  ImVec2 cellCenter(Point p) const { return {origin.x + (p.x + 0.5f) * cellSize, origin.y + (p.y + 0.5f) * cellSize}; }
  Rect gridRect() const { return {origin, {origin.x + gridWidth * cellSize, origin.y + gridHeight * cellSize}}; }
  // The cell under a screen position, or nullopt outside the grid.
  std::optional<Point> screenToCell(ImVec2 screen) const;
  // Inclusive range of cells visible inside `clip` (clamped to the grid);
  // empty (x0 > x1) when nothing is visible.
  void visibleCells(const Rect& clip, int& x0, int& y0, int& x1, int& y1) const;
};

// Zooms by `factor` keeping the grid point under `screen` fixed. `area` is the
// pane's grid rectangle (as given to GridTransform::fit). Zoom stays in [0.25, 256].
void zoomAt(ViewState& view, const Rect& area, int w, int h, ImVec2 screen, float factor);

// 1 to 4 pane rectangles inside `area`, left to right then top to bottom.
// An area at least as wide as tall: 2 side by side, 3 in three columns;
// a taller one stacks them; 4 are always 2 x 2. `gap` pixels between panes.
// The GUI and the headless export both lay out their panes with this.
std::vector<Rect> layoutPanes(const Rect& area, int count, float gap = 6.0f);

}  // namespace replan::render
