// LPA* and D* Lite: one search against the oracle, and long random sequences
// of blocks, unblocks and start moves where every repair must give what a
// fresh shortest-path search gives on the current grid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "oracle.h"
#include "test_scale.h"
#include "replan/generators.h"
#include "replan/grid.h"
#include "replan/navigator.h"
#include "replan/planner.h"
#include "replan/registry.h"

using namespace replan;

namespace {

const char* const kIncremental[] = {"lpa", "dstar-lite"};

std::unique_ptr<Planner> make(const std::string& id) {
  auto p = makePlanner(id);
  REQUIRE(p != nullptr);
  return p;
}

// A fresh search for comparison: A* if it has landed, else a fresh D* Lite.
std::unique_ptr<Planner> makeFresh() {
  try {
    return makePlanner("astar");
  } catch (const std::logic_error&) {
    return makePlanner("dstar-lite");
  }
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

Point randomFree(const Grid& g, Rng& rng) {
  for (;;) {
    const Point p{rng.below(g.width()), rng.below(g.height())};
    if (!g.blocked(p)) return p;
  }
}

// LPA* is rooted at the start (g = distance from the start), D* Lite at the
// goal (g = distance to the goal).
bool rootedAtStart(const Planner& p) { return p.id() == "lpa"; }

// The planner's answer on `grid` from `start` equals the oracle's: same
// reachability and cost, a legal path, and along it (but for the search's
// target, which the optimized termination may leave overconsistent: the start
// for D* Lite, the goal for LPA*) g == rhs == the true distance from the root.
// With exact = false (an inadmissible heuristic) only reachability and a
// legal path are required.
void checkAgainstOracle(const Planner& planner, const Grid& grid, Point start, Point goal, bool exact = true) {
  const double want = oracle::shortestCost(grid, start, goal);
  INFO(planner.id() << " start (" << start.x << "," << start.y << ") goal (" << goal.x << "," << goal.y << ")");
  if (std::isinf(want)) {
    REQUIRE(planner.status() == Status::NoPath);
    REQUIRE(planner.path().empty());
    return;
  }
  REQUIRE(planner.status() == Status::Found);
  const std::vector<Cell> path = planner.path();
  double cost = 0;
  REQUIRE(oracle::validPath(grid, path, start, goal, &cost));
  if (!exact) {
    REQUIRE(cost >= want - 1e-9);
    return;
  }
  REQUIRE(near(cost, want));
  const bool forward = rootedAtStart(planner);
  REQUIRE(near(planner.cellView(forward ? path.back() : path.front()).rhs, want));
  const std::vector<double> fromRoot = oracle::distancesFrom(grid, forward ? start : goal);
  for (size_t i = 0; i < path.size(); ++i) {
    if (i == (forward ? path.size() - 1 : 0)) continue;
    const CellView v = planner.cellView(path[i]);
    INFO("path cell " << i << " of " << path.size());
    REQUIRE(v.g == v.rhs);
    REQUIRE(near(v.g, fromRoot[static_cast<size_t>(path[i])]));
    REQUIRE(!(v.flags & kInconsistent));
    REQUIRE((v.flags & kOnPath));
  }
}

// Everything a user can observe of a planner's state.
void requireSameState(const Planner& a, const Planner& b, const Grid& grid) {
  REQUIRE(a.status() == b.status());
  REQUIRE(a.stats() == b.stats());
  REQUIRE(a.path() == b.path());
  for (Cell c = 0; c < grid.cellCount(); ++c) {
    const CellView x = a.cellView(c), y = b.cellView(c);
    REQUIRE(x.g == y.g);
    REQUIRE(x.rhs == y.rhs);
    REQUIRE(x.h == y.h);
    REQUIRE(x.key == y.key);
    REQUIRE(x.flags == y.flags);
  }
}

}  // namespace

TEST_CASE("LPA* and D* Lite find shortest paths in one search", "[incremental]") {
  for (Connectivity conn : {Connectivity::Four, Connectivity::Eight})
    for (double density : {0.0, 0.2, 0.35})
      for (uint64_t seed = 1; seed <= 8; ++seed) {
        const Grid grid = randomGrid(41, 29, density, seed, conn);
        Rng rng(seed * 977);
        const Point s = randomFree(grid, rng), t = randomFree(grid, rng);
        auto fresh = makeFresh();
        fresh->reset({&grid, s, t, {}});
        fresh->run();
        for (const char* id : kIncremental) {
          auto p = make(id);
          p->reset({&grid, s, t, {}});
          p->run();
          checkAgainstOracle(*p, grid, s, t);
          if (fresh->status() == Status::Found) REQUIRE(near(p->pathCost(), fresh->pathCost()));
        }
      }
}

TEST_CASE("LPA* and D* Lite: start == goal, unreachable goal, blocked start", "[incremental]") {
  for (const char* id : kIncremental) {
    Grid grid(12, 9, Connectivity::Eight);
    auto p = make(id);
    p->reset({&grid, {3, 4}, {3, 4}, {}});
    REQUIRE(p->status() == Status::Found);  // nothing to expand
    REQUIRE(p->path() == std::vector<Cell>{grid.index(Point{3, 4})});
    REQUIRE(p->pathCost() == 0.0);

    // A wall around the goal: NoPath after at most two expansions per cell.
    for (int y = 2; y <= 6; ++y)
      for (int x = 6; x <= 10; ++x)
        if (x == 6 || x == 10 || y == 2 || y == 6) grid.setBlocked(Point{x, y}, true);
    p->reset({&grid, {0, 0}, {8, 4}, {}});
    for (int i = 0; i < 4 * grid.cellCount() && !isDone(p->status()); ++i) p->step();
    REQUIRE(p->status() == Status::NoPath);
    REQUIRE(p->path().empty());
    REQUIRE(p->stats().expanded <= static_cast<uint64_t>(2 * grid.cellCount()));

    // Opening the wall repairs to a path; closing it again gives NoPath.
    const Cell door = grid.index(Point{6, 4});
    grid.setBlocked(door, false);
    p->cellsChanged(std::vector<Cell>{door});
    p->replan();
    p->run();
    checkAgainstOracle(*p, grid, {0, 0}, {8, 4});
    grid.setBlocked(door, true);
    p->cellsChanged(std::vector<Cell>{door});
    p->replan();
    p->run();
    REQUIRE(p->status() == Status::NoPath);
    REQUIRE(p->stats().searches == 3);

    // The agent's own cell blocked (possible from the GUI): NoPath, then back.
    grid.setBlocked(door, false);
    const Cell at = grid.index(Point{0, 0});
    grid.setBlocked(at, true);
    p->cellsChanged(std::vector<Cell>{door, at});
    p->replan();
    p->run();
    REQUIRE(p->status() == Status::NoPath);
    grid.setBlocked(at, false);
    p->cellsChanged(std::vector<Cell>{at});
    p->replan();
    p->run();
    checkAgainstOracle(*p, grid, {0, 0}, {8, 4});
  }
}

TEST_CASE("8-connected: a cell change updates the diagonals passing its corner", "[incremental]") {
  for (const char* id : kIncremental) {
    Grid grid(3, 3, Connectivity::Eight);
    auto p = make(id);
    // (0,1) -> (1,0) is one diagonal move past the corner cells (0,0) and (1,1).
    p->reset({&grid, {0, 1}, {1, 0}, {}});
    p->run();
    REQUIRE(near(p->pathCost(), kSqrt2));
    const Cell corner = grid.index(Point{0, 0});
    grid.setBlocked(corner, true);
    p->cellsChanged(std::vector<Cell>{corner});
    p->replan();
    p->run();
    checkAgainstOracle(*p, grid, {0, 1}, {1, 0});
    REQUIRE(near(p->pathCost(), 2.0));
    grid.setBlocked(corner, false);
    p->cellsChanged(std::vector<Cell>{corner});
    p->replan();
    p->run();
    REQUIRE(near(p->pathCost(), kSqrt2));
  }
}

namespace {

struct RepairTotals {
  uint64_t repairExpanded = 0;
  uint64_t freshExpanded = 0;
};

// A long random sequence on one grid: blocks and unblocks (half of them on
// the current path, rarely the start or the goal), start moves along the
// path (one to four moveStart calls before a repair, sometimes with a change
// sensed on the way), and plain replans. After every repair the planner must
// agree with the oracle on the current grid from the current start.
RepairTotals runSequence(const std::string& id, Connectivity conn, uint64_t seed, const SearchOptions& options,
                         int steps) {
  const bool exact = isAdmissible(options.heuristicFor(Grid(1, 1, conn)), conn);
  RepairTotals totals;
  Grid grid = randomGrid(32, 28, 0.25, seed, conn);
  Rng rng(seed * 7919 + (conn == Connectivity::Four ? 1 : 2));
  Point start = randomFree(grid, rng);
  const Point goal = randomFree(grid, rng);
  auto p = make(id);
  p->reset({&grid, start, goal, options});
  p->run();
  checkAgainstOracle(*p, grid, start, goal, exact);
  auto toggle = [&](Cell c, std::vector<Cell>& changed) {
    const Point pt = grid.point(c);
    if ((pt == start || pt == goal) && rng.below(20) != 0) return;
    grid.setBlocked(c, !grid.blocked(c));
    changed.push_back(c);
  };
  auto anyCell = [&] { return grid.index(Point{rng.below(grid.width()), rng.below(grid.height())}); };
  for (int stepNo = 0; stepNo < steps; ++stepNo) {
    INFO(id << " " << (conn == Connectivity::Four ? 4 : 8) << "-connected seed " << seed << " step " << stepNo);
    std::vector<Cell> changed;
    const int action = rng.below(20);
    const std::vector<Cell> path = p->path();
    if (action < 12) {
      const int n = 1 + rng.below(action < 4 ? 6 : 3);
      for (int k = 0; k < n; ++k) {
        const bool onPath = rng.below(2) == 0 && path.size() > 2;
        toggle(onPath ? path[1 + static_cast<size_t>(rng.below(int(path.size()) - 2))] : anyCell(), changed);
      }
    } else if (action < 19) {
      const size_t walk = std::min(path.empty() ? 0 : path.size() - 1, size_t(1 + rng.below(4)));
      for (size_t k = 1; k <= walk; ++k) {
        start = grid.point(path[k]);
        p->moveStart(start);
      }
      if (action >= 17) toggle(anyCell(), changed);
    }
    if (!changed.empty()) p->cellsChanged(changed);
    const uint64_t before = p->stats().expanded;
    p->replan();
    p->run();
    totals.repairExpanded += p->stats().expanded - before;
    // At most two expansions per vertex with a consistent heuristic, four otherwise.
    const uint64_t vertices = uint64_t(grid.width() + 2) * uint64_t(grid.height() + 2);
    REQUIRE(p->stats().expanded - before <= (exact ? 2 : 4) * vertices);
    checkAgainstOracle(*p, grid, start, goal, exact);

    auto fresh = makeFresh();
    fresh->reset({&grid, start, goal, options});
    fresh->run();
    totals.freshExpanded += fresh->stats().expanded;
  }
  return totals;
}

}  // namespace

TEST_CASE("Repairs after random blocks, unblocks and start moves match a fresh search", "[incremental]") {
  for (const char* id : kIncremental)
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
      RepairTotals sum;
      for (uint64_t seed = 1; seed <= test_scale::scaled(uint64_t{12}); ++seed) {
        const RepairTotals t = runSequence(id, conn, seed, {}, 300);
        sum.repairExpanded += t.repairExpanded;
        sum.freshExpanded += t.freshExpanded;
      }
      // Incremental search pays off for small changes: less work than searching afresh each time.
      INFO(id << " repairs expanded " << sum.repairExpanded << ", fresh searches " << sum.freshExpanded);
      REQUIRE(sum.repairExpanded < sum.freshExpanded);
    }
}

TEST_CASE("Repairs stay exact with every heuristic, tie-break and neighbour order", "[incremental]") {
  std::vector<SearchOptions> variants(7);
  variants[0].tieBreak = TieBreak::SmallerG;  // the papers' key order
  variants[1].heuristic = Heuristic::Euclidean;  // keys not exact integers
  variants[2].heuristic = Heuristic::Chebyshev;
  variants[3].heuristic = Heuristic::Zero;
  variants[4].heuristic = Heuristic::Octile;
  variants[5].order = NeighborOrder::parse("RDLU");
  variants[6].tieBreak = TieBreak::SmallerG;
  variants[6].heuristic = Heuristic::Euclidean;
  for (const char* id : kIncremental)
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight})
      for (size_t v = 0; v < variants.size(); ++v)
        for (uint64_t seed = 1; seed <= test_scale::scaled(uint64_t{3}); ++seed) {
          INFO("options variant " << v);
          runSequence(id, conn, 100 + seed, variants[v], 150);
        }
}

TEST_CASE("An inadmissible heuristic still gives legal paths, after bounded work", "[incremental]") {
  // Manhattan overestimates diagonal moves: paths may be longer, but every
  // repair must end with a legal path exactly when the goal is reachable.
  SearchOptions options;
  options.heuristic = Heuristic::Manhattan;
  for (const char* id : kIncremental)
    for (TieBreak tb : {TieBreak::LargerG, TieBreak::SmallerG})
      for (uint64_t seed = 1; seed <= 4; ++seed) {
        options.tieBreak = tb;
        runSequence(id, Connectivity::Eight, 200 + seed, options, 150);
      }
}

TEST_CASE("step() until done and run() give the same repair", "[incremental]") {
  for (const char* id : kIncremental)
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
      Grid grid = randomGrid(30, 24, 0.25, 42, conn);
      Rng rng(4242);
      Point start = randomFree(grid, rng);
      const Point goal = randomFree(grid, rng);
      auto a = make(id), b = make(id);
      a->setRecordEvents(true);
      b->setRecordEvents(true);
      a->reset({&grid, start, goal, {}});
      b->reset({&grid, start, goal, {}});
      a->run();
      while (!isDone(b->step())) {
      }
      requireSameState(*a, *b, grid);
      std::array<uint64_t, 6> eventCount{};
      for (const Event& e : a->takeEvents()) ++eventCount[static_cast<size_t>(e.type)];
      b->takeEvents();
      for (int round = 0; round < 40; ++round) {
        const std::vector<Cell> path = a->path();
        if (path.size() > 2 && rng.below(2) == 0) {
          start = grid.point(path[1]);
          a->moveStart(start);
          b->moveStart(start);
        }
        std::vector<Cell> changed;
        for (int k = 0; k < 3; ++k) {
          const Cell c = path.size() > 3 && k == 0 ? path[2] : grid.index(Point{rng.below(30), rng.below(24)});
          if (grid.point(c) == start || grid.point(c) == goal) continue;
          grid.setBlocked(c, !grid.blocked(c));
          changed.push_back(c);
        }
        a->cellsChanged(changed);
        b->cellsChanged(changed);
        a->replan();
        b->replan();
        a->run();
        uint64_t steps = 0;
        while (!isDone(b->step())) ++steps;
        REQUIRE(steps <= a->stats().expanded);
        requireSameState(*a, *b, grid);
        const auto ea = a->takeEvents(), eb = b->takeEvents();
        REQUIRE(ea.size() == eb.size());
        for (size_t i = 0; i < ea.size(); ++i) {
          REQUIRE(ea[i].type == eb[i].type);
          REQUIRE(ea[i].cell == eb[i].cell);
          ++eventCount[static_cast<size_t>(ea[i].type)];
        }
        // The event stream tells everything the counters count (LPA*'s re-keys included).
        REQUIRE(eventCount[size_t(EventType::Expanded)] == a->stats().expanded);
        REQUIRE(eventCount[size_t(EventType::Generated)] == a->stats().generated);
        REQUIRE(eventCount[size_t(EventType::SearchStarted)] == a->stats().searches);
        REQUIRE(eventCount[size_t(EventType::PathFound)] + eventCount[size_t(EventType::NoPath)] ==
                a->stats().searches);
      }
    }
}

TEST_CASE("Each step() of a repair is one expansion", "[incremental]") {
  Grid grid = randomGrid(30, 30, 0.2, 5, Connectivity::Four);
  grid.setBlocked(Point{0, 0}, false);
  grid.setBlocked(Point{29, 29}, false);
  for (const char* id : kIncremental) {
    auto p = make(id);
    p->reset({&grid, {0, 0}, {29, 29}, {}});
    p->run();
    checkAgainstOracle(*p, grid, {0, 0}, {29, 29});
    const std::vector<Cell> path = p->path();
    REQUIRE(path.size() > 10);
    p->moveStart(grid.point(path[3]));
    const Cell c = path[6];
    grid.setBlocked(c, true);
    p->cellsChanged(std::vector<Cell>{c});
    p->replan();
    while (p->status() == Status::Searching) {
      const uint64_t before = p->stats().expanded;
      const Status s = p->step();
      // The final step may only find that nothing is left to do.
      if (s == Status::Searching) REQUIRE(p->stats().expanded == before + 1);
      else REQUIRE(p->stats().expanded <= before + 1);
    }
    checkAgainstOracle(*p, grid, grid.point(path[3]), {29, 29});
    grid.setBlocked(c, false);
  }
}

TEST_CASE("After the start moves, open keys are exact (LPA*) or lower bounds (D* Lite)", "[incremental]") {
  Grid grid = randomGrid(40, 40, 0.25, 9, Connectivity::Four);
  for (const char* id : kIncremental) {
    auto p = make(id);
    Point start{0, 0};
    grid.setBlocked(start, false);
    grid.setBlocked(Point{39, 39}, false);
    p->reset({&grid, start, {39, 39}, {}});
    p->run();
    for (int round = 0; round < 10 && p->path().size() > 3; ++round) {
      start = grid.point(p->path()[2]);
      p->moveStart(start);
      p->replan();
      p->run();
      checkAgainstOracle(*p, grid, start, {39, 39});
      for (Cell c = 0; c < grid.cellCount(); ++c) {
        const CellView v = p->cellView(c);
        if (!(v.flags & kOpen)) continue;
        const double m = std::min(v.g, v.rhs);
        REQUIRE(v.key.k2 == m);
        if (std::string(id) == "lpa") REQUIRE(v.key.k1 == m + v.h);
        else REQUIRE(v.key.k1 >= m);  // D* Lite: h(s_last, s) + k_m, a lower bound of today's key
      }
    }
  }
}

TEST_CASE("Unknown-world navigation with LPA* and D* Lite reaches the goal when it can", "[incremental]") {
  for (const char* id : kIncremental)
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight})
      for (uint64_t seed = 1; seed <= 4; ++seed) {
        Grid world = randomGrid(60, 60, 0.25, seed, conn);
        world.setBlocked(Point{0, 0}, false);
        world.setBlocked(Point{59, 59}, false);
        auto p = make(id);
        Navigator nav(world, {0, 0}, {59, 59}, *p);
        const NavigationResult r = nav.run();
        const double best = oracle::shortestCost(world, {0, 0}, {59, 59});
        INFO(id << " seed " << seed);
        REQUIRE(r.reached == !std::isinf(best));
        REQUIRE(r.unreachable == std::isinf(best));
        if (r.reached) REQUIRE(r.cost >= best - 1e-9);
      }
}

// The paper's LPA* searches from the start: its first search is A* with the
// same tie-breaking, cell for cell.
TEST_CASE("LPA*'s first search expands what A* expands, in the same order", "[incremental]") {
  size_t compared = 0;
  for (TieBreak tie : {TieBreak::SmallerG, TieBreak::LargerG})
    for (uint64_t seed = 1; seed <= test_scale::scaled(uint64_t{60}); ++seed) {
      const Connectivity conn = seed % 2 ? Connectivity::Four : Connectivity::Eight;
      const Grid grid = randomGrid(25 + int(seed % 11), 20 + int(seed % 7), 0.3 * double(seed % 4) / 3, seed, conn);
      Rng rng(seed * 31);
      const Point s = randomFree(grid, rng), t = randomFree(grid, rng);
      SearchOptions o;
      o.tieBreak = tie;
      auto expandedCells = [&](const char* id) {
        auto p = make(id);
        p->setRecordEvents(true);
        p->reset({&grid, s, t, o});
        p->run();
        std::vector<Cell> cells;
        for (const Event& e : p->events())
          if (e.type == EventType::Expanded) cells.push_back(e.cell);
        return cells;
      };
      INFO("seed " << seed << (tie == TieBreak::SmallerG ? " smaller-g" : " larger-g"));
      REQUIRE(expandedCells("lpa") == expandedCells("astar"));
      ++compared;
    }
  REQUIRE(compared > 10);
}

// When the agent moves, LPA* changes its root (rhs(new) = 0, the old root
// from its neighbours) and repairs: correct after every move, and bounded
// (each vertex at most twice per repair). On these worlds a root move changes
// most g-values, so the repair costs about what a fresh search does.
TEST_CASE("LPA* follows the agent by moving its root and repairing", "[incremental]") {
  uint64_t repairs = 0, fresh = 0;
  for (uint64_t seed = 1; seed <= test_scale::scaled(uint64_t{10}); ++seed) {
    Grid grid = randomGrid(50, 50, 0.25, seed, Connectivity::Four);
    Point start{0, 0};
    const Point goal{49, 49};
    grid.setBlocked(start, false);
    grid.setBlocked(goal, false);
    if (std::isinf(oracle::shortestCost(grid, start, goal))) continue;
    auto p = make("lpa");
    p->reset({&grid, start, goal, {}});
    p->run();
    for (int round = 0; round < 20 && p->path().size() > 2; ++round) {
      start = grid.point(p->path()[1]);
      p->moveStart(start);
      const uint64_t before = p->stats().expanded;
      p->replan();
      p->run();
      repairs += p->stats().expanded - before;
      checkAgainstOracle(*p, grid, start, goal);
      auto f = make("lpa");
      f->reset({&grid, start, goal, {}});
      f->run();
      fresh += f->stats().expanded;
    }
  }
  INFO("repairs expanded " << repairs << ", fresh searches " << fresh);
  REQUIRE(repairs > 0);
  REQUIRE(repairs <= 2 * fresh);
}
