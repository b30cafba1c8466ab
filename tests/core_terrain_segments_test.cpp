// Jump Point Search and Theta* on weighted terrain, against the independent
// weighted Dijkstra and segment rule of support/terrain_oracle.h: JPS's jumps
// stop where costs change and stay optimal on terrain made of regions (where
// jumps matter), Theta*'s segments cross cells of one cost only, cost c x
// their length, and never make a path dearer than the weighted grid optimum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/grid_geometry.h"
#include "replan/registry.h"
#include "terrain_oracle.h"
#include "test_scale.h"

using namespace replan;

namespace {

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Terrain of regions: a background cost and rectangles of other costs (with
// a chance of a cost-1 road across), so most cells are uniform and jumps are long.
void paintRegions(Grid& g, Rng& rng) {
  const int top = rng.below(3) == 0 ? 255 : 9;
  const uint8_t background = static_cast<uint8_t>(1 + rng.below(std::min(top, 5)));
  std::vector<uint8_t> cost(static_cast<size_t>(g.cellCount()), background);
  const int rects = rng.below(8);
  for (int r = 0; r < rects; ++r) {
    const int w = 1 + rng.below(std::max(1, g.width() / 2)), h = 1 + rng.below(std::max(1, g.height() / 2));
    const int x0 = rng.below(g.width()), y0 = rng.below(g.height());
    const uint8_t c = static_cast<uint8_t>(1 + rng.below(top));
    for (int y = y0; y < std::min(g.height(), y0 + h); ++y)
      for (int x = x0; x < std::min(g.width(), x0 + w); ++x) cost[static_cast<size_t>(g.index(x, y))] = c;
  }
  if (rng.below(3) == 0) {
    const int row = rng.below(g.height());
    for (int x = 0; x < g.width(); ++x) cost[static_cast<size_t>(g.index(x, row))] = 1;
  }
  for (Cell c = 0; c < g.cellCount(); ++c)
    if (!g.blocked(c)) g.setCost(c, cost[static_cast<size_t>(c)]);
}

std::vector<test_worlds::World> regionWorlds(int count, uint64_t seed, test_worlds::Shape shape, bool eightOnly) {
  std::vector<test_worlds::World> out;
  Rng rng(seed ^ 0x5eed);
  for (auto& w : test_worlds::randomWorlds(eightOnly ? 2 * count : count, seed, shape)) {
    if (eightOnly && w.grid.connectivity() != Connectivity::Eight) continue;
    paintRegions(w.grid, rng);
    out.push_back(std::move(w));
  }
  return out;
}

// The search's own cost of the path's end (its integers decoded), and the oracle's.
void checkOptimal(const Planner& p, const Grid& g, Point s, Point t) {
  const double want = terrain_oracle::shortestCost(g, s, t);
  INFO(p.id() << " " << g.width() << "x" << g.height() << " minCost " << g.minCost() << " (" << s.x << "," << s.y
              << ") -> (" << t.x << "," << t.y << ")");
  if (std::isinf(want)) {
    REQUIRE(p.status() == Status::NoPath);
    return;
  }
  REQUIRE(p.status() == Status::Found);
  double cost = -1;
  REQUIRE(terrain_oracle::validSegmentPath(g, p.path(), s, t, &cost));
  REQUIRE(near(cost, want));
  REQUIRE(near(p.pathCost(), want));
  REQUIRE(near(p.cellView(g.index(t)).g, want));
}

}  // namespace

TEST_CASE("the oracle's segment cells are the cells the wall test walks") {
  Rng rng(5);
  for (int i = 0; i < test_scale::scaled(2000); ++i) {
    const Point a{rng.below(12), rng.below(12)}, b{rng.below(12), rng.below(12)};
    std::set<std::pair<int, int>> walked, boxed;
    for (Point p : segmentSupercover(a, b)) walked.insert({p.x, p.y});
    for (Point p : terrain_oracle::segmentCells(a, b)) boxed.insert({p.x, p.y});
    INFO("(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")");
    REQUIRE(walked == boxed);
  }
}

TEST_CASE("jps on terrain of regions is optimal and costs exactly what A* does") {
  const auto worlds = regionWorlds(test_scale::scaled(500), 8128, {2, 48, 0.0, 0.3}, true);
  REQUIRE(worlds.size() > 100);
  for (const auto& w : worlds) {
    auto jps = makePlanner("jps"), astar = makePlanner("astar");
    jps->reset({&w.grid, w.start, w.goal, {}});
    astar->reset({&w.grid, w.start, w.goal, {}});
    jps->run();
    astar->run();
    checkOptimal(*jps, w.grid, w.start, w.goal);
    if (jps->status() == Status::Found)  // the same integers: equal to the last bit
      REQUIRE(jps->cellView(w.grid.index(w.goal)).g == astar->cellView(w.grid.index(w.goal)).g);
  }
}

TEST_CASE("jps on noisy terrain (few uniform cells) and with every admissible heuristic stays optimal") {
  Rng rng(99);
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(400), 4711, {2, 32, 0.0, 0.3});
  for (const auto& w0 : worlds) {
    if (w0.grid.connectivity() != Connectivity::Eight) continue;
    Grid g = w0.grid;
    const double share = rng.uniform();
    for (Cell c = 0; c < g.cellCount(); ++c)
      if (!g.blocked(c) && rng.uniform() < share) g.setCost(c, static_cast<uint8_t>(1 + rng.below(4)));
    for (Heuristic h : {Heuristic::Octile, Heuristic::Euclidean, Heuristic::Chebyshev, Heuristic::Zero}) {
      SearchOptions o;
      o.heuristic = h;
      auto p = makePlanner("jps");
      p->reset({&g, w0.start, w0.goal, o});
      p->run();
      checkOptimal(*p, g, w0.start, w0.goal);
    }
  }
}

TEST_CASE("jps still jumps on terrain: large regions of one cost take far fewer expansions than A*") {
  Grid g(96, 96, Connectivity::Eight);
  for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 3);
  for (int y = 30; y < 60; ++y)
    for (int x = 20; x < 50; ++x) g.setCost(Point{x, y}, 7);  // a dear block in the way
  for (int y = 10; y < 90; ++y) g.setBlocked(Point{70, y}, true);
  const Point s{2, 50}, t{93, 40};
  auto jps = makePlanner("jps"), astar = makePlanner("astar");
  jps->reset({&g, s, t, {}});
  astar->reset({&g, s, t, {}});
  jps->run();
  astar->run();
  checkOptimal(*jps, g, s, t);
  REQUIRE(jps->stats().expanded * 10 < astar->stats().expanded);
}

TEST_CASE("jps keeps its stops in step with cost changes, terrain coming and going, and reset on new costs") {
  Rng rng(17);
  for (const auto& w0 : regionWorlds(test_scale::scaled(80), 606, {4, 40, 0.0, 0.25}, true)) {
    Grid g = w0.grid;
    auto p = makePlanner("jps");
    p->reset({&g, w0.start, w0.goal, {}});
    p->run();
    checkOptimal(*p, g, w0.start, w0.goal);
    for (int round = 0; round < 6; ++round) {
      std::vector<Cell> changed;
      if (round == 3) {  // back to unit costs, then terrain again
        g = terrain_oracle::withFreeCost(g, 1);
        for (Cell c = 0; c < g.cellCount(); ++c) changed.push_back(c);
        REQUIRE(g.unitCosts());
      } else {
        for (int k = 0, n = 1 + rng.below(12); k < n; ++k) {
          const Cell c = rng.below(g.cellCount());
          if (c == g.index(w0.start) || c == g.index(w0.goal)) continue;
          const int r = rng.below(8);
          g.setCost(c, static_cast<uint8_t>(r == 0 ? 0 : 1 + rng.below(9)));
          changed.push_back(c);
        }
      }
      p->cellsChanged(changed);
      p->replan();
      p->run();
      checkOptimal(*p, g, w0.start, w0.goal);
    }
    // The same walls, other costs: reset() must not keep the old copy.
    for (Cell c = 0; c < g.cellCount(); ++c)
      if (!g.blocked(c)) g.setCost(c, static_cast<uint8_t>(1 + (c * 7) % 5));
    p->reset({&g, w0.start, w0.goal, {}});
    p->run();
    checkOptimal(*p, g, w0.start, w0.goal);
  }
}

TEST_CASE("theta-star on terrain: segments over cells of one cost, priced c x length, never above the grid optimum") {
  const auto worlds = regionWorlds(test_scale::scaled(400), 271, {2, 40, 0.0, 0.3}, false);
  int cheaper = 0;
  for (const auto& w : worlds) {
    auto p = makePlanner("theta-star");
    p->reset({&w.grid, w.start, w.goal, {}});
    p->run();
    const double want = terrain_oracle::shortestCost(w.grid, w.start, w.goal);
    INFO(w.grid.width() << "x" << w.grid.height() << " conn " << int(w.grid.connectivity()));
    if (std::isinf(want)) {
      REQUIRE(p->status() == Status::NoPath);
      continue;
    }
    REQUIRE(p->status() == Status::Found);
    const std::vector<Cell> path = p->path();
    double cost = -1;
    REQUIRE(terrain_oracle::validSegmentPath(w.grid, path, w.start, w.goal, &cost));
    for (size_t i = 1; i < path.size(); ++i) {  // every segment: one cost over the cells the wall test looks at
      const Point a = w.grid.point(path[i - 1]), b = w.grid.point(path[i]);
      if (adjacent(a, b) && w.grid.edgeCost(path[i - 1], path[i]) > 0) continue;  // a grid move
      for (Point q : terrain_oracle::segmentCells(a, b)) REQUIRE(w.grid.cost(q) == w.grid.cost(a));
    }
    REQUIRE(near(p->pathCost(), cost));
    REQUIRE(p->cellView(path.back()).g == Approx(cost).epsilon(1e-9));  // the search's own price
    REQUIRE(cost <= want * (1 + 1e-9));
    if (cost < want - 1e-6) ++cheaper;
  }
  REQUIRE(cheaper * 4 > static_cast<int>(worlds.size()));  // straight lines pay off on terrain too
}

TEST_CASE("theta-star on a grid of one cost k: the unit-cost path, k times its cost") {
  for (const auto& w : test_worlds::randomWorlds(test_scale::scaled(150), 12, {2, 30, 0.0, 0.3})) {
    const Grid heavy = terrain_oracle::withFreeCost(w.grid, 4);
    auto unit = makePlanner("theta-star"), weighted = makePlanner("theta-star");
    unit->reset({&w.grid, w.start, w.goal, {}});
    weighted->reset({&heavy, w.start, w.goal, {}});
    unit->run();
    weighted->run();
    REQUIRE(unit->status() == weighted->status());
    if (unit->status() != Status::Found) continue;
    REQUIRE(weighted->path() == unit->path());
    REQUIRE(weighted->pathCost() == Approx(4 * unit->pathCost()));
  }
}

TEST_CASE("theta-star takes a straight cheap road and keeps to grid edges where costs differ") {
  Grid g(12, 5, Connectivity::Eight);
  for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 9);
  for (int x = 0; x < 12; ++x) g.setCost(Point{x, 4}, 1);  // a road along the bottom row
  auto p = makePlanner("theta-star");
  p->reset({&g, {0, 4}, {11, 4}, {}});
  p->run();
  REQUIRE(p->path() == std::vector<Cell>{g.index(0, 4), g.index(11, 4)});  // one segment along the road
  REQUIRE(p->pathCost() == Approx(11));
  // From above the road: no segment may cross from cost 9 into the road.
  p->reset({&g, {0, 0}, {11, 4}, {}});
  p->run();
  double cost = -1;
  REQUIRE(terrain_oracle::validSegmentPath(g, p->path(), {0, 0}, {11, 4}, &cost));
  REQUIRE(cost <= terrain_oracle::shortestCost(g, {0, 0}, {11, 4}) + 1e-9);
  REQUIRE(near(p->pathCost(), cost));
}
