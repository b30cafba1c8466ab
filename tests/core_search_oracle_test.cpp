// Path costs of the planners against the independent oracle (plain Dijkstra)
// on many seeded random grids of mixed size, density and connectivity.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "oracle.h"
#include "replan/generators.h"
#include "replan/registry.h"

using namespace replan;

namespace {

struct Case {
  Grid grid;
  Point start, goal;
  double optimal;  // oracle cost, inf if unreachable
};

// 1200 grids from 1x1 to 60x60, densities 0..0.45, both connectivities; start
// and goal are freed, every 12th query has start == goal.
std::vector<Case> makeCases(bool fourConnectedOnly = false) {
  std::vector<Case> cases;
  Rng rng(20240611);
  for (int i = 0; i < 1200; ++i) {
    const int w = 1 + rng.below(i < 100 ? 4 : 60), h = 1 + rng.below(i < 100 ? 4 : 60);
    const double density = 0.45 * rng.uniform();
    const Connectivity conn = fourConnectedOnly || i % 2 == 0 ? Connectivity::Four : Connectivity::Eight;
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

std::unique_ptr<Planner> make(const std::string& id) {
  std::unique_ptr<Planner> p;
  INFO("planner " << id);
  REQUIRE_NOTHROW(p = makePlanner(id));  // fails clearly while a planner is still a placeholder
  REQUIRE(p != nullptr);
  return p;
}

std::string describe(const Case& c) {
  return std::to_string(c.grid.width()) + "x" + std::to_string(c.grid.height()) + " " +
         (c.grid.connectivity() == Connectivity::Four ? "4" : "8") + "-connected, start (" +
         std::to_string(c.start.x) + "," + std::to_string(c.start.y) + ") goal (" + std::to_string(c.goal.x) + "," +
         std::to_string(c.goal.y) + ")";
}

// Runs `id` on every case and checks status, path validity and (if optimal) cost.
void checkPlanner(const std::string& id, bool optimal, const std::vector<Case>& cases, SearchOptions options = {}) {
  auto planner = make(id);
  int unreachable = 0, same = 0;
  for (const Case& c : cases) {
    INFO(id << " on " << describe(c));
    planner->reset({&c.grid, c.start, c.goal, options});
    const Status s = planner->run();
    if (c.optimal == kInf) {
      ++unreachable;
      REQUIRE(s == Status::NoPath);
      REQUIRE(planner->path().empty());
      REQUIRE(planner->pathCost() == kInf);
      continue;
    }
    REQUIRE(s == Status::Found);
    double cost = -1;
    REQUIRE(oracle::validPath(c.grid, planner->path(), c.start, c.goal, &cost));
    REQUIRE(cost == Approx(planner->pathCost()).margin(1e-9));
    if (optimal) REQUIRE(cost == Approx(c.optimal).margin(1e-9));
    if (c.start == c.goal) {
      ++same;
      REQUIRE(planner->path().size() == 1);
      REQUIRE(planner->pathCost() == 0.0);
    }
  }
  // The case mix really contains the corner cases.
  REQUIRE(unreachable >= 50);
  REQUIRE(same >= 50);
}

}  // namespace

TEST_CASE("the oracle cases mix sizes, densities and reachability") {
  const auto cases = makeCases();
  int tiny = 0, large = 0, eight = 0;
  for (const Case& c : cases) {
    tiny += c.grid.cellCount() == 1;
    large += c.grid.width() >= 50 && c.grid.height() >= 50;
    eight += c.grid.connectivity() == Connectivity::Eight;
  }
  REQUIRE(cases.size() >= 1000);
  REQUIRE(tiny >= 1);
  REQUIRE(large >= 20);
  REQUIRE(eight == static_cast<int>(cases.size()) / 2);
}

TEST_CASE("bfs returns shortest paths on 4-connected grids") { checkPlanner("bfs", true, makeCases(true)); }
TEST_CASE("dijkstra returns shortest paths") { checkPlanner("dijkstra", true, makeCases()); }
TEST_CASE("astar returns shortest paths") { checkPlanner("astar", true, makeCases()); }
TEST_CASE("forward-astar returns shortest paths") { checkPlanner("forward-astar", true, makeCases()); }
TEST_CASE("lpa returns shortest paths") { checkPlanner("lpa", true, makeCases()); }
TEST_CASE("dstar-lite returns shortest paths") { checkPlanner("dstar-lite", true, makeCases()); }
TEST_CASE("best-first returns a valid path whenever one exists") { checkPlanner("best-first", false, makeCases()); }

TEST_CASE("astar with other heuristics and tie-breaks stays optimal") {
  for (Heuristic h : {Heuristic::Zero, Heuristic::Euclidean, Heuristic::Chebyshev}) {
    SearchOptions o;
    o.heuristic = h;
    o.tieBreak = TieBreak::SmallerG;
    o.order = NeighborOrder::parse("RDLU");
    INFO("heuristic " << heuristicName(h));
    checkPlanner("astar", true, makeCases(), o);
  }
}

TEST_CASE("rtaa and lrta with unlimited lookahead: the first search costs what A* costs") {
  const auto cases = makeCases();
  auto astar = make("astar");
  for (const char* id : {"rtaa", "lrta"}) {
    auto p = make(id);
    for (const Case& c : cases) {
      INFO(id << " on " << describe(c));
      astar->reset({&c.grid, c.start, c.goal, {}});
      astar->run();
      p->reset({&c.grid, c.start, c.goal, {}});
      REQUIRE(p->run() == astar->status());
      REQUIRE(p->pathCost() == astar->pathCost());
      if (p->status() == Status::Found) REQUIRE(oracle::validPath(c.grid, p->path(), c.start, c.goal));
    }
  }
}

TEST_CASE("a blocked or out-of-grid start or goal gives NoPath without crashing") {
  Grid g(5, 4, Connectivity::Eight);
  g.setBlocked(Point{1, 1}, true);
  g.setBlocked(Point{3, 2}, true);
  for (const PlannerInfo& info : plannerRegistry()) {
    auto p = make(info.id);
    for (auto [s, t] : {std::pair{Point{1, 1}, Point{4, 3}}, std::pair{Point{0, 0}, Point{3, 2}},
                        std::pair{Point{1, 1}, Point{1, 1}}, std::pair{Point{-1, 0}, Point{4, 3}},
                        std::pair{Point{0, 0}, Point{5, 0}}}) {
      INFO(info.id << " start (" << s.x << "," << s.y << ") goal (" << t.x << "," << t.y << ")");
      p->reset({&g, s, t, {}});
      REQUIRE(p->run() == Status::NoPath);
      REQUIRE(p->path().empty());
      REQUIRE(p->pathCost() == kInf);
      REQUIRE(p->stats().expanded == 0);
    }
  }
}

// What every registered planner promises by its descriptor, on the same
// grids: Found exactly when the oracle reaches the goal, a valid path (straight
// segments allowed for jump and any-angle planners), and the cost its
// optimality says. IDA* and other work-bounded planners may stop in WorkBound
// on the larger grids; that must be rare.
TEST_CASE("every registered planner keeps its descriptor's promise against the oracle") {
  const std::vector<Case> cases = makeCases();
  for (const PlannerInfo& info : plannerRegistry()) {
    auto planner = make(info.id);
    double factor = 1.0;
    for (const ParamSpec& s : info.params)
      if (s.id == info.optimalityBound) factor = s.defaultValue;
    const bool segments = info.has(kCapAnyAngle) || info.has(kCapJumps);
    size_t checked = 0, bounded = 0;
    for (const Case& c : cases) {
      if (!info.supports(c.grid.connectivity())) continue;
      INFO(info.id << " on " << describe(c));
      SearchOptions o;
      o.maxExpansions = 200'000;
      planner->reset({&c.grid, c.start, c.goal, o});
      const Status st = planner->run();
      if (st == Status::WorkBound) {
        ++bounded;
        REQUIRE(planner->path().empty());
        continue;
      }
      ++checked;
      if (c.optimal == kInf) {
        REQUIRE(st == Status::NoPath);
        REQUIRE(planner->path().empty());
        continue;
      }
      REQUIRE(st == Status::Found);
      double cost = 0;
      if (segments) REQUIRE(oracle::validSegmentPath(c.grid, planner->path(), c.start, c.goal, &cost));
      else REQUIRE(oracle::validPath(c.grid, planner->path(), c.start, c.goal, &cost));
      REQUIRE(planner->pathCost() == Approx(cost).margin(1e-6));
      if (info.has(kCapAnyAngle)) {
        REQUIRE(cost >= std::hypot(c.start.x - c.goal.x, c.start.y - c.goal.y) - 1e-6);
        REQUIRE(cost <= c.optimal + 1e-6);
      } else if (info.optimal()) {
        REQUIRE(cost == Approx(c.optimal).margin(1e-6));
      } else {
        REQUIRE(cost >= c.optimal - 1e-6);
        if (info.optimality == Optimality::Bounded) REQUIRE(cost <= factor * c.optimal + 1e-6);
      }
    }
    INFO(info.id << ": " << checked << " checked, " << bounded << " stopped at the work bound");
    REQUIRE(checked > 500);
    REQUIRE(bounded * 20 <= checked);
  }
}
