// The sensor's work is bounded by the map: a sensing looks at its square
// clipped to the grid, counted by Navigator::cellsLookedAt() (not timed).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

#include "random_worlds.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

// Cells of the (2r+1)^2 square around p inside a w x h grid.
uint64_t clippedSquare(Point p, int r, int w, int h) {
  const int64_t x0 = std::max<int64_t>(0, int64_t{p.x} - r), x1 = std::min<int64_t>(w - 1, int64_t{p.x} + r);
  const int64_t y0 = std::max<int64_t>(0, int64_t{p.y} - r), y1 = std::min<int64_t>(h - 1, int64_t{p.y} + r);
  return static_cast<uint64_t>((x1 - x0 + 1) * (y1 - y0 + 1));
}

}  // namespace

TEST_CASE("a sensor radius far beyond the map looks at each cell once per sensing") {
  const Grid open(100, 100, Connectivity::Eight);
  std::unique_ptr<Planner> planner = makePlanner("dstar-lite");
  NavigatorOptions options;
  options.sensorRadius = 8192;  // (2R+1)^2 = 268,468,225 cells per sensing if not clipped
  Navigator nav(open, {50, 50}, {99, 99}, *planner, {}, options);
  CHECK(nav.cellsLookedAt() == 10'000);  // the first sensing, around the start
  CHECK(std::count(nav.sensedMask().begin(), nav.sensedMask().end(), 1) == 10'000);
  const NavigationResult r = nav.run();
  REQUIRE(r.reached);
  // One whole-map look per sensing, at most one sensing per move plus the first.
  CHECK(nav.cellsLookedAt() % 10'000 == 0);
  CHECK(nav.cellsLookedAt() >= 10'000 * (r.moves + 1));
  CHECK(nav.cellsLookedAt() <= 10'000 * (2 * r.moves + 1));
}

TEST_CASE("the first sensing looks at exactly the sensor square clipped to the grid") {
  std::unique_ptr<Planner> planner = makePlanner("astar");
  SECTION("fixed cases") {
    const Grid g(100, 60, Connectivity::Eight);
    struct Case {
      Point at;
      int r;
      uint64_t looks;
    };
    for (const Case& c : {Case{{50, 30}, 3, 49}, Case{{0, 0}, 3, 16}, Case{{99, 59}, 1, 4}, Case{{0, 30}, 2, 15},
                          Case{{50, 30}, 1 << 30, 6000}, Case{{99, 0}, 2147483647, 6000}}) {
      NavigatorOptions options;
      options.sensorRadius = c.r;
      Navigator nav(g, c.at, {50, 31}, *planner, {}, options);
      INFO("at " << c.at.x << "," << c.at.y << " r " << c.r);
      CHECK(nav.cellsLookedAt() == c.looks);
    }
    // Radius 1 on a 4-connected grid: the cell and its neighbours inside the grid.
    const Grid four(10, 10, Connectivity::Four);
    Navigator corner(four, {0, 0}, {5, 5}, *planner, {}, {});
    CHECK(corner.cellsLookedAt() == 3);
    Navigator middle(four, {4, 4}, {5, 5}, *planner, {}, {});
    CHECK(middle.cellsLookedAt() == 5);
  }
  SECTION("random grids, positions and radii") {
    const auto worlds = test_worlds::randomWorlds(test_scale::scaled(300), 77, {1, 40, 0.0, 0.3});
    Rng rng(5);
    for (const auto& w : worlds) {
      NavigatorOptions options;
      options.sensorRadius = 2 + rng.below(60);  // radius 1 on a 4-connected grid is the cross, not the square
      Navigator nav(w.grid, w.start, w.goal, *planner, {}, options);
      INFO(w.grid.width() << "x" << w.grid.height() << " at " << w.start.x << "," << w.start.y << " r "
                          << options.sensorRadius);
      CHECK(nav.cellsLookedAt() == clippedSquare(w.start, options.sensorRadius, w.grid.width(), w.grid.height()));
    }
  }
}
