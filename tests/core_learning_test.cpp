// RTAA* and LRTA*: the learned heuristic stays admissible and consistent,
// never decreases, follows the update rule of each algorithm, and the
// search-move loop reaches the goal. The loop is driven here directly
// (search, move the start to the end of path(), moveStart(), replan()).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "oracle.h"
#include "test_scale.h"
#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/registry.h"

using namespace replan;

namespace {

constexpr double kTol = 1e-9;

using test_worlds::World;

// 8..25 cells a side, 10-35% obstacles.
std::vector<World> worlds(int count, uint64_t seed) { return test_worlds::randomWorlds(count, seed, {8, 25, 0.1, 0.35}); }

std::vector<double> learnedH(const Planner& p, const Grid& g) {
  std::vector<double> h(static_cast<size_t>(g.cellCount()));
  for (Cell c = 0; c < g.cellCount(); ++c) h[static_cast<size_t>(c)] = p.cellView(c).h;
  return h;
}

// Admissible (<= true distance to the goal), consistent, zero at the goal,
// and nowhere lower than before the search. Returns "" or the first violation
// (one REQUIRE per search keeps the test fast).
std::string soundnessProblem(const std::vector<double>& h, const std::vector<double>& before,
                             const std::vector<double>& distToGoal, const Grid& g, Point goal) {
  if (h[static_cast<size_t>(g.index(goal))] != 0.0) return "h(goal) != 0";
  std::string problem;
  for (Cell c = 0; c < g.cellCount() && problem.empty(); ++c) {
    if (g.blocked(c)) continue;
    const size_t i = static_cast<size_t>(c);
    const std::string where = "cell (" + std::to_string(g.point(c).x) + "," + std::to_string(g.point(c).y) + "): ";
    if (h[i] < before[i]) problem = where + "h decreased";
    else if (distToGoal[i] < kInf && h[i] > distToGoal[i] + kTol) problem = where + "h overestimates";
    g.forEachNeighbor(c, [&](Cell n, double cost) {
      if (problem.empty() && h[i] > cost + h[static_cast<size_t>(n)] + kTol) problem = where + "h inconsistent";
    });
  }
  return problem;
}

// The update rule itself, checked on the planner's own g values:
// RTAA*: h(s) = f(best) - g(s) for every expanded s, and that is >= the old h.
// LRTA*: h(s) = min over neighbours of c(s,s') + h(s') for every expanded s
// (which, had it fallen below the old h and been clamped, would not hold).
std::string updateProblem(const std::string& id, const Planner& p, const std::vector<double>& h,
                          const std::vector<double>& before, const Grid& g) {
  const CellView best = p.cellView(p.path().back());
  const double fBest = best.g + best.h;
  for (Cell s = 0; s < g.cellCount(); ++s) {
    const CellView v = p.cellView(s);
    if (!(v.flags & kClosed)) continue;
    const size_t i = static_cast<size_t>(s);
    const std::string where = "expanded cell (" + std::to_string(g.point(s).x) + "," + std::to_string(g.point(s).y) + "): ";
    if (id == "rtaa") {
      const double raw = fBest - v.g;
      if (raw < before[i] - kTol) return where + "f(best) - g below the old h";
      if (std::abs(h[i] - std::max(raw, before[i])) > kTol) return where + "h != f(best) - g";
    } else {
      double bellman = kInf;
      g.forEachNeighbor(s, [&](Cell n, double cost) { bellman = std::min(bellman, cost + h[static_cast<size_t>(n)]); });
      if (std::abs(h[i] - bellman) > kTol) return where + "h != min c + h(neighbour)";
    }
  }
  return "";
}

struct Trip {
  bool reached = false;
  bool unreachable = false;
  std::vector<Point> positions;          // agent after every move
  std::vector<std::vector<double>> hs;   // learned h after every search
  uint64_t searches = 0;
};

// One search-move loop. stepsPerMove 0: move to the end of path(); else at
// most that many cells along it.
Trip drive(const std::string& id, const World& w, int lookahead, size_t stepsPerMove, bool check,
           size_t maxSearches = 50'000) {
  auto p = makePlanner(id);
  REQUIRE(p != nullptr);
  const std::vector<double> dist = oracle::distancesFrom(w.grid, w.goal);
  SearchOptions o;
  o.lookahead = lookahead;
  p->reset({&w.grid, w.start, w.goal, o});
  // Nothing is learned before the first search ends: the table starts as the heuristic.
  std::vector<double> before = learnedH(*p, w.grid);
  for (Cell c = 0; c < w.grid.cellCount(); ++c)
    REQUIRE(before[static_cast<size_t>(c)] ==
            heuristicValue(defaultHeuristic(w.grid.connectivity()), w.grid.point(c), w.goal));
  Trip trip;
  Point agent = w.start;
  for (size_t round = 0; round < maxSearches; ++round) {
    p->run();
    const std::vector<double> h = learnedH(*p, w.grid);
    if (check) {
      INFO("search " << round + 1);
      REQUIRE(soundnessProblem(h, before, dist, w.grid, w.goal) == "");
      if (p->status() != Status::NoPath) REQUIRE(updateProblem(id, *p, h, before, w.grid) == "");
    }
    trip.hs.push_back(h);
    if (p->status() == Status::NoPath) {
      REQUIRE(dist[static_cast<size_t>(w.grid.index(agent))] == kInf);
      trip.unreachable = true;
      break;
    }
    REQUIRE((p->status() == Status::Found || p->status() == Status::Partial));
    const std::vector<Cell> path = p->path();
    REQUIRE(oracle::validPath(w.grid, path, agent, w.grid.point(path.back())));
    const size_t to = stepsPerMove == 0 ? path.size() - 1 : std::min(path.size() - 1, stepsPerMove);
    agent = w.grid.point(path[to]);
    trip.positions.push_back(agent);
    if (agent == w.goal) {
      trip.reached = true;
      break;
    }
    before = h;
    p->moveStart(agent);
    p->replan();
  }
  trip.searches = p->stats().searches;
  return trip;
}

}  // namespace

TEST_CASE("learned heuristics stay admissible, consistent and monotone, and the agent reaches the goal") {
  const auto ws = worlds(24, 31337);
  int reachedCount = 0, unreachableCount = 0;
  for (const char* id : {"rtaa", "lrta"}) {
    for (int lookahead : {1, 5, 0}) {
      for (size_t stepsPerMove : {size_t{0}, size_t{1}}) {
        for (size_t i = 0; i < ws.size(); ++i) {
          const World& w = ws[i];
          INFO(id << " lookahead " << lookahead << " steps per move " << stepsPerMove << " world " << i << " ("
                  << w.grid.width() << "x" << w.grid.height() << ")");
          const bool reachable = oracle::shortestCost(w.grid, w.start, w.goal) < kInf;
          // With a bounded lookahead an unreachable goal is proved so only when
          // one search exhausts the start's component; otherwise h just keeps
          // rising, so those runs are cut short.
          const Trip t = drive(id, w, lookahead, stepsPerMove, true, reachable || lookahead == 0 ? 50'000 : 300);
          REQUIRE(t.reached == reachable);
          if (reachable) REQUIRE(!t.unreachable);
          if (!reachable && lookahead == 0) REQUIRE(t.unreachable);  // bounded: only if the component is small
          reachedCount += t.reached;
          unreachableCount += t.unreachable;
        }
      }
    }
  }
  REQUIRE(reachedCount > 0);
  REQUIRE(unreachableCount > 0);
}

TEST_CASE("with lookahead 1 RTAA* and LRTA* make the same moves and learn the same values") {
  const auto ws = worlds(test_scale::scaled(40), 2718);
  for (size_t i = 0; i < ws.size(); ++i) {
    INFO("world " << i);
    const Trip a = drive("rtaa", ws[i], 1, 0, false), b = drive("lrta", ws[i], 1, 0, false);
    REQUIRE(a.positions == b.positions);
    REQUIRE(a.hs == b.hs);
    REQUIRE(a.reached == b.reached);
  }
}

TEST_CASE("with more lookahead LRTA* learns at least as much as RTAA* per search") {
  // Koenig & Likhachev 2006: LRTA*'s values dominate RTAA*'s after the same
  // search (RTAA* trades informedness for speed).
  const auto ws = worlds(30, 1618);
  for (size_t i = 0; i < ws.size(); ++i) {
    const World& w = ws[i];
    for (int lookahead : {3, 10, 0}) {
      INFO("world " << i << " lookahead " << lookahead);
      auto r = makePlanner("rtaa"), l = makePlanner("lrta");
      SearchOptions o;
      o.lookahead = lookahead;
      r->reset({&w.grid, w.start, w.goal, o});
      l->reset({&w.grid, w.start, w.goal, o});
      r->run();
      l->run();
      REQUIRE(r->path() == l->path());
      for (Cell c = 0; c < w.grid.cellCount(); ++c) REQUIRE(l->cellView(c).h >= r->cellView(c).h - kTol);
    }
  }
}

TEST_CASE("the learned heuristic survives replan and moveStart, reset and moveGoal clear it") {
  Grid g(12, 6, Connectivity::Four);
  for (int y = 0; y < 5; ++y) g.setBlocked(Point{6, y}, true);  // wall with a gap at the bottom
  for (const char* id : {"rtaa", "lrta"}) {
    INFO(id);
    auto p = makePlanner(id);
    SearchOptions o;
    o.lookahead = 4;
    const Point start{2, 1}, goal{10, 1};
    p->reset({&g, start, goal, o});
    p->run();
    REQUIRE(p->status() == Status::Partial);
    REQUIRE(p->stats().heuristicUpdates > 0);
    const Cell s = g.index(start);
    const double learned = p->cellView(s).h;
    REQUIRE(learned > heuristicValue(Heuristic::Manhattan, start, goal));
    p->moveStart(g.point(p->path().back()));
    p->replan();
    p->run();
    REQUIRE(p->cellView(s).h >= learned);
    REQUIRE(p->stats().searches == 2);
    p->moveGoal(goal);
    REQUIRE(p->cellView(s).h == heuristicValue(Heuristic::Manhattan, start, goal));
    REQUIRE(p->stats().searches == 1);
    p->run();
    p->reset({&g, start, goal, o});
    REQUIRE(p->stats().heuristicUpdates == 0);
    REQUIRE(p->cellView(s).h == heuristicValue(Heuristic::Manhattan, start, goal));
  }
}
