// Bidirectional BFS and Bidirectional A* (core/src/planners/bidirectional.h):
// costs against the oracle and the MovingAI scenarios, fewest moves for BFS,
// the two frontiers and their flags, the meeting cell, step() against run().
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

struct Case {
  Grid grid;
  Point start, goal;
  double optimal;  // oracle cost, inf if unreachable
};

// The recipe of core_search_oracle_test: grids from 1x1 to 60x60, densities
// 0..0.45, 4- and 8-connected alternating; every 12th query has start == goal.
std::vector<Case> oracleCases() {
  std::vector<Case> cases;
  Rng rng(20240611);
  const int count = test_scale::scaled(1200);
  for (int i = 0; i < count; ++i) {
    const int w = 1 + rng.below(i < 100 ? 4 : 60), h = 1 + rng.below(i < 100 ? 4 : 60);
    const double density = 0.45 * rng.uniform();
    const Connectivity conn = i % 2 == 0 ? Connectivity::Four : Connectivity::Eight;
    Case c{randomGrid(w, h, density, 1000 + static_cast<uint64_t>(i), conn), {}, {}, 0};
    c.start = {rng.below(w), rng.below(h)};
    c.goal = i % 12 == 0 ? c.start : Point{rng.below(w), rng.below(h)};
    c.grid.setBlocked(c.start, false);
    c.grid.setBlocked(c.goal, false);
    c.optimal = oracle::shortestCost(c.grid, c.start, c.goal);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::unique_ptr<Planner> make(const std::string& id, bool events = false) {
  std::unique_ptr<Planner> p = makePlanner(id);
  REQUIRE(p != nullptr);
  p->setRecordEvents(events);
  return p;
}

std::string describe(const Case& c) {
  return std::to_string(c.grid.width()) + "x" + std::to_string(c.grid.height()) + " " +
         (c.grid.connectivity() == Connectivity::Four ? "4" : "8") + "-connected, start (" +
         std::to_string(c.start.x) + "," + std::to_string(c.start.y) + ") goal (" + std::to_string(c.goal.x) + "," +
         std::to_string(c.goal.y) + ")";
}

// A 40x30 8-connected world with 20% obstacles, corner to corner, reachable.
struct Corners {
  Grid grid = randomGrid(40, 30, 0.2, 4711, Connectivity::Eight);
  Point start{0, 0}, goal{39, 29};
  Corners() {
    grid.setBlocked(start, false);
    grid.setBlocked(goal, false);
  }
};

}  // namespace

TEST_CASE("bidir-astar costs what the oracle costs on every random case, with every admissible heuristic") {
  const std::vector<Case> cases = oracleCases();
  auto p = make("bidir-astar");
  int unreachable = 0, same = 0, found = 0;
  for (const Case& c : cases) {
    const bool four = c.grid.connectivity() == Connectivity::Four;
    // Admissible on this connectivity (manhattan overestimates diagonals).
    std::vector<Heuristic> hs = {Heuristic::Zero, Heuristic::Euclidean, Heuristic::Chebyshev};
    hs.push_back(four ? Heuristic::Manhattan : Heuristic::Octile);
    for (size_t k = 0; k < hs.size(); ++k) {
      SearchOptions o;
      if (k > 0) o.heuristic = hs[k];  // k == 0: the default heuristic
      if (k % 2 == 1) o.tieBreak = TieBreak::SmallerG;
      if (k == 2) o.order = NeighborOrder::parse("RDLU");
      INFO(describe(c) << " heuristic " << heuristicName(o.heuristicFor(c.grid)));
      p->reset({&c.grid, c.start, c.goal, o});
      const Status s = p->run();
      if (c.optimal == kInf) {
        REQUIRE(s == Status::NoPath);
        REQUIRE(p->path().empty());
        unreachable += k == 0;
        continue;
      }
      REQUIRE(s == Status::Found);
      double cost = -1;
      REQUIRE(oracle::validPath(c.grid, p->path(), c.start, c.goal, &cost));
      REQUIRE(cost == Approx(c.optimal).margin(1e-9));
      REQUIRE(p->pathCost() == Approx(c.optimal).margin(1e-9));
      found += k == 0;
      if (c.start == c.goal) {
        same += k == 0;
        REQUIRE(p->path().size() == 1);
        REQUIRE(p->stats().expanded == 0);
      }
    }
  }
  if (test_scale::factor() == 1.0) {  // the full case mix has the corner cases
    REQUIRE(unreachable >= 50);
    REQUIRE(same >= 50);
    REQUIRE(found >= 800);
  }
}

TEST_CASE("bidir-astar costs the scenario's optimum on every query of the three MovingAI maps") {
  auto bidir = make("bidir-astar"), astar = make("astar");
  for (const char* name : {"den520d", "ost003d", "brc202d"}) {
    const std::string base = std::string(REPLAN_ASSETS_DIR) + "/maps/" + name + ".map";
    const Grid grid = loadMap(base);
    const std::vector<ScenarioEntry> scen = loadScenario(base + ".scen", &grid);
    REQUIRE(scen.size() >= 100);
    for (const ScenarioEntry& e : scen) {
      INFO(name << " line " << e.line);
      bidir->reset({&grid, e.start, e.goal, {}});
      REQUIRE(bidir->run() == Status::Found);
      double cost = -1;
      REQUIRE(oracle::validPath(grid, bidir->path(), e.start, e.goal, &cost));
      REQUIRE(std::abs(cost - e.optimal) < 1e-4);  // the .scen file's rounding
      astar->reset({&grid, e.start, e.goal, {}});
      astar->run();
      REQUIRE(bidir->pathCost() == Approx(astar->pathCost()).margin(1e-9));
    }
  }
}

TEST_CASE("bidir-bfs finds a path whenever one exists: fewest moves, shortest on 4-connected grids") {
  const std::vector<Case> cases = oracleCases();
  auto p = make("bidir-bfs"), bfs = make("bfs");
  int four = 0, eight = 0;
  for (const Case& c : cases) {
    INFO(describe(c));
    for (const char* order : {"ULDR", "DRUL"}) {
      SearchOptions o;
      o.order = NeighborOrder::parse(order);
      p->reset({&c.grid, c.start, c.goal, o});
      const Status s = p->run();
      if (c.optimal == kInf) {
        REQUIRE(s == Status::NoPath);
        REQUIRE(p->path().empty());
        continue;
      }
      REQUIRE(s == Status::Found);
      double cost = -1;
      REQUIRE(oracle::validPath(c.grid, p->path(), c.start, c.goal, &cost));
      REQUIRE(p->pathCost() == Approx(cost).margin(1e-9));
      // BFS's path has the fewest moves; so must this one.
      bfs->reset({&c.grid, c.start, c.goal, o});
      REQUIRE(bfs->run() == Status::Found);
      REQUIRE(p->path().size() == bfs->path().size());
      if (c.grid.connectivity() == Connectivity::Four) {
        REQUIRE(cost == c.optimal);
        ++four;
      } else {
        REQUIRE(cost >= c.optimal - 1e-9);
        ++eight;
      }
    }
  }
  if (test_scale::factor() == 1.0) {
    REQUIRE(four >= 400);
    REQUIRE(eight >= 400);
  }
}

TEST_CASE("mid-search both frontiers are open, the backward one flagged kReverse, and cellView follows the flags") {
  const Corners w;
  REQUIRE(oracle::shortestCost(w.grid, w.start, w.goal) < kInf);
  const std::vector<double> fromStart = oracle::distancesFrom(w.grid, w.start);
  const std::vector<double> toGoal = oracle::distancesFrom(w.grid, w.goal);
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    INFO(id);
    const bool astar = std::string(id) == "bidir-astar";
    auto p = make(id);
    p->reset({&w.grid, w.start, w.goal, {}});
    REQUIRE(p->run() == Status::Found);
    const uint64_t half = p->stats().expanded / 2;
    REQUIRE(half >= 10);
    p->reset({&w.grid, w.start, w.goal, {}});
    for (uint64_t i = 0; i < half; ++i) REQUIRE(p->step() == Status::Searching);
    int openF = 0, closedF = 0, openB = 0, closedB = 0;
    for (Cell c = 0; c < w.grid.cellCount(); ++c) {
      const CellView v = p->cellView(c);
      const bool reverse = v.flags & kReverse;
      REQUIRE(!((v.flags & kOpen) && (v.flags & kClosed)));
      if (reverse) REQUIRE((v.flags & (kOpen | kClosed)) != 0);
      (reverse ? openB : openF) += (v.flags & kOpen) != 0;
      (reverse ? closedB : closedF) += (v.flags & kClosed) != 0;
      // h towards the respective target (0 for BFS).
      const Point pt = w.grid.point(c);
      const double h = astar ? heuristicValue(Heuristic::Octile, pt, reverse ? w.start : w.goal) : 0.0;
      REQUIRE(v.h == h);
      if (!(v.flags & (kOpen | kClosed))) {
        REQUIRE(v.g == kInf);
        continue;
      }
      // A* with a consistent h closes cells with their exact distance: from
      // the start forward, to the goal backward.
      const double exact = (reverse ? toGoal : fromStart)[static_cast<size_t>(c)];
      if (astar && (v.flags & kClosed)) REQUIRE(v.g == Approx(exact).margin(1e-9));
      else REQUIRE(v.g >= exact - 1e-9);
    }
    REQUIRE(openF > 0);
    REQUIRE(closedF > 0);
    REQUIRE(openB > 0);
    REQUIRE(closedB > 0);
    REQUIRE(p->stats().expanded == half);
  }
}

TEST_CASE("the meeting cell is marked, on the path, and reported with the path's cost") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(150), 8080, {2, 30, 0.0, 0.3});
  int met = 0;
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    auto p = make(id, true);
    for (size_t i = 0; i < worlds.size(); ++i) {
      const auto& w = worlds[i];
      INFO(id << " world " << i);
      p->reset({&w.grid, w.start, w.goal, {}});
      if (p->run() != Status::Found) {
        for (Cell c = 0; c < w.grid.cellCount(); ++c) REQUIRE((p->cellFlags(c) & kMarked) == 0);
        continue;
      }
      std::vector<Cell> marked;
      for (Cell c = 0; c < w.grid.cellCount(); ++c)
        if (p->cellFlags(c) & kMarked) marked.push_back(c);
      REQUIRE(marked.size() == 1);
      const std::vector<Cell> path = p->path();
      size_t onPath = 0;
      for (Cell c = 0; c < w.grid.cellCount(); ++c) onPath += (p->cellFlags(c) & kOnPath) != 0;
      REQUIRE(onPath == path.size());
      REQUIRE(std::find(path.begin(), path.end(), marked[0]) != path.end());
      // The last FrontiersMet names the marked cell with the cost through it;
      // for A* each one improves on the one before.
      const Event* last = nullptr;
      double previous = kInf;
      for (const Event& e : p->events()) {
        if (e.type != EventType::FrontiersMet) continue;
        if (std::string(id) == "bidir-astar") REQUIRE(e.g < previous);
        previous = e.g;
        last = &e;
      }
      REQUIRE(last != nullptr);
      REQUIRE(last->cell == marked[0]);
      REQUIRE(last->g == Approx(p->pathCost()).margin(1e-9));
      REQUIRE(p->events().back().type == EventType::PathFound);
      REQUIRE(p->events().back().cell == w.grid.index(w.goal));
      REQUIRE(p->events().back().g == Approx(p->pathCost()).margin(1e-9));
      met += w.start != w.goal;
    }
  }
  REQUIRE(met > static_cast<int>(worlds.size()));
}

TEST_CASE("step() until done and run() give the same searches, one expansion per step") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(120), 31337);
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    auto stepped = make(id, true), ran = make(id, true);
    for (size_t i = 0; i < worlds.size(); ++i) {
      const auto& w = worlds[i];
      INFO(id << " world " << i);
      SearchOptions o;
      if (i % 3 == 1) o.tieBreak = TieBreak::SmallerG;
      if (i % 4 == 2) o.order = NeighborOrder::parse("LURD");
      if (i % 5 == 3) o.heuristic = Heuristic::Euclidean;
      stepped->reset({&w.grid, w.start, w.goal, o});
      ran->reset({&w.grid, w.start, w.goal, o});
      while (!isDone(stepped->status())) {
        const uint64_t before = stepped->stats().expanded;
        stepped->step();
        REQUIRE(stepped->stats().expanded == before + 1);
      }
      ran->run();
      REQUIRE(stepped->status() == ran->status());
      REQUIRE(stepped->path() == ran->path());
      REQUIRE(stepped->stats() == ran->stats());
      const auto& a = stepped->events();
      const auto& b = ran->events();
      REQUIRE(a.size() == b.size());
      for (size_t k = 0; k < a.size(); ++k) {
        REQUIRE(a[k].type == b[k].type);
        REQUIRE(a[k].cell == b[k].cell);
        REQUIRE(a[k].g == b[k].g);
      }
      for (Cell c = 0; c < w.grid.cellCount(); ++c) {
        const CellView va = stepped->cellView(c), vb = ran->cellView(c);
        REQUIRE(va.g == vb.g);
        REQUIRE(va.h == vb.h);
        REQUIRE(va.flags == vb.flags);
      }
    }
  }
}

TEST_CASE("start == goal is a one-cell path, a blocked or outside end is NoPath") {
  Grid g(6, 5, Connectivity::Four);
  g.setBlocked(Point{2, 2}, true);
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    INFO(id);
    auto p = make(id, true);
    p->reset({&g, {3, 1}, {3, 1}, {}});
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->path() == std::vector<Cell>{g.index(3, 1)});
    REQUIRE(p->pathCost() == 0.0);
    REQUIRE(p->stats().expanded == 0);
    REQUIRE((p->cellFlags(g.index(3, 1)) & (kMarked | kOnPath)) == (kMarked | kOnPath));
    for (auto [s, t] : {std::pair{Point{2, 2}, Point{0, 0}}, std::pair{Point{0, 0}, Point{2, 2}},
                        std::pair{Point{-1, 0}, Point{0, 0}}, std::pair{Point{0, 0}, Point{6, 0}}}) {
      p->reset({&g, s, t, {}});
      REQUIRE(p->run() == Status::NoPath);
      REQUIRE(p->path().empty());
      REQUIRE(p->stats().expanded == 0);
      REQUIRE(p->events().back().type == EventType::NoPath);
    }
  }
}

TEST_CASE("an enclosed goal is proven unreachable from the goal's side alone") {
  // The backward search empties its pocket of 1 cell at once; the forward
  // search would have to sweep the grid.
  Grid g(50, 50, Connectivity::Eight);
  for (Dir d : {Dir::Up, Dir::Left, Dir::Down, Dir::Right, Dir::UpLeft, Dir::DownLeft, Dir::DownRight, Dir::UpRight})
    g.setBlocked(Point{40 + kDirDx[static_cast<size_t>(d)], 40 + kDirDy[static_cast<size_t>(d)]}, true);
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    INFO(id);
    auto p = make(id);
    p->reset({&g, {0, 0}, {40, 40}, {}});
    REQUIRE(p->run() == Status::NoPath);
    REQUIRE(p->stats().expanded <= 2);
  }
}

TEST_CASE("after cellsChanged and moveStart, replan() searches the changed grid from the agent") {
  const Corners w;
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    INFO(id);
    auto p = make(id);
    // Block the path's third cell, move the agent one cell along it, replan.
    Grid changed = w.grid;
    p->reset({&changed, w.start, w.goal, {}});
    p->run();
    const std::vector<Cell> path = p->path();
    REQUIRE(path.size() > 3);
    changed.setBlocked(path[2], true);
    p->cellsChanged(std::span<const Cell>(&path[2], 1));
    const Point next = changed.point(path[1]);
    p->moveStart(next);
    p->replan();
    REQUIRE(p->stats().searches == 2);
    const double optimal = oracle::shortestCost(changed, next, w.goal);
    if (optimal == kInf) {
      REQUIRE(p->run() == Status::NoPath);
      continue;
    }
    REQUIRE(p->run() == Status::Found);
    double cost = -1;
    REQUIRE(oracle::validPath(changed, p->path(), next, w.goal, &cost));
    if (std::string(id) == "bidir-astar") REQUIRE(cost == Approx(optimal).margin(1e-9));
  }
}

TEST_CASE("a grid that changes size between searches is picked up by replan()") {
  for (const char* id : {"bidir-astar", "bidir-bfs"}) {
    INFO(id);
    auto p = make(id);
    Grid g(6, 4, Connectivity::Four);
    p->reset({&g, {0, 0}, {2, 3}, {}});
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->pathCost() == 5.0);
    g = Grid(3, 9, Connectivity::Four);  // same object, new size: no reset()
    g.setBlocked(Point{1, 1}, true);
    const Cell changed = g.index(1, 1);
    p->cellsChanged(std::span<const Cell>(&changed, 1));
    for (Cell c = 0; c < g.cellCount(); ++c) REQUIRE(p->cellFlags(c) == 0);
    p->moveStart({1, 8});
    p->replan();
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->path().front() == g.index(1, 8));
    REQUIRE(p->path().back() == g.index(2, 3));
    REQUIRE(p->pathCost() == 6.0);
  }
}
