// session::Playback, the one playback driver: a played lesson is the same run
// as the one scripted by hand on RunSession, pane by pane; the timeline's
// rules (events at one moment in file order, a pause shows the world as it
// is at that point of the file, every pane sees every change at the same
// moment of its own run, crossing pauses in file order); play units;
// captions with live values; replaying a run with edits to any step.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <vector>

#include "replan/lesson.h"
#include "replan/registry.h"
#include "replan/session/playback.h"
#include "replan/session/scene.h"
#include "lesson_texts.h"
#include "test_scale.h"

using namespace replan;
using session::Playback;
using session::PlayUnit;
using session::RunSession;
using session::RunSpec;
using session::StepSize;

namespace {

const std::string kLessons = REPLAN_ASSETS_DIR "/lessons/";

RunSpec lessonSpec(const std::string& name) { return RunSpec::fromLesson(loadLesson(kLessons + name)); }

RunSpec specOfText(const std::string& text, const std::string& name = "test.lesson") {
  std::istringstream in(text);
  return RunSpec::fromLesson(readLesson(in, name, ""));
}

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

// The two runs show the same thing: world, belief, what is sensed, agent,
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

// Plays the whole lesson step by step; after every step each pane that
// stepped must match its by-hand run stepped as often. `byHandStep` makes the
// by-hand run's k-th expansion step (and its changes).
void requireSameAsByHand(Playback& played, std::vector<std::unique_ptr<RunSession>>& byHand,
                         const std::function<void(size_t pane, RunSession&, uint64_t k)>& byHandStep) {
  std::vector<uint64_t> done(played.paneCount(), 0);
  for (size_t i = 0; i < played.paneCount(); ++i) requireSameScene(*played.session(i), *byHand[i]);
  int pauses = 0;
  for (int guard = 0; played.stepOnce() && guard < 100'000; ++guard) {
    pauses += played.paused();
    for (size_t i = 0; i < played.paneCount(); ++i)
      while (done[i] < played.paneSteps(i)) {
        byHandStep(i, *byHand[i], ++done[i]);
        requireSameScene(*played.session(i), *byHand[i]);
      }
  }
  REQUIRE(played.finished());
  CHECK(pauses > 0);
  for (size_t i = 0; i < played.paneCount(); ++i) {
    CHECK(byHand[i]->done());
    CHECK(played.session(i)->counters().moves == byHand[i]->counters().moves);
  }
}

std::vector<std::unique_ptr<RunSession>> sessionsOf(const RunSpec& spec) {
  std::vector<std::unique_ptr<RunSession>> out;
  for (size_t i = 0; i < spec.panes.size(); ++i) out.push_back(std::make_unique<RunSession>(spec, i));
  return out;
}

// Steps until paused or finished; false if it finished.
bool toNextPause(Playback& p) {
  while (p.stepOnce())
    if (p.paused()) return true;
  return false;
}

bool wallUp(const RunSession& s, Point p) { return s.navigator().trueWorld().blocked(p); }

}  // namespace

TEST_CASE("a lesson with a change after a pause at one move plays as the run scripted by hand", "[session][lesson]") {
  const RunSpec spec = lessonSpec("02-replan-vs-repair.lesson");
  REQUIRE(spec.panes.size() == 2);
  // The wall, written after the pause at move 2: it comes when the playback
  // goes on, before the panes' next step.
  std::vector<WorldChange> wall;
  for (int y = 1; y <= 7; ++y) wall.push_back({2, {8, y}, true, 0, {}});
  auto byHand = sessionsOf(spec);
  std::vector<bool> built(2, false);
  Playback played(spec);
  requireSameAsByHand(played, byHand, [&](size_t i, RunSession& s, uint64_t) {
    if (!built[i] && s.navigator().moves() >= 2) {
      s.applyChanges(wall);
      built[i] = true;
    }
    s.step(StepSize::Expansion);
  });
  for (size_t i = 0; i < 2; ++i) CHECK(wallUp(*played.session(i), {8, 4}));
}

TEST_CASE("a lesson with changes by expansion step plays as the same run scripted by hand", "[session][lesson]") {
  const RunSpec spec = specOfText(lesson_text::openRoom(20, 4) + R"(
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
  auto byHand = sessionsOf(spec);
  Playback played(spec);
  requireSameAsByHand(played, byHand, [](size_t, RunSession& s, uint64_t k) {
    s.step(StepSize::Expansion);
    if (k == 12) s.applyChanges({{0, {16, 0}, true, 0, {}}, {0, {16, 1}, true, 0, {}}, {0, {16, 2}, true, 0, {}}});
  });
  for (size_t i = 0; i < 2; ++i) {
    CHECK(wallUp(*played.session(i), {16, 1}));
    CHECK(played.session(i)->navigator().result().reached);
  }
}

TEST_CASE("a pause stops every pane at its moment with its caption, the next step goes on", "[session][lesson]") {
  Playback p(lessonSpec("02-replan-vs-repair.lesson"));
  CHECK(p.caption() == "Both agents see an empty room: both plan the straight line to the goal.");
  CHECK_FALSE(p.paused());
  REQUIRE(toNextPause(p));
  CHECK(p.caption() == "A wall is about to rise across the room. Neither agent can see it yet.");
  CHECK(p.pauseLine() == 38);
  REQUIRE(p.pauseSteps().size() == 1);
  CHECK(p.pauseSteps()[0] == p.step());
  for (size_t i = 0; i < 2; ++i) CHECK(p.session(i)->counters().moves == 2);  // both held at move 2
  // Leaving the pause: the change and the caption after it, then a step of each pane.
  const uint64_t steps0 = p.paneSteps(0), steps1 = p.paneSteps(1);
  REQUIRE(p.stepOnce());
  CHECK_FALSE(p.paused());
  CHECK(p.caption() == "The wall is there, but an agent only notices a cell when it stands next to it.");
  CHECK(p.paneSteps(0) == steps0 + 1);
  CHECK(p.paneSteps(1) == steps1 + 1);
  // The next pause: at move 6.
  REQUIRE(toNextPause(p));
  CHECK(p.pauseLine() == 50);
  for (size_t i = 0; i < 2; ++i) CHECK(p.session(i)->counters().moves == 6);
}

TEST_CASE("a one-pane lesson pauses at its expansion step", "[session][lesson]") {
  Playback p(lessonSpec("01-astar-fgh.lesson"));
  REQUIRE(toNextPause(p));
  CHECK(p.paneSteps(0) == 3);
  CHECK(p.caption().rfind("Find the open cells' f values", 0) == 0);
}

TEST_CASE("a pause shows the world as it is at that point of the file, in every pane", "[session][lesson]") {
  for (const bool pauseFirst : {true, false}) {
    INFO((pauseFirst ? "the pause, then the change" : "the change, then the pause"));
    Playback p(specOfText(lesson_text::pauseAndChange(pauseFirst, lesson_text::kThreePanes, "unknown")));
    REQUIRE(toNextPause(p));
    for (size_t i = 0; i < 3; ++i) {
      INFO("pane " << i + 1);
      CHECK(p.session(i)->navigator().moves() == 2);
      CHECK(wallUp(*p.session(i), {8, 3}) == !pauseFirst);
    }
    REQUIRE(p.stepOnce());  // on from the pause: every pane has the wall now
    for (size_t i = 0; i < 3; ++i) CHECK(wallUp(*p.session(i), {8, 3}));
  }
}

TEST_CASE("lesson 07: at its pause no pane has the wall yet, after it every pane has", "[session][lesson]") {
  Playback p(lessonSpec("07-demo-map-three-planners.lesson"));
  REQUIRE(p.paneCount() == 3);
  REQUIRE(toNextPause(p));
  for (size_t i = 0; i < 3; ++i) {
    INFO("pane " << i + 1);
    CHECK(p.session(i)->navigator().moves() == 12);
    CHECK_FALSE(wallUp(*p.session(i), {11, 3}));
  }
  REQUIRE(p.stepOnce());
  for (size_t i = 0; i < 3; ++i) CHECK(wallUp(*p.session(i), {11, 3}));
}

TEST_CASE("pauses at moves and at steps that cross stop the playback in file order", "[session][lesson]") {
  // Pane 2 (RTAA*, lookahead 1) moves after 2 steps; pane 1 (A*) plans 8+.
  const RunSpec spec = specOfText(lesson_text::openRoom(20, 3) + R"(
start = [0, 1]
goal = [19, 1]
world = "known"
[[pane]]
planner = "astar"
tie_break = "smaller-g"
[[pane]]
planner = "rtaa"
lookahead = 1
[[pause]]
at_step = 8
text = "step 8"
[[pause]]
at_move = 1
text = "move 1"
)");
  Playback p(spec);
  REQUIRE(toNextPause(p));
  CHECK(p.caption() == "step 8");
  CHECK(p.paneSteps(0) == 8);
  CHECK(p.session(1)->navigator().moves() == 1);  // held at the move-1 pause meanwhile
  REQUIRE(toNextPause(p));
  CHECK(p.caption() == "move 1");
  CHECK(p.session(0)->navigator().moves() == 1);
  CHECK(p.session(1)->navigator().moves() == 1);
  CHECK_FALSE(toNextPause(p));
  CHECK(p.finished());
}

TEST_CASE("captions and pauses at one moment fire in file order, each pause in turn", "[session][lesson]") {
  const RunSpec spec = specOfText(R"(
map_ascii = '''
..........
'''
start = [0, 0]
goal = [9, 0]
[[pane]]
planner = "astar"
[[caption]]
at_move = 1
text = "a"
[[pause]]
at_move = 1
[[caption]]
at_move = 1
text = "b"
[[pause]]
at_move = 1
text = "c"
[[caption]]
at_move = 1
text = "d"
)");
  Playback p(spec);
  REQUIRE(toNextPause(p));
  CHECK(p.caption() == "a");  // a pause without text keeps the caption
  const uint64_t moves = p.session(0)->navigator().moves();
  REQUIRE(p.stepOnce());  // the second pause at once, no step between
  REQUIRE(p.paused());
  CHECK(p.caption() == "c");
  CHECK(p.session(0)->navigator().moves() == moves);
  REQUIRE(p.stepOnce());
  CHECK_FALSE(p.paused());
  CHECK(p.caption() == "d");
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

Stand standOf(const Playback& p) {
  Stand s;
  for (size_t i = 0; i < p.paneCount(); ++i) {
    const session::RunCounters c = p.session(i)->counters();
    s.steps.push_back(p.paneSteps(i));
    s.moves.push_back(c.moves);
    s.expansions.push_back(c.expansions);
    s.searches.push_back(c.searches);
    s.cost.push_back(c.cost);
  }
  s.caption = p.caption();
  s.pauseLine = p.pauseLine();
  return s;
}

// Plays to the end by lesson steps (advance) or by steps; the stands at each
// pause and at the end. `calls` counts the calls.
std::vector<Stand> playThrough(Playback& p, bool byAdvance, uint64_t& calls) {
  std::vector<Stand> stands;
  for (int guard = 0; guard < 1'000'000 && !p.finished(); ++guard) {
    const uint64_t before = p.totalMoves();
    if (byAdvance) p.advance(p.lessonUnit());
    else p.stepOnce();
    ++calls;
    // A lesson step that no pause or end cut short has made a move.
    if (byAdvance && !p.paused() && !p.finished()) REQUIRE(p.totalMoves() > before);
    if (p.paused()) stands.push_back(standOf(p));
  }
  REQUIRE(p.finished());
  stands.push_back(standOf(p));
  return stands;
}

void requireMovesPlaySameAsSteps(RunSpec spec) {
  spec.playBy = LessonMoment::Move;
  Playback byMove(spec);
  spec.playBy = LessonMoment::Step;
  Playback byStep(spec);
  uint64_t advances = 0, steps = 0;
  const std::vector<Stand> moved = playThrough(byMove, true, advances);
  const std::vector<Stand> stepped = playThrough(byStep, false, steps);
  REQUIRE(moved.size() > 1);  // a pause at least, and the end
  REQUIRE(moved.size() == stepped.size());
  for (size_t k = 0; k < moved.size(); ++k) {
    INFO("stand " << k << " (pause line " << stepped[k].pauseLine << ")");
    CHECK(moved[k] == stepped[k]);
  }
  CHECK(byMove.step() == byStep.step());
  // Grouped: fewer lesson steps than steps, and no more than one per move and pause.
  CHECK(advances < steps);
  CHECK(advances <= byMove.totalMoves() + moved.size());
}

}  // namespace

TEST_CASE("a lesson played by move reaches the same moments, captions and pauses as by step", "[session][lesson]") {
  SECTION("the real-time search lesson (pauses at moves)") {
    requireMovesPlaySameAsSteps(lessonSpec("04-learning-lookahead.lesson"));
  }
  SECTION("the wall lesson (changes at moves)") { requireMovesPlaySameAsSteps(lessonSpec("02-replan-vs-repair.lesson")); }
  SECTION("pauses, captions and changes at expansion steps between two moves") {
    const RunSpec spec = specOfText(lesson_text::openRoom(20, 3) + R"(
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
)",
                                    "between.lesson");
    REQUIRE(spec.playBy == LessonMoment::Move);
    requireMovesPlaySameAsSteps(spec);
  }
}

TEST_CASE("every play unit makes the same runs, changes by move included", "[session]") {
  Grid g(16, 9, Connectivity::Eight);
  for (int y = 1; y < 8; ++y) g.setBlocked(Point{8, y}, true);
  RunSpec spec = RunSpec::plain(g, {1, 4}, {14, 4}, {{"dstar-lite", {}}, {"forward-astar", {}}, {"lpa", {}}});
  spec.addChanges({{2, {5, 4}, true, 1, {}}, {3, {8, 1}, false, 2, {}}, {5, {10, 6}, true, 3, {}}, {5, {14, 4}, true, 4, {}}});
  auto playWith = [&](PlayUnit unit) {
    auto p = std::make_unique<Playback>(spec);
    for (int i = 0; i < 100000 && !p->finished(); ++i) p->advance(unit);
    REQUIRE(p->finished());
    return p;
  };
  const auto reference = playWith(PlayUnit::Expansion);
  for (const PlayUnit unit : {PlayUnit::Move, PlayUnit::AnyMove, PlayUnit::Search, PlayUnit::ToEnd}) {
    INFO("unit " << static_cast<int>(unit));
    const auto p = playWith(unit);
    if (unit != PlayUnit::Move && unit != PlayUnit::Search) CHECK(p->step() == reference->step());  // all lock-step
    for (size_t i = 0; i < 3; ++i) {
      const RunSession &a = *p->session(i), &b = *reference->session(i);
      CHECK(a.navigator().trail() == b.navigator().trail());
      CHECK(a.counters().expansions == b.counters().expansions);
      CHECK(a.counters().searches == b.counters().searches);
      CHECK(a.counters().cost == b.counters().cost);
      CHECK(a.navigator().trueWorld() == b.navigator().trueWorld());
      CHECK(a.navigator().trueWorld().blocked(5, 4));
      REQUIRE(a.refused().size() == 1);  // the goal
      CHECK(a.refused()[0].line == 4);
    }
  }
}

TEST_CASE("move and search units step every pane through its own, any-move stops at the first agent's", "[session]") {
  const Grid g(20, 8, Connectivity::Eight);
  const RunSpec spec = RunSpec::plain(g, {1, 4}, {18, 4}, {{"astar", {}}, {"dijkstra", {}}});
  Playback p(spec);
  p.advance(PlayUnit::Search);  // each pane's first search, to its end
  for (size_t i = 0; i < 2; ++i) CHECK(p.session(i)->navigator().phase() == NavPhase::Moving);
  CHECK(p.paneSteps(0) < p.paneSteps(1));  // A* was through first and waited
  CHECK(p.totalMoves() == 0);
  p.advance(PlayUnit::Move);  // one move each
  for (size_t i = 0; i < 2; ++i) CHECK(p.session(i)->navigator().moves() == 1);
  CHECK(p.log().units.size() == 2);
  Playback q(spec);
  q.advance(PlayUnit::AnyMove);  // lock-step until A*, searching less, moves
  CHECK(q.session(0)->navigator().moves() == 1);
  CHECK(q.session(1)->navigator().moves() == 0);
  CHECK(q.paneSteps(0) == q.paneSteps(1));
  CHECK(q.log().units.empty());  // lock-step by expansion: nothing to log
}

TEST_CASE("captions fill their live values from the panes at the moment they show", "[session][lesson]") {
  const RunSpec spec = specOfText(R"(
map_ascii = '''
.............
.....@.......
.....@.......
.............
'''
start = [0, 1]
goal = [12, 1]
world = "unknown"
[[pane]]
planner = "forward-astar"
[[pane]]
planner = "dstar-lite"
[[caption]]
at_step = 0
text = "{pane1.name} has expanded {pane1.expanded} cells in {pane1.searches} searches; {{pane2}} {pane2.moves} moves"
[[pause]]
at_move = 3
text = "{pane2.name}: cost {pane2.cost}, status {pane2.status}, steps {pane2.steps}, id {pane1.planner}"
)");
  Playback p(spec);
  auto expected = [&] {
    const session::RunCounters a = p.session(0)->counters(), b = p.session(1)->counters();
    return p.session(0)->info().name + " has expanded " + std::to_string(a.expansions) + " cells in " +
           std::to_string(a.searches) + " searches; {pane2} " + std::to_string(b.moves) + " moves";
  };
  CHECK(p.captionText().find("{pane1.expanded}") != std::string::npos);
  for (int k = 0; k < 30 && !p.paused(); ++k) {
    CHECK(p.caption() == expected());
    p.stepOnce();
  }
  if (!p.paused()) REQUIRE(toNextPause(p));
  const session::RunCounters b = p.session(1)->counters();
  CHECK(p.caption() == "D* Lite: cost " + session::formatValue(b.cost) + ", status " + p.session(1)->statusText() +
                           ", steps " + std::to_string(p.paneSteps(1)) + ", id forward-astar");
}

namespace {

// Everything a pane shows, as bytes: world, belief, sensed cells, agent,
// trail, plans, highlights, counters, status, every cell's values and flags;
// and the playback's step, caption and pause.
std::string digest(const Playback& p) {
  std::ostringstream out;
  out << p.step() << '|' << p.caption() << '|' << p.pauseLine() << '|' << p.finished() << '\n';
  for (size_t i = 0; i < p.paneCount(); ++i) {
    const session::GridScene s = p.session(i)->scene();
    out << p.paneSteps(i) << ' ' << s.status << ' ' << s.counters->expansions << ' ' << s.counters->searches << ' '
        << s.counters->moves << ' ' << s.counters->cost << ' ' << s.agent->x << ',' << s.agent->y << '\n';
    for (uint8_t c : s.world->costs()) out << static_cast<int>(c);
    out << '\n';
    for (uint8_t c : s.belief->costs()) out << static_cast<int>(c);
    out << '\n';
    for (uint8_t c : s.sensedMask) out << static_cast<int>(c);
    for (auto span : {s.trail, s.plan, s.previousPlan, s.updated}) {
      out << '\n';
      for (Cell c : span) out << c << ' ';
    }
    out << '\n';
    for (int y = 0; y < s.world->height(); ++y)
      for (int x = 0; x < s.world->width(); ++x) out << session::describeCell(s, {x, y}) << ';';
    out << '\n';
  }
  return out.str();
}

}  // namespace

TEST_CASE("a run replays from its spec and its edits to any step, exactly", "[session]") {
  const RunSpec spec = lessonSpec("02-replan-vs-repair.lesson");
  Playback live(spec);
  std::vector<std::string> states{digest(live)};
  // Edits at a few steps, as the GUI makes them between steps: walls painted
  // and erased in every pane, a cost, the goal moved, the agent put elsewhere.
  const std::vector<std::pair<uint64_t, session::RunEdit>> script = {
      {3, {session::RunEdit::Kind::Block, {5, 5}, true, 1}},
      {3, {session::RunEdit::Kind::Block, {5, 3}, true, 1}},
      {10, {session::RunEdit::Kind::Cost, {10, 4}, false, 0}},
      {40, {session::RunEdit::Kind::MoveGoal, {13, 7}, false, 1}},
      {41, {session::RunEdit::Kind::Block, {5, 5}, false, 1}},
      {60, {session::RunEdit::Kind::RelocateAgent, {2, 1}, false, 1}},
  };
  size_t next = 0;
  for (int call = 0;; ++call) {
    for (; next < script.size() && script[next].first <= live.step(); ++next)
      for (size_t i = 0; i < live.paneCount(); ++i) live.edit(i, script[next].second);
    states.back() = digest(live);  // the state at this step, its edits included
    // Steps as a client makes them: single steps, and units a pane at a time.
    const uint64_t before = live.step();
    if (call % 5 == 3) live.advance(PlayUnit::Move);
    else if (call % 7 == 5) live.advance(PlayUnit::Search);
    else live.stepOnce();
    if (live.step() == before) break;
    for (uint64_t k = before + 1; k < live.step(); ++k) states.push_back("");  // inside a unit: checked below
    states.push_back(digest(live));
  }
  REQUIRE(live.finished());
  REQUIRE(next == script.size());
  REQUIRE(live.edits().size() == script.size() * 2);
  CHECK(live.session(0)->navigator().goal() == Point{13, 7});
  const uint64_t last = live.step();
  REQUIRE(states.size() == last + 1);
  // Any step, in any order: the same state as live.
  std::vector<uint64_t> targets = {0, 1, 2, 3, 4, 9, 10, 11, 39, 40, 41, 59, 60, 61, last};
  for (uint64_t k = 5; k < last; k += std::max<uint64_t>(1, last / static_cast<uint64_t>(test_scale::scaled(12))))
    targets.push_back(k);
  REQUIRE_FALSE(live.log().units.empty());
  for (const uint64_t k : targets) {
    INFO("step " << k << " of " << last);
    const auto replayed = Playback::replay(spec, live.log(), k);
    REQUIRE(replayed->step() == k);
    if (!states[k].empty()) CHECK(digest(*replayed) == states[k]);
  }
  // Inside a unit too: one step short of its end, then on to it.
  for (const session::StampedUnit& u : live.log().units) {
    const auto replayed = Playback::replay(spec, live.log(), u.step + 1);
    REQUIRE(replayed->step() == u.step + 1);
  }
  const auto all = Playback::replay(spec, live.log(), last);
  CHECK(all->log() == live.log());
  CHECK(digest(*all) == states[last]);
}

TEST_CASE("a pane that cannot start is failed from the start, the others run", "[session]") {
  RunSpec spec = RunSpec::plain(Grid(8, 3, Connectivity::Four), {0, 1}, {7, 1}, {{"astar", {}}, {"jps", {}}});
  Playback p(spec);
  CHECK_FALSE(p.failed(0));
  REQUIRE(p.failed(1));  // JPS needs 8-connected grids
  CHECK(p.session(1) == nullptr);
  CHECK(p.error(1).find("8-connected") != std::string::npos);
  for (int k = 0; k < 1000 && p.stepOnce(); ++k) {
  }
  CHECK(p.finished());
  CHECK(p.session(0)->navigator().result().reached);
}

TEST_CASE("the shipped lessons stop at their pauses in file order, and lesson 06's captions hold", "[session][lesson]") {
  for (const auto& entry : std::filesystem::directory_iterator(REPLAN_ASSETS_DIR "/lessons")) {
    if (entry.path().extension() != ".lesson") continue;
    INFO(entry.path().filename().string());
    Playback p(RunSpec::fromLesson(loadLesson(entry.path().string())));
    std::vector<int> lines;
    while (toNextPause(p)) lines.push_back(p.pauseLine());
    CHECK_FALSE(lines.empty());
    CHECK(std::is_sorted(lines.begin(), lines.end()));
  }
  // Lesson 06: the step-8 pause (line 45) first; at the move-1 pause every
  // agent has found a path and moved, as its text says.
  Playback p(lessonSpec("06-new-planners.lesson"));
  REQUIRE(toNextPause(p));
  CHECK(p.pauseLine() == 45);
  REQUIRE(toNextPause(p));
  CHECK(p.pauseLine() == 53);
  CHECK(p.caption().rfind("Every agent has found a path and moved.", 0) == 0);
  for (size_t i = 0; i < 4; ++i) CHECK(p.session(i)->navigator().moves() >= 1);
}
