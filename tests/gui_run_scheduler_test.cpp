// The GUI's RunScheduler on its own (no window, no ImGui frame): panes step
// in lockstep, run-to-end finishes every pane, a lesson waits on its title
// card and stops at its pauses, and a moved goal is followed by the running
// panes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "replan/lesson.h"
#include "replan/session/run_spec.h"
#include "run_scheduler.h"

using replan::Point;
using replan::ui::Document;
using replan::ui::Granularity;
using replan::ui::RunScheduler;

namespace {

struct Heard {
  std::vector<std::string> status, errors;
  int started = 0, stepped = 0;
};

RunScheduler makeScheduler(const Document& doc, Heard& heard) {
  replan::ui::Notes notes{[&](std::string m) { heard.status.push_back(std::move(m)); },
                          [&](std::string m) { heard.status.push_back(std::move(m)); },
                          [&](std::string m) { heard.errors.push_back(std::move(m)); }};
  return RunScheduler(doc, notes, {[&] { ++heard.started; }, [&] { ++heard.stepped; }});
}

Document openRoom(int w, int h) {
  Document d;
  d.grid = replan::Grid(w, h);
  d.start = {0, 0};
  d.goal = {w - 1, h - 1};
  return d;
}

}  // namespace

TEST_CASE("scheduler: compare panes step in lockstep, one step each per step", "[gui][scheduler]") {
  const Document doc = openRoom(12, 9);
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  s.setPaneCount(3);
  REQUIRE(s.paneCount() == 3);
  for (int i = 0; i < 3; ++i) CHECK_FALSE(s.run(i).active());
  // Three different planners by default: the compare mode's point.
  CHECK(s.run(0).config().plannerId != s.run(1).config().plannerId);
  CHECK(s.run(1).config().plannerId != s.run(2).config().plannerId);

  s.stepOnce(Granularity::Expansion);  // the first step starts the runs and shows their initial state
  CHECK(heard.started == 1);
  for (int k = 1; k <= 5; ++k) {
    s.stepOnce(Granularity::Expansion);
    for (int i = 0; i < 3; ++i) CHECK(s.run(i).stepsTaken() == static_cast<uint64_t>(k));
  }
  CHECK(heard.stepped == 5);
  CHECK_FALSE(s.playing());
}

TEST_CASE("scheduler: run to the end finishes every pane, then stops playing", "[gui][scheduler]") {
  const Document doc = openRoom(20, 20);
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  s.setPaneCount(2);
  s.runToEnd();
  CHECK(s.playing());
  CHECK(s.runningToEnd());
  for (int frame = 0; frame < 1000 && s.playing(); ++frame) s.tick(1.0f / 60, 1.0f);
  CHECK_FALSE(s.playing());
  REQUIRE(s.allDone());
  for (int i = 0; i < 2; ++i) {
    CHECK(s.run(i).result().reached);
    CHECK(s.run(i).navigator()->agent() == doc.goal);
  }
  s.reset();
  CHECK_FALSE(s.anyActive());
}

TEST_CASE("scheduler: playing steps by the speed, the fraction carries over", "[gui][scheduler]") {
  const Document doc = openRoom(30, 30);
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  s.play();
  REQUIRE(s.playing());
  const uint64_t atStart = s.run(0).stepsTaken();
  for (int frame = 0; frame < 60; ++frame) s.tick(1.0f / 60, 30.0f);  // one second at 30 steps/s
  CHECK(s.run(0).stepsTaken() - atStart >= 29);
  CHECK(s.run(0).stepsTaken() - atStart <= 31);
  s.pause();
  const uint64_t paused = s.run(0).stepsTaken();
  s.tick(1.0f, 30.0f);
  CHECK(s.run(0).stepsTaken() == paused);
}

TEST_CASE("scheduler: a moved goal is followed by the running panes", "[gui][scheduler]") {
  Document doc = openRoom(15, 15);
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  s.setPaneCount(2);
  for (int k = 0; k < 6; ++k) s.stepOnce(Granularity::Move);
  const uint64_t moves = s.run(0).result().moves;
  REQUIRE(moves > 0);
  doc.goal = {14, 0};
  CHECK_FALSE(s.endpointsMoved(false, true));
  for (int i = 0; i < 2; ++i) {
    CHECK(s.run(i).navigator()->goal() == doc.goal);
    CHECK(s.run(i).result().moves == moves);  // the agent stays where it was
  }
  s.runToEnd();
  for (int frame = 0; frame < 1000 && s.playing(); ++frame) s.tick(1.0f / 60, 1.0f);
  for (int i = 0; i < 2; ++i) CHECK(s.run(i).navigator()->agent() == doc.goal);
}

TEST_CASE("scheduler: a lesson plays to its pause, keeps its own speed, and closes on other options", "[gui][scheduler][lesson]") {
  Document doc;
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  auto lesson = replan::session::loadRunSpec(REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson");
  doc.grid = lesson.world;
  doc.start = lesson.start;
  doc.goal = lesson.goal;
  const size_t panes = lesson.panes.size();
  const double speed = lesson.speed;
  s.openLesson(std::move(lesson));
  REQUIRE(s.lesson() != nullptr);
  CHECK(s.paneCount() == static_cast<int>(panes));
  REQUIRE(s.lessonSpeed());
  CHECK(*s.lessonSpeed() == Approx(speed));
  CHECK(s.atTitleCard());  // opened paused on the title card
  CHECK_FALSE(s.playing());
  REQUIRE(s.lessonPlayback() != nullptr);
  s.tick(1.0f, 600.0f);
  CHECK(s.lessonPlayback()->step() == 0);
  s.play();  // Space: the lesson starts
  CHECK_FALSE(s.atTitleCard());
  CHECK(s.playing());
  for (int frame = 0; frame < 2000 && s.playing(); ++frame) s.tick(1.0f / 60, 600.0f);
  CHECK(s.lessonPlayback()->paused());
  CHECK_FALSE(s.playing());
  REQUIRE_FALSE(heard.status.empty());
  CHECK(heard.status.back().rfind("paused at 02-replan-vs-repair.lesson:", 0) == 0);

  s.play();  // Space: on from the pause
  CHECK(!s.lessonPlayback()->paused());

  s.applyConfig([](replan::ui::RunConfig& c) { c.sensorRadius = 3; });
  CHECK(s.lesson() == nullptr);
  CHECK_FALSE(s.lessonSpeed());
  const auto closed = std::find_if(heard.status.begin(), heard.status.end(),
                                   [](const std::string& m) { return m.rfind("lesson closed: ", 0) == 0; });
  CHECK(closed != heard.status.end());
  CHECK(heard.status.back() == "options changed: the run was reset");
  CHECK(heard.errors.empty());
}

TEST_CASE("scheduler: a lesson's refused changes are told in the pane's log and Messages, once", "[gui][scheduler][lesson]") {
  // A one-row corridor: the agent stands on (0,0) until its first move and on
  // (1,0) after it, so a change blocking that cell is refused by the navigator.
  for (const auto& [moment, cell] : {std::pair<std::string, std::string>{"at_move = 1", "1,0"},
                                     std::pair<std::string, std::string>{"at_step = 1", "0,0"}}) {
    INFO(moment);
    const std::string path = std::string(REPLAN_TEST_OUTPUT_DIR) + "/refused.lesson";
    std::filesystem::create_directories(REPLAN_TEST_OUTPUT_DIR);
    std::ofstream(path) << "map_ascii = '''\n......\n'''\n"
                           "start = [0, 0]\ngoal = [5, 0]\n"
                           "[[pane]]\nplanner = \"dstar-lite\"\n"
                           "[[change]]\n" +
                               moment + "\n" + "do = [\"block " + cell + "\"]\n";  // line 10
    Document doc;
    Heard heard;
    RunScheduler s = makeScheduler(doc, heard);
    auto lesson = replan::session::loadRunSpec(path);
    doc.grid = lesson.world;
    doc.start = lesson.start;
    doc.goal = lesson.goal;
    s.openLesson(std::move(lesson));
    s.runToEnd();
    for (int frame = 0; frame < 100 && s.playing(); ++frame) s.tick(1.0f / 60, 1.0f);
    REQUIRE(s.run(0).result().reached);
    const std::string told = s.run(0).displayName() + ": the change at refused.lesson:10 was refused: (" + cell +
                             ") is the agent's cell or the goal";
    CHECK(std::count(heard.status.begin(), heard.status.end(), told) == 1);
    CHECK(std::count(s.run(0).log().begin(), s.run(0).log().end(), told) == 1);
  }
}

TEST_CASE("scheduler: a lesson played by move steps and plays one agent move at a time", "[gui][scheduler][lesson]") {
  Document doc;
  Heard heard;
  RunScheduler s = makeScheduler(doc, heard);
  auto lesson = replan::session::loadRunSpec(REPLAN_ASSETS_DIR "/lessons/04-learning-lookahead.lesson");
  REQUIRE(lesson.playBy == replan::LessonMoment::Move);
  doc.grid = lesson.world;
  doc.start = lesson.start;
  doc.goal = lesson.goal;
  CHECK(std::string(s.stepUnit()) == "steps");
  s.openLesson(std::move(lesson));
  REQUIRE(s.lessonPlayback() != nullptr);
  CHECK(std::string(s.stepUnit()) == "moves");  // the speed slider's unit
  // Step (by expansion, the GUI's default) is one lesson step: a move, made of several expansion steps.
  for (int k = 0; k < 3; ++k) {
    const uint64_t moves = s.lessonPlayback()->totalMoves(), steps = s.lessonPlayback()->step();
    s.stepOnce(Granularity::Expansion);
    CHECK(s.lessonPlayback()->totalMoves() > moves);
    CHECK(s.lessonPlayback()->step() > steps);
  }
  // Playing: speed lesson steps a second, each at least one move.
  const uint64_t moves = s.lessonPlayback()->totalMoves(), steps = s.lessonPlayback()->step();
  s.play();
  for (int frame = 0; frame < 30; ++frame) s.tick(1.0f / 60, 4.0f);  // half a second at 4 moves/s: 2 lesson steps
  CHECK(s.lessonPlayback()->totalMoves() >= moves + 2);
  CHECK(s.lessonPlayback()->step() >= steps + 4);  // lookahead 1: an expansion, then a move
  CHECK(heard.errors.empty());
}
