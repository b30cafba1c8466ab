// The terrain-capable planners on weighted grids against an independent
// weighted Dijkstra (support/terrain_oracle.h): one search, and for the
// incremental ones repairs after random cost changes.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "terrain_oracle.h"
#include "test_scale.h"

using namespace replan;

namespace {

// Planners that run on terrain, from their descriptors (a new one is picked up by these tests).
std::vector<const PlannerInfo*> terrainPlanners() {
  std::vector<const PlannerInfo*> out;
  for (const PlannerInfo& info : plannerRegistry())
    if (info.runsOnTerrain()) out.push_back(&info);
  return out;
}

// Optimal on terrain now, or once an anytime planner stops improving.
bool cheapestOnTerrain(const PlannerInfo& info) {
  return info.has(kCapTerrain) && (info.optimal() || info.has(kCapAnytime));
}

double boundOf(const PlannerInfo& info) {
  for (const ParamSpec& s : info.params)
    if (s.id == info.optimalityBound) return s.defaultValue;
  return 1.0;
}

// Lets an anytime planner improve until it has nothing left to improve.
void runToTheEnd(Planner& p) {
  p.run();
  for (int i = 0; i < 64 && p.status() == Status::Found && p.improvable(); ++i) {
    p.replan();
    p.run();
  }
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Random terrain on the free cells of w: a fraction of them get costs up to maxCost;
// with floor > 1 every free cell costs at least that (the heuristic's scale).
void paintTerrain(Grid& g, Rng& rng, int maxCost, int floor = 1) {
  const double share = rng.uniform();
  for (Cell c = 0; c < g.cellCount(); ++c) {
    if (g.blocked(c)) continue;
    int k = floor;
    if (rng.uniform() < share) k = floor + rng.below(maxCost - floor + 1);
    g.setCost(c, static_cast<uint8_t>(k));
  }
}

std::vector<test_worlds::World> weightedWorlds(int count, uint64_t seed) {
  std::vector<test_worlds::World> worlds = test_worlds::randomWorlds(count, seed, {2, 24, 0.0, 0.3});
  Rng rng(seed * 7 + 1);
  for (size_t i = 0; i < worlds.size(); ++i) {
    const int maxCost = i % 3 == 0 ? 255 : 9;
    const int floor = i % 4 == 3 ? 1 + rng.below(4) : 1;
    paintTerrain(worlds[i].grid, rng, std::max(maxCost, floor), floor);
  }
  return worlds;
}

// Jump and any-angle paths join cells by straight segments (terrain_oracle::segmentCost's rule).
bool segmentPaths(const PlannerInfo& info) { return info.has(kCapAnyAngle) || info.has(kCapJumps); }

bool validPlan(const Grid& g, const std::vector<Cell>& path, Point s, Point t, bool segments, double* cost) {
  return segments ? terrain_oracle::validSegmentPath(g, path, s, t, cost) : terrain_oracle::validPath(g, path, s, t, cost);
}

void checkPlan(const Planner& p, const Grid& g, Point s, Point t, bool segments = false) {
  const double want = terrain_oracle::shortestCost(g, s, t);
  INFO(p.id() << " " << g.width() << "x" << g.height() << " conn " << int(g.connectivity()) << " minCost "
              << g.minCost() << " (" << s.x << "," << s.y << ") -> (" << t.x << "," << t.y << ")");
  if (std::isinf(want)) {
    REQUIRE(p.status() == Status::NoPath);
    return;
  }
  REQUIRE(p.status() == Status::Found);
  double cost = -1;
  REQUIRE(validPlan(g, p.path(), s, t, segments, &cost));
  REQUIRE(near(cost, want));
  REQUIRE(near(p.pathCost(), want));
}

}  // namespace

TEST_CASE("every planner that runs on terrain keeps its descriptor's promise on weighted grids, 4- and 8-connected") {
  const auto worlds = weightedWorlds(test_scale::scaled(300), 4242);
  const auto planners = terrainPlanners();
  REQUIRE(planners.size() >= 6);
  for (const PlannerInfo* info : planners) {
    const bool segments = segmentPaths(*info);
    size_t checked = 0;
    for (const auto& w : worlds) {
      if (!info->supports(w.grid.connectivity())) continue;
      SearchOptions o;
      o.maxExpansions = 400'000;
      auto p = info->make();
      p->reset({&w.grid, w.start, w.goal, o});
      if (cheapestOnTerrain(*info)) runToTheEnd(*p);
      else p->run();
      if (p->status() == Status::WorkBound) continue;
      ++checked;
      if (cheapestOnTerrain(*info) && !info->has(kCapAnyAngle)) {
        checkPlan(*p, w.grid, w.start, w.goal, segments);
        continue;
      }
      const double want = terrain_oracle::shortestCost(w.grid, w.start, w.goal);
      INFO(info->id << " " << w.grid.width() << "x" << w.grid.height() << " conn " << int(w.grid.connectivity()));
      if (std::isinf(want)) {
        REQUIRE(p->status() == Status::NoPath);
        continue;
      }
      REQUIRE(p->status() == Status::Found);
      double cost = -1;
      REQUIRE(validPlan(w.grid, p->path(), w.start, w.goal, segments, &cost));
      REQUIRE(near(p->pathCost(), cost));  // priced by the terrain, cost-blind or not
      if (info->has(kCapAnyAngle)) {
        // Straight segments may beat every grid path, never the cheapest cells' straight line.
        const double dx = w.goal.x - w.start.x, dy = w.goal.y - w.start.y;
        REQUIRE(cost >= w.grid.minCost() * std::sqrt(dx * dx + dy * dy) - 1e-9);
        if (info->has(kCapTerrain)) REQUIRE(cost <= want * (1 + 1e-9) + 1e-9);  // the grid's optimum at most
        continue;
      }
      REQUIRE(cost >= want - 1e-9);
      if (info->has(kCapTerrain) && info->optimality == Optimality::Bounded)
        REQUIRE(cost <= boundOf(*info) * want + 1e-9);
    }
    INFO(info->id);
    REQUIRE(checked * 10 >= worlds.size() * (info->supports(Connectivity::Four) ? 9 : 4));
  }
}

TEST_CASE("the heuristic is scaled by the smallest cost: every admissible one stays optimal") {
  const auto worlds = weightedWorlds(test_scale::scaled(120), 77);
  for (const PlannerInfo* info : terrainPlanners())
    for (Heuristic h : {Heuristic::Octile, Heuristic::Euclidean, Heuristic::Chebyshev, Heuristic::Manhattan}) {
      size_t tried = 0, checked = 0;
      for (const auto& w : worlds) {
        if (!info->optimal() || !info->has(kCapTerrain) || info->has(kCapAnyAngle) || info->has(kCapJumps)) continue;
        if (!isAdmissible(h, w.grid.connectivity()) || !info->supports(w.grid.connectivity())) continue;
        SearchOptions o;
        o.heuristic = h;
        o.maxExpansions = 400'000;  // as above: a planner that gives up (IDA*'s work bound) claims nothing
        auto p = info->make();
        p->reset({&w.grid, w.start, w.goal, o});
        p->run();
        ++tried;
        if (p->status() == Status::WorkBound) continue;
        ++checked;
        checkPlan(*p, w.grid, w.start, w.goal);
      }
      INFO(info->id << " heuristic " << int(h));
      REQUIRE(checked * 10 >= tried * 9);
    }
}

TEST_CASE("weighted A* on terrain stays within its bound") {
  const PlannerInfo* info = findPlanner("wastar");
  REQUIRE(info != nullptr);
  REQUIRE(info->has(kCapTerrain));
  for (const auto& w : weightedWorlds(test_scale::scaled(150), 9)) {
    SearchOptions o;
    o.weight = 1.5;
    auto p = info->make();
    p->reset({&w.grid, w.start, w.goal, o});
    p->run();
    const double want = terrain_oracle::shortestCost(w.grid, w.start, w.goal);
    if (std::isinf(want)) {
      REQUIRE(p->status() == Status::NoPath);
      continue;
    }
    double cost = -1;
    REQUIRE(terrain_oracle::validPath(w.grid, p->path(), w.start, w.goal, &cost));
    REQUIRE(cost >= want - 1e-9);
    REQUIRE(cost <= 1.5 * want + 1e-9);
  }
}

TEST_CASE("dynamic terrain planners replan after random cost changes to what a fresh weighted Dijkstra finds") {
  const int cases = test_scale::scaled(60);
  for (const PlannerInfo* info : terrainPlanners()) {
    if (info->kind != PlannerKind::Dynamic || !cheapestOnTerrain(*info)) continue;
    const std::string id = info->id;
    Rng rng(31);
    const auto worlds = weightedWorlds(cases, 555);
    for (const auto& w0 : worlds) {
      Grid g = w0.grid;
      Point s = w0.start;
      if (!info->supports(g.connectivity())) continue;
      auto p = makePlanner(id);
      p->reset({&g, s, w0.goal, {}});
      runToTheEnd(*p);
      checkPlan(*p, g, s, w0.goal, segmentPaths(*info));
      for (int round = 0; round < 8; ++round) {
        std::vector<Cell> changed;
        const int n = 1 + rng.below(6);
        for (int k = 0; k < n; ++k) {
          const Cell c = rng.below(g.cellCount());
          if (c == g.index(s) || c == g.index(w0.goal)) continue;
          const int r = rng.below(10);
          g.setCost(c, static_cast<uint8_t>(r == 0 ? 0 : r < 8 ? 1 + rng.below(12) : 1 + rng.below(255)));
          changed.push_back(c);
        }
        // Now and then the agent moves first (D* Lite's k_m, LPA*'s new root).
        if (p->status() == Status::Found && rng.below(2) == 0) {
          const Cell next = p->nextCell();
          if (next != kNoCell && !g.blocked(next)) {
            s = g.point(next);
            p->moveStart(s);
          }
        }
        p->cellsChanged(changed);
        p->replan();
        runToTheEnd(*p);
        checkPlan(*p, g, s, w0.goal, segmentPaths(*info));
      }
    }
  }
}

TEST_CASE("a rising and falling smallest cost keeps the incremental heuristic admissible") {
  for (const PlannerInfo* info : terrainPlanners()) {
    if (!info->has(kCapIncremental) || !cheapestOnTerrain(*info) || !info->supports(Connectivity::Eight)) continue;
    const std::string id = info->id;
    Grid g(12, 6, Connectivity::Eight);
    for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 5);
    const Point s{0, 0}, t{11, 5};
    auto p = makePlanner(id);
    p->reset({&g, s, t, {}});
    runToTheEnd(*p);
    checkPlan(*p, g, s, t, segmentPaths(*info));
    std::vector<Cell> changed;
    for (int x = 0; x < 12; ++x) {  // a cheap road along the bottom row
      g.setCost(Point{x, 5}, 1);
      changed.push_back(g.index(x, 5));
    }
    p->cellsChanged(changed);
    p->replan();
    runToTheEnd(*p);
    checkPlan(*p, g, s, t, segmentPaths(*info));
    for (Cell c : changed) g.setCost(c, 40);  // and it gets dear
    p->cellsChanged(changed);
    p->replan();
    runToTheEnd(*p);
    checkPlan(*p, g, s, t, segmentPaths(*info));
    for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 1);  // back to a unit grid
    std::vector<Cell> all(static_cast<size_t>(g.cellCount()));
    for (Cell c = 0; c < g.cellCount(); ++c) all[static_cast<size_t>(c)] = c;
    p->cellsChanged(all);
    p->replan();
    runToTheEnd(*p);
    checkPlan(*p, g, s, t, segmentPaths(*info));
    REQUIRE(p->pathCost() == Approx(5 * kSqrt2 + 6));
  }
}

TEST_CASE("on a grid whose cells all cost k, paths cost k times the unit ones") {
  for (const auto& w : test_worlds::randomWorlds(test_scale::scaled(60), 3, {2, 30, 0.0, 0.3})) {
    const Grid heavy = terrain_oracle::withFreeCost(w.grid, 3);
    auto unit = makePlanner("dijkstra"), weighted = makePlanner("dijkstra");
    unit->reset({&w.grid, w.start, w.goal, {}});
    weighted->reset({&heavy, w.start, w.goal, {}});
    unit->run();
    weighted->run();
    REQUIRE(unit->status() == weighted->status());
    if (unit->status() != Status::Found) continue;
    REQUIRE(weighted->pathCost() == Approx(3 * unit->pathCost()));
  }
}

TEST_CASE("h shown on terrain is the octile distance times the smallest cost") {
  Grid g(9, 5, Connectivity::Eight);
  for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 3);
  g.setCost(Point{4, 4}, 200);
  const Point s{0, 0}, t{8, 4};
  for (const char* id : {"astar", "lpa"}) {  // both measure h towards the goal
    auto p = makePlanner(id);
    p->reset({&g, s, t, {}});
    p->run();
    REQUIRE(p->cellView(g.index(s)).h == Approx(3 * (4 * kSqrt2 + 4)));
    REQUIRE(p->cellView(g.index(2, 1)).h == Approx(3 * (3 * kSqrt2 + 3)));
    checkPlan(*p, g, s, t);
    REQUIRE(p->pathCost() == Approx(3 * (4 * kSqrt2 + 4)));  // around the dear cell
  }
}

TEST_CASE("navigating weighted terrain: known or fully sensed, the trajectory is the cheapest, else it arrives") {
  const auto worlds = weightedWorlds(test_scale::scaled(80), 2024);
  for (const PlannerInfo* info : terrainPlanners())
    for (const auto& w : worlds) {
      if (info->kind != PlannerKind::Dynamic || !info->supports(w.grid.connectivity())) continue;
      const std::string id = info->id;
      const double want = terrain_oracle::shortestCost(w.grid, w.start, w.goal);
      INFO(id << " " << w.grid.width() << "x" << w.grid.height() << " conn " << int(w.grid.connectivity()));
      for (int mode = 0; mode < 3; ++mode) {
        NavigatorOptions o;
        o.knownWorld = mode == 0;
        o.sensorRadius = mode == 1 ? Grid::kMaxSide : 1;  // mode 1 senses the whole map at once
        auto p = makePlanner(id);
        Navigator nav(w.grid, w.start, w.goal, *p, {}, o);
        const NavigationResult r = nav.run();
        INFO("mode " << mode);
        REQUIRE(r.reached == !std::isinf(want));
        if (!r.reached) continue;
        if (mode < 2 && info->optimal() && info->has(kCapTerrain)) REQUIRE(near(r.cost, want));
        else REQUIRE(r.cost >= want - 1e-9);
      }
    }
}

TEST_CASE("setTrueCost: a known-world navigator hears of a dearer and a cheaper cell at once") {
  Grid g(7, 3, Connectivity::Four);
  for (int x = 1; x < 6; ++x) g.setBlocked(Point{x, 2}, true);  // rows 0 and 1 only
  const Point s{0, 0}, t{6, 0};
  for (const PlannerInfo* info : terrainPlanners()) {
    if (info->kind != PlannerKind::Dynamic || !cheapestOnTerrain(*info) || !info->optimal()) continue;
    INFO(info->id);
    auto p = info->make();
    NavigatorOptions o;
    o.knownWorld = true;
    Navigator nav(g, s, t, *p, {}, o);
    REQUIRE(nav.setTrueCost(Point{3, 0}, 50));  // the straight row gets dear: the path goes by row 1
    REQUIRE(nav.setTrueCost(Point{3, 1}, 50));
    REQUIRE(nav.trueWorld().cost(Point{3, 0}) == 50);
    REQUIRE_FALSE(nav.setTrueCost(t, 0));  // the goal is never blocked
    REQUIRE_FALSE(nav.setTrueCost(Point{9, 0}, 3));
    REQUIRE(nav.setTrueCell(Point{3, 1}, false));  // already free: keeps its cost
    REQUIRE(nav.trueWorld().cost(Point{3, 1}) == 50);
    const NavigationResult r = nav.run();
    REQUIRE(r.reached);
    REQUIRE(near(r.cost, terrain_oracle::shortestCost(nav.trueWorld(), s, t)));
    REQUIRE(r.cost == Approx(6 + 49));  // through one dear cell: (1+50)/2 twice
  }
}

TEST_CASE("in the unknown world, unsensed cells are believed free at the map's lowest cost") {
  Grid g(9, 5, Connectivity::Eight);
  for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 3);
  g.setCost(Point{8, 0}, 9);
  g.setBlocked(Point{6, 3}, true);
  auto p = makePlanner("dstar-lite");
  Navigator nav(g, {0, 0}, {8, 4}, *p);
  REQUIRE(nav.belief().cost(Point{8, 0}) == 3);  // not sensed yet: the lowest cost, not its 9
  REQUIRE(nav.belief().cost(Point{6, 3}) == 3);  // nor the wall
  REQUIRE(nav.belief().cost(Point{1, 1}) == 3);  // sensed
  const NavigationResult r = nav.run();
  REQUIRE(r.reached);
  REQUIRE(r.cost >= terrain_oracle::shortestCost(g, {0, 0}, {8, 4}) - 1e-9);
  REQUIRE(nav.belief().cost(Point{6, 3}) == 0);  // sensed on the way
}
