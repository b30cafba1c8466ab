// The GUI and `replan-cli render` show the same run the same way: for every
// planner, the same map, world changes, steps and goal move give the same
// counters and the same scene (cells, numbers, flags, highlights, plan,
// status) in the GUI's pane (App::paneScene, changes painted through the
// RunController) and in the exporter's pane (headless::NavPane, changes
// from a script).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "gui_harness.h"
#include "nav_pane.h"
#include "replan/registry.h"
#include "replan/session/scene.h"
#include "replan/world_changes.h"
#include "sanitized.h"

using namespace replan;
using gui_test::Harness;
using ui::Granularity;

namespace {

constexpr Point kStart{1, 5}, kGoal{18, 5}, kMovedGoal{15, 10};
constexpr uint64_t kGoalMoveAt = 4;  // agent moves

// A wall the agent cannot see from the start, a cell on its way blocked
// after 2 moves and freed after 6, and a refused change (the goal).
const std::vector<WorldChange> kChanges = {
    {2, {9, 5}, true, 1, {}}, {2, {9, 4}, true, 2, {}}, {3, kGoal, true, 3, {}}, {6, {9, 5}, false, 4, {}}};

void wall(Grid& g) {
  for (int y = 2; y <= 8; ++y) g.setBlocked(Point{12, y}, true);
}

void requireSameScene(const session::GridScene& gui, const session::GridScene& out) {
  REQUIRE(gui.world);
  REQUIRE(out.world);
  CHECK(*gui.world == *out.world);
  CHECK(*gui.belief == *out.belief);
  CHECK(std::vector<uint8_t>(gui.sensedMask.begin(), gui.sensedMask.end()) ==
        std::vector<uint8_t>(out.sensedMask.begin(), out.sensedMask.end()));
  CHECK(gui.start == out.start);
  CHECK(gui.goal == out.goal);
  CHECK(gui.agent == out.agent);
  auto cells = [](std::span<const Cell> s) { return std::vector<Cell>(s.begin(), s.end()); };
  CHECK(cells(gui.trail) == cells(out.trail));
  CHECK(cells(gui.plan) == cells(out.plan));
  CHECK(cells(gui.previousPlan) == cells(out.previousPlan));
  CHECK(cells(gui.updated) == cells(out.updated));
  CHECK(gui.title == out.title);
  CHECK(gui.status == out.status);
  REQUIRE(gui.counters);
  REQUIRE(out.counters);
  CHECK(gui.counters->expansions == out.counters->expansions);
  CHECK(gui.counters->searches == out.counters->searches);
  CHECK(gui.counters->moves == out.counters->moves);
  CHECK(gui.counters->cost == out.counters->cost);
  // Every cell's values and flags as the tooltip prints them.
  for (int y = 0; y < gui.world->height(); ++y)
    for (int x = 0; x < gui.world->width(); ++x) CHECK(session::describeCell(gui, {x, y}) == session::describeCell(out, {x, y}));
}

}  // namespace

TEST_CASE("the GUI's pane and the exported pane show the same run, goal move included", "[gui][render]") {
  Harness h;
  GeneratorParams p;
  p.kind = GeneratorKind::Empty;
  p.width = 20;
  p.height = 12;
  p.connectivity = Connectivity::Eight;
  for (const PlannerInfo& info : plannerRegistry()) {
    if (!info.supports(Connectivity::Eight)) continue;
    for (const bool known : {false, true}) {
      if (known && test_build::kSanitized) continue;  // the unknown world covers the same code
      INFO(info.id << (known ? ", known world" : ", unknown world"));
      h.app().newGrid(p);
      wall(h.app().document().grid);
      h.app().document().start = kStart;
      h.app().document().goal = kGoal;
      h.app().setPanePlanner(0, info.id);
      h.app().setKnownWorld(known);
      ui::RunController& run = h.app().pane(0);
      h.app().stepOnce(Granularity::Expansion);  // starts the run
      REQUIRE(run.active());

      Grid world = h.app().document().grid;
      headless::NavPane out(info, world, kStart, kGoal, run.config().searchOptions(), run.config().navigatorOptions(),
                            kChanges);
      requireSameScene(h.app().paneScene(0), out.scene());

      size_t painted = 0;  // kChanges[0..painted) applied on the GUI's side
      bool goalMoved = false;
      for (int step = 0; step < 5000 && !out.done(); ++step) {
        const Granularity g = step % 3 == 2 ? Granularity::Move : Granularity::Expansion;
        h.app().stepOnce(g);
        out.clearUpdated();
        out.step(g == Granularity::Move ? session::StepSize::Move : session::StepSize::Expansion);
        for (; painted < kChanges.size() && kChanges[painted].atMove <= run.navigator()->moves(); ++painted)
          run.setTrueCell(kChanges[painted].cell, kChanges[painted].blocked);
        if (!goalMoved && run.navigator()->moves() >= kGoalMoveAt) {
          REQUIRE(run.moveGoal(kMovedGoal));
          REQUIRE(out.moveGoal(kMovedGoal));
          goalMoved = true;
        }
        INFO("step " << step);
        requireSameScene(h.app().paneScene(0), out.scene());
        REQUIRE(run.done() == out.done());
      }
      CHECK(goalMoved);
      CHECK(out.done());
      REQUIRE(out.refused().size() == 1);
      CHECK(out.refused()[0].line == 3);
    }
  }
}
