// Line of sight for Theta* on the best-first engine's padded grid (one byte
// per cell, 1 = free, a blocked border): the rule of grid_geometry.h's
// lineOfSight (and on weighted terrain: those cells all of one cost), walked
// with integer steps and no bounds checks. The supercover of a segment stays
// inside the box of its end cells, so the border is never crossed.
#pragma once

#include <cstdint>
#include <cstdlib>

namespace replan::search {

// Walks the cells of the segment between the centres of padded cells
// (ax, ay) and (bx, by): ok(p) for every cell it passes through and, where it
// passes exactly through a corner, for both cells beside that corner; false
// at the first cell ok rejects.
template <class Ok>
inline bool paddedSegmentCells(int32_t stride, int ax, int ay, int bx, int by, Ok&& ok) {
  const int nx = std::abs(bx - ax), ny = std::abs(by - ay);
  const int32_t sx = bx > ax ? 1 : -1, sy = by > ay ? stride : -stride;
  int32_t p = ay * stride + ax;
  if (!ok(p)) return false;
  // e = (1 + 2 ix) ny - (1 + 2 iy) nx after ix steps in x and iy in y: the
  // sign says whether the segment leaves the current cell through a vertical
  // side (< 0), a horizontal one (> 0) or a corner (0).
  int64_t e = int64_t{ny} - nx;
  for (int left = nx + ny; left > 0;) {
    if (e == 0) {
      if (!ok(p + sx) || !ok(p + sy)) return false;
      p += sx + sy;
      e += 2 * (int64_t{ny} - nx);
      left -= 2;
    } else if (e < 0) {
      p += sx;
      e += 2 * int64_t{ny};
      --left;
    } else {
      p += sy;
      e -= 2 * int64_t{nx};
      --left;
    }
    if (!ok(p)) return false;
  }
  return true;
}

// True if every cell the segment between the centres of padded cells
// (ax, ay) and (bx, by) passes through is free, and where it passes exactly
// through a corner, both cells beside that corner are free too.
inline bool paddedLineOfSight(const uint8_t* free, int32_t stride, int ax, int ay, int bx, int by) {
  return paddedSegmentCells(stride, ax, ay, bx, by, [free](int32_t p) { return free[p] != 0; });
}

// Weighted terrain: the one cost c every cell of that test shares (padded
// costs, 0 = blocked or border), or 0 when one is blocked or costs otherwise.
inline int paddedUniformSight(const uint8_t* cost, int32_t stride, int ax, int ay, int bx, int by) {
  const uint8_t c = cost[ay * stride + ax];
  if (c == 0) return 0;
  return paddedSegmentCells(stride, ax, ay, bx, by, [cost, c](int32_t p) { return cost[p] == c; }) ? c : 0;
}

}  // namespace replan::search
