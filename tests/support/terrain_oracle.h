// Independent reference for weighted terrain: a plain Dijkstra that reads only
// Grid::cost() and applies warthog's rule itself (cardinal: mean of the two
// cells; diagonal: sqrt(2) x mean of the 2x2 square, all four passable), with
// std::priority_queue and doubles, sharing no code with the engines.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "replan/grid.h"

namespace terrain_oracle {

// `g` with every passable cell at cost `k` (walls stay): a one-cost grid.
inline replan::Grid withFreeCost(replan::Grid g, uint8_t k) {
  for (replan::Cell c = 0; c < g.cellCount(); ++c)
    if (!g.blocked(c)) g.setCost(c, k);
  return g;
}

inline int costAt(const replan::Grid& g, int x, int y) {
  return x >= 0 && y >= 0 && x < g.width() && y < g.height() ? g.cost(g.index(x, y)) : 0;
}

// The cost of the move (x, y) -> (x + dx, y + dy), or 0 if it is not allowed.
inline double moveCost(const replan::Grid& g, int x, int y, int dx, int dy) {
  const int a = costAt(g, x, y), b = costAt(g, x + dx, y + dy);
  if (a == 0 || b == 0 || std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return 0;
  if (dx == 0 || dy == 0) return (a + b) / 2.0;
  if (g.connectivity() != replan::Connectivity::Eight) return 0;
  const int c = costAt(g, x + dx, y), d = costAt(g, x, y + dy);
  if (c == 0 || d == 0) return 0;
  return std::sqrt(2.0) * (a + b + c + d) / 4.0;
}

inline std::vector<double> distancesFrom(const replan::Grid& g, replan::Point source) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<size_t>(g.width()) * static_cast<size_t>(g.height()), inf);
  if (costAt(g, source.x, source.y) == 0) return dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  const int src = source.y * g.width() + source.x;
  dist[static_cast<size_t>(src)] = 0;
  pq.push({0.0, src});
  while (!pq.empty()) {
    const auto [d, c] = pq.top();
    pq.pop();
    if (d > dist[static_cast<size_t>(c)]) continue;
    const int x = c % g.width(), y = c / g.width();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const double m = moveCost(g, x, y, dx, dy);
        if (m == 0) continue;
        const int n = (y + dy) * g.width() + (x + dx);
        if (d + m < dist[static_cast<size_t>(n)]) {
          dist[static_cast<size_t>(n)] = d + m;
          pq.push({d + m, n});
        }
      }
  }
  return dist;
}

inline double shortestCost(const replan::Grid& g, replan::Point s, replan::Point t) {
  return distancesFrom(g, s)[static_cast<size_t>(t.y * g.width() + t.x)];
}

// True if `path` is a chain of allowed moves from s to t; its cost in *cost.
inline bool validPath(const replan::Grid& g, const std::vector<replan::Cell>& path, replan::Point s, replan::Point t,
                      double* cost) {
  if (path.empty()) return false;
  const auto pt = [&](replan::Cell c) { return replan::Point{c % g.width(), c / g.width()}; };
  if (!(pt(path.front()) == s) || !(pt(path.back()) == t) || costAt(g, s.x, s.y) == 0) return false;
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const replan::Point a = pt(path[i - 1]), b = pt(path[i]);
    const double m = moveCost(g, a.x, a.y, b.x - a.x, b.y - a.y);
    if (m == 0) return false;
    total += m;
  }
  *cost = total;
  return true;
}

// --- segments (jump and any-angle paths) ---------------------------------
// The cells a segment between the centres of a and b looks at: every cell
// whose closed square the closed segment meets (the cells it passes through
// and, where it passes exactly through a corner, the two beside it). Found
// by testing each cell of the box against the segment (separating axes, in
// doubled integer coordinates), not by walking it as the planners do.
inline std::vector<replan::Point> segmentCells(replan::Point a, replan::Point b) {
  std::vector<replan::Point> out;
  const long long ax = 2LL * a.x + 1, ay = 2LL * a.y + 1, bx = 2LL * b.x + 1, by = 2LL * b.y + 1;
  const long long ux = bx - ax, uy = by - ay;
  for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y)
    for (int x = std::min(a.x, b.x); x <= std::max(a.x, b.x); ++x) {
      bool below = false, above = false;
      for (int k = 0; k < 4; ++k) {
        const long long cx = 2LL * x + 2 * (k & 1), cy = 2LL * y + 2 * (k >> 1);
        const long long side = ux * (cy - ay) - uy * (cx - ax);
        below = below || side <= 0;
        above = above || side >= 0;
      }
      if (below && above) out.push_back({x, y});  // the box of the segment overlaps the cell already
    }
  return out;
}

// The cost of one path step a -> b on weighted terrain, or 0 if not allowed:
// a legal move; a straight or diagonal run of legal moves (a jump: their
// sum); a segment whose cells (segmentCells) are all passable with one cost
// c (any-angle: c x its euclidean length).
inline double segmentCost(const replan::Grid& g, replan::Point a, replan::Point b) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0 && dy == 0) return 0;
  if (dx == 0 || dy == 0 || std::abs(dx) == std::abs(dy)) {
    const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
    double total = 0;
    int x = a.x, y = a.y;
    while (x != b.x || y != b.y) {
      const double m = moveCost(g, x, y, sx, sy);
      if (m == 0) {
        total = 0;
        break;
      }
      total += m;
      x += sx;
      y += sy;
    }
    if (total > 0) return total;
  }
  const int c = costAt(g, a.x, a.y);
  if (c == 0) return 0;
  for (const replan::Point p : segmentCells(a, b))
    if (costAt(g, p.x, p.y) != c) return 0;
  return c * std::sqrt(double(dx) * dx + double(dy) * dy);
}

// True if `path` joins s to t by steps segmentCost allows; its cost in *cost.
inline bool validSegmentPath(const replan::Grid& g, const std::vector<replan::Cell>& path, replan::Point s,
                             replan::Point t, double* cost) {
  if (path.empty()) return false;
  const auto pt = [&](replan::Cell c) { return replan::Point{c % g.width(), c / g.width()}; };
  if (!(pt(path.front()) == s) || !(pt(path.back()) == t) || costAt(g, s.x, s.y) == 0) return false;
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double m = segmentCost(g, pt(path[i - 1]), pt(path[i]));
    if (m == 0) return false;
    total += m;
  }
  *cost = total;
  return true;
}

}  // namespace terrain_oracle
