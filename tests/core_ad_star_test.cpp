// AD*: at eps = 1 one search is optimal; the eps schedule (replan() with
// nothing changed lowers eps to 1) keeps every solution within eps x the
// shortest, ends optimal and reuses earlier work; after changes and agent
// moves the plan is within eps x a fresh search's and equal to it once no
// longer improvable; significant changes raise eps again; step() and run()
// leave the same state.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

std::unique_ptr<Planner> makeAdStar() {
  std::unique_ptr<Planner> p = makePlanner("ad-star");
  REQUIRE(p != nullptr);
  p->setRecordEvents(true);
  return p;
}

std::string describe(const test_worlds::World& w) {
  return std::to_string(w.grid.width()) + "x" + std::to_string(w.grid.height()) + " " +
         std::to_string(int(w.grid.connectivity())) + "-connected, start (" + std::to_string(w.start.x) + "," +
         std::to_string(w.start.y) + ") goal (" + std::to_string(w.goal.x) + "," + std::to_string(w.goal.y) + ")";
}

// The last search's published solution: SolutionImproved carries its cost (g) and eps (h).
struct Solution {
  double cost = kInf;
  double eps = 0;
};
Solution lastSolution(Planner& p) {
  Solution s;
  int seen = 0;
  for (const Event& e : p.takeEvents())
    if (e.type == EventType::SolutionImproved) {
      s = {e.g, e.h};
      ++seen;
    }
  REQUIRE(seen == 1);
  return s;
}

SearchOptions withEpsilon(double eps, TieBreak tie = TieBreak::LargerG) {
  SearchOptions o;
  REQUIRE(setParam(o, "epsilon", eps));
  o.tieBreak = tie;
  return o;
}

// The path's cost on g, checked to be a legal path from s to the goal.
double checkedCost(const Planner& p, const Grid& g, Point s, Point goal) {
  double cost = -1;
  REQUIRE(oracle::validPath(g, p.path(), s, goal, &cost));
  REQUIRE(p.pathCost() == Approx(cost).margin(1e-9));
  return cost;
}

}  // namespace

TEST_CASE("ad-star: the descriptor") {
  const PlannerInfo* info = findPlanner("ad-star");
  REQUIRE(info != nullptr);
  CHECK(info->kind == PlannerKind::Dynamic);
  CHECK(info->optimality == Optimality::Bounded);
  CHECK(info->optimalityBound == "epsilon");
  CHECK(info->capabilities == (kCapIncremental | kCapHasRhs | kCapAnytime | kCapTerrain));
  REQUIRE(info->params.size() == 2);
  CHECK(info->params[0].id == "epsilon");
  CHECK(info->params[1].id == "epsilon-step");
}

TEST_CASE("ad-star: one search at eps = 1 costs what the oracle costs, with every heuristic") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(600), 7311, {1, 45, 0.0, 0.4});
  auto p = makeAdStar();
  int found = 0, eight = 0;
  for (size_t i = 0; i < worlds.size(); ++i) {
    const auto& w = worlds[i];
    INFO(describe(w));
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    SearchOptions o = withEpsilon(1.0, i % 3 == 0 ? TieBreak::SmallerG : TieBreak::LargerG);
    // Other consistent heuristics (odd worlds are 8-connected), and manhattan,
    // inadmissible on 8-connected grids (AD* then uses h = 0).
    const std::array<std::optional<Heuristic>, 8> hs = {std::nullopt,         Heuristic::Euclidean,
                                                         Heuristic::Euclidean, Heuristic::Manhattan,
                                                         std::nullopt,         Heuristic::Chebyshev,
                                                         Heuristic::Zero,      Heuristic::Octile};
    o.heuristic = hs[i % 8];
    if (i % 5 == 3) o.order = NeighborOrder::parse("RDLU");
    INFO("heuristic " << heuristicName(o.heuristicFor(w.grid)));
    p->reset({&w.grid, w.start, w.goal, o});
    const Status s = p->run();
    REQUIRE_FALSE(p->improvable());
    if (std::isinf(optimal)) {
      REQUIRE(s == Status::NoPath);
      REQUIRE(p->path().empty());
      continue;
    }
    REQUIRE(s == Status::Found);
    REQUIRE(checkedCost(*p, w.grid, w.start, w.goal) == Approx(optimal).margin(1e-9));
    const Solution sol = lastSolution(*p);
    REQUIRE(sol.eps == 1.0);
    REQUIRE(sol.cost == Approx(optimal).margin(1e-9));
    ++found;
    eight += w.grid.connectivity() == Connectivity::Eight;
  }
  REQUIRE(found > static_cast<int>(worlds.size()) / 2);
  REQUIRE(eight > found / 3);
  REQUIRE(eight < 2 * found / 3);
}

TEST_CASE("ad-star: replan() on a static map lowers eps to 1, every solution within eps x optimal, reusing work") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(150), 8807, {20, 60, 0.0, 0.35});
  auto p = makeAdStar();
  auto fresh = makeAdStar();
  uint64_t anytimeExpanded = 0, freshExpanded = 0;
  int runs = 0, improved = 0;
  for (const auto& w : worlds) {
    INFO(describe(w));
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    if (std::isinf(optimal)) continue;
    const SearchOptions o;  // eps 2.5, step 0.5
    p->reset({&w.grid, w.start, w.goal, o});
    REQUIRE(p->run() == Status::Found);
    std::vector<double> schedule;
    double firstCost = kInf, cost = kInf;
    for (;;) {
      const Solution sol = lastSolution(*p);
      cost = checkedCost(*p, w.grid, w.start, w.goal);
      REQUIRE(sol.cost == Approx(cost).margin(1e-9));
      REQUIRE(cost >= optimal - 1e-9);
      REQUIRE(cost <= sol.eps * optimal + 1e-9);
      REQUIRE(p->liveText() == std::string("epsilon ") + (sol.eps == 2.5 ? "2.5" : sol.eps == 2.0 ? "2.0" : sol.eps == 1.5 ? "1.5" : "1.0"));
      if (schedule.empty()) firstCost = cost;
      schedule.push_back(sol.eps);
      REQUIRE(p->improvable() == (sol.eps > 1.0));
      if (!p->improvable()) break;
      p->replan();
      REQUIRE(p->run() == Status::Found);
    }
    REQUIRE(schedule == std::vector<double>{2.5, 2.0, 1.5, 1.0});
    REQUIRE(cost == Approx(optimal).margin(1e-9));
    improved += cost < firstCost - 1e-9;
    anytimeExpanded += p->stats().expanded;
    REQUIRE(p->stats().searches == schedule.size());
    // The same eps values, each a search from scratch.
    for (double eps : schedule) {
      fresh->reset({&w.grid, w.start, w.goal, withEpsilon(eps)});
      REQUIRE(fresh->run() == Status::Found);
      freshExpanded += fresh->stats().expanded;
    }
    ++runs;
  }
  REQUIRE(runs > static_cast<int>(worlds.size()) / 2);
  REQUIRE(improved > 0);  // the schedule does improve some first solutions
  INFO("expanded: anytime " << anytimeExpanded << ", fresh searches " << freshExpanded);
  REQUIRE(anytimeExpanded < freshExpanded);
}

TEST_CASE("ad-star: after blocks, unblocks and moves the plan is within eps x a fresh search, equal once final") {
  Rng rng(4409);
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 9103, {6, 35, 0.0, 0.3});
  auto p = makeAdStar();
  int finalChecks = 0, boundedChecks = 0, noPath = 0;
  for (const auto& w0 : worlds) {
    test_worlds::World w = w0;
    INFO(describe(w));
    Point agent = w.start;
    p->reset({&w.grid, agent, w.goal, {}});
    p->run();
    for (int round = 0; round < 30; ++round) {
      INFO("round " << round << ", agent (" << agent.x << "," << agent.y << ")");
      const double optimal = oracle::shortestCost(w.grid, agent, w.goal);
      if (std::isinf(optimal)) {
        REQUIRE(p->status() == Status::NoPath);
        ++noPath;
      } else {
        REQUIRE(p->status() == Status::Found);
        const Solution sol = lastSolution(*p);
        const double cost = checkedCost(*p, w.grid, agent, w.goal);
        if (p->improvable()) {
          REQUIRE(cost <= sol.eps * optimal + 1e-9);
          ++boundedChecks;
        } else {
          REQUIRE(sol.eps == 1.0);
          REQUIRE(cost == Approx(optimal).margin(1e-9));
          ++finalChecks;
        }
      }
      p->takeEvents();
      // Changes now and then, a move along the plan otherwise (if there is one).
      if (rng.below(3) == 0 || p->status() != Status::Found || agent == w.goal) {
        std::vector<Cell> changed;
        for (int k = 1 + rng.below(4); k > 0; --k) {
          const Point q{rng.below(w.grid.width()), rng.below(w.grid.height())};
          if (q == agent || q == w.goal) continue;
          w.grid.setBlocked(q, !w.grid.blocked(q));
          changed.push_back(w.grid.index(q));
        }
        p->cellsChanged(changed);
      } else {
        agent = w.grid.point(p->nextCell());
        p->moveStart(agent);
      }
      p->replan();
      p->run();
    }
  }
  REQUIRE(finalChecks > static_cast<int>(worlds.size()) * 5);
  REQUIRE(boundedChecks > static_cast<int>(worlds.size()));
  REQUIRE(noPath > 0);
}

TEST_CASE("ad-star: a significant change raises eps back to its start value, a small one does not") {
  // An open 30x20 map: the path runs along row 10, a wall piece far away at the top.
  Grid g(30, 20, Connectivity::Eight);
  const Point start{0, 10}, goal{29, 10};
  auto p = makeAdStar();
  p->reset({&g, start, goal, {}});
  p->run();
  REQUIRE(lastSolution(*p).eps == 2.5);
  for (double eps : {2.0, 1.5, 1.0}) {  // nothing changed: eps drops by the step
    p->replan();
    p->run();
    REQUIRE(lastSolution(*p).eps == eps);
  }
  REQUIRE_FALSE(p->improvable());
  REQUIRE(p->liveText() == "epsilon 1.0");

  // A cell off the path: not significant, eps stays 1.
  const Cell far = g.index(5, 0);
  g.setBlocked(far, true);
  p->cellsChanged(std::span<const Cell>(&far, 1));
  p->replan();
  REQUIRE(p->run() == Status::Found);
  REQUIRE(lastSolution(*p).eps == 1.0);
  REQUIRE_FALSE(p->improvable());

  // A cell on the path: the old solution is broken, eps goes back to 2.5.
  const std::vector<Cell> path = p->path();
  REQUIRE(path.size() > 10);
  const Cell onPath = path[path.size() / 2];
  g.setBlocked(onPath, true);
  p->cellsChanged(std::span<const Cell>(&onPath, 1));
  p->replan();
  REQUIRE(p->run() == Status::Found);
  REQUIRE(lastSolution(*p).eps == 2.5);
  REQUIRE(p->improvable());
  REQUIRE(p->liveText() == "epsilon 2.5");
  double cost = checkedCost(*p, g, start, goal);
  REQUIRE(cost <= 2.5 * oracle::shortestCost(g, start, goal) + 1e-9);

  // Back to 1, then many cells changed at once (more than 32) away from the path.
  while (p->improvable()) {
    p->replan();
    p->run();
  }
  p->takeEvents();
  std::vector<Cell> many;
  for (int x = 0; x < 30; ++x)
    for (int y : {0, 1}) many.push_back(g.index(x, y));
  for (Cell c : many) g.setBlocked(c, true);
  p->cellsChanged(many);
  p->replan();
  REQUIRE(p->run() == Status::Found);
  REQUIRE(lastSolution(*p).eps == 2.5);
  cost = checkedCost(*p, g, start, goal);
  REQUIRE(cost <= 2.5 * oracle::shortestCost(g, start, goal) + 1e-9);

  // A custom start value is the one restored.
  p->reset({&g, start, goal, withEpsilon(4.0)});
  p->run();
  REQUIRE(lastSolution(*p).eps == 4.0);
  p->replan();
  p->run();
  REQUIRE(lastSolution(*p).eps == 3.5);
  const std::vector<Cell> path2 = p->path();
  const Cell cut = path2[path2.size() / 2];
  g.setBlocked(cut, true);
  p->cellsChanged(std::span<const Cell>(&cut, 1));
  p->replan();
  p->run();
  REQUIRE(lastSolution(*p).eps == 4.0);
}

TEST_CASE("ad-star: step() and run() leave the same state over a whole schedule with changes and moves") {
  Rng rng(5150);
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(80), 6021, {2, 25, 0.0, 0.3});
  for (size_t i = 0; i < worlds.size(); ++i) {
    test_worlds::World w = worlds[i];
    INFO(describe(w));
    auto stepped = makeAdStar(), ran = makeAdStar();
    SearchOptions o;
    if (i % 2) o.tieBreak = TieBreak::SmallerG;
    if (i % 3 == 2) o.order = NeighborOrder::parse("DRUL");
    Point agent = w.start;
    stepped->reset({&w.grid, agent, w.goal, o});
    ran->reset({&w.grid, agent, w.goal, o});
    for (int round = 0; round < 8; ++round) {
      for (int guard = 0; !isDone(stepped->status()); ++guard) {
        REQUIRE(guard < 100000);
        stepped->step();
      }
      ran->run();
      REQUIRE(stepped->status() == ran->status());
      REQUIRE(stepped->path() == ran->path());
      REQUIRE(stepped->stats() == ran->stats());
      REQUIRE(stepped->liveText() == ran->liveText());
      for (Cell c = 0; c < w.grid.cellCount(); ++c) {
        const CellView a = stepped->cellView(c), b = ran->cellView(c);
        REQUIRE(a.g == b.g);
        REQUIRE(a.rhs == b.rhs);
        REQUIRE(a.h == b.h);
        REQUIRE(a.key == b.key);
        REQUIRE(a.flags == b.flags);
      }
      const std::vector<Event> ea = stepped->takeEvents(), eb = ran->takeEvents();
      REQUIRE(ea.size() == eb.size());
      for (size_t k = 0; k < ea.size(); ++k) {
        REQUIRE(ea[k].type == eb[k].type);
        REQUIRE(ea[k].cell == eb[k].cell);
        REQUIRE(ea[k].g == eb[k].g);
        REQUIRE(ea[k].h == eb[k].h);
      }
      if (rng.below(2) == 0 && ran->status() == Status::Found && agent != w.goal) {
        agent = w.grid.point(ran->nextCell());
        stepped->moveStart(agent);
        ran->moveStart(agent);
      } else {
        const Point q{rng.below(w.grid.width()), rng.below(w.grid.height())};
        if (q != agent && q != w.goal) {
          w.grid.setBlocked(q, !w.grid.blocked(q));
          const Cell c = w.grid.index(q);
          stepped->cellsChanged(std::span<const Cell>(&c, 1));
          ran->cellsChanged(std::span<const Cell>(&c, 1));
        }
      }
      stepped->replan();
      ran->replan();
    }
  }
}
