// render::LessonPlayer: a played lesson is the same run as the one scripted
// by hand on RunSession (changes by move through its script, changes by
// expansion step after that step), pane by pane; captions, pauses (all panes
// at the pause's moment), resume and the end.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <sstream>
#include <vector>

#include "replan/lesson.h"
#include "replan/registry.h"
#include "replan/render/lesson_player.h"

using namespace replan;
using render::LessonPlayer;
using render::RunSession;
using render::StepSize;

namespace {

std::vector<Cell> cells(std::span<const Cell> s) { return {s.begin(), s.end()}; }
std::vector<Cell> sortedCells(std::span<const Cell> s) {
  std::vector<Cell> v = cells(s);
  std::sort(v.begin(), v.end());
  return v;
}
std::vector<uint8_t> flags(const Planner& p, Cell n) {
  std::vector<uint8_t> out(static_cast<size_t>(n));
  p.allCellFlags(out);
  return out;
}

// The two panes show the same thing: world, belief, what is sensed, agent,
// trail, plans, highlighted cells, counters, status and the planner's cells.
void requireSameScene(const RunSession& played, const RunSession& byHand) {
  const render::GridScene a = played.scene(), b = byHand.scene();
  REQUIRE(*a.world == *b.world);
  REQUIRE(*a.belief == *b.belief);
  REQUIRE(std::equal(a.sensedMask.begin(), a.sensedMask.end(), b.sensedMask.begin(), b.sensedMask.end()));
  REQUIRE(a.agent == b.agent);
  REQUIRE(cells(a.trail) == cells(b.trail));
  REQUIRE(cells(a.plan) == cells(b.plan));
  REQUIRE(cells(a.previousPlan) == cells(b.previousPlan));
  REQUIRE(sortedCells(a.updated) == sortedCells(b.updated));
  REQUIRE(a.counters->expansions == b.counters->expansions);
  REQUIRE(a.counters->searches == b.counters->searches);
  REQUIRE(a.counters->moves == b.counters->moves);
  REQUIRE(a.counters->cost == b.counters->cost);
  REQUIRE(a.status == b.status);
  REQUIRE(flags(*a.planner, a.world->cellCount()) == flags(*b.planner, b.world->cellCount()));
}

// Plays the whole lesson (resuming at every pause); after every player step
// each pane that stepped must match its by-hand run stepped as often. `byHandStep`
// makes the by-hand run's k-th expansion step (and its changes).
void requireSameAsByHand(LessonPlayer& player, std::vector<std::unique_ptr<RunSession>>& byHand,
                         const std::function<void(size_t pane, RunSession&, uint64_t k)>& byHandStep) {
  std::vector<uint64_t> done(player.paneCount(), 0);
  for (size_t i = 0; i < player.paneCount(); ++i) requireSameScene(player.session(i), *byHand[i]);
  int pauses = 0;
  for (int guard = 0; !player.finished() && guard < 100'000; ++guard) {
    if (player.paused()) {
      ++pauses;
      player.resume();
    }
    player.step();
    for (size_t i = 0; i < player.paneCount(); ++i)
      while (done[i] < player.steps(i)) {
        byHandStep(i, *byHand[i], ++done[i]);
        requireSameScene(player.session(i), *byHand[i]);
      }
  }
  REQUIRE(player.finished());
  CHECK(pauses > 0);
  for (size_t i = 0; i < player.paneCount(); ++i) {
    CHECK(byHand[i]->done());
    CHECK(player.session(i).counters().moves == byHand[i]->counters().moves);
  }
}

}  // namespace

TEST_CASE("a lesson with changes by move plays as the same run scripted by hand", "[render][lesson]") {
  const Lesson lesson = loadLesson(REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson");
  REQUIRE(lesson.panes.size() == 2);
  // The lesson's wall, written out as a --changes script.
  std::vector<WorldChange> wall;
  for (int y = 1; y <= 7; ++y) wall.push_back({2, {8, y}, true, 0, {}});
  std::vector<std::unique_ptr<RunSession>> byHand;
  for (const LessonPane& p : lesson.panes)
    byHand.push_back(std::make_unique<RunSession>(*findPlanner(p.planner), lesson.world, lesson.start, lesson.goal,
                                                  p.search, lesson.navigation, wall));
  LessonPlayer player(lesson);
  requireSameAsByHand(player, byHand, [](size_t, RunSession& s, uint64_t) { s.step(StepSize::Expansion); });
  for (size_t i = 0; i < 2; ++i) CHECK(player.session(i).navigator().trueWorld().blocked(Point{8, 4}));
}

TEST_CASE("a lesson with changes by expansion step plays as the same run scripted by hand", "[render][lesson]") {
  std::istringstream text(R"(
map_ascii = '''
....................
....................
....................
....................
'''
start = [0, 1]
goal = [19, 1]
world = "known"
[[pane]]
planner = "dstar-lite"
[[pane]]
planner = "astar"
[[change]]
at_step = 12
do = ["block 16,0", "block 16,1", "block 16,2"]
[[pause]]
at_step = 12
text = "A wall."
)");
  const Lesson lesson = readLesson(text, "by-step.lesson", "");
  std::vector<std::unique_ptr<RunSession>> byHand;
  for (const LessonPane& p : lesson.panes)
    byHand.push_back(std::make_unique<RunSession>(*findPlanner(p.planner), lesson.world, lesson.start, lesson.goal,
                                                  p.search, lesson.navigation));
  LessonPlayer player(lesson);
  requireSameAsByHand(player, byHand, [](size_t, RunSession& s, uint64_t k) {
    s.step(StepSize::Expansion);
    if (k == 12)
      for (int y = 0; y <= 2; ++y) s.setTrueCell({16, y}, true);
  });
  for (size_t i = 0; i < 2; ++i) {
    CHECK(player.session(i).navigator().trueWorld().blocked(Point{16, 1}));
    CHECK(player.session(i).navigator().result().reached);
  }
}

TEST_CASE("a pause stops every pane at its moment with its caption until resume", "[render][lesson]") {
  LessonPlayer player(loadLesson(REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson"));
  CHECK(player.caption() == "Both agents see an empty room: both plan the straight line to the goal.");
  CHECK_FALSE(player.paused());
  while (!player.paused() && !player.finished()) player.step();
  REQUIRE(player.paused());
  CHECK(player.caption() == "A wall is about to rise across the room. Neither agent can see it yet.");
  CHECK(player.pauseLine() > 0);
  for (size_t i = 0; i < 2; ++i) CHECK(player.session(i).counters().moves == 2);  // both held at move 2
  // Paused: stepping does nothing.
  const uint64_t steps = player.steps(0);
  player.step();
  CHECK(player.steps(0) == steps);
  player.resume();
  player.step();
  CHECK(player.steps(0) + player.steps(1) > 2 * steps - 1);
  CHECK_FALSE(player.paused());
  // The next pause: at move 6, after the caption of move 2.
  while (!player.paused() && !player.finished()) player.step();
  REQUIRE(player.paused());
  for (size_t i = 0; i < 2; ++i) CHECK(player.session(i).counters().moves == 6);
}

TEST_CASE("a one-pane lesson pauses at its expansion step", "[render][lesson]") {
  LessonPlayer player(loadLesson(REPLAN_ASSETS_DIR "/lessons/01-astar-fgh.lesson"));
  while (!player.paused() && !player.finished()) player.step();
  REQUIRE(player.paused());
  CHECK(player.steps(0) == 3);
  CHECK(player.caption().rfind("Find the open cells' f values", 0) == 0);
}
