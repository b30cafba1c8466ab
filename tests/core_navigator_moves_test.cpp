// Navigator::setGoal and Navigator::relocateAgent: moving the goal or carrying
// the agent elsewhere in the middle of a run (and after it ended), for every
// registry planner on seeded random worlds, checked against the oracle.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "nav_compare.h"
#include "oracle.h"
#include "replan/generators.h"
#include "replan/navigator.h"
#include "replan/registry.h"

using namespace replan;

namespace {

struct PlannerSetup {
  const PlannerInfo* info = nullptr;
  int lookahead = 0;
  std::string label() const {
    return lookahead ? info->id + " (lookahead " + std::to_string(lookahead) + ")" : info->id;
  }
  // Returns shortest plans on its belief: the registry's optimal planners.
  bool optimal() const { return info->optimal() && lookahead == 0; }
};

// Every registry planner with its defaults; the lookahead planners also with small lookaheads.
std::vector<PlannerSetup> allSetups() {
  std::vector<PlannerSetup> out;
  for (const PlannerInfo& info : plannerRegistry()) {
    out.push_back({&info, 0});
    if (!info.params.empty())
      for (int la : {1, 5}) out.push_back({&info, la});
  }
  return out;
}

struct RandomCase {
  Grid world;
  Point start, goal;
  NavigatorOptions options;
  std::string text;
};

Point randomFree(Rng& rng, const Grid& g) {
  for (;;) {
    const Point p{rng.below(g.width()), rng.below(g.height())};
    if (!g.blocked(p)) return p;
  }
}

// Sizes 5..30, densities 0..0.35; case i alternates connectivity, known world
// and sensor radius. Start and goal are free; the goal need not be reachable.
RandomCase randomCase(Rng& rng, int i, int minSide = 5, int maxSide = 30) {
  RandomCase rc;
  const int w = minSide + rng.below(maxSide - minSide + 1), h = minSide + rng.below(maxSide - minSide + 1);
  const double density = 0.35 * rng.uniform();
  const Connectivity c = i % 2 ? Connectivity::Eight : Connectivity::Four;
  rc.world = randomGrid(w, h, density, rng.next(), c);
  rc.start = {rng.below(w), rng.below(h)};
  rc.goal = {rng.below(w), rng.below(h)};
  rc.world.setBlocked(rc.start, false);
  rc.world.setBlocked(rc.goal, false);
  rc.options.knownWorld = (i / 2) % 2 == 1;
  rc.options.sensorRadius = 1 + (i / 4) % 2;
  rc.text = std::to_string(w) + "x" + std::to_string(h) + (c == Connectivity::Eight ? " 8-conn" : " 4-conn") +
            (rc.options.knownWorld ? " known" : " unknown") + " radius " + std::to_string(rc.options.sensorRadius);
  return rc;
}

std::string pointText(Point p) { return std::to_string(p.x) + "," + std::to_string(p.y); }

// Everything a refused call must leave alone.
struct Snapshot {
  NavigationResult r;
  NavPhase phase;
  Point agent, start, goal;
  std::vector<Cell> trail, plan;
  Grid belief;
};

Snapshot snapshot(const Navigator& nav) {
  return {nav.result(), nav.phase(), nav.agent(), nav.start(), nav.goal(), nav.trail(), nav.plan(), nav.belief()};
}

void requireSame(const Snapshot& a, const Snapshot& b) {
  requireSameCounters(a.r, b.r);
  REQUIRE(a.r.planningMillis == b.r.planningMillis);
  REQUIRE(a.phase == b.phase);
  REQUIRE(a.agent == b.agent);
  REQUIRE(a.start == b.start);
  REQUIRE(a.goal == b.goal);
  REQUIRE(a.trail == b.trail);
  REQUIRE(a.plan == b.plan);
  REQUIRE(a.belief == b.belief);
}

// Out of bounds on every side, and a cell blocked in the true world (in an
// unknown world possibly still free in the belief): refused, nothing changes.
void requireRefusals(Navigator& nav, Rng& rng) {
  const Grid& w = nav.trueWorld();
  std::vector<Point> bad{{-1, 0}, {0, -1}, {w.width(), 0}, {0, w.height()}, {w.width() + 5, w.height() + 5}};
  for (int tries = 0; tries < 50; ++tries) {
    const Point p{rng.below(w.width()), rng.below(w.height())};
    if (w.blocked(p)) {
      bad.push_back(p);
      break;
    }
  }
  const Snapshot before = snapshot(nav);
  for (Point p : bad) {
    INFO("refused cell " << pointText(p));
    REQUIRE_FALSE(nav.setGoal(p));
    requireSame(before, snapshot(nav));
    REQUIRE_FALSE(nav.relocateAgent(p));
    requireSame(before, snapshot(nav));
  }
}

// The counters that stay cumulative over goal moves and relocations.
struct Counters {
  uint64_t expanded = 0, generated = 0, searches = 0;
  double millis = 0;
};

Counters countersOf(const NavigationResult& r) { return {r.expanded, r.generated, r.searches, r.planningMillis}; }

void requireNotBelow(const NavigationResult& r, const Counters& before) {
  REQUIRE(r.expanded >= before.expanded);
  REQUIRE(r.generated >= before.generated);
  REQUIRE(r.searches >= before.searches);
  REQUIRE(r.planningMillis >= before.millis);
}

// The trajectory since start(): free cells of the true world, legal moves, and
// the result's moves and cost (as requireTrailCost allows) describe it.
void requireTrajectory(const Navigator& nav) {
  const Grid& w = nav.trueWorld();
  const std::vector<Cell>& trail = nav.trail();
  REQUIRE_FALSE(trail.empty());
  REQUIRE(trail.front() == w.index(nav.start()));
  REQUIRE(trail.back() == w.index(nav.agent()));
  const NavigationResult r = nav.result();
  REQUIRE(r.moves == trail.size() - 1);
  double cost = 0;
  for (size_t i = 0; i < trail.size(); ++i) {
    REQUIRE_FALSE(w.blocked(trail[i]));
    if (i == 0) continue;
    const double step = w.edgeCost(trail[i - 1], trail[i]);
    REQUIRE(step > 0);  // neighbours, no corner cut
    cost += step;
  }
  requireTrailCost(segmentCosts(nav.planner()), w, trail, r.cost, cost);
}

// With a static true world the belief only ever learns the truth: sensed
// cells are as in the world, unsensed ones free (free-space assumption).
void requireTruthfulBelief(const Navigator& nav) {
  const Grid& w = nav.trueWorld();
  for (Cell c = 0; c < w.cellCount(); ++c) {
    if (nav.sensed(c)) REQUIRE(nav.belief().blocked(c) == w.blocked(c));
    else REQUIRE_FALSE(nav.belief().blocked(c));
  }
}

// Some work between the moves: a few expansions (so a search may be cut
// short), a few moves, or the whole run.
void advanceSome(Navigator& nav, Rng& rng) {
  switch (rng.below(6)) {
    case 0: nav.run(); break;
    case 1:
    case 2:
      for (int k = rng.below(25); k > 0 && !nav.done(); --k) nav.step();
      break;
    default:
      for (int k = rng.below(8); k > 0 && !nav.done(); --k) nav.stepMove();
  }
}

// The new plan right after a goal move (or relocation), before the agent moves:
// legal on the belief from the agent; for the optimal planners the shortest.
void requireFirstPlan(Navigator& nav, const PlannerSetup& setup) {
  while (nav.phase() == NavPhase::Planning) nav.step();
  const Point agent = nav.agent(), goal = nav.goal();
  const double best = oracle::shortestCost(nav.belief(), agent, goal);
  if (agent == goal) {
    REQUIRE(nav.phase() == NavPhase::Reached);
    return;
  }
  if (std::isinf(best)) {
    // Lookahead planners may wander first; every other planner proves it now.
    if (setup.lookahead == 0) REQUIRE(nav.phase() == NavPhase::Unreachable);
    return;
  }
  REQUIRE(nav.phase() == NavPhase::Moving);
  const std::vector<Cell> plan = nav.plan();
  REQUIRE(plan.size() >= 2);
  const bool found = nav.planner().status() == Status::Found;
  const Point end = found ? goal : nav.belief().point(plan.back());
  double cost = 0;
  REQUIRE(oracle::validPath(nav.belief(), plan, agent, end, &cost));
  if (setup.optimal()) REQUIRE(cost == Approx(best).epsilon(1e-9));
}

// The run ends Reached exactly when the goal is reachable from where the
// agent is in the true world; never GaveUp.
void requireOutcome(const Navigator& nav) {
  REQUIRE(nav.done());
  const bool reachable = !std::isinf(oracle::shortestCost(nav.trueWorld(), nav.agent(), nav.goal()));
  REQUIRE(nav.phase() == (reachable ? NavPhase::Reached : NavPhase::Unreachable));
  const NavigationResult r = nav.result();
  REQUIRE(r.reached == reachable);
  REQUIRE(r.unreachable == !reachable);
  if (r.reached) REQUIRE(nav.agent() == nav.goal());
}

std::vector<double> hValues(const Planner& p, const Grid& g) {
  std::vector<double> h(static_cast<size_t>(g.cellCount()));
  for (Cell c = 0; c < g.cellCount(); ++c) h[static_cast<size_t>(c)] = p.cellView(c).h;
  return h;
}

enum class Moves { Goal, Agent, Both };

// Runs `rounds` random worlds per setup, moving the goal and/or the agent
// 1..4 times per run at random moments (also after the run ended).
void exercise(Moves what, int rounds, uint64_t seed) {
  for (const PlannerSetup& setup : allSetups()) {
    INFO("planner " << setup.label());
    Rng rng(seed);
    for (int i = 0; i < rounds; ++i) {
      const RandomCase rc = randomCase(rng, i);
      INFO("world " << i << " " << rc.text << " start " << pointText(rc.start) << " goal " << pointText(rc.goal));
      std::unique_ptr<Planner> planner = setup.info->make();
      SearchOptions search;
      search.lookahead = setup.lookahead;
      Navigator nav(rc.world, rc.start, rc.goal, *planner, search, rc.options);
      const int ops = 1 + rng.below(4);
      for (int op = 0; op < ops; ++op) {
        advanceSome(nav, rng);
        requireTrajectory(nav);
        if (op == 0) requireRefusals(nav, rng);
        const bool moveGoal = what == Moves::Goal || (what == Moves::Both && rng.below(2) == 0);
        const Point to = randomFree(rng, rc.world);
        INFO("op " << op << (moveGoal ? ": goal to " : ": agent to ") << pointText(to) << " from agent "
                   << pointText(nav.agent()) << " goal " << pointText(nav.goal()) << " phase " << int(nav.phase()));
        const Snapshot before = snapshot(nav);
        const Counters counters = countersOf(before.r);
        if (moveGoal) {
          REQUIRE(nav.setGoal(to));
          REQUIRE(nav.goal() == to);
          REQUIRE(nav.agent() == before.agent);
          REQUIRE(nav.start() == before.start);
          REQUIRE(nav.trail() == before.trail);
          REQUIRE(nav.belief() == before.belief);
          const NavigationResult r = nav.result();
          REQUIRE(r.moves == before.r.moves);
          REQUIRE(r.cost == before.r.cost);
          requireNotBelow(r, counters);
          REQUIRE(r.searches == before.r.searches + (to == before.goal ? 0 : 1));
          if (to == before.goal) requireSame(before, snapshot(nav));
        } else {
          const std::vector<double> h = setup.info->id == "rtaa" || setup.info->id == "lrta"
                                            ? hValues(nav.planner(), rc.world)
                                            : std::vector<double>{};
          REQUIRE(nav.relocateAgent(to));
          REQUIRE(nav.agent() == to);
          REQUIRE(nav.start() == to);
          REQUIRE(nav.goal() == before.goal);
          REQUIRE(nav.trail() == std::vector<Cell>{rc.world.index(to)});
          REQUIRE(nav.sensed(rc.world.index(to)));
          const NavigationResult r = nav.result();
          REQUIRE(r.moves == 0);
          REQUIRE(r.cost == 0);
          requireNotBelow(r, counters);
          REQUIRE(r.searches == before.r.searches + 1);
          // Learned h survives: the new search has not finished, so it learned nothing yet.
          if (!h.empty() && nav.phase() == NavPhase::Planning) REQUIRE(hValues(nav.planner(), rc.world) == h);
        }
        requireTruthfulBelief(nav);
        requireFirstPlan(nav, setup);
        requireNotBelow(nav.result(), counters);
      }
      const Counters counters = countersOf(nav.result());
      nav.run();
      requireNotBelow(nav.result(), counters);
      requireTrajectory(nav);
      requireTruthfulBelief(nav);
      requireOutcome(nav);
    }
  }
}

}  // namespace

TEST_CASE("navigator moves: goal moves mid-run and after the end, every planner, random worlds") {
  exercise(Moves::Goal, 150, 2024);
}

TEST_CASE("navigator moves: agent relocations mid-run and after the end, every planner, random worlds") {
  exercise(Moves::Agent, 150, 4048);
}

TEST_CASE("navigator moves: goal moves and relocations interleaved") { exercise(Moves::Both, 80, 77); }

TEST_CASE("navigator moves: a goal move on a fixed map keeps the trajectory and continues it") {
  // 4-connected, known world: the agent walks (0,0) -> (4,0), then the goal
  // moves to (0,2) after the run ended.
  Grid world(5, 3, Connectivity::Four);
  std::unique_ptr<Planner> planner = makePlanner("astar");
  NavigatorOptions o;
  o.knownWorld = true;
  Navigator nav(world, {0, 0}, {4, 0}, *planner, {}, o);
  REQUIRE(nav.run().reached);
  const NavigationResult first = nav.result();
  CHECK(first.moves == 4);
  CHECK(first.searches == 1);
  REQUIRE(nav.setGoal({0, 2}));
  CHECK(nav.phase() != NavPhase::Reached);
  CHECK(nav.result().searches == 2);
  CHECK(planner->stats().searches == 1);  // the planner was reset; the navigator keeps the total
  const NavigationResult r = nav.run();
  CHECK(r.reached);
  CHECK(r.moves == 4 + 6);
  CHECK(r.cost == 10);
  CHECK(r.searches == 2);
  CHECK(r.expanded == first.expanded + planner->stats().expanded);
  CHECK(nav.start() == Point{0, 0});
  CHECK(nav.trail().size() == 11);
  // Onto the agent's own cell: Reached at once, one more search.
  REQUIRE(nav.setGoal({3, 2}));
  REQUIRE(nav.setGoal({0, 2}));
  CHECK(nav.phase() == NavPhase::Reached);
  CHECK(nav.result().searches == 4);
  CHECK(nav.result().moves == 10);
  // The same goal again: nothing happens.
  const NavigationResult again = nav.result();
  REQUIRE(nav.setGoal({0, 2}));
  CHECK(nav.result().searches == again.searches);
  CHECK(nav.result().planningMillis == again.planningMillis);
}

TEST_CASE("navigator moves: relocation begins a new trajectory and may leave an enclosure") {
  // The agent starts walled in; the goal is unreachable from there. Put on
  // the other side, it reaches the goal with a trajectory counted from there.
  Grid world(7, 5, Connectivity::Four);
  for (int y = 0; y < 5; ++y) world.setBlocked(Point{2, y}, true);
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    std::unique_ptr<Planner> planner = info.make();
    Navigator nav(world, {0, 2}, {6, 2}, *planner);
    const NavigationResult stuck = nav.run();
    REQUIRE(nav.phase() == NavPhase::Unreachable);
    REQUIRE(nav.relocateAgent({3, 0}));
    CHECK(nav.start() == Point{3, 0});
    CHECK(nav.result().moves == 0);
    CHECK(nav.result().searches == stuck.searches + 1);
    const NavigationResult r = nav.run();
    CHECK(r.reached);
    // 3 right, 2 down for the optimal planners; no fewer for any.
    CHECK(r.moves >= 5);
    if (info.optimal()) CHECK(r.moves == 5);
    if (info.has(kCapAnyAngle)) CHECK((r.cost >= std::hypot(3, 2) - 1e-9 && r.cost <= 5 + 1e-9));
    else CHECK(r.cost == r.moves);
    CHECK(r.expanded >= stuck.expanded);
    CHECK(nav.trail().front() == world.index(3, 0));
    CHECK(nav.belief().blocked(2, 2));  // the wall learned before the relocation is still known
    // Relocated onto the goal: Reached without moving.
    REQUIRE(nav.relocateAgent({6, 2}));
    CHECK(nav.phase() == NavPhase::Reached);
    CHECK(nav.result().moves == 0);
    CHECK(nav.trail().size() == 1);
  }
}

TEST_CASE("navigator moves: setTrueCell refuses the current agent cell and goal, not the old ones") {
  Grid world(6, 6, Connectivity::Eight);
  for (bool known : {false, true}) {
    INFO("known " << known);
    std::unique_ptr<Planner> planner = makePlanner("dstar-lite");
    NavigatorOptions o;
    o.knownWorld = known;
    Navigator nav(world, {0, 0}, {5, 5}, *planner, {}, o);
    nav.stepMove();
    REQUIRE(nav.setGoal({5, 0}));
    CHECK_FALSE(nav.setTrueCell({5, 0}, true));
    CHECK(nav.setTrueCell({5, 5}, true));  // the old goal
    REQUIRE(nav.relocateAgent({0, 5}));
    CHECK_FALSE(nav.setTrueCell({0, 5}, true));
    CHECK(nav.setTrueCell({0, 0}, true));  // the old start
    CHECK_FALSE(nav.setGoal({5, 5}));      // now blocked in the true world
    CHECK_FALSE(nav.relocateAgent({0, 0}));
    const NavigationResult r = nav.run();
    CHECK(r.reached);
    CHECK(nav.agent() == Point{5, 0});
  }
}

TEST_CASE("navigator moves: known-world edits after the end reach the planner when the run goes on") {
  // After Reached the navigator updates the belief but not the planner; a
  // relocation must tell the planner, or it would plan through the new wall.
  Grid world(7, 3, Connectivity::Four);
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    std::unique_ptr<Planner> planner = info.make();
    NavigatorOptions o;
    o.knownWorld = true;
    Navigator nav(world, {0, 1}, {6, 1}, *planner, {}, o);
    REQUIRE(nav.run().reached);
    for (int y = 0; y < 2; ++y) REQUIRE(nav.setTrueCell({3, y}, true));
    REQUIRE(nav.relocateAgent({0, 0}));
    const NavigationResult r = nav.run();
    REQUIRE(r.reached);
    // The new wall is in the plan's way: the cost is the detour's, as the descriptor promises it.
    const double optimal = oracle::shortestCost(nav.trueWorld(), {0, 0}, {6, 1});
    if (info.has(kCapAnyAngle)) CHECK((r.cost >= std::hypot(6, 1) - 1e-9 && r.cost <= optimal + 1e-9));
    else if (info.optimal()) CHECK(r.cost == optimal);
    else CHECK(r.cost >= optimal);
    for (Cell c : nav.trail()) CHECK_FALSE(nav.trueWorld().blocked(c));
  }
}

TEST_CASE("navigator moves: D* Lite repairs after a relocation with fewer expansions than a fresh search") {
  // Relocated mid-run, D* Lite keeps its search tree (rooted at the goal) and
  // adds h(old, new) to k_m; a fresh D* Lite on the same belief from the new
  // cell starts from nothing. Summed over many worlds the repair is cheaper.
  Rng rng(31337);
  uint64_t repairSum = 0, freshSum = 0;
  int cases = 0, cheaper = 0;
  for (int i = 0; i < 300; ++i) {
    const RandomCase rc = randomCase(rng, i, 10, 40);
    INFO("world " << i << " " << rc.text);
    std::unique_ptr<Planner> planner = makePlanner("dstar-lite");
    Navigator nav(rc.world, rc.start, rc.goal, *planner, {}, rc.options);
    for (int k = 1 + rng.below(6); k > 0 && !nav.done(); --k) nav.stepMove();
    if (nav.done()) continue;
    const Point to = randomFree(rng, rc.world);
    if (to == nav.agent() || to == nav.goal()) continue;
    const uint64_t before = nav.result().expanded;
    REQUIRE(nav.relocateAgent(to));
    while (nav.phase() == NavPhase::Planning) nav.step();
    const uint64_t repair = nav.result().expanded - before;

    std::unique_ptr<Planner> fresh = makePlanner("dstar-lite");
    fresh->reset(Problem{&nav.belief(), to, nav.goal(), {}});
    fresh->run();
    const uint64_t freshExpanded = fresh->stats().expanded;
    // Same answer: both shortest on the belief.
    const double best = oracle::shortestCost(nav.belief(), to, nav.goal());
    if (std::isinf(best)) {
      REQUIRE(nav.phase() == NavPhase::Unreachable);
      REQUIRE(fresh->status() == Status::NoPath);
    } else {
      REQUIRE(nav.phase() == NavPhase::Moving);
      REQUIRE(planner->pathCost() == Approx(best));
      REQUIRE(fresh->pathCost() == Approx(best));
    }
    repairSum += repair;
    freshSum += freshExpanded;
    ++cases;
    cheaper += repair < freshExpanded;
  }
  INFO("cases " << cases << ", repair cheaper in " << cheaper << ", expansions repair " << repairSum << " fresh "
                << freshSum);
  REQUIRE(cases >= 150);
  CHECK(repairSum < freshSum);
  CHECK(cheaper * 2 > cases);
  WARN("D* Lite after relocation: " << cases << " cases, repair cheaper in " << cheaper << "; expansions repair "
                                    << repairSum << " vs fresh " << freshSum);
}
