// IDA*: the oracle's cost on small random grids and mazes (NoPath when the
// goal is unreachable), thresholds that rise to exactly the path cost, memory
// held in the stack of the current path (no g anywhere else), the canonical
// move pruning (one route per cell in open space), the work bound, and step()
// against run().
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "oracle.h"
#include "random_worlds.h"
#include "test_scale.h"
#include "replan/generators.h"
#include "replan/navigator.h"
#include "replan/registry.h"

using namespace replan;

namespace {

using test_worlds::World;

std::unique_ptr<Planner> makeIda(bool events = false) {
  std::unique_ptr<Planner> p = makePlanner("ida-star");
  REQUIRE(p != nullptr);
  p->setRecordEvents(events);
  return p;
}

// Up to 12x12, 0-40% obstacles, alternating 4- and 8-connected.
std::vector<World> smallWorlds(int count, uint64_t seed) {
  return test_worlds::randomWorlds(test_scale::scaled(count), seed, {1, 12, 0.0, 0.4});
}

std::string describe(const World& w) {
  return std::to_string(w.grid.width()) + "x" + std::to_string(w.grid.height()) +
         (w.grid.connectivity() == Connectivity::Four ? " 4-conn" : " 8-conn") + " start " +
         std::to_string(w.start.x) + "," + std::to_string(w.start.y) + " goal " + std::to_string(w.goal.x) + "," +
         std::to_string(w.goal.y);
}

// Checks one finished search against the oracle.
void requireOracleAnswer(const Planner& p, const World& w) {
  const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
  if (optimal == kInf) {
    REQUIRE(p.status() == Status::NoPath);
    REQUIRE(p.path().empty());
    return;
  }
  REQUIRE(p.status() == Status::Found);
  double cost = -1;
  REQUIRE(oracle::validPath(w.grid, p.path(), w.start, w.goal, &cost));
  REQUIRE(cost == Approx(optimal).margin(1e-9));
  REQUIRE(p.pathCost() == Approx(optimal).margin(1e-9));
}

// Free cells the start can reach (a bound on any simple path from it).
size_t regionSize(const Grid& g, Point start) {
  size_t n = 0;
  for (double d : oracle::distancesFrom(g, start)) n += d < kInf;
  return n;
}

}  // namespace

TEST_CASE("ida-star gives the oracle's cost on small random grids, NoPath when unreachable") {
  int reachable = 0, unreachable = 0;
  for (const World& w : smallWorlds(2000, 5150)) {
    INFO(describe(w));
    auto p = makeIda();
    p->reset({&w.grid, w.start, w.goal, {}});
    p->run();
    requireOracleAnswer(*p, w);
    (p->status() == Status::Found ? reachable : unreachable)++;
  }
  REQUIRE(reachable >= test_scale::scaled(1000));
  REQUIRE(unreachable >= test_scale::scaled(100));
}

TEST_CASE("ida-star stays optimal with other admissible heuristics and neighbour orders") {
  const auto worlds = smallWorlds(1000, 77);
  for (size_t i = 0; i < worlds.size(); ++i) {
    const World& w = worlds[i];
    INFO(describe(w));
    SearchOptions o;
    o.heuristic = i % 2 ? Heuristic::Euclidean : Heuristic::Chebyshev;  // both admissible on both connectivities
    o.order = NeighborOrder::parse(i % 3 ? "RDLU" : "DLUR");
    o.tieBreak = TieBreak::SmallerG;  // no meaning for IDA*: must not matter
    auto p = makeIda();
    p->reset({&w.grid, w.start, w.goal, o});
    p->run();
    requireOracleAnswer(*p, w);
  }
}

TEST_CASE("ida-star gives the oracle's cost on mazes and rooms") {
  for (Connectivity c : {Connectivity::Four, Connectivity::Eight})
    for (GeneratorKind kind : {GeneratorKind::RecursiveDivision, GeneratorKind::DepthFirst, GeneratorKind::Rooms})
      for (uint64_t seed = 1; seed <= static_cast<uint64_t>(test_scale::scaled(8)); ++seed) {
        GeneratorParams gp;
        gp.kind = kind;
        gp.width = 11 + static_cast<int>(seed);
        gp.height = 19 - static_cast<int>(seed);
        gp.seed = seed;
        gp.connectivity = c;
        World w{generate(gp), {0, 0}, {gp.width - 1, gp.height - 1}};
        w.grid.setBlocked(w.start, false);
        w.grid.setBlocked(w.goal, false);
        INFO(generatorName(kind) << " seed " << seed << " " << describe(w));
        auto p = makeIda();
        p->reset({&w.grid, w.start, w.goal, {}});
        p->run();
        requireOracleAnswer(*p, w);
      }
}

TEST_CASE("ida-star thresholds rise strictly from h(start) to exactly the path cost, children stay under them") {
  int iterated = 0;
  for (const World& w : smallWorlds(1000, 31337)) {
    INFO(describe(w));
    auto p = makeIda(true);
    p->reset({&w.grid, w.start, w.goal, {}});
    p->run();
    requireOracleAnswer(*p, w);
    std::vector<double> thresholds;
    double threshold = kInf;
    bool startNext = false;
    for (const Event& e : p->events()) {
      if (e.type == EventType::IterationStarted) {
        threshold = e.g;
        thresholds.push_back(e.g);
        startNext = true;
      } else if (e.type == EventType::Expanded) {
        // Every iteration begins at the start.
        if (startNext) REQUIRE(e.cell == w.grid.index(w.start));
        startNext = false;
      } else if (e.type == EventType::Generated) {
        REQUIRE(e.g + e.h <= threshold + 1e-9);
      }
    }
    if (p->status() == Status::NoPath || w.start == w.goal) {
      REQUIRE(thresholds.empty());  // unreachable: known before any iteration
      continue;
    }
    REQUIRE(!thresholds.empty());
    REQUIRE(thresholds.front() == p->cellView(w.grid.index(w.start)).h);
    for (size_t i = 1; i < thresholds.size(); ++i) REQUIRE(thresholds[i - 1] < thresholds[i]);
    const Event& last = p->events().back();
    REQUIRE(last.type == EventType::PathFound);
    REQUIRE(thresholds.back() == last.g);  // exact costs: the same a + b*sqrt(2)
    REQUIRE(last.g == Approx(p->pathCost()).margin(1e-9));
    iterated += thresholds.size() > 1;
  }
  REQUIRE(iterated >= test_scale::scaled(100));  // many searches needed more than one iteration
}

TEST_CASE("ida-star keeps its state on the stack: a simple path from the start, g nowhere else") {
  size_t deepest = 0;
  for (const World& w : smallWorlds(200, 4096)) {
    INFO(describe(w));
    auto p = makeIda();
    p->reset({&w.grid, w.start, w.goal, {}});
    const size_t region = regionSize(w.grid, w.start);
    const Cell start = w.grid.index(w.start);
    for (int steps = 0; !isDone(p->status()); ++steps) {
      REQUIRE(steps < 2'000'000);
      p->step();
      size_t depth = 0;
      for (Cell c = 0; c < w.grid.cellCount(); ++c) {
        const CellView v = p->cellView(c);
        const bool onStack = (v.flags & kOpen) != 0;
        const bool goalOfPath = p->status() == Status::Found && c == w.grid.index(w.goal);
        REQUIRE(std::isfinite(v.g) == (onStack || goalOfPath));
        if (!onStack) continue;
        ++depth;
        REQUIRE(!w.grid.blocked(c));
        REQUIRE((v.flags & kClosed) == 0);  // kOpen and kClosed exclude each other
        if (c == start) {
          REQUIRE(v.g == 0);
          continue;
        }
        // Every stack cell but the start follows a stack neighbour with a smaller g.
        bool follows = false;
        w.grid.forEachNeighbor(c, [&](Cell n, double cost) {
          const CellView u = p->cellView(n);
          if ((u.flags & kOpen) && u.g + cost == Approx(v.g).margin(1e-9)) follows = true;
        });
        REQUIRE(follows);
      }
      REQUIRE(depth <= region);
      deepest = std::max(deepest, depth);
      if (p->status() == Status::Found) REQUIRE(p->path().size() == depth + (w.start == w.goal ? 0 : 1));
    }
  }
  REQUIRE(deepest >= 10);  // the walk really went deep
}

TEST_CASE("ida-star expands no cell twice within an iteration on open grids (canonical moves)") {
  Rng rng(8080);
  for (int i = 0; i < test_scale::scaled(60); ++i) {
    const Connectivity c = i % 2 ? Connectivity::Eight : Connectivity::Four;
    const Grid g(2 + rng.below(30), 2 + rng.below(30), c);
    const Point s{rng.below(g.width()), rng.below(g.height())}, t{rng.below(g.width()), rng.below(g.height())};
    INFO(g.width() << "x" << g.height() << " " << int(c) << "-conn");
    auto p = makeIda(true);
    p->reset({&g, s, t, {}});
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->pathCost() == Approx(oracle::shortestCost(g, s, t)).margin(1e-9));
    std::set<Cell> expanded;
    for (const Event& e : p->events()) {
      if (e.type == EventType::IterationStarted) expanded.clear();
      if (e.type == EventType::Expanded) REQUIRE(expanded.insert(e.cell).second);
    }
    // The default heuristic is exact on an empty grid: one iteration straight to the goal.
    REQUIRE(p->stats().expanded == p->path().size() - 1);
  }
}

namespace {

// 200x200, 8-connected, a wall down the middle open only at the bottom: the
// goal right of the wall is near by h and far by path, which IDA* pays for
// with many iterations over the whole left half.
Grid wallGrid() {
  Grid g(200, 200, Connectivity::Eight);
  for (int y = 0; y < 199; ++y) g.setBlocked(Point{100, y}, true);
  return g;
}

}  // namespace

TEST_CASE("ida-star ends in WorkBound after exactly max-expansions expansions") {
  const Grid g = wallGrid();
  const Point s{0, 0}, t{199, 0};
  REQUIRE(std::isfinite(oracle::shortestCost(g, s, t)));
  SearchOptions o;
  REQUIRE(setParam(o, "max-expansions", 10000));
  auto p = makeIda(true);
  p->reset({&g, s, t, o});
  REQUIRE(p->run() == Status::WorkBound);
  REQUIRE(p->stats().expanded == 10000);
  REQUIRE(p->path().empty());
  REQUIRE(p->pathCost() == kInf);
  const std::vector<Event>& ev = p->events();
  REQUIRE(ev.back().type == EventType::WorkBoundReached);
  size_t bounds = 0, ends = 0, iterations = 0;
  for (const Event& e : ev) {
    bounds += e.type == EventType::WorkBoundReached;
    ends += e.type == EventType::PathFound || e.type == EventType::NoPath;
    iterations += e.type == EventType::IterationStarted;
  }
  REQUIRE(bounds == 1);
  REQUIRE(ends == 0);
  REQUIRE(iterations > 1);
  REQUIRE(p->step() == Status::WorkBound);  // done: a no-op
  REQUIRE(p->stats().expanded == 10000);

  // The bound counts per search: the next one gets as many again.
  p->replan();
  REQUIRE(p->run() == Status::WorkBound);
  REQUIRE(p->stats().expanded == 20000);
  REQUIRE(p->stats().searches == 2);

  // Stepped, it stops at the same expansion.
  auto stepped = makeIda(true);
  stepped->reset({&g, s, t, o});
  uint64_t steps = 0;
  while (!isDone(stepped->status())) {
    stepped->step();
    ++steps;
  }
  REQUIRE(stepped->status() == Status::WorkBound);
  REQUIRE(steps == 10000);

  // In the Navigator a work-bound search gives up.
  NavigatorOptions known;
  known.knownWorld = true;
  auto navPlanner = makeIda();
  Navigator nav(g, s, t, *navPlanner, o, known);
  nav.run();
  REQUIRE(nav.phase() == NavPhase::GaveUp);
  REQUIRE_FALSE(nav.result().reached);
  REQUIRE_FALSE(nav.result().unreachable);
}

TEST_CASE("ida-star: step() until done and run() give the same state, also at the work bound") {
  const auto worlds = smallWorlds(150, 999);
  for (size_t i = 0; i < worlds.size(); ++i) {
    World w = worlds[i];
    INFO(describe(w));
    SearchOptions o;
    if (i % 3 == 0) o.maxExpansions = 1 + i % 40;  // ends mid-iteration on the harder ones
    if (i % 4 == 1) o.order = NeighborOrder::parse("RULD");
    auto stepped = makeIda(true), ran = makeIda(true);
    auto compare = [&] {
      REQUIRE(stepped->status() == ran->status());
      REQUIRE(stepped->path() == ran->path());
      REQUIRE(stepped->stats() == ran->stats());
      for (Cell c = 0; c < w.grid.cellCount(); ++c) {
        const CellView a = stepped->cellView(c), b = ran->cellView(c);
        REQUIRE((a.g == b.g && a.h == b.h && a.flags == b.flags));
      }
      const auto& ea = stepped->events();
      const auto& eb = ran->events();
      REQUIRE(ea.size() == eb.size());
      for (size_t k = 0; k < ea.size(); ++k)
        REQUIRE((ea[k].type == eb[k].type && ea[k].cell == eb[k].cell && ea[k].g == eb[k].g && ea[k].h == eb[k].h));
    };
    // One expansion per step; only the step that finds the goal unreachable expands nothing.
    auto stepToEnd = [&] {
      while (!isDone(stepped->status())) {
        const uint64_t before = stepped->stats().expanded;
        stepped->step();
        if (stepped->status() != Status::NoPath) REQUIRE(stepped->stats().expanded == before + 1);
      }
    };
    stepped->reset({&w.grid, w.start, w.goal, o});
    ran->reset({&w.grid, w.start, w.goal, o});
    stepToEnd();
    ran->run();
    compare();
    if (stepped->status() == Status::WorkBound) REQUIRE(stepped->stats().expanded == o.maxExpansions);

    // A second search after a change on the way and a start move.
    const std::vector<Cell> path = ran->path();
    if (path.size() < 3 || w.grid.point(path[2]) == w.goal) continue;
    const Cell changed = path[2];
    w.grid.setBlocked(changed, true);
    for (Planner* p : {stepped.get(), ran.get()}) {
      p->cellsChanged(std::span<const Cell>(&changed, 1));
      p->moveStart(w.grid.point(path[1]));
      p->replan();
    }
    stepToEnd();
    ran->run();
    compare();
    if (ran->status() != Status::WorkBound) requireOracleAnswer(*ran, World{w.grid, w.grid.point(path[1]), w.goal});
  }
}

TEST_CASE("ida-star answers start == goal with Found at once, a blocked or outside end with NoPath") {
  Grid g(7, 5, Connectivity::Four);
  g.setBlocked(Point{3, 2}, true);
  auto p = makeIda(true);
  p->reset({&g, {1, 1}, {1, 1}, {}});
  REQUIRE(p->status() == Status::Found);
  REQUIRE(p->path() == std::vector<Cell>{g.index(1, 1)});
  REQUIRE(p->stats().expanded == 0);
  REQUIRE((p->cellFlags(g.index(1, 1)) & kOnPath) != 0);
  for (auto [s, t] : {std::pair{Point{3, 2}, Point{0, 0}}, std::pair{Point{0, 0}, Point{3, 2}},
                      std::pair{Point{-1, 0}, Point{0, 0}}, std::pair{Point{0, 0}, Point{0, 5}}}) {
    p->reset({&g, s, t, {}});
    REQUIRE(p->run() == Status::NoPath);
    REQUIRE(p->stats().expanded == 0);
    REQUIRE(p->path().empty());
  }
}
