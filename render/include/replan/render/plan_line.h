// The plan as a polyline with straight segments. A Navigator follows a dense
// plan (every segment of the planner's path() walked cell by cell, see
// replan/grid_geometry.h); drawn cell by cell, a Theta* or JPS path would
// show as a staircase. planPolyline recovers the straight segments.
#pragma once

#include <span>
#include <vector>

#include "replan/grid.h"

namespace replan::render {

// The corners to draw `plan` through, on a grid `width` cells wide: plan's
// first cell (the agent) and then the waypoints of `path` that plan still
// has to reach, when plan is the walk of path's remaining segments (every
// cell of plan within a cell's half-diagonal of the segment it walks and
// both ending at the same cell). Otherwise, or when path is empty, plan
// itself (a dense path draws as it is).
std::vector<Cell> planPolyline(int width, std::span<const Cell> plan, std::span<const Cell> path);

}  // namespace replan::render
