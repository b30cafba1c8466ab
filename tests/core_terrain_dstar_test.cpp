// D* and AD* on weighted terrain, beyond the registry-wide terrain tests:
// D*'s h at the agent is the weighted distance after every repair of random
// cost rises and falls, and AD*'s rule for when a cost change is significant
// (the old path blocked, or dearer than eps0 times its cost: eps back to eps0;
// a smaller rise or a cheaper cell: eps keeps falling).
#include <catch2/catch.hpp>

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

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

void runToTheEnd(Planner& p) {
  p.run();
  for (int i = 0; i < 64 && p.status() == Status::Found && p.improvable(); ++i) {
    p.replan();
    p.run();
  }
}

void setAll(Grid& g, int x0, int x1, uint8_t cost, std::vector<Cell>& changed) {
  for (int x = x0; x <= x1; ++x) {
    g.setCost(Point{x, 0}, cost);
    changed.push_back(g.index(x, 0));
  }
}

}  // namespace

TEST_CASE("dstar: after repairs of cost rises and falls, h(agent) is the weighted distance to the goal") {
  Rng rng(404);
  for (const auto& w0 : test_worlds::randomWorlds(test_scale::scaled(80), 909, {3, 30, 0.0, 0.25})) {
    Grid g = w0.grid;
    for (Cell c = 0; c < g.cellCount(); ++c)
      if (!g.blocked(c)) g.setCost(c, static_cast<uint8_t>(1 + rng.below(3)));
    auto p = makePlanner("dstar");
    p->reset({&g, w0.start, w0.goal, {}});
    p->run();
    for (int round = 0; round < 6; ++round) {
      const double want = terrain_oracle::shortestCost(g, w0.start, w0.goal);
      INFO(g.width() << "x" << g.height() << " round " << round);
      if (std::isinf(want)) {
        REQUIRE(p->status() == Status::NoPath);
      } else {
        REQUIRE(p->status() == Status::Found);
        REQUIRE(near(p->cellView(g.index(w0.start)).g, want));
        REQUIRE(near(p->pathCost(), want));
      }
      std::vector<Cell> changed;
      for (int k = 0, n = 1 + rng.below(10); k < n; ++k) {
        const Cell c = rng.below(g.cellCount());
        if (c == g.index(w0.start) || c == g.index(w0.goal) || g.blocked(c)) continue;
        g.setCost(c, static_cast<uint8_t>(rng.below(2) ? 1 : 1 + rng.below(40)));  // costs only, no walls
        changed.push_back(c);
      }
      p->cellsChanged(changed);
      p->replan();
      p->run();
    }
  }
}

TEST_CASE("ad-star: a dearer path is a significant change only past eps0 times its cost, a cheaper one never") {
  // One corridor, so the path cannot step aside, and one dear cell off it, so
  // the grid has terrain from the start (terrain appearing on a unit-cost
  // grid is a new map: AD* starts again at eps0).
  Grid g(21, 2, Connectivity::Eight);
  for (int x = 0; x < 20; ++x) g.setBlocked(Point{x, 1}, true);
  g.setCost(Point{20, 1}, 2);
  const Point s{0, 0}, t{19, 0};
  auto p = makePlanner("ad-star");
  SearchOptions o;
  o.epsilon = 2.5;
  o.epsilonStep = 0.5;
  p->reset({&g, s, t, o});
  runToTheEnd(*p);
  REQUIRE_FALSE(p->improvable());
  REQUIRE(p->liveText() == "epsilon 1.0");

  std::vector<Cell> changed;
  setAll(g, 5, 9, 5, changed);  // 19 -> 39: below 2.5 x 19
  REQUIRE(terrain_oracle::shortestCost(g, s, t) == Approx(39));
  p->cellsChanged(changed);
  p->replan();
  p->run();
  REQUIRE(p->liveText() == "epsilon 1.0");
  REQUIRE_FALSE(p->improvable());
  REQUIRE(p->pathCost() == Approx(39));

  changed.clear();
  setAll(g, 10, 16, 20, changed);  // 39 -> 172: above 2.5 x 39
  REQUIRE(terrain_oracle::shortestCost(g, s, t) == Approx(172));
  p->cellsChanged(changed);
  p->replan();
  p->run();
  REQUIRE(p->liveText() == "epsilon 2.5");
  REQUIRE(p->improvable());
  runToTheEnd(*p);
  REQUIRE(p->pathCost() == Approx(terrain_oracle::shortestCost(g, s, t)));

  changed.clear();
  setAll(g, 1, 18, 1, changed);  // all cheaper: not significant
  p->cellsChanged(changed);
  p->replan();
  p->run();
  REQUIRE(p->liveText() == "epsilon 1.0");
  REQUIRE(p->pathCost() == Approx(19));
}
