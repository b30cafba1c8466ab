// Independent reference for planner tests: a plain Dijkstra written without
// any of the planner code (own neighbour rules, std::priority_queue), so a
// shared bug cannot hide in both.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "replan/grid.h"

namespace oracle {

inline bool freeAt(const replan::Grid& g, int x, int y) {
  return x >= 0 && y >= 0 && x < g.width() && y < g.height() && !g.blocked(x, y);
}

// Distances from `source` to every cell (infinity where unreachable).
inline std::vector<double> distancesFrom(const replan::Grid& g, replan::Point source) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<size_t>(g.width()) * g.height(), inf);
  if (!freeAt(g, source.x, source.y)) return dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  const int src = source.y * g.width() + source.x;
  dist[src] = 0;
  pq.push({0.0, src});
  const bool eight = g.connectivity() == replan::Connectivity::Eight;
  while (!pq.empty()) {
    auto [d, c] = pq.top();
    pq.pop();
    if (d > dist[c]) continue;
    const int x = c % g.width(), y = c / g.width();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && !eight) continue;
        if (!freeAt(g, x + dx, y + dy)) continue;
        if (diag && (!freeAt(g, x + dx, y) || !freeAt(g, x, y + dy))) continue;
        const double nd = d + (diag ? std::sqrt(2.0) : 1.0);
        const int n = (y + dy) * g.width() + (x + dx);
        if (nd < dist[n] - 1e-12) {
          dist[n] = nd;
          pq.push({nd, n});
        }
      }
  }
  return dist;
}

inline double shortestCost(const replan::Grid& g, replan::Point s, replan::Point t) {
  return distancesFrom(g, s)[static_cast<size_t>(t.y * g.width() + t.x)];
}

// True if `path` is a sequence of legal moves from s to t on g; its cost in *cost.
inline bool validPath(const replan::Grid& g, const std::vector<replan::Cell>& path, replan::Point s, replan::Point t,
                      double* cost = nullptr) {
  if (path.empty()) return false;
  auto pt = [&](replan::Cell c) { return replan::Point{c % g.width(), c / g.width()}; };
  if (!(pt(path.front()) == s) || !(pt(path.back()) == t)) return false;
  double total = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    const replan::Point p = pt(path[i]);
    if (!freeAt(g, p.x, p.y)) return false;
    if (i == 0) continue;
    const replan::Point q = pt(path[i - 1]);
    const int dx = p.x - q.x, dy = p.y - q.y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return false;
    const bool diag = dx != 0 && dy != 0;
    if (diag && (g.connectivity() != replan::Connectivity::Eight || !freeAt(g, q.x + dx, q.y) || !freeAt(g, q.x, q.y + dy)))
      return false;
    total += diag ? std::sqrt(2.0) : 1.0;
  }
  if (cost) *cost = total;
  return true;
}

// True if the segment between the centres of a and b touches only free
// cells: every cell whose closed square meets the segment (so passing exactly
// through a corner needs all four cells there free). Written as box clipping,
// independently of the planners' supercover walk.
inline bool clearSegment(const replan::Grid& g, replan::Point a, replan::Point b) {
  const int x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      // Liang-Barsky: does a + t (b - a), t in [0, 1], meet [x-.5, x+.5] x [y-.5, y+.5]?
      double lo = 0, hi = 1;
      const double d[2] = {double(b.x - a.x), double(b.y - a.y)};
      const double o[2] = {double(a.x), double(a.y)};
      const double c[2] = {double(x), double(y)};
      bool meets = true;
      for (int k = 0; k < 2 && meets; ++k) {
        if (d[k] == 0) {
          meets = std::abs(o[k] - c[k]) <= 0.5;
          continue;
        }
        double t0 = (c[k] - 0.5 - o[k]) / d[k], t1 = (c[k] + 0.5 - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
        meets = lo <= hi;
      }
      if (meets && !freeAt(g, x, y)) return false;
    }
  return true;
}

// validPath for planners whose consecutive cells may be the ends of a
// straight segment (jump points, any-angle): a legal move costs its move
// cost, any other step must be a clear segment and costs its euclidean length.
inline bool validSegmentPath(const replan::Grid& g, const std::vector<replan::Cell>& path, replan::Point s,
                             replan::Point t, double* cost = nullptr) {
  if (path.empty()) return false;
  auto pt = [&](replan::Cell c) { return replan::Point{c % g.width(), c / g.width()}; };
  if (!(pt(path.front()) == s) || !(pt(path.back()) == t)) return false;
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const replan::Point p = pt(path[i]), q = pt(path[i - 1]);
    const int dx = p.x - q.x, dy = p.y - q.y;
    if (dx == 0 && dy == 0) return false;
    if (std::abs(dx) <= 1 && std::abs(dy) <= 1) {
      double step = 0;
      if (validPath(g, {path[i - 1], path[i]}, q, p, &step)) {
        total += step;
        continue;
      }
      // Not a move: a diagonal on a 4-connected grid may still be a segment
      // (grid_geometry.h's stepCost); anything else fails the segment test too.
    }
    if (!clearSegment(g, q, p)) return false;
    total += std::sqrt(double(dx) * dx + double(dy) * dy);
  }
  if (cost) *cost = total;
  return true;
}

}  // namespace oracle
