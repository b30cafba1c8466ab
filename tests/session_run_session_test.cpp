// session::RunSession, the run behind a GUI pane and an exported pane: which
// cells it highlights, its counters after a goal move, changes applied as one
// edit, every step size giving the same run, and the work hook.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <vector>

#include "replan/registry.h"
#include "replan/session/run_session.h"

using namespace replan;
using session::PaneSpec;
using session::RunSession;
using session::RunSpec;
using session::StepSize;

namespace {

Grid corridor() { return Grid(12, 3, Connectivity::Four); }

NavigatorOptions worldMode(bool known) {
  NavigatorOptions o;
  o.knownWorld = known;
  return o;
}
NavigatorOptions unknownWorld() { return worldMode(false); }

RunSpec specOf(const std::string& planner, const Grid& g, Point start, Point goal, NavigatorOptions nav = {}) {
  return RunSpec::plain(g, start, goal, {PaneSpec{planner, {}}}, nav);
}

std::vector<Cell> sorted(std::vector<Cell> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("a step highlights the cells its events drew anew, each once, not the agent's new cell", "[render][session]") {
  const Grid g = corridor();
  RunSession run(specOf("astar", g, {0, 1}, {11, 1}, worldMode(true)), 0);
  run.clearUpdated();
  run.step(StepSize::Expansion);
  std::set<Cell> expected;
  for (const Event& e : run.lastEvents())
    if (session::eventChangesCell(e.type)) expected.insert(e.cell);
  REQUIRE_FALSE(expected.empty());
  CHECK(sorted(run.updated()) == std::vector<Cell>(expected.begin(), expected.end()));

  while (run.navigator().phase() == NavPhase::Planning) run.step(StepSize::Expansion);
  run.clearUpdated();
  CHECK(run.updated().empty());
  run.step(StepSize::Expansion);  // a move in a known world: no event, nothing highlighted
  REQUIRE(run.navigator().moves() == 1);
  CHECK(run.updated().empty());
}

TEST_CASE("changes highlight the cells they change, a refused one is reported", "[render][session]") {
  const Grid g = corridor();
  const std::vector<WorldChange> changes = {{1, {6, 0}, true, 1, {}}, {1, {11, 1}, true, 2, {}}, {1, {7, 0}, false, 3, {}}};
  RunSession run(specOf("dstar-lite", g, {0, 1}, {11, 1}, unknownWorld()), 0);
  run.step(StepSize::Move);
  run.clearUpdated();
  const size_t eventsOfMove = run.lastEvents().size();
  const std::vector<WorldChange> refused = run.applyChanges(changes);
  const std::vector<Cell>& hl = run.updated();
  CHECK(std::count(hl.begin(), hl.end(), g.index(6, 0)) == 1);     // blocked now
  CHECK(std::count(hl.begin(), hl.end(), g.index(7, 0)) == 0);     // was free already
  CHECK(std::count(hl.begin(), hl.end(), g.index(11, 1)) == 0);    // the goal: refused
  REQUIRE(refused.size() == 1);
  CHECK(refused[0].line == 2);
  REQUIRE(run.refused() == refused);
  CHECK(run.navigator().trueWorld().blocked(6, 0));
  CHECK(run.lastEvents().size() >= eventsOfMove);  // the changes' events join the step's
}

TEST_CASE("counters stay cumulative over a goal move", "[render][session]") {
  const Grid g = corridor();
  RunSession run(specOf("astar", g, {0, 1}, {11, 1}), 0);
  run.step(StepSize::Move);
  run.step(StepSize::Move);
  const session::RunCounters before = run.counters();
  REQUIRE(before.moves == 2);
  REQUIRE(run.moveGoal({5, 2}));
  run.step(StepSize::Expansion);
  const session::RunCounters after = run.counters();
  CHECK(after.searches == before.searches + 1);
  CHECK(after.expansions > before.expansions);  // the planner's own count restarted with the new goal
  CHECK(run.planner().stats().expanded < after.expansions);
  CHECK(after.moves == 2);
  const session::GridScene s = run.scene();
  REQUIRE(s.counters);
  CHECK(s.counters->expansions == after.expansions);
  CHECK(s.counters->searches == after.searches);
}

TEST_CASE("every step size makes the same run", "[render][session]") {
  Grid g(16, 9, Connectivity::Eight);
  for (int y = 1; y < 8; ++y) g.setBlocked(Point{8, y}, true);
  g.setBlocked(Point{5, 4}, true);
  auto runWith = [&](StepSize size, bool hook) {
    auto run = std::make_unique<RunSession>(specOf("dstar-lite", g, {1, 4}, {14, 4}, unknownWorld()), 0);
    if (hook) run->setWorkHook([](RunSession&) {});
    for (int i = 0; i < 10000 && !run->done(); ++i) run->step(size);
    REQUIRE(run->done());
    return run;
  };
  const auto reference = runWith(StepSize::Expansion, false);
  REQUIRE(reference->counters().searches > 1);
  for (const StepSize size : {StepSize::Expansion, StepSize::Move, StepSize::Search, StepSize::ToEnd})
    for (const bool hook : {false, true}) {
      INFO("step size " << static_cast<int>(size) << (hook ? ", with a work hook" : ""));
      const auto run = runWith(size, hook);
      CHECK(run->navigator().trail() == reference->navigator().trail());
      CHECK(run->counters().expansions == reference->counters().expansions);
      CHECK(run->counters().searches == reference->counters().searches);
      CHECK(run->counters().cost == reference->counters().cost);
      CHECK(run->navigator().trueWorld() == reference->navigator().trueWorld());
    }
}

TEST_CASE("a search step ends with the search under way, or the next one", "[render][session]") {
  Grid g(16, 9, Connectivity::Eight);
  for (int y = 1; y < 8; ++y) g.setBlocked(Point{8, y}, true);
  RunSession run(specOf("astar", g, {1, 4}, {14, 4}, unknownWorld()), 0);
  REQUIRE(run.navigator().phase() == NavPhase::Planning);
  run.step(StepSize::Search);
  CHECK(run.navigator().phase() != NavPhase::Planning);
  CHECK(run.navigator().moves() == 0);  // the first search ended: no move yet
  const uint64_t searches = run.counters().searches;
  run.step(StepSize::Search);  // moves until the wall is sensed, then the replan to its end
  CHECK(run.counters().searches == searches + 1);
  CHECK(run.navigator().phase() != NavPhase::Planning);
  CHECK(run.navigator().moves() > 0);
}

TEST_CASE("the work hook sees every expansion and may change the world at one", "[render][session]") {
  const Grid g(20, 20, Connectivity::Eight);
  RunSession run(specOf("astar", g, {1, 10}, {18, 10}), 0);
  std::vector<uint64_t> seen;
  bool blocked = false;
  run.setWorkHook([&](RunSession& s) {
    const uint64_t n = s.counters().expansions;
    if (seen.empty() || seen.back() != n) seen.push_back(n);
    if (n == 5 && !blocked) blocked = s.setTrueCell({10, 10}, true);  // on the straight line, before it is reached
  });
  run.step(StepSize::Move);  // the whole first search, unit by unit, and one move
  REQUIRE(blocked);
  REQUIRE(run.navigator().moves() == 1);
  REQUIRE(std::find(seen.begin(), seen.end(), 5u) != seen.end());
  for (size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] == seen[i - 1] + 1);  // none skipped
  CHECK(std::count(run.updated().begin(), run.updated().end(), g.index(10, 10)) == 1);
  run.step(StepSize::ToEnd);
  CHECK(run.navigator().phase() == NavPhase::Reached);
  const std::vector<Cell>& trail = run.navigator().trail();
  CHECK(std::find(trail.begin(), trail.end(), g.index(10, 10)) == trail.end());
}

TEST_CASE("a search-only run ends with the search, never moves, and searches again after an edit", "[render][session]") {
  Grid g(14, 9, Connectivity::Eight);
  for (int y = 0; y < 7; ++y) g.setBlocked(Point{6, y}, true);
  const Point start{1, 1}, goal{12, 1};
  RunSession run(specOf("astar", g, start, goal, unknownWorld()), 0, session::RunMode::Search);
  CHECK(run.navigator().options().knownWorld);  // a search sees the whole map
  CHECK(run.statusText() == "searching");
  for (int i = 0; i < 10000 && !run.done(); ++i) run.step(StepSize::Expansion);
  REQUIRE(run.done());

  auto fresh = makePlanner("astar");
  fresh->reset({&g, start, goal, {}});
  fresh->run();
  const session::RunCounters c = run.counters();
  CHECK(c.expansions == fresh->stats().expanded);
  CHECK(c.cost == Approx(fresh->pathCost()));
  CHECK(c.moves == 0);
  CHECK(run.statusText() == "found");
  const session::GridScene s = run.scene();
  CHECK_FALSE(s.agent);
  CHECK(s.trail.empty());
  REQUIRE_FALSE(s.plan.empty());
  CHECK(s.plan.front() == g.index(start));
  CHECK(s.plan.back() == g.index(goal));

  run.step(StepSize::ToEnd);  // done: nothing happens
  CHECK(run.counters().expansions == c.expansions);
  REQUIRE(run.setTrueCell({6, 7}, true));  // the gap the path went through: one row lower remains
  CHECK_FALSE(run.done());
  run.step(StepSize::ToEnd);
  REQUIRE(run.done());
  CHECK(run.counters().searches == c.searches + 1);
  CHECK(run.counters().cost > c.cost);
  CHECK(run.navigator().agent() == start);
  CHECK(run.navigator().moves() == 0);
}
