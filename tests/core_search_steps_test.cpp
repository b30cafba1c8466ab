// step() versus run(), the event stream versus the stats, and the documented
// expansion order (tie-breaking, neighbour order, Forward A*/RTAA*/LRTA*
// expanding what A* expands in their first search).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/registry.h"

using namespace replan;

namespace {

const std::vector<std::string> kEngineIds = {"bfs", "dijkstra", "best-first", "astar", "forward-astar", "rtaa", "lrta"};

bool isEnginePlanner(const std::string& id) {
  for (const std::string& e : kEngineIds)
    if (e == id) return true;
  return false;
}

std::unique_ptr<Planner> make(const std::string& id) {
  std::unique_ptr<Planner> p;
  INFO("planner " << id);
  REQUIRE_NOTHROW(p = makePlanner(id));
  REQUIRE(p != nullptr);
  p->setRecordEvents(true);
  return p;
}

using test_worlds::World;

// 1..30 cells a side, 0-35% obstacles.
std::vector<World> worlds(int count, uint64_t seed) { return test_worlds::randomWorlds(count, seed); }

bool sameView(const CellView& a, const CellView& b) {
  return a.g == b.g && a.h == b.h && a.rhs == b.rhs && a.key == b.key && a.flags == b.flags;
}

bool sameEvents(const std::vector<Event>& a, const std::vector<Event>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].type != b[i].type || a[i].cell != b[i].cell || !(a[i].g == b[i].g) || !(a[i].h == b[i].h)) return false;
  return true;
}

size_t countOf(const std::vector<Event>& events, EventType t) {
  size_t n = 0;
  for (const Event& e : events) n += e.type == t;
  return n;
}

// Steps `p` to the end of its current search; for the engine planners every
// step must be exactly one expansion.
void stepToEnd(Planner& p, bool oneExpansionPerStep) {
  for (int guard = 0; !isDone(p.status()); ++guard) {
    REQUIRE(guard < 1'000'000);
    const uint64_t before = p.stats().expanded;
    p.step();
    if (oneExpansionPerStep) REQUIRE(p.stats().expanded == before + 1);
  }
}

void requireSameState(const Planner& a, const Planner& b, const Grid& g) {
  REQUIRE(a.status() == b.status());
  REQUIRE(a.path() == b.path());
  REQUIRE(a.pathCost() == b.pathCost());
  REQUIRE(a.stats() == b.stats());
  for (Cell c = 0; c < g.cellCount(); ++c) {
    INFO("cell " << c);
    REQUIRE(sameView(a.cellView(c), b.cellView(c)));
  }
  REQUIRE(sameEvents(a.events(), b.events()));
}

// Every search in the stream ends with exactly one PathFound or NoPath, and
// the counted events match the stats.
void requireEventsMatchStats(const Planner& p, uint64_t searchesEnded) {
  const auto& ev = p.events();
  const PlannerStats& s = p.stats();
  REQUIRE(countOf(ev, EventType::Expanded) == s.expanded);
  REQUIRE(countOf(ev, EventType::Generated) == s.generated);
  REQUIRE(countOf(ev, EventType::SearchStarted) == s.searches);
  REQUIRE(countOf(ev, EventType::HeuristicUpdated) == s.heuristicUpdates);
  REQUIRE(countOf(ev, EventType::PathFound) + countOf(ev, EventType::NoPath) == searchesEnded);
}

std::vector<Event> expansions(const std::vector<Event>& events) {
  std::vector<Event> out;
  for (const Event& e : events)
    if (e.type == EventType::Expanded) out.push_back(e);
  return out;
}

}  // namespace

TEST_CASE("step() until done and run() leave every planner in the same state") {
  const auto ws = worlds(120, 77);
  for (const PlannerInfo& info : plannerRegistry()) DYNAMIC_SECTION("planner " << info.id) {
    for (int lookahead : {0, 7}) {
      if (lookahead && info.params.empty()) continue;
      auto stepped = make(info.id), ran = make(info.id);
      const bool engine = isEnginePlanner(info.id);
      for (size_t i = 0; i < ws.size(); ++i) {
        World w = ws[i];
        INFO(info.id << " lookahead " << lookahead << " world " << i << " (" << w.grid.width() << "x"
                     << w.grid.height() << ")");
        SearchOptions o;
        o.lookahead = lookahead;
        if (i % 3 == 1) o.tieBreak = TieBreak::SmallerG;
        if (i % 4 == 2) o.order = NeighborOrder::parse("DRUL");
        stepped->reset({&w.grid, w.start, w.goal, o});
        ran->reset({&w.grid, w.start, w.goal, o});
        stepToEnd(*stepped, engine);
        ran->run();
        requireSameState(*stepped, *ran, w.grid);
        requireEventsMatchStats(*stepped, 1);

        // A second search after the agent moved and a cell on its way changed.
        const std::vector<Cell> path = ran->path();
        if (path.size() < 3) continue;
        const Point next = w.grid.point(path[1]);
        const Cell changed = path[2];
        if (w.grid.point(changed) == w.goal) continue;
        w.grid.setBlocked(changed, true);
        for (Planner* p : {stepped.get(), ran.get()}) {
          p->cellsChanged(std::span<const Cell>(&changed, 1));
          p->moveStart(next);
          p->replan();
        }
        stepToEnd(*stepped, engine);
        ran->run();
        requireSameState(*stepped, *ran, w.grid);
        requireEventsMatchStats(*stepped, 2);
      }
    }
  }
}

TEST_CASE("step() and run() are no-ops once a search is done") {
  Grid g(6, 6, Connectivity::Eight);
  for (const std::string& id : kEngineIds) {
    auto p = make(id);
    p->reset({&g, {0, 0}, {5, 5}, {}});
    REQUIRE(p->run() == Status::Found);
    const PlannerStats s = p->stats();
    const size_t events = p->events().size();
    REQUIRE(p->step() == Status::Found);
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->stats() == s);
    REQUIRE(p->events().size() == events);
  }
}

TEST_CASE("events are recorded only when asked for") {
  Grid g(8, 8, Connectivity::Eight);
  for (const std::string& id : kEngineIds) {
    auto p = make(id);
    p->setRecordEvents(false);
    p->reset({&g, {0, 0}, {7, 5}, {}});
    p->run();
    REQUIRE(p->stats().expanded > 0);
    REQUIRE(p->events().empty());
  }
}

TEST_CASE("the first search of forward-astar, rtaa and lrta expands exactly what astar expands") {
  const auto ws = worlds(200, 4242);
  auto astar = make("astar");
  for (const char* id : {"forward-astar", "rtaa", "lrta"}) {
    auto p = make(id);
    for (size_t i = 0; i < ws.size(); ++i) {
      const World& w = ws[i];
      SearchOptions o;
      if (i % 3 == 0) o.tieBreak = TieBreak::SmallerG;
      if (i % 5 == 1) o.order = NeighborOrder::parse("RDLU");
      if (i % 7 == 3) o.heuristic = w.grid.connectivity() == Connectivity::Eight ? Heuristic::Euclidean : Heuristic::Zero;
      INFO(id << " world " << i);
      astar->reset({&w.grid, w.start, w.goal, o});
      astar->run();
      const auto reference = expansions(astar->events());
      for (int lookahead : {0, 1, 5, 40}) {
        if (lookahead && std::string(id) == "forward-astar") continue;
        o.lookahead = lookahead;
        INFO("lookahead " << lookahead);
        p->reset({&w.grid, w.start, w.goal, o});
        p->run();
        const auto got = expansions(p->events());
        const size_t n = lookahead ? std::min<size_t>(static_cast<size_t>(lookahead), reference.size())
                                   : reference.size();
        REQUIRE(got.size() == n);
        for (size_t k = 0; k < n; ++k) {
          REQUIRE(got[k].cell == reference[k].cell);
          REQUIRE(got[k].g == reference[k].g);
          REQUIRE(got[k].h == reference[k].h);
        }
        if (n == reference.size()) REQUIRE(p->path() == astar->path());
      }
    }
  }
}

TEST_CASE("forward-astar's replan is a fresh A* from the moved start") {
  const auto ws = worlds(60, 99);
  auto fwd = make("forward-astar"), astar = make("astar");
  for (const World& w : ws) {
    fwd->reset({&w.grid, w.start, w.goal, {}});
    fwd->run();
    if (fwd->path().size() < 2) continue;
    const Point next = w.grid.point(fwd->path()[1]);
    fwd->takeEvents();
    fwd->moveStart(next);
    fwd->replan();
    fwd->run();
    astar->reset({&w.grid, next, w.goal, {}});
    astar->run();
    REQUIRE(fwd->stats().searches == 2);
    REQUIRE(fwd->path() == astar->path());
    const auto a = expansions(fwd->events()), b = expansions(astar->events());
    REQUIRE(a.size() == b.size());
    for (size_t k = 0; k < a.size(); ++k) REQUIRE(a[k].cell == b[k].cell);
  }
}

TEST_CASE("neighbour order sets the generation order, FIFO keeps it among equal keys") {
  // Empty 4-connected 5x5 grid, start in the centre: the four neighbours all
  // have the same priority in BFS and Dijkstra, so they are expanded in the
  // neighbour order.
  Grid g(5, 5, Connectivity::Four);
  const Point c{2, 2};
  for (const char* id : {"bfs", "dijkstra"}) {
    for (const char* order : {"ULDR", "RDLU", "LURD"}) {
      INFO(id << " order " << order);
      auto p = make(id);
      SearchOptions o;
      o.order = NeighborOrder::parse(order);
      p->reset({&g, c, {0, 0}, o});
      p->run();
      const auto ex = expansions(p->events());
      REQUIRE(ex.size() >= 5);
      REQUIRE(ex[0].cell == g.index(c));
      for (int k = 0; k < 4; ++k) {
        const Dir d = o.order.cardinal[static_cast<size_t>(k)];
        const Point n{c.x + kDirDx[static_cast<size_t>(d)], c.y + kDirDy[static_cast<size_t>(d)]};
        REQUIRE(ex[static_cast<size_t>(k) + 1].cell == g.index(n));
      }
    }
  }
}

TEST_CASE("the g tie-break: larger g dives to the goal, smaller g fills the f-contour") {
  // Empty 4-connected 5x5 grid from (0,0) to (4,4) with manhattan: every cell
  // of the square has f = 8.
  Grid g(5, 5, Connectivity::Four);
  auto p = make("astar");
  SearchOptions o;
  o.tieBreak = TieBreak::LargerG;
  p->reset({&g, {0, 0}, {4, 4}, o});
  p->run();
  auto ex = expansions(p->events());
  REQUIRE(p->stats().expanded == 8);  // only the path, goal not expanded
  for (size_t k = 0; k < ex.size(); ++k) REQUIRE(ex[k].g == static_cast<double>(k));
  // Neighbour order U,L,D,R: down is generated before right, FIFO keeps it first.
  REQUIRE(p->path()[1] == g.index(0, 1));
  REQUIRE(p->path()[2] == g.index(0, 2));

  o.order = NeighborOrder::parse("RDLU");
  p->reset({&g, {0, 0}, {4, 4}, o});
  p->run();
  REQUIRE(p->stats().expanded == 8);
  REQUIRE(p->path()[1] == g.index(1, 0));
  REQUIRE(p->path()[2] == g.index(2, 0));

  o = {};
  o.tieBreak = TieBreak::SmallerG;
  p->reset({&g, {0, 0}, {4, 4}, o});
  p->run();
  ex = expansions(p->events());
  REQUIRE(p->stats().expanded == 24);  // every cell but the goal
  for (size_t k = 1; k < ex.size(); ++k) REQUIRE(ex[k].g >= ex[k - 1].g);
  REQUIRE(p->pathCost() == 8.0);
}

TEST_CASE("equal-cost routes tie exactly: A* walks straight across an empty 8-connected grid") {
  // With floating-point costs, routes mixing the same unit and diagonal moves
  // in another order differed by an ulp and A* swept most of the grid.
  for (auto [w, h, gx, gy] : {std::array<int, 4>{200, 200, 199, 77}, {64, 64, 63, 40}, {50, 50, 17, 49}}) {
    Grid g(w, h, Connectivity::Eight);
    for (const char* id : {"astar", "forward-astar", "rtaa", "lrta"}) {
      INFO(id << " " << w << "x" << h);
      auto p = make(id);
      p->reset({&g, {0, 0}, {gx, gy}, {}});
      p->run();
      REQUIRE(p->stats().expanded == p->path().size() - 1);
      REQUIRE(p->pathCost() == Approx((std::max(gx, gy) - std::min(gx, gy)) + kSqrt2 * std::min(gx, gy)));
    }
  }
}

TEST_CASE("greedy best-first follows h alone") {
  // Open 9x5 grid: greedy walks straight at the goal, one expansion per column,
  // h falling at every step.
  Grid g(9, 5, Connectivity::Four);
  auto p = make("best-first");
  p->reset({&g, {0, 2}, {8, 2}, {}});
  p->run();
  REQUIRE(p->stats().expanded == 8);  // straight line, one cell per column
  const auto ex = expansions(p->events());
  for (size_t k = 1; k < ex.size(); ++k) REQUIRE(ex[k].h < ex[k - 1].h);
  REQUIRE(p->cellView(g.index(4, 2)).h == 4.0);
  REQUIRE(p->cellView(g.index(4, 2)).g == 4.0);
}

TEST_CASE("cellView shows g, h and flags, with h = 0 for BFS and Dijkstra") {
  Grid g(7, 4, Connectivity::Eight);
  g.setBlocked(Point{3, 1}, true);
  g.setBlocked(Point{3, 2}, true);
  for (const std::string& id : kEngineIds) {
    INFO(id);
    auto p = make(id);
    p->reset({&g, {0, 0}, {6, 3}, {}});
    p->run();
    const bool noH = id == "bfs" || id == "dijkstra";
    size_t onPath = 0;
    for (Cell c = 0; c < g.cellCount(); ++c) {
      const CellView v = p->cellView(c);
      const Point pt = g.point(c);
      if (noH) REQUIRE(v.h == 0.0);
      else if (id != "rtaa" && id != "lrta") REQUIRE(v.h == heuristicValue(Heuristic::Octile, pt, Point{6, 3}));
      if (v.flags & kOnPath) ++onPath;
      REQUIRE(!((v.flags & kOpen) && (v.flags & kClosed)));
      if (v.flags & (kOpen | kClosed)) REQUIRE(v.g < kInf);
      else REQUIRE(v.g == kInf);
    }
    REQUIRE(onPath == p->path().size());
    REQUIRE(p->cellView(-1).g == kInf);
    REQUIRE(p->cellView(g.cellCount()).flags == 0);
  }
}

TEST_CASE("cellView g is a + b*sqrt(2) for a unit and b diagonal moves, bit for bit") {
  const auto ws = worlds(60, 555);
  auto p = make("astar");
  for (const World& w : ws) {
    p->reset({&w.grid, w.start, w.goal, {}});
    if (p->run() != Status::Found) continue;
    const std::vector<Cell> path = p->path();
    int a = 0, b = 0;
    for (size_t k = 0; k < path.size(); ++k) {
      if (k > 0) (w.grid.edgeCost(path[k - 1], path[k]) == 1.0 ? a : b) += 1;
      REQUIRE(p->cellView(path[k]).g == static_cast<double>(a) + static_cast<double>(b) * kSqrt2);
    }
  }
}

TEST_CASE("cellView h is the heuristic on grids of many widths") {
  // Guards the engine's division-free row computation.
  for (int w : {1, 2, 3, 7, 62, 63, 64, 65, 126, 127, 128, 200, 255, 256, 511, 1000}) {
    Grid g(w, 3, Connectivity::Eight);
    auto p = make("astar");
    const Point goal{w - 1, 2};
    p->reset({&g, {0, 0}, goal, {}});
    for (Cell c = 0; c < g.cellCount(); ++c)
      REQUIRE(p->cellView(c).h == heuristicValue(Heuristic::Octile, g.point(c), goal));
    p->run();
    REQUIRE(p->status() == Status::Found);
    for (const Event& e : p->events())
      if (e.type == EventType::Generated || e.type == EventType::Expanded)
        REQUIRE(e.h == heuristicValue(Heuristic::Octile, g.point(e.cell), goal));
  }
}

TEST_CASE("before reset() the engine planners are idle and every call is safe") {
  for (const std::string& id : kEngineIds) {
    INFO(id);
    auto p = make(id);
    const Cell c = 3;
    p->cellsChanged(std::span<const Cell>(&c, 1));
    p->moveStart({1, 1});
    p->replan();
    REQUIRE(p->step() == Status::Idle);
    REQUIRE(p->run() == Status::Idle);
    REQUIRE(p->path().empty());
    REQUIRE(p->cellView(0).g == kInf);
    REQUIRE(p->stats().searches == 0);
  }
}

TEST_CASE("a grid that changes size between searches is picked up by replan()") {
  for (const std::string& id : kEngineIds) {
    INFO(id);
    auto p = make(id);
    Grid g(6, 4, Connectivity::Four);
    p->reset({&g, {0, 0}, {2, 3}, {}});
    p->run();
    REQUIRE(p->pathCost() == 5.0);
    g = Grid(3, 9, Connectivity::Four);  // same object, new size: no reset()
    g.setBlocked(Point{1, 1}, true);
    p->moveStart({1, 8});
    p->replan();
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->path().front() == g.index(1, 8));
    REQUIRE(p->pathCost() == 6.0);
    for (Cell c = 0; c < g.cellCount(); ++c) REQUIRE(p->cellView(c).g >= 0.0);
  }
}

TEST_CASE("cellFlags equals cellView().flags for every planner, mid-search and after a repair") {
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    Grid g = randomGrid(23, 17, 0.25, 99, Connectivity::Eight);
    g.setBlocked(Point{0, 0}, false);
    g.setBlocked(Point{22, 16}, false);
    std::unique_ptr<Planner> p = info.make();
    auto same = [&] {
      for (Cell c = 0; c < g.cellCount(); ++c) REQUIRE(p->cellFlags(c) == p->cellView(c).flags);
    };
    same();  // before reset
    p->reset({&g, {0, 0}, {22, 16}, {}});
    for (int i = 0; i < 20; ++i) p->step();
    same();
    p->run();
    same();
    g.setBlocked(Point{11, 8}, !g.blocked(Point{11, 8}));
    const Cell changed = g.index(11, 8);
    p->cellsChanged(std::span<const Cell>(&changed, 1));
    p->replan();
    p->run();
    same();
  }
}
