// Straight segments between cell centres, for paths whose consecutive cells
// are not neighbours (jump points, any-angle planners). A segment is valid
// when its supercover, every cell the segment passes through or touches at a
// corner, is free: it then crosses no wall and, where it passes exactly
// through a corner, both cells beside that corner are free (the MovingAI
// no-corner-cutting rule).
#pragma once

#include <vector>

#include "replan/grid.h"

namespace replan {

// The supercover of the segment from a's centre to b's centre, a first, b
// last; corner cells come right before the diagonal step they flank.
std::vector<Point> segmentSupercover(Point a, Point b);

// True if a and b are inside g and every supercover cell is free.
bool lineOfSight(const Grid& g, Point a, Point b);

// The cells an agent passes walking the segment: a, ..., b, each a legal move
// from the previous one when lineOfSight(g, a, b) holds (on 4-connected
// grids a corner crossing goes through one of its side cells).
std::vector<Point> segmentWalk(const Grid& g, Point a, Point b);

// Euclidean distance between cell centres.
double euclidean(Point a, Point b);

// True if a and b are different cells at most one step apart in x and y.
inline bool adjacent(Point a, Point b) {
  const int dx = a.x - b.x, dy = a.y - b.y;
  return (dx != 0 || dy != 0) && dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1;
}

// The cost of going from a to b along a path() step: the edge cost of a legal
// move, else the euclidean length of a segment with line of sight (also a
// diagonal neighbour on a 4-connected grid), else 0. On weighted terrain a
// segment along one of the 8 directions that is a chain of legal moves costs
// their sum (a jump), else one whose lineOfSight cells all cost c costs c x
// its length (Theta*'s rule), else 0.
double stepCost(const Grid& g, Point a, Point b);

// path() expanded to single moves (every segment walked), and the cost along
// it: cost[i] is the cost from the first cell to cells[i], a segment's cells
// at their distance from the segment's start (on terrain times the segment's
// cost c, or along its moves for a jump), so a walk interrupted inside a
// segment has paid what the straight line to that cell costs.
struct DensePath {
  std::vector<Cell> cells;
  std::vector<double> cost;
};
DensePath densePath(const Grid& g, const std::vector<Cell>& path);

}  // namespace replan
