#include "replan/grid_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace replan {

namespace {

// Walks the cells of the segment a-b between centres: calls cell(p) for each
// cell the segment's interior crosses and corner(p, q) before a step that
// passes exactly through a corner, p and q the two cells beside it.
template <class Cell, class Corner>
void walkSegment(Point a, Point b, Cell&& cell, Corner&& corner) {
  const int nx = std::abs(b.x - a.x), ny = std::abs(b.y - a.y);
  const int sx = b.x > a.x ? 1 : -1, sy = b.y > a.y ? 1 : -1;
  Point p = a;
  cell(p);
  for (int ix = 0, iy = 0; ix < nx || iy < ny;) {
    // Compare where the segment crosses the next vertical line, (0.5 + ix) / nx,
    // with the next horizontal one, (0.5 + iy) / ny, in integers.
    const long long decision = (1LL + 2LL * ix) * ny - (1LL + 2LL * iy) * nx;
    if (decision == 0) {
      corner(Point{p.x + sx, p.y}, Point{p.x, p.y + sy});
      p.x += sx;
      p.y += sy;
      ++ix;
      ++iy;
    } else if (decision < 0) {
      p.x += sx;
      ++ix;
    } else {
      p.y += sy;
      ++iy;
    }
    cell(p);
  }
}

}  // namespace

std::vector<Point> segmentSupercover(Point a, Point b) {
  std::vector<Point> out;
  walkSegment(
      a, b, [&](Point p) { out.push_back(p); },
      [&](Point p, Point q) {
        out.push_back(p);
        out.push_back(q);
      });
  return out;
}

bool lineOfSight(const Grid& g, Point a, Point b) {
  bool ok = g.passable(a.x, a.y) && g.passable(b.x, b.y);
  if (!ok) return false;
  walkSegment(
      a, b, [&](Point p) { ok = ok && g.passable(p.x, p.y); },
      [&](Point p, Point q) { ok = ok && g.passable(p.x, p.y) && g.passable(q.x, q.y); });
  return ok;
}

std::vector<Point> segmentWalk(const Grid& g, Point a, Point b) {
  std::vector<Point> out;
  const bool four = g.connectivity() == Connectivity::Four;
  walkSegment(
      a, b, [&](Point p) { out.push_back(p); },
      [&](Point p, Point) {
        if (four) out.push_back(p);
      });
  return out;
}

double euclidean(Point a, Point b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

namespace {
// A legal move between neighbours; 0 otherwise.
double moveCost(const Grid& g, Point a, Point b) {
  return adjacent(a, b) && g.inBounds(a) && g.inBounds(b) ? g.edgeCost(g.index(a), g.index(b)) : 0.0;
}
}  // namespace

namespace {
// Weighted terrain: the one cost every cell lineOfSight looks at has, or 0
// when one is blocked or they differ.
int uniformCost(const Grid& g, Point a, Point b) {
  if (!g.inBounds(a) || !g.inBounds(b)) return 0;
  const int c = g.cost(a);
  bool ok = c > 0;
  const auto same = [&](Point p) { return g.inBounds(p) && g.cost(p) == c; };
  walkSegment(
      a, b, [&](Point p) { ok = ok && same(p); }, [&](Point p, Point q) { ok = ok && same(p) && same(q); });
  return ok ? c : 0;
}

// A segment along one of the 8 directions walked as legal moves (a jump): the
// cells after a and the cost up to each; empty if it is no such chain.
DensePath moveChain(const Grid& g, Point a, Point b) {
  DensePath out;
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (a == b || (dx != 0 && dy != 0 && std::abs(dx) != std::abs(dy))) return out;
  const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
  double total = 0;
  for (Point p = a; !(p == b);) {
    const Point q{p.x + sx, p.y + sy};
    const double c = moveCost(g, p, q);
    if (c <= 0) return {};
    total += c;
    out.cells.push_back(g.index(q));
    out.cost.push_back(total);
    p = q;
  }
  return out;
}
}  // namespace

// On weighted terrain a segment is a chain of legal moves along one of the 8
// directions (a jump, priced move by move) or a line over cells of one cost
// c, priced c times its length (Theta*'s rule); for one of cost c that is
// both, at the same price.
double stepCost(const Grid& g, Point a, Point b) {
  if (const double c = moveCost(g, a, b); c > 0) return c;
  if (a == b) return 0.0;
  if (!g.unitCosts()) {
    if (const DensePath chain = moveChain(g, a, b); !chain.cost.empty()) return chain.cost.back();
    return uniformCost(g, a, b) * euclidean(a, b);
  }
  // Also a diagonal neighbour on a 4-connected grid: an any-angle segment.
  return lineOfSight(g, a, b) ? euclidean(a, b) : 0.0;
}

DensePath densePath(const Grid& g, const std::vector<Cell>& path) {
  DensePath out;
  if (path.empty()) return out;
  out.cells.push_back(path.front());
  out.cost.push_back(0.0);
  for (size_t i = 1; i < path.size(); ++i) {
    const Point a = g.point(path[i - 1]), b = g.point(path[i]);
    const double base = out.cost.back();
    if (const double c = moveCost(g, a, b); c > 0) {
      out.cells.push_back(path[i]);
      out.cost.push_back(base + c);
      continue;
    }
    if (!g.unitCosts()) {
      if (const DensePath chain = moveChain(g, a, b); !chain.cost.empty()) {
        for (size_t k = 0; k < chain.cells.size(); ++k) {
          out.cells.push_back(chain.cells[k]);
          out.cost.push_back(base + chain.cost[k]);
        }
        continue;
      }
    }
    const double scale = g.unitCosts() ? 1.0 : std::max(1, uniformCost(g, a, b));
    const std::vector<Point> walk = segmentWalk(g, a, b);
    for (size_t k = 1; k < walk.size(); ++k) {
      out.cells.push_back(g.index(walk[k]));
      out.cost.push_back(base + scale * euclidean(a, walk[k]));
    }
  }
  return out;
}

}  // namespace replan
