#include "replan/render/plan_line.h"

#include <cstddef>

namespace replan::render {
namespace {

// Squared distance from c's centre to the segment a-b (cell units).
double distance2(Point a, Point b, Point c) {
  const double dx = b.x - a.x, dy = b.y - a.y, px = c.x - a.x, py = c.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? (px * dx + py * dy) / len2 : 0.0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const double ex = px - t * dx, ey = py - t * dy;
  return ex * ex + ey * ey;
}

}  // namespace

std::vector<Cell> planPolyline(int width, std::span<const Cell> plan, std::span<const Cell> path) {
  const std::vector<Cell> dense(plan.begin(), plan.end());
  if (plan.size() < 2 || path.size() < 2 || width <= 0 || plan.back() != path.back()) return dense;
  auto point = [width](Cell c) { return Point{c % width, c / width}; };
  // Match path's waypoints into plan from the end (the plan is a suffix of
  // the walk: the agent may be part way along a segment).
  std::vector<size_t> at;  // plan index of path[k], for k = path.size() - 1 down
  size_t k = path.size();
  for (size_t i = plan.size(); i-- > 0 && k > 0;)
    if (plan[i] == path[k - 1]) {
      at.push_back(i);
      --k;
    }
  // k = how many of path's waypoints lie behind the agent; the first unmatched
  // one is where the segment the agent is on began.
  if (k == 0 && at.back() != 0) return dense;  // the whole path matched but the plan starts before it
  constexpr double kTolerance2 = 0.75 * 0.75;   // a walked cell touches the line (half-diagonal 0.707)
  std::vector<Cell> out{plan.front()};
  size_t from = 0;  // plan index the current segment's check starts at
  Point segStart = k > 0 ? point(path[k - 1]) : point(plan.front());
  for (size_t m = at.size(); m-- > 0;) {
    const size_t to = at[m];
    const Point segEnd = point(plan[to]);
    for (size_t i = from; i <= to; ++i)
      if (distance2(segStart, segEnd, point(plan[i])) > kTolerance2) return dense;
    if (to != 0) out.push_back(plan[to]);
    from = to;
    segStart = segEnd;
  }
  return out;
}

}  // namespace replan::render
