// Theta*: any-angle paths that are valid (oracle::validSegmentPath), never
// shorter than the straight line and never longer than the grid's shortest
// path (the oracle's octile or 4-connected optimum), on random grids and on
// the MovingAI scenarios in assets/maps; often shorter than the grid optimum
// on open grids. Its fast line-of-sight test agrees with replan::lineOfSight.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

// The engine-side line of sight is internal to core (no public header): it is
// checked here against the public replan::lineOfSight, which it must equal.
#include "../core/src/planners/theta_star_sight.h"
#include "oracle.h"
#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/grid_geometry.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

std::unique_ptr<Planner> makeTheta() {
  std::unique_ptr<Planner> p = makePlanner("theta-star");
  REQUIRE(p != nullptr);
  return p;
}

double straight(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string describe(const Grid& g, Point s, Point t) {
  return std::to_string(g.width()) + "x" + std::to_string(g.height()) + " " + std::to_string(int(g.connectivity())) +
         "-connected, start (" + std::to_string(s.x) + "," + std::to_string(s.y) + ") goal (" + std::to_string(t.x) +
         "," + std::to_string(t.y) + ")";
}

// The engine's padded copy of g: 1 = free, a blocked border one cell wide.
std::vector<uint8_t> padded(const Grid& g) {
  const int stride = g.width() + 2;
  std::vector<uint8_t> out(static_cast<size_t>(stride) * static_cast<size_t>(g.height() + 2), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) out[static_cast<size_t>((y + 1) * stride + x + 1)] = !g.blocked(x, y);
  return out;
}

bool fastSight(const Grid& g, const std::vector<uint8_t>& free, Point a, Point b) {
  return search::paddedLineOfSight(free.data(), g.width() + 2, a.x + 1, a.y + 1, b.x + 1, b.y + 1);
}

// What Theta* promises on one problem whose grid optimum is `optimal`;
// returns the path's cost (inf if none).
double checkProblem(Planner& theta, const Grid& g, Point s, Point t, double optimal) {
  INFO(describe(g, s, t));
  theta.reset({&g, s, t, {}});
  const Status st = theta.run();
  if (std::isinf(optimal)) {
    REQUIRE(st == Status::NoPath);
    REQUIRE(theta.path().empty());
    return kInf;
  }
  REQUIRE(st == Status::Found);
  double cost = 0;
  REQUIRE(oracle::validSegmentPath(g, theta.path(), s, t, &cost));
  REQUIRE(theta.pathCost() == Approx(cost).margin(1e-9));
  REQUIRE(cost >= straight(s, t) - 1e-9);
  REQUIRE(cost <= optimal + 1e-6);
  return cost;
}

}  // namespace

TEST_CASE("theta-star: the padded-grid line of sight is replan::lineOfSight") {
  // Every pair of cells on small grids, then random pairs on larger ones.
  int clear = 0, blocked = 0;
  const auto small = test_worlds::randomWorlds(test_scale::scaled(60), 6301, {1, 9, 0.0, 0.5});
  for (const auto& w : small) {
    const std::vector<uint8_t> free = padded(w.grid);
    for (Cell a = 0; a < w.grid.cellCount(); ++a)
      for (Cell b = 0; b < w.grid.cellCount(); ++b) {
        const Point pa = w.grid.point(a), pb = w.grid.point(b);
        INFO("(" << pa.x << "," << pa.y << ") -> (" << pb.x << "," << pb.y << ")");
        const bool expected = lineOfSight(w.grid, pa, pb);
        REQUIRE(fastSight(w.grid, free, pa, pb) == expected);
        (expected ? clear : blocked)++;
      }
  }
  const auto large = test_worlds::randomWorlds(test_scale::scaled(60), 6302, {20, 200, 0.0, 0.3});
  Rng rng(6303);
  for (const auto& w : large) {
    const std::vector<uint8_t> free = padded(w.grid);
    for (int k = 0; k < 200; ++k) {
      const Point pa{rng.below(w.grid.width()), rng.below(w.grid.height())};
      const Point pb{rng.below(w.grid.width()), rng.below(w.grid.height())};
      INFO("(" << pa.x << "," << pa.y << ") -> (" << pb.x << "," << pb.y << ")");
      const bool expected = lineOfSight(w.grid, pa, pb);
      REQUIRE(fastSight(w.grid, free, pa, pb) == expected);
      (expected ? clear : blocked)++;
    }
  }
  // Both answers are common: about 130 clear and 390 blocked pairs per grid.
  const int grids = static_cast<int>(small.size() + large.size());
  REQUIRE(clear > 40 * grids);
  REQUIRE(blocked > 100 * grids);
}

TEST_CASE("theta-star: a segment through a corner needs both cells beside it free") {
  Grid g(3, 3, Connectivity::Eight);
  g.setBlocked(Point{1, 0}, true);
  const std::vector<uint8_t> free = padded(g);
  CHECK_FALSE(fastSight(g, free, {0, 0}, {2, 2}));  // passes exactly through the corner of (1,0)
  CHECK_FALSE(fastSight(g, free, {0, 0}, {1, 1}));
  CHECK(fastSight(g, free, {0, 1}, {2, 2}));  // passes below it
  CHECK_FALSE(fastSight(g, free, {0, 2}, {2, 0}));  // the other diagonal passes the corner of (1,0) and (2,1)
  CHECK(fastSight(g, free, {0, 2}, {2, 2}));        // along the bottom row
}

TEST_CASE("theta-star: valid any-angle paths between the straight line and the grid optimum on random grids") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(800), 6304, {1, 50, 0.0, 0.45});
  auto theta = makeTheta();
  int found = 0, unreachable = 0;
  for (const auto& w : worlds) {
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    (std::isinf(checkProblem(*theta, w.grid, w.start, w.goal, optimal)) ? unreachable : found)++;
  }
  REQUIRE(found > static_cast<int>(worlds.size()) / 2);
  REQUIRE(unreachable * 40 > static_cast<int>(worlds.size()));
}

TEST_CASE("theta-star: every expanded cell has g between the straight line and its grid distance") {
  // The invariant behind the cost bound (theta_star.cpp), checked per cell.
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(300), 6305, {2, 40, 0.0, 0.4});
  auto theta = makeTheta();
  uint64_t checked = 0;
  for (const auto& w : worlds) {
    INFO(describe(w.grid, w.start, w.goal));
    theta->reset({&w.grid, w.start, w.goal, {}});
    theta->run();
    const std::vector<double> dist = oracle::distancesFrom(w.grid, w.start);
    for (Cell c = 0; c < w.grid.cellCount(); ++c) {
      const CellView v = theta->cellView(c);
      if (!(v.flags & kClosed)) continue;
      INFO("cell (" << w.grid.point(c).x << "," << w.grid.point(c).y << ")");
      REQUIRE(v.g <= dist[static_cast<size_t>(c)] + 1e-6);
      REQUIRE(v.g >= straight(w.start, w.grid.point(c)) - 1e-6);
      ++checked;
    }
  }
  REQUIRE(checked > 20 * worlds.size());
}

TEST_CASE("theta-star: valid paths no longer than the octile optimum on the MovingAI scenarios") {
  auto theta = makeTheta();
  for (const char* name : {"ost003d", "den520d", "brc202d"}) {
    const std::string base = std::string(REPLAN_ASSETS_DIR) + "/maps/" + name + ".map";
    const Grid g = loadMap(base);
    const std::vector<ScenarioEntry> scen = loadScenario(base + ".scen", &g);
    REQUIRE(scen.size() >= 100);
    int shorter = 0;
    for (const ScenarioEntry& e : scen) {
      INFO(name << " line " << e.line);
      const double cost = checkProblem(*theta, g, e.start, e.goal, e.optimal);
      shorter += cost < e.optimal - 1e-6;
    }
    INFO(name << ": " << shorter << " of " << scen.size() << " shorter than the octile optimum");
    CHECK(shorter * 2 > static_cast<int>(scen.size()));
  }
}

TEST_CASE("theta-star: shorter than the octile optimum on most open 8-connected problems") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(400), 6306, {10, 60, 0.0, 0.15});
  auto theta = makeTheta();
  int considered = 0, shorter = 0;
  for (const auto& w : worlds) {
    if (w.grid.connectivity() != Connectivity::Eight) continue;
    const int dx = std::abs(w.start.x - w.goal.x), dy = std::abs(w.start.y - w.goal.y);
    if (dx == 0 || dy == 0 || dx == dy) continue;  // along one of the 8 directions: nothing to gain
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    if (std::isinf(optimal)) continue;
    ++considered;
    shorter += checkProblem(*theta, w.grid, w.start, w.goal, optimal) < optimal - 1e-6;
  }
  INFO(shorter << " of " << considered << " shorter than the octile optimum");
  REQUIRE(considered * 4 > static_cast<int>(worlds.size()));
  CHECK(shorter * 4 > considered * 3);
}

TEST_CASE("theta-star: the heuristic is euclidean whatever the options say") {
  const Grid g(12, 9, Connectivity::Eight);
  const Point s{1, 1}, t{10, 6};
  auto plain = makeTheta();
  plain->reset({&g, s, t, {}});
  plain->run();
  for (Heuristic h : {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Zero}) {
    INFO(heuristicName(h));
    SearchOptions o;
    o.heuristic = h;
    auto theta = makeTheta();
    theta->reset({&g, s, t, o});
    REQUIRE(theta->run() == Status::Found);
    CHECK(theta->path() == plain->path());
    CHECK(theta->stats() == plain->stats());
    for (Cell c = 0; c < g.cellCount(); ++c)
      REQUIRE(theta->cellView(c).h == Approx(straight(g.point(c), t)).margin(1e-6));
  }
  // On an empty grid the path is the straight line.
  CHECK(plain->path() == std::vector<Cell>{g.index(s), g.index(t)});
  CHECK(plain->pathCost() == Approx(straight(s, t)));
}

TEST_CASE("theta-star: on a 4-connected grid segments may run diagonally, and the walk takes side cells") {
  // Segments are the same on both connectivities (grid_geometry.h); walking a
  // diagonal one on a 4-connected grid passes a free cell beside each corner.
  const Grid g(7, 7, Connectivity::Four);
  auto theta = makeTheta();
  theta->reset({&g, {0, 0}, {6, 6}, {}});
  REQUIRE(theta->run() == Status::Found);
  CHECK(theta->path() == std::vector<Cell>{g.index(0, 0), g.index(6, 6)});
  CHECK(theta->pathCost() == Approx(6 * kSqrt2));
  const DensePath walk = densePath(g, theta->path());
  CHECK(walk.cells.size() == 13);
  for (size_t i = 1; i < walk.cells.size(); ++i) REQUIRE(g.edgeCost(walk.cells[i - 1], walk.cells[i]) == 1.0);
}
