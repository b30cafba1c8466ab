// Planner-specific promises on weighted terrain, beyond the registry-wide
// core_terrain_search_test: RTAA*/LRTA* keep their learned h admissible and
// consistent, MPGAA*'s repairs after cost changes equal a fresh search, ARA*'s
// episodes stay within epsilon, and the cost-blind BFS ones still find the
// fewest moves. The reference is the independent weighted Dijkstra.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "random_worlds.h"
#include "replan/generators.h"
#include "replan/registry.h"
#include "terrain_oracle.h"
#include "test_scale.h"

using namespace replan;

namespace {

constexpr double kTol = 1e-9;

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Free cells get costs 1..maxCost (at least one stays 1 on most maps, so the
// heuristic's scale rarely moves).
std::vector<test_worlds::World> terrainWorlds(int count, uint64_t seed, int maxCost) {
  std::vector<test_worlds::World> worlds = test_worlds::randomWorlds(count, seed, {6, 22, 0.05, 0.3});
  Rng rng(seed + 99);
  for (auto& w : worlds)
    for (Cell c = 0; c < w.grid.cellCount(); ++c)
      if (!w.grid.blocked(c) && rng.below(2) == 0) w.grid.setCost(c, static_cast<uint8_t>(1 + rng.below(maxCost)));
  return worlds;
}

// "" or the first cell where h overestimates, is inconsistent, or fell.
std::string learnedProblem(const Planner& p, const Grid& g, Point goal, std::vector<double>& before) {
  const std::vector<double> dist = terrain_oracle::distancesFrom(g, goal);  // moves are symmetric
  std::vector<double> h(static_cast<size_t>(g.cellCount()));
  for (Cell c = 0; c < g.cellCount(); ++c) h[static_cast<size_t>(c)] = p.cellView(c).h;
  if (h[static_cast<size_t>(g.index(goal))] != 0.0) return "h(goal) != 0";
  for (Cell c = 0; c < g.cellCount(); ++c) {
    if (g.blocked(c)) continue;
    const size_t i = static_cast<size_t>(c);
    const Point a = g.point(c);
    const std::string where = "(" + std::to_string(a.x) + "," + std::to_string(a.y) + "): ";
    if (!before.empty() && h[i] < before[i] - kTol) return where + "h fell";
    if (!std::isinf(dist[i]) && h[i] > dist[i] * (1 + kTol) + kTol) return where + "h overestimates";
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const double m = terrain_oracle::moveCost(g, a.x, a.y, dx, dy);
        if (m > 0 && h[i] > m + h[static_cast<size_t>(g.index(a.x + dx, a.y + dy))] + kTol * h[i] + kTol)
          return where + "h inconsistent";
      }
  }
  before = h;
  return "";
}

int moves(const std::vector<Cell>& path) { return static_cast<int>(path.size()) - 1; }

}  // namespace

TEST_CASE("RTAA* and LRTA* on terrain: learned h stays admissible and consistent, also as cells get dearer") {
  const auto worlds = terrainWorlds(test_scale::scaled(30), 8080, 20);
  int reached = 0;
  for (const char* id : {"rtaa", "lrta"})
    for (int lookahead : {1, 6})
      for (size_t wi = 0; wi < worlds.size(); ++wi) {
        Grid g = worlds[wi].grid;
        const Point goal = worlds[wi].goal;
        Point agent = worlds[wi].start;
        if (std::isinf(terrain_oracle::shortestCost(g, agent, goal))) continue;
        INFO(id << " lookahead " << lookahead << " world " << wi);
        Rng rng(wi + 5);
        SearchOptions o;
        o.lookahead = lookahead;
        auto p = makePlanner(id);
        p->reset({&g, agent, goal, o});
        std::vector<double> before;
        for (int round = 0; round < 20'000 && !(agent == goal); ++round) {
          p->run();
          REQUIRE(learnedProblem(*p, g, goal, before) == "");
          REQUIRE((p->status() == Status::Found || p->status() == Status::Partial));
          const std::vector<Cell> path = p->path();
          double cost = 0;
          REQUIRE(terrain_oracle::validPath(g, path, agent, g.point(path.back()), &cost));
          agent = g.point(path[1 < path.size() ? 1 : 0]);
          p->moveStart(agent);
          if (round % 5 == 4) {  // a free cell away from the agent and goal gets dearer
            const Cell c = rng.below(g.cellCount());
            if (!g.blocked(c) && !(g.point(c) == agent) && !(g.point(c) == goal) && g.cost(c) < 200) {
              g.setCost(c, static_cast<uint8_t>(g.cost(c) + 30));
              const std::vector<Cell> changed{c};
              p->cellsChanged(changed);
            }
          }
          p->replan();
        }
        REQUIRE(agent == goal);
        ++reached;
      }
  REQUIRE(reached > 0);
}

TEST_CASE("MPGAA* on terrain: after dearer and cheaper cells every plan costs what a fresh A* finds") {
  const auto worlds = terrainWorlds(test_scale::scaled(60), 4711, 12);
  uint64_t repairs = 0, joins = 0, plans = 0;
  for (size_t wi = 0; wi < worlds.size(); ++wi) {
    Grid g = worlds[wi].grid;
    g.setCost(worlds[wi].goal, 1);  // a cost-1 cell that never changes: the heuristic's scale stays put
    const Point goal = worlds[wi].goal;
    Point agent = worlds[wi].start;
    Rng rng(wi * 3 + 1);
    auto p = makePlanner("mpgaa-star"), fresh = makePlanner("astar");
    p->reset({&g, agent, goal, {}});
    for (int round = 0; round < 12; ++round) {
      p->run();
      fresh->reset({&g, agent, goal, {}});
      fresh->run();
      INFO("world " << wi << " round " << round);
      REQUIRE(p->status() == fresh->status());
      if (p->status() != Status::Found) break;
      double cost = 0;
      REQUIRE(terrain_oracle::validPath(g, p->path(), agent, goal, &cost));
      REQUIRE(near(cost, fresh->pathCost()));
      ++plans;
      if (!p->liveText().empty()) ++joins;
      // The agent walks a few cells, then cells on and beside its path change cost.
      const std::vector<Cell> path = p->path();
      const size_t walk = std::min<size_t>(path.size() - 1, 1 + rng.below(3));
      for (size_t i = 1; i <= walk; ++i) {
        agent = g.point(path[i]);
        p->moveStart(agent);
      }
      if (agent == goal) break;
      std::vector<Cell> changed;
      for (int k = 0; k < 4; ++k) {
        const Point q = g.point(path[std::min(path.size() - 1, walk + 1 + static_cast<size_t>(rng.below(6)))]);
        const int x = std::clamp(q.x + rng.below(3) - 1, 0, g.width() - 1), y = std::clamp(q.y + rng.below(3) - 1, 0, g.height() - 1);
        const Cell c = g.index(x, y);
        if (g.point(c) == agent || g.point(c) == goal) continue;
        const int r = rng.below(8);
        const uint8_t to = r == 0 ? 0 : r < 4 ? static_cast<uint8_t>(1 + rng.below(3)) : static_cast<uint8_t>(4 + rng.below(40));
        if (to == g.cost(c)) continue;
        g.setCost(c, to);
        changed.push_back(c);
      }
      const uint64_t updatesBefore = p->stats().heuristicUpdates;
      p->cellsChanged(changed);
      repairs += p->stats().heuristicUpdates > updatesBefore;
      p->replan();
    }
  }
  INFO("plans " << plans << " joined " << joins << " repairs " << repairs);
  REQUIRE(plans > 0);
  REQUIRE(joins > 0);    // stored paths were reused on terrain
  REQUIRE(repairs > 0);  // and cheaper cells lowered learned h
}

TEST_CASE("ARA* on terrain: every episode within its epsilon, solutions never worse, the last one optimal") {
  for (const auto& w : terrainWorlds(test_scale::scaled(60), 31, 30)) {
    const double want = terrain_oracle::shortestCost(w.grid, w.start, w.goal);
    SearchOptions o;
    o.epsilon = 3.0;
    o.epsilonStep = 0.5;
    auto p = makePlanner("ara-star");
    p->reset({&w.grid, w.start, w.goal, o});
    double eps = 3.0, last = kInf;
    for (int episode = 0; episode < 10; ++episode) {
      p->run();
      if (std::isinf(want)) {
        REQUIRE(p->status() == Status::NoPath);
        break;
      }
      REQUIRE(p->status() == Status::Found);
      double cost = 0;
      REQUIRE(terrain_oracle::validPath(w.grid, p->path(), w.start, w.goal, &cost));
      REQUIRE(cost >= want - kTol);
      REQUIRE(cost <= eps * want + 1e-6);
      REQUIRE(cost <= last + kTol);
      last = cost;
      if (!p->improvable()) break;
      p->replan();
      eps = std::max(1.0, eps - 0.5);
    }
    if (!std::isinf(want)) REQUIRE(near(last, want));
  }
}

TEST_CASE("BFS and bidirectional BFS on terrain still find the fewest moves, priced by the terrain") {
  for (const auto& w : terrainWorlds(test_scale::scaled(80), 5, 40)) {
    const Grid unit = terrain_oracle::withFreeCost(w.grid, 1);
    auto ref = makePlanner("bfs");
    ref->reset({&unit, w.start, w.goal, {}});
    ref->run();
    for (const char* id : {"bfs", "bidir-bfs"}) {
      INFO(id);
      auto p = makePlanner(id);
      p->reset({&w.grid, w.start, w.goal, {}});
      p->run();
      REQUIRE(p->status() == ref->status());
      if (p->status() != Status::Found) continue;
      REQUIRE(moves(p->path()) == moves(ref->path()));
      double cost = 0;
      REQUIRE(terrain_oracle::validPath(w.grid, p->path(), w.start, w.goal, &cost));
      REQUIRE(near(p->pathCost(), cost));
      if (std::string(id) == "bfs") REQUIRE(near(p->cellView(w.grid.index(w.goal)).g, cost));  // g: the terrain's cost
    }
  }
}

TEST_CASE("MPGAA* on uniform terrain joins its stored path at once, and not across a cell that got dearer") {
  for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
    Grid g(12, 8, conn);
    for (Cell c = 0; c < g.cellCount(); ++c) g.setCost(c, 3);
    const Point goal{11, 7};
    auto p = makePlanner("mpgaa-star");
    p->reset({&g, {0, 0}, goal, {}});
    p->run();
    REQUIRE(p->status() == Status::Found);
    std::vector<Cell> path = p->path();
    Point agent = g.point(path[1]);
    p->moveStart(agent);
    Cell away = kNoCell;  // two cells or more from the path
    for (Cell c = 0; c < g.cellCount() && away == kNoCell; ++c)
      if (std::none_of(path.begin(), path.end(), [&](Cell q) {
            return std::abs(g.point(q).x - g.point(c).x) <= 1 && std::abs(g.point(q).y - g.point(c).y) <= 1;
          }))
        away = c;
    REQUIRE(away != kNoCell);
    g.setCost(away, 9);
    const std::vector<Cell> far{away};
    p->cellsChanged(far);
    p->replan();
    const uint64_t expandedBefore = p->stats().expanded;
    p->run();
    REQUIRE(p->status() == Status::Found);
    REQUIRE(p->stats().expanded == expandedBefore);  // the agent stands on the stored path
    REQUIRE(!p->liveText().empty());
    double cost = 0;
    REQUIRE(terrain_oracle::validPath(g, p->path(), agent, goal, &cost));
    REQUIRE(near(cost, terrain_oracle::shortestCost(g, agent, goal)));

    path = p->path();
    const Cell ahead = path[path.size() / 2];
    g.setCost(ahead, 200);  // on the path: it must not be followed blindly
    const std::vector<Cell> onPath{ahead};
    p->cellsChanged(onPath);
    p->replan();
    p->run();
    REQUIRE(p->status() == Status::Found);
    REQUIRE(terrain_oracle::validPath(g, p->path(), agent, goal, &cost));
    REQUIRE(near(cost, terrain_oracle::shortestCost(g, agent, goal)));
    const std::vector<Cell> around = p->path();
    REQUIRE(std::find(around.begin(), around.end(), ahead) == around.end());
  }
}
