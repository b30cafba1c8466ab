// Depth-First Search: it finds a path whenever one exists (the oracle says
// when), generates every cell at most once, and is not optimal: committing to
// the deepest branch makes its paths on open grids far longer than the shortest.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

std::unique_ptr<Planner> makeDfs() {
  std::unique_ptr<Planner> p = makePlanner("dfs");
  REQUIRE(p != nullptr);
  return p;
}

int reachableCells(const Grid& g, Point s) {
  int n = 0;
  for (double d : oracle::distancesFrom(g, s)) n += !std::isinf(d);
  return n;
}

}  // namespace

TEST_CASE("dfs reaches the goal exactly when it is reachable, along a valid path") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(600), 4101, {1, 40, 0.0, 0.45});
  auto dfs = makeDfs();
  int reached = 0, unreachable = 0;
  for (const auto& w : worlds) {
    INFO(w.grid.width() << "x" << w.grid.height() << " " << int(w.grid.connectivity()) << "-connected, start ("
                        << w.start.x << "," << w.start.y << ") goal (" << w.goal.x << "," << w.goal.y << ")");
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    dfs->reset({&w.grid, w.start, w.goal, {}});
    const Status s = dfs->run();
    // A cell is generated once: at most every cell the start reaches, and
    // each generated cell expanded at most once.
    const int reachable = reachableCells(w.grid, w.start);
    REQUIRE(dfs->stats().generated <= static_cast<uint64_t>(reachable));
    REQUIRE(dfs->stats().expanded <= dfs->stats().generated);
    if (std::isinf(optimal)) {
      ++unreachable;
      REQUIRE(s == Status::NoPath);
      REQUIRE(dfs->path().empty());
      // Proving it took the whole reachable region.
      REQUIRE(dfs->stats().expanded == static_cast<uint64_t>(reachable));
      continue;
    }
    ++reached;
    REQUIRE(s == Status::Found);
    double cost = 0;
    REQUIRE(oracle::validPath(w.grid, dfs->path(), w.start, w.goal, &cost));
    REQUIRE(dfs->pathCost() == Approx(cost).margin(1e-9));
    REQUIRE(cost >= optimal - 1e-9);
  }
  REQUIRE(reached > static_cast<int>(worlds.size()) / 3);
  REQUIRE(unreachable > static_cast<int>(worlds.size()) / 20);
}

TEST_CASE("dfs is not optimal: on open grids its path is often far longer than the shortest") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(300), 4102, {10, 40, 0.0, 0.1});
  auto dfs = makeDfs();
  int considered = 0, muchLonger = 0;
  double worst = 1;
  for (const auto& w : worlds) {
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    if (std::isinf(optimal) || optimal < 5) continue;
    dfs->reset({&w.grid, w.start, w.goal, {}});
    REQUIRE(dfs->run() == Status::Found);
    ++considered;
    const double ratio = dfs->pathCost() / optimal;
    muchLonger += ratio > 1.5;
    worst = std::max(worst, ratio);
  }
  INFO(muchLonger << " of " << considered << " paths cost more than 1.5 x the shortest; worst ratio " << worst);
  REQUIRE(considered > static_cast<int>(worlds.size()) / 2);
  REQUIRE(muchLonger * 3 > considered);
  REQUIRE(worst > 5);
}

TEST_CASE("dfs dives along the first direction of the neighbour order") {
  // An empty 4-connected 9x9 grid, start in the middle, goal in the bottom-left
  // corner. Up is tried first and each cell's neighbours are pushed in reverse
  // order, so the dive goes up to the border before anything else.
  const Grid g(9, 9, Connectivity::Four);
  auto dfs = makeDfs();
  dfs->reset({&g, {4, 4}, {0, 8}, {}});
  for (int k = 0; k < 5; ++k) dfs->step();  // (4,4), (4,3), (4,2), (4,1), (4,0)
  for (int y = 0; y <= 4; ++y) CHECK((dfs->cellView(g.index(4, y)).flags & kClosed) != 0);
  CHECK((dfs->cellView(g.index(3, 4)).flags & kClosed) == 0);  // left of the start: generated, not expanded
  CHECK((dfs->cellView(g.index(3, 4)).flags & kOpen) != 0);
  REQUIRE(dfs->run() == Status::Found);
  CHECK(dfs->pathCost() >= 2 * oracle::shortestCost(g, {4, 4}, {0, 8}));
}
