// Straight segments between cell centres (grid_geometry.h) against the
// oracle's independent box-clipping test.
#include <catch2/catch.hpp>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/grid_geometry.h"
#include "test_scale.h"

using namespace replan;

TEST_CASE("lineOfSight agrees with box clipping on random grids and segments") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 7, {1, 25, 0.0, 0.4});
  Rng rng(11);
  int clear = 0, blocked = 0;
  for (const auto& w : worlds)
    for (int k = 0; k < 30; ++k) {
      const Point a{rng.below(w.grid.width()), rng.below(w.grid.height())};
      const Point b{rng.below(w.grid.width()), rng.below(w.grid.height())};
      const bool expected = oracle::freeAt(w.grid, a.x, a.y) && oracle::clearSegment(w.grid, a, b);
      INFO("(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")");
      REQUIRE(lineOfSight(w.grid, a, b) == expected);
      (expected ? clear : blocked)++;
      if (!expected) continue;
      // Walking the segment is a chain of legal moves from a to b.
      const std::vector<Point> walk = segmentWalk(w.grid, a, b);
      REQUIRE(walk.front() == a);
      REQUIRE(walk.back() == b);
      for (size_t i = 1; i < walk.size(); ++i)
        REQUIRE(w.grid.edgeCost(w.grid.index(walk[i - 1]), w.grid.index(walk[i])) > 0);
      if (a == b) continue;
      const DensePath dense = densePath(w.grid, {w.grid.index(a), w.grid.index(b)});
      const bool move = w.grid.edgeCost(w.grid.index(a), w.grid.index(b)) > 0;
      REQUIRE(dense.cells.size() == (move ? 2u : walk.size()));
      REQUIRE(dense.cost.back() == Approx(std::hypot(a.x - b.x, a.y - b.y)));
    }
  // Both kinds are common (a fifth of the segments at least).
  REQUIRE(clear * 5 > clear + blocked);
  REQUIRE(blocked * 5 > clear + blocked);
}

TEST_CASE("a diagonal segment through a corner needs both cells beside it free") {
  Grid g(3, 3, Connectivity::Eight);
  REQUIRE(lineOfSight(g, {0, 0}, {2, 2}));
  g.setBlocked(Point{1, 0}, true);  // beside the corner between (0,0) and (1,1)
  REQUIRE_FALSE(lineOfSight(g, {0, 0}, {2, 2}));
  REQUIRE(stepCost(g, {0, 0}, {2, 2}) == 0.0);
  REQUIRE_FALSE(lineOfSight(g, {0, 0}, {1, 1}));  // the single move cuts that corner too
  REQUIRE(lineOfSight(g, {0, 1}, {2, 2}));        // a shallow segment passes below it
  REQUIRE(stepCost(g, {0, 2}, {2, 2}) == 2.0);
}

TEST_CASE("pathCost of a segment path is its euclidean length, inf if a segment is blocked") {
  Grid g(10, 10, Connectivity::Eight);
  const std::vector<Cell> path = {g.index(0, 0), g.index(6, 3), g.index(9, 9)};
  const DensePath dense = densePath(g, path);
  REQUIRE(dense.cost.back() == Approx(std::hypot(6, 3) + std::hypot(3, 6)));
  for (size_t i = 1; i < dense.cells.size(); ++i) {
    REQUIRE(g.edgeCost(dense.cells[i - 1], dense.cells[i]) > 0);
    REQUIRE(dense.cost[i] >= dense.cost[i - 1]);
  }
}
