// Jump Point Search: optimal costs against the oracle on random 8-connected
// grids and against A* on every query of the MovingAI scenarios, paths made
// of straight and diagonal segments between jump points, step() versus run(),
// scanned cells shown only while events are recorded, and cellsChanged()
// keeping its bit rows in step with the grid.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/grid_geometry.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

const std::string kAssets = REPLAN_ASSETS_DIR;

std::unique_ptr<Planner> make(const std::string& id) {
  std::unique_ptr<Planner> p = makePlanner(id);
  REQUIRE(p != nullptr);
  return p;
}

// 8-connected random worlds of 1..40 cells a side, up to 40% obstacles.
std::vector<test_worlds::World> eightConnected(int count, uint64_t seed) {
  std::vector<test_worlds::World> out;
  for (auto& w : test_worlds::randomWorlds(2 * count, seed, {1, 40, 0.0, 0.4}))
    if (w.grid.connectivity() == Connectivity::Eight) out.push_back(std::move(w));
  return out;
}

// The g of the path's end as the planner shows it (a + b*sqrt(2), exact for
// both A* and JPS, so equal costs compare equal).
double goalG(const Planner& p) {
  const std::vector<Cell> path = p.path();
  REQUIRE(!path.empty());
  return p.cellView(path.back()).g;
}

// Consecutive path cells lie on one row, column or diagonal (jump points are
// joined by straight or diagonal segments only).
bool straightOrDiagonalSegments(const Grid& g, const std::vector<Cell>& path) {
  for (size_t i = 1; i < path.size(); ++i) {
    const Point a = g.point(path[i - 1]), b = g.point(path[i]);
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    if (!(dx == 0 || dy == 0 || dx == dy)) return false;
  }
  return true;
}

struct Outcome {
  Status status;
  std::vector<Cell> path;
  uint64_t expanded, generated;
};

Outcome searchAlone(const Grid& g, Point s, Point t) {
  auto p = make("jps");
  p->reset({&g, s, t, {}});
  p->run();
  return {p->status(), p->path(), p->stats().expanded, p->stats().generated};
}

}  // namespace

TEST_CASE("jps is described as an optimal static jump planner for 8-connected grids") {
  const PlannerInfo* info = findPlanner("jps");
  REQUIRE(info != nullptr);
  CHECK(info->name == "Jump Point Search");
  CHECK(info->kind == PlannerKind::Static);
  CHECK(info->optimality == Optimality::Optimal);
  CHECK(info->capabilities == (kCapJumps | kCapEightOnly | kCapTerrain));
  CHECK(info->supports(Connectivity::Eight));
  CHECK_FALSE(info->supports(Connectivity::Four));
  for (StepKind k : {StepKind::SearchStarted, StepKind::Expanded, StepKind::Generated, StepKind::Scanned,
                     StepKind::PathFound, StepKind::NoPath, StepKind::Moved, StepKind::WorldChanged})
    CHECK(info->pseudo.line(k) >= 0);
}

TEST_CASE("jps finds the oracle's cost on random 8-connected grids, along straight and diagonal segments") {
  auto jps = make("jps");
  int found = 0, none = 0;
  for (const auto& w : eightConnected(test_scale::scaled(600), 4242)) {
    INFO(w.grid.width() << "x" << w.grid.height() << " from " << w.start.x << "," << w.start.y << " to " << w.goal.x
                        << "," << w.goal.y);
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    jps->reset({&w.grid, w.start, w.goal, {}});
    const Status st = jps->run();
    if (optimal == kInf) {
      REQUIRE(st == Status::NoPath);
      REQUIRE(jps->path().empty());
      ++none;
      continue;
    }
    REQUIRE(st == Status::Found);
    double cost = 0;
    REQUIRE(oracle::validSegmentPath(w.grid, jps->path(), w.start, w.goal, &cost));
    REQUIRE(straightOrDiagonalSegments(w.grid, jps->path()));
    REQUIRE(cost == Approx(optimal).margin(1e-9));
    REQUIRE(goalG(*jps) == Approx(optimal).margin(1e-9));
    REQUIRE(jps->pathCost() == Approx(optimal).margin(1e-9));
    ++found;
  }
  CHECK(found > test_scale::scaled(200));
  CHECK(none > test_scale::scaled(10));
}

TEST_CASE("jps equals A*'s cost on every query of the three MovingAI scenarios") {
  for (const std::string name : {"den520d", "brc202d", "ost003d"}) {
    const Grid grid = loadMap(kAssets + "/maps/" + name + ".map");
    const std::vector<ScenarioEntry> queries = loadScenario(kAssets + "/maps/" + name + ".map.scen", &grid);
    REQUIRE(queries.size() >= 100);
    auto jps = make("jps"), astar = make("astar");
    uint64_t jpsExpanded = 0, astarExpanded = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      const ScenarioEntry& q = queries[i];
      INFO(name << " query " << i);
      astar->reset({&grid, q.start, q.goal, {}});
      jps->reset({&grid, q.start, q.goal, {}});
      REQUIRE(astar->run() == Status::Found);
      REQUIRE(jps->run() == Status::Found);
      REQUIRE(goalG(*jps) == goalG(*astar));  // exact: both count unit and diagonal moves
      REQUIRE(jps->pathCost() == Approx(astar->pathCost()).margin(1e-6));
      REQUIRE(jps->pathCost() == Approx(q.optimal).margin(1e-5));
      REQUIRE(oracle::validSegmentPath(grid, jps->path(), q.start, q.goal));
      jpsExpanded += jps->stats().expanded;
      astarExpanded += astar->stats().expanded;
    }
    INFO(name << ": jps expanded " << jpsExpanded << ", A* " << astarExpanded);
    CHECK(jpsExpanded * 5 < astarExpanded);  // pruning works: far fewer expansions
  }
}

TEST_CASE("jps: step() one expansion at a time gives what run() gives, events included") {
  for (const auto& w : eightConnected(test_scale::scaled(150), 99)) {
    INFO(w.grid.width() << "x" << w.grid.height());
    auto stepped = make("jps"), ran = make("jps");
    stepped->setRecordEvents(true);
    ran->setRecordEvents(true);
    stepped->reset({&w.grid, w.start, w.goal, {}});
    ran->reset({&w.grid, w.start, w.goal, {}});
    ran->run();
    for (int guard = 0; !isDone(stepped->status()); ++guard) {
      REQUIRE(guard < 100000);
      const uint64_t before = stepped->stats().expanded;
      stepped->step();
      REQUIRE(stepped->stats().expanded == before + 1);
    }
    REQUIRE(stepped->status() == ran->status());
    REQUIRE(stepped->path() == ran->path());
    REQUIRE(stepped->stats() == ran->stats());
    const auto &a = stepped->events(), &b = ran->events();
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      REQUIRE(a[i].type == b[i].type);
      REQUIRE(a[i].cell == b[i].cell);
    }
    for (Cell c = 0; c < w.grid.cellCount(); ++c) REQUIRE(stepped->cellFlags(c) == ran->cellFlags(c));
  }
}

TEST_CASE("jps shows scanned cells only while recording, and recording changes nothing else") {
  int scannedTotal = 0, markedTotal = 0;
  for (const auto& w : eightConnected(test_scale::scaled(200), 7)) {
    INFO(w.grid.width() << "x" << w.grid.height());
    auto quiet = make("jps"), recorded = make("jps");
    recorded->setRecordEvents(true);
    quiet->reset({&w.grid, w.start, w.goal, {}});
    recorded->reset({&w.grid, w.start, w.goal, {}});
    quiet->run();
    recorded->run();
    REQUIRE(quiet->status() == recorded->status());
    REQUIRE(quiet->path() == recorded->path());
    REQUIRE(quiet->stats() == recorded->stats());
    REQUIRE(quiet->events().empty());

    std::vector<uint8_t> quietFlags(static_cast<size_t>(w.grid.cellCount())), flags(quietFlags.size());
    quiet->allCellFlags(quietFlags);
    recorded->allCellFlags(flags);
    std::set<Cell> scannedEvents;
    for (const Event& e : recorded->events())
      if (e.type == EventType::Scanned) REQUIRE(scannedEvents.insert(e.cell).second);  // once per search
    for (Cell c = 0; c < w.grid.cellCount(); ++c) {
      const size_t i = static_cast<size_t>(c);
      REQUIRE((quietFlags[i] & kScanned) == 0);
      REQUIRE((flags[i] & ~kScanned) == quietFlags[i]);  // the rest is the same
      const bool scanned = (flags[i] & kScanned) != 0;
      REQUIRE(scanned == (scannedEvents.count(c) == 1));
      if (scanned) REQUIRE_FALSE(w.grid.blocked(c));
      // Intermediate jump points: a cost, never on the open list.
      if (flags[i] & kMarked) {
        REQUIRE((flags[i] & (kOpen | kClosed)) == 0);
        REQUIRE(recorded->cellView(c).g < kInf);
        ++markedTotal;
      }
    }
    for (Cell c : recorded->path()) REQUIRE((recorded->cellFlags(c) & kOnPath) != 0);
    scannedTotal += static_cast<int>(scannedEvents.size());

    // The next search forgets the last one's scanned cells.
    recorded->setRecordEvents(false);
    recorded->reset({&w.grid, w.start, w.goal, {}});
    recorded->run();
    recorded->allCellFlags(flags);
    for (uint8_t f : flags) REQUIRE((f & kScanned) == 0);
  }
  CHECK(scannedTotal > 1000);
  CHECK(markedTotal > 50);
}

TEST_CASE("jps after cellsChanged (and after edits it was not told of) equals a fresh planner") {
  Rng rng(31337);
  int compared = 0;
  for (const auto& w0 : eightConnected(test_scale::scaled(60), 2024)) {
    Grid grid = w0.grid;
    Point start = w0.start, goal = w0.goal;
    auto jps = make("jps");
    jps->reset({&grid, start, goal, {}});
    jps->run();
    for (int round = 0; round < 12; ++round) {
      INFO(grid.width() << "x" << grid.height() << " round " << round);
      std::vector<Cell> changed;
      for (int k = 1 + rng.below(6); k > 0; --k) {
        const Cell c = rng.below(grid.cellCount());
        grid.setBlocked(c, !grid.blocked(c));
        changed.push_back(c);
      }
      grid.setBlocked(start, false);
      grid.setBlocked(goal, false);
      changed.push_back(grid.index(start));
      changed.push_back(grid.index(goal));
      const uint64_t before = jps->stats().expanded, generatedBefore = jps->stats().generated;
      const bool told = round % 3 != 2;
      if (told) {
        // The Navigator's way: changes, then a replan from the same planner.
        jps->cellsChanged(changed);
        jps->replan();
      } else {
        // The GUI's way after painting: a new problem on the edited grid.
        start = {rng.below(grid.width()), rng.below(grid.height())};
        grid.setBlocked(start, false);
        jps->reset({&grid, start, goal, {}});
      }
      jps->run();
      const Outcome fresh = searchAlone(grid, start, goal);
      REQUIRE(jps->status() == fresh.status);
      REQUIRE(jps->path() == fresh.path);
      const uint64_t expanded = told ? jps->stats().expanded - before : jps->stats().expanded;
      const uint64_t generated = told ? jps->stats().generated - generatedBefore : jps->stats().generated;
      REQUIRE(expanded == fresh.expanded);
      REQUIRE(generated == fresh.generated);
      const double optimal = oracle::shortestCost(grid, start, goal);
      if (optimal < kInf) REQUIRE(jps->pathCost() == Approx(optimal).margin(1e-9));
      ++compared;
    }
  }
  CHECK(compared == 12 * static_cast<int>(eightConnected(test_scale::scaled(60), 2024).size()));
}

TEST_CASE("jps on a 4-connected grid expands like A* and finds its costs") {
  auto jps = make("jps"), astar = make("astar");
  int found = 0;
  for (const auto& w : test_worlds::randomWorlds(test_scale::scaled(200), 515)) {
    if (w.grid.connectivity() != Connectivity::Four) continue;
    jps->reset({&w.grid, w.start, w.goal, {}});
    astar->reset({&w.grid, w.start, w.goal, {}});
    REQUIRE(jps->run() == astar->run());
    REQUIRE(jps->path() == astar->path());
    REQUIRE(jps->stats() == astar->stats());
    found += jps->status() == Status::Found;
  }
  CHECK(found > test_scale::scaled(30));
}

TEST_CASE("jps crosses an open room along one diagonal and one straight segment") {
  Grid g(40, 25, Connectivity::Eight);
  auto jps = make("jps");
  jps->reset({&g, {0, 0}, {39, 10}, {}});
  REQUIRE(jps->run() == Status::Found);
  // (0,0) -> (10,10) diagonally, then straight to (39,10): a corner point in
  // between, since the goal's row is reached by the diagonal's straight part.
  const std::vector<Cell> path = jps->path();
  REQUIRE(path.front() == g.index(0, 0));
  REQUIRE(path.back() == g.index(39, 10));
  REQUIRE(path.size() == 3);
  REQUIRE(path[1] == g.index(10, 10));
  CHECK(jps->pathCost() == Approx(10 * kSqrt2 + 29));
  CHECK(jps->stats().expanded <= 2);
}
