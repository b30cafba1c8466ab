#include "replan/render/view.h"

#include <algorithm>
#include <cmath>

namespace replan::render {

GridTransform GridTransform::fit(const Rect& area, int w, int h, const ViewState& view) {
  GridTransform xf;
  xf.gridWidth = w;
  xf.gridHeight = h;
  if (w <= 0 || h <= 0) return xf;
  float cell = std::min(area.width() / static_cast<float>(w), area.height() / static_cast<float>(h));
  // Whole-pixel cells are crisper, but not at the price of >15% of the area.
  if (cell >= 3.0f && std::floor(cell) >= 0.85f * cell) cell = std::floor(cell);
  cell = std::max(cell, 1e-3f) * view.zoom;
  xf.cellSize = cell;
  const float gw = cell * static_cast<float>(w), gh = cell * static_cast<float>(h);
  // Whole pixels keep cell edges crisp and frames reproducible.
  xf.origin = {std::floor(area.min.x + (area.width() - gw) * 0.5f + view.pan.x),
               std::floor(area.min.y + (area.height() - gh) * 0.5f + view.pan.y)};
  return xf;
}

std::optional<Point> GridTransform::screenToCell(ImVec2 screen) const {
  if (cellSize <= 0) return std::nullopt;
  const float fx = (screen.x - origin.x) / cellSize, fy = (screen.y - origin.y) / cellSize;
  if (fx < 0 || fy < 0) return std::nullopt;
  const int x = static_cast<int>(fx), y = static_cast<int>(fy);
  if (x >= gridWidth || y >= gridHeight) return std::nullopt;
  return Point{x, y};
}

void GridTransform::visibleCells(const Rect& clip, int& x0, int& y0, int& x1, int& y1) const {
  x0 = std::max(0, static_cast<int>(std::floor((clip.min.x - origin.x) / cellSize)));
  y0 = std::max(0, static_cast<int>(std::floor((clip.min.y - origin.y) / cellSize)));
  x1 = std::min(gridWidth - 1, static_cast<int>(std::ceil((clip.max.x - origin.x) / cellSize)) - 1);
  y1 = std::min(gridHeight - 1, static_cast<int>(std::ceil((clip.max.y - origin.y) / cellSize)) - 1);
  if (y0 > y1) x1 = x0 - 1;  // one empty test for the caller: x0 > x1
}

void zoomAt(ViewState& view, const Rect& area, int w, int h, ImVec2 screen, float factor) {
  const GridTransform before = GridTransform::fit(area, w, h, view);
  const float gx = (screen.x - before.origin.x) / before.cellSize;
  const float gy = (screen.y - before.origin.y) / before.cellSize;
  view.zoom = std::clamp(view.zoom * factor, 0.25f, 256.0f);
  // Re-fit with the new zoom and no pan, then choose the pan that brings the
  // grid point back under the cursor.
  ViewState unpanned{view.zoom, {0, 0}};
  const GridTransform after = GridTransform::fit(area, w, h, unpanned);
  view.pan = {screen.x - gx * after.cellSize - after.origin.x, screen.y - gy * after.cellSize - after.origin.y};
}

std::vector<Rect> layoutPanes(const Rect& area, int count, float gap) {
  std::vector<Rect> out;
  count = std::clamp(count, 1, 4);
  // Side by side in a wide area (a projector, a laptop), stacked in a tall one; four as 2 x 2.
  const bool wide = area.width() >= area.height();
  const int cols = count == 4 ? 2 : (wide ? count : 1);
  const int rows = count == 4 ? 2 : (wide ? 1 : count);
  const float cw = (area.width() - gap * static_cast<float>(cols - 1)) / static_cast<float>(cols);
  const float ch = (area.height() - gap * static_cast<float>(rows - 1)) / static_cast<float>(rows);
  for (int i = 0; i < count; ++i) {
    const int c = i % cols, r = i / cols;
    const float x = std::floor(area.min.x + static_cast<float>(c) * (cw + gap));
    const float y = std::floor(area.min.y + static_cast<float>(r) * (ch + gap));
    out.push_back({{x, y}, {std::floor(x + cw), std::floor(y + ch)}});
  }
  return out;
}

}  // namespace replan::render
