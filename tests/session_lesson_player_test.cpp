// session::LessonPlayer: a played lesson is the same run as the one scripted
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
#include "replan/session/lesson_player.h"

using namespace replan;
using session::LessonPlayer;
using session::RunSession;
using session::StepSize;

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
  const session::GridScene a = played.scene(), b = byHand.scene();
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

namespace {

// Where a playback stands: per pane its steps and counters; the caption and pause.
struct Stand {
  std::vector<uint64_t> steps, moves, expansions, searches;
  std::vector<double> cost;
  std::string caption;
  int pauseLine = 0;
  bool operator==(const Stand&) const = default;
};

Stand standOf(const LessonPlayer& p) {
  Stand s;
  for (size_t i = 0; i < p.paneCount(); ++i) {
    const session::RunCounters& c = p.session(i).counters();
    s.steps.push_back(p.steps(i));
    s.moves.push_back(c.moves);
    s.expansions.push_back(c.expansions);
    s.searches.push_back(c.searches);
    s.cost.push_back(c.cost);
  }
  s.caption = p.caption();
  s.pauseLine = p.pauseLine();
  return s;
}

// Plays to the end by advance() or by step(), resuming at every pause; the
// stands at each pause and at the end. `calls` counts advance()/step() calls.
std::vector<Stand> playThrough(LessonPlayer& p, bool byAdvance, uint64_t& calls) {
  std::vector<Stand> stands;
  for (int guard = 0; guard < 1'000'000; ++guard) {
    if (p.paused()) {
      stands.push_back(standOf(p));
      p.resume();
      continue;
    }
    if (p.finished()) break;
    const uint64_t before = p.totalMoves();
    if (byAdvance) p.advance();
    else p.step();
    ++calls;
    // An advance that no pause or end cut short has made a move.
    if (byAdvance && !p.paused() && !p.finished()) REQUIRE(p.totalMoves() > before);
  }
  REQUIRE(p.finished());
  stands.push_back(standOf(p));
  return stands;
}

void requireMovesPlaySameAsSteps(Lesson lesson) {
  lesson.playBy = LessonMoment::Move;
  LessonPlayer byMove(lesson);
  lesson.playBy = LessonMoment::Step;
  LessonPlayer byStep(lesson);
  uint64_t advances = 0, steps = 0;
  const std::vector<Stand> moved = playThrough(byMove, true, advances);
  const std::vector<Stand> stepped = playThrough(byStep, false, steps);
  REQUIRE(moved.size() > 1);  // a pause at least, and the end
  REQUIRE(moved.size() == stepped.size());
  for (size_t k = 0; k < moved.size(); ++k) {
    INFO("stand " << k << " (pause line " << stepped[k].pauseLine << ")");
    CHECK(moved[k] == stepped[k]);
    CHECK(moved[k].caption == stepped[k].caption);
  }
  CHECK(byMove.playerSteps() == byStep.playerSteps());
  // Grouped: fewer lesson steps than expansion steps, and no more than one per move and pause.
  CHECK(advances < steps);
  CHECK(advances <= byMove.totalMoves() + moved.size());
}

}  // namespace

TEST_CASE("a lesson played by move reaches the same moments, captions and pauses as by expansion step",
          "[render][lesson]") {
  SECTION("the real-time search lesson (pauses at moves)") {
    requireMovesPlaySameAsSteps(loadLesson(REPLAN_ASSETS_DIR "/lessons/04-learning-lookahead.lesson"));
  }
  SECTION("the wall lesson (changes at moves)") {
    requireMovesPlaySameAsSteps(loadLesson(REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson"));
  }
  SECTION("pauses, captions and changes at expansion steps between two moves") {
    std::istringstream text(R"(
map_ascii = '''
....................
....................
....................
'''
start = [0, 1]
goal = [19, 1]
play_by = "move"
[[pane]]
planner = "dstar-lite"
[[pane]]
planner = "rtaa"
lookahead = 3
[[caption]]
at_step = 5
text = "five"
[[change]]
at_step = 7
do = ["block 12,0", "block 12,1"]
[[pause]]
at_step = 7
text = "A wall."
[[pause]]
at_move = 4
[[caption]]
at_step = 30
text = "thirty"
)");
    const Lesson lesson = readLesson(text, "between.lesson", "");
    REQUIRE(lesson.playBy == LessonMoment::Move);
    requireMovesPlaySameAsSteps(lesson);
  }
}

TEST_CASE("advance() is step() in a lesson played by step", "[render][lesson]") {
  const Lesson lesson = loadLesson(REPLAN_ASSETS_DIR "/lessons/01-astar-fgh.lesson");
  REQUIRE(lesson.playBy == LessonMoment::Step);
  LessonPlayer a(lesson), b(lesson);
  for (int k = 0; k < 20 && !a.finished(); ++k) {
    if (a.paused()) {
      a.resume();
      b.resume();
    }
    a.advance();
    b.step();
    REQUIRE(standOf(a) == standOf(b));
  }
}
