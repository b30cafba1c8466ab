// One playback driver: the GUI, `replan-cli render` and `replan-cli lesson
// --run` show the same run the same way. For every planner, the same map,
// world changes, steps and goal move give the same counters and the same
// scene (cells, numbers, flags, highlights, plan, status) in the GUI's pane
// (App::paneScene, changes painted through the RunController) and in the
// exporter's playback (session::Playback, changes from a script); every
// shipped lesson shows the same scene in every pane at every lesson step in
// the GUI and in the exporter's playback, and `lesson --run` reports the
// same moments and outcomes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "gui_harness.h"
#include "replan/session/playback.h"
#include "run_cli.h"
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

      session::RunSpec spec = session::RunSpec::plain(h.app().document().grid, kStart, kGoal,
                                                      {run.config().paneSpec()}, run.config().navigatorOptions());
      spec.addChanges(kChanges);
      session::Playback playback(spec);
      session::RunSession& out = *playback.session(0);
      requireSameScene(h.app().paneScene(0), out.scene());

      size_t painted = 0;  // kChanges[0..painted) applied on the GUI's side
      bool goalMoved = false;
      for (int step = 0; step < 5000 && !out.done(); ++step) {
        const Granularity g = step % 3 == 2 ? Granularity::Move : Granularity::Expansion;
        h.app().stepOnce(g);
        playback.clearUpdated();
        playback.advance(g == Granularity::Move ? session::PlayUnit::Move : session::PlayUnit::Expansion);
        for (; painted < kChanges.size() && kChanges[painted].atMove <= run.navigator()->moves(); ++painted)
          run.setTrueCell(kChanges[painted].cell, kChanges[painted].blocked);
        if (!goalMoved && run.navigator()->moves() >= kGoalMoveAt) {
          REQUIRE(run.moveGoal(kMovedGoal));
          REQUIRE(playback.edit(0, {session::RunEdit::Kind::MoveGoal, kMovedGoal}));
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

namespace {

std::vector<std::string> shippedLessons() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(REPLAN_ASSETS_DIR "/lessons"))
    if (e.path().extension() == ".lesson") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("every shipped lesson: the same scene in the GUI and in the export at every step, lesson --run agrees",
          "[gui][render][lesson]") {
  Harness h;
  const std::vector<std::string> lessons = shippedLessons();
  REQUIRE(lessons.size() >= 7);
  for (const std::string& file : lessons) {
    INFO(file);
    REQUIRE(h.app().openFile(file));
    REQUIRE(h.app().atTitleCard());
    // The exporter's playback, with what `lesson --run` prints: per pane the
    // moment of each event, and the outcome.
    std::vector<std::string> events(h.app().paneCount());
    session::Playback::Observer observer;
    observer.event = [&](const session::Playback& p, size_t i, const LessonEvent& e, const std::vector<WorldChange>&) {
      events[i] += "  line " + std::to_string(e.line) + ": " +
                   (e.kind == LessonEvent::Kind::Change ? "change" : e.kind == LessonEvent::Kind::Caption ? "caption" : "pause") +
                   " at move " + std::to_string(p.session(i)->navigator().moves()) + ", step " +
                   std::to_string(p.paneSteps(i)) + ",";
    };
    session::Playback out(session::loadRunSpec(file), observer);
    REQUIRE(out.paneCount() == static_cast<size_t>(h.app().paneCount()));
    uint64_t steps = 0;
    for (;; ++steps) {
      INFO("lesson step " << steps);
      const session::Playback* gui = h.app().lessonPlayback();
      REQUIRE(gui != nullptr);
      REQUIRE(gui->step() == out.step());
      CHECK(gui->paused() == out.paused());
      CHECK(gui->caption() == out.caption());
      for (int i = 0; i < h.app().paneCount(); ++i) {
        INFO("pane " << i + 1);
        requireSameScene(h.app().paneScene(i), out.session(static_cast<size_t>(i))->scene());
      }
      if (out.finished()) break;
      REQUIRE(steps < 20000);
      h.app().stepOnce(Granularity::Expansion);  // one lesson step, as one exported frame
      out.clearUpdated();
      out.advance(out.lessonUnit());
    }
    CHECK(h.app().lessonPlayback()->finished());
    const cli_test::Run r = cli_test::cli({"lesson", "--check", file, "--run"});
    REQUIRE(r.code == 0);
    for (size_t i = 0; i < out.paneCount(); ++i) {
      const session::RunSession& s = *out.session(i);
      const NavigationResult res = s.navigator().result();
      char outcome[200];
      std::snprintf(outcome, sizeof outcome, "  %s: moves %llu, cost %.3f, expanded %llu, searches %llu, steps %llu\n",
                    std::string(phaseName(s.navigator().phase())).c_str(), static_cast<unsigned long long>(res.moves),
                    res.cost, static_cast<unsigned long long>(res.expanded),
                    static_cast<unsigned long long>(res.searches), static_cast<unsigned long long>(out.paneSteps(i)));
      const size_t at = r.out.find("pane " + std::to_string(i + 1) + ": " + out.spec().panes[i].planner + "\n");
      REQUIRE(at != std::string::npos);
      const size_t end = r.out.find(outcome, at);
      CHECK(end != std::string::npos);
      // Every event line at the same moment, in the same order.
      std::string printed = r.out.substr(at, end == std::string::npos ? std::string::npos : end - at), moments;
      std::istringstream lines(printed);
      for (std::string line; std::getline(lines, line);)
        if (line.rfind("  line ", 0) == 0) moments += line.substr(0, line.find(", agent") + 1);
      CHECK(moments == events[i]);
    }
  }
}
