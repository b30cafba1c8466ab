// Randomised stress: thousands of seeded navigation runs, every registry
// planner, with cells of the true world painted on and off mid-run - on the
// agent's own cell and the goal (both refused), on the current plan and
// anywhere else - between single Navigator steps (mid-search and mid-walk).
// Checked after every step: nothing throws, the agent never stands on a
// true-world obstacle, every move was legal in the world as it was when it was
// made and result().cost is the sum of those moves' costs. Painting stops after
// a few moves; from then on the world is static and the run must end, reaching
// the goal unless the agent's knowledge proves it unreachable.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nav_compare.h"
#include "oracle.h"
#include "test_scale.h"
#include "replan/generators.h"
#include "replan/navigator.h"
#include "replan/registry.h"

using namespace replan;

namespace {

constexpr uint64_t kRoundsPerPlanner = 5000;

// Inner-loop checks without Catch's per-assertion cost; the message says what broke.
#define STRESS_CHECK(cond, what)                       \
  do {                                                 \
    if (!(cond)) {                                     \
      std::ostringstream os_;                          \
      os_ << what;                                     \
      FAIL(os_.str());                                 \
    }                                                  \
  } while (0)

struct Round {
  uint64_t seed = 0;
  std::string planner;
  int lookahead = 0;
  bool known = false;
  int sensorRadius = 1;
  uint64_t paintUntilMove = 0;  // no painting once the agent has made this many moves
  Grid world;
  Point start, goal;
};

std::string describe(const Round& r) {
  std::ostringstream os;
  os << r.planner << " seed " << r.seed << " " << r.world.width() << "x" << r.world.height()
     << (r.world.connectivity() == Connectivity::Four ? " 4-conn" : " 8-conn") << (r.known ? " known" : " unknown")
     << " radius " << r.sensorRadius << " lookahead " << r.lookahead << " start " << r.start.x << "," << r.start.y
     << " goal " << r.goal.x << "," << r.goal.y << " paint until move " << r.paintUntilMove;
  return os.str();
}

Point randomFreeCell(const Grid& g, Rng& rng) {
  for (;;) {
    const Point p{rng.below(g.width()), rng.below(g.height())};
    if (!g.blocked(p)) return p;
  }
}

Round makeRound(const PlannerInfo& info, uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 17);
  Round r;
  r.seed = seed;
  r.planner = info.id;
  const Connectivity c = rng.below(2) ? Connectivity::Four : Connectivity::Eight;
  const int w = 1 + rng.below(32), h = 1 + rng.below(32);
  r.world = randomGrid(w, h, 0.35 * rng.uniform(), seed, c);
  if (r.world.blockedCount() == r.world.cellCount()) r.world.setBlocked(Cell{0}, false);
  r.start = randomFreeCell(r.world, rng);
  r.goal = rng.below(20) == 0 ? r.start : randomFreeCell(r.world, rng);
  if (!info.params.empty()) {
    constexpr int kLookaheads[] = {0, 0, 1, 1, 2, 5, 25};
    r.lookahead = kLookaheads[rng.below(7)];
  }
  r.known = rng.below(3) == 0;
  r.sensorRadius = 1 + rng.below(2);
  r.paintUntilMove = static_cast<uint64_t>(rng.below(30));
  return r;
}

struct Outcomes {
  std::map<std::string, int> byKind;  // "reached", "unreachable", ...
  int refused = 0, painted = 0;
};

// One burst of edits of the true world; checks the Navigator's answers.
void paint(Navigator& nav, Rng& rng, Outcomes& out) {
  const Grid& world = nav.trueWorld();
  const int edits = 1 + rng.below(4);
  for (int i = 0; i < edits; ++i) {
    Point p;
    bool block = rng.below(2) == 0;
    const std::vector<Cell> plan = nav.plan();
    switch (rng.below(6)) {
      case 0: p = nav.agent(); block = true; break;
      case 1: p = nav.goal(); block = rng.below(4) != 0; break;
      case 2:
      case 3:
        if (plan.size() > 1) {
          p = world.point(plan[1 + static_cast<size_t>(rng.below(static_cast<int>(plan.size() - 1)))]);
          break;
        }
        [[fallthrough]];
      case 4: p = {rng.below(world.width()), rng.below(world.height())}; break;
      default: p = {rng.below(world.width() + 4) - 2, rng.below(world.height() + 4) - 2}; break;
    }
    const bool inside = world.inBounds(p);
    const bool before = inside && world.blocked(p);
    const bool mustRefuse = !inside || (block && (p == nav.agent() || p == nav.goal()));
    const bool accepted = nav.setTrueCell(p, block);
    STRESS_CHECK(accepted == !mustRefuse, "setTrueCell(" << p.x << "," << p.y << ", " << block << ") returned "
                                                         << accepted);
    if (inside) {
      STRESS_CHECK(world.blocked(p) == (accepted ? block : before), "true world cell " << p.x << "," << p.y
                                                                                       << " has the wrong state");
    }
    (accepted ? out.painted : out.refused)++;
  }
}

void runRound(const Round& r, Outcomes& out) {
  INFO(describe(r));
  auto planner = makePlanner(r.planner);
  SearchOptions search;
  search.lookahead = r.lookahead;
  NavigatorOptions options;
  options.knownWorld = r.known;
  options.sensorRadius = r.sensorRadius;
  Navigator nav(r.world, r.start, r.goal, *planner, search, options);
  Rng rng(r.seed ^ 0xC0FFEEull);

  const uint64_t cells = static_cast<uint64_t>(r.world.cellCount());
  const uint64_t stepBound = (nav.maxMoves() + 1) * (16 * cells + 1000);
  uint64_t steps = 0, moves = 0;
  int bursts = 0;
  double cost = 0;  // of the moves made, each in the world as it was at the time
  const bool segments = segmentCosts(*planner);
  while (!nav.done()) {
    const double paid = nav.result().cost;
    if (nav.moves() < r.paintUntilMove && bursts < 80 && rng.below(3) == 0) {
      ++bursts;
      paint(nav, rng, out);
      STRESS_CHECK(!nav.trueWorld().blocked(nav.agent()), "painting put an obstacle under the agent");
    }
    try {
      nav.step();
    } catch (const std::exception& e) {
      FAIL("Navigator::step threw: " << e.what());
    }
    ++steps;
    STRESS_CHECK(steps < stepBound, "no end after " << steps << " steps");
    const Grid& world = nav.trueWorld();  // unchanged inside step(): the world of any move it made
    const std::vector<Cell>& trail = nav.trail();
    STRESS_CHECK(trail.size() == nav.moves() + 1, "trail has " << trail.size() << " cells after " << nav.moves()
                                                               << " moves");
    if (nav.moves() != moves) {
      STRESS_CHECK(nav.moves() == moves + 1, "one step made " << nav.moves() - moves << " moves");
      moves = nav.moves();
      const double c = world.edgeCost(trail[trail.size() - 2], trail.back());
      STRESS_CHECK(c > 0, "illegal move " << trail[trail.size() - 2] << " -> " << trail.back());
      cost += c;
      // Any-angle plans charge a segment its length: each move at most its edge cost (nav_compare.h).
      const double charged = nav.result().cost - paid;
      if (segments) STRESS_CHECK(charged > 0 && charged <= c + 1e-9, "a move of cost " << c << " charged " << charged);
    }
    STRESS_CHECK(trail.back() == world.index(nav.agent()), "trail does not end at the agent");
    STRESS_CHECK(!world.blocked(nav.agent()), "the agent stands on an obstacle at " << nav.agent().x << ","
                                                                                   << nav.agent().y);
  }

  const NavigationResult res = nav.result();
  if (segments) REQUIRE(res.cost <= cost + 1e-9);
  else REQUIRE(res.cost == Approx(cost).margin(1e-9));
  REQUIRE(res.moves == moves);
  const Grid& world = nav.trueWorld();
  if (r.known) REQUIRE(nav.belief() == world);
  const bool reachable = std::isfinite(oracle::shortestCost(world, nav.agent(), nav.goal()));
  switch (nav.phase()) {
    case NavPhase::Reached:
      REQUIRE(nav.agent() == nav.goal());
      out.byKind["reached"]++;
      break;
    case NavPhase::Unreachable:
      // The planner's proof holds on what the agent knows...
      REQUIRE(std::isinf(oracle::shortestCost(nav.belief(), nav.agent(), nav.goal())));
      // ...which, in a known world, is the truth. An unknown world may still
      // connect the agent and the goal through a cell freed after it was
      // sensed blocked: the agent cannot know that without seeing it again.
      if (reachable) {
        REQUIRE_FALSE(r.known);
        out.byKind["unreachable, stale belief"]++;
      } else {
        out.byKind["unreachable"]++;
      }
      break;
    case NavPhase::GaveUp:
      // Only a bounded lookahead can fail to prove a closed region closed
      // (closed in what the agent knows; see Unreachable).
      REQUIRE(r.lookahead > 0);
      REQUIRE(std::isinf(oracle::shortestCost(nav.belief(), nav.agent(), nav.goal())));
      out.byKind["gave up (lookahead)"]++;
      break;
    default: FAIL("the run ended in phase " << int(nav.phase()));
  }
}

}  // namespace

TEST_CASE("every planner survives random painting during navigation", "[stress]") {
  const uint64_t rounds = test_scale::scaled(kRoundsPerPlanner);
  for (const PlannerInfo& info : plannerRegistry()) {
    Outcomes out;
    for (uint64_t seed = 1; seed <= rounds; ++seed) runRound(makeRound(info, seed), out);
    std::ostringstream summary;
    for (const auto& [kind, n] : out.byKind) summary << kind << ": " << n << "; ";
    summary << "edits painted " << out.painted << ", refused " << out.refused;
    INFO(info.id << ": " << summary.str());
    // The rounds exercise both endings and both kinds of edit.
    CHECK(out.byKind["reached"] > static_cast<int>(rounds) / 4);
    CHECK(out.byKind["unreachable"] + out.byKind["unreachable, stale belief"] > 0);
    CHECK(out.refused > 0);
    CHECK(out.painted > 0);
    WARN(info.id << ": " << summary.str());
  }
}
