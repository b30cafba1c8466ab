// replan-cli lesson: checks a .lesson file (replan/lesson.h) and prints its
// summary; --run plays it headlessly through session::Playback (the GUI's and
// the exporter's playback) and tells, pane by pane, where each event fired
// and whether the agents got there.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "output.h"
#include "replan/lesson.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "replan/session/playback.h"

namespace replan::cli {

namespace {

const char* kindName(LessonEvent::Kind k) {
  switch (k) {
    case LessonEvent::Kind::Change: return "change";
    case LessonEvent::Kind::Caption: return "caption";
    case LessonEvent::Kind::Pause: return "pause";
  }
  return "?";
}

// The true world at the end of the run: '@' blocked, '+' a cell the script
// changed, '*' the trail, S start, G goal, A the agent when it did not arrive.
std::string picture(const Navigator& nav, const std::vector<uint8_t>& scripted) {
  const Grid& w = nav.trueWorld();
  std::vector<std::string> rows(static_cast<size_t>(w.height()), std::string(static_cast<size_t>(w.width()), '.'));
  for (Cell c = 0; c < w.cellCount(); ++c) {
    const Point p = w.point(c);
    char& ch = rows[static_cast<size_t>(p.y)][static_cast<size_t>(p.x)];
    if (w.blocked(c)) ch = scripted[static_cast<size_t>(c)] ? '+' : '@';
  }
  for (Cell c : nav.trail()) rows[static_cast<size_t>(w.point(c).y)][static_cast<size_t>(w.point(c).x)] = '*';
  auto mark = [&](Point p, char ch) { rows[static_cast<size_t>(p.y)][static_cast<size_t>(p.x)] = ch; };
  mark(nav.start(), 'S');
  mark(nav.goal(), 'G');
  if (!nav.result().reached) mark(nav.agent(), 'A');
  std::string out;
  for (const std::string& r : rows) out += "  " + r + "\n";
  return out;
}

// Plays the lesson to its end (every pause passed) and prints each pane's
// events where they fired, its outcome and, with `trail`, its final world.
void playThrough(const Lesson& lesson, bool trail) {
  const size_t n = lesson.panes.size();
  std::vector<std::string> lines(n);
  std::vector<std::vector<uint8_t>> scripted(n, std::vector<uint8_t>(static_cast<size_t>(lesson.world.cellCount()), 0));
  session::Playback::Observer observer;
  observer.event = [&](const session::Playback& playing, size_t i, const LessonEvent& e,
                       const std::vector<WorldChange>& refused) {
    const Navigator& nav = playing.session(i)->navigator();
    std::string note;
    if (e.kind == LessonEvent::Kind::Change) {
      for (const WorldChange& c : e.changes) scripted[i][static_cast<size_t>(lesson.world.index(c.cell))] = 1;
      if (!refused.empty()) note = " (" + std::to_string(refused.size()) + " refused by the navigator)";
    } else if (!e.text.empty()) {
      note = " \"" + e.text + "\"";
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "  line %d: %s at move %llu, step %llu, agent (%d,%d), %s", e.line, kindName(e.kind),
                  static_cast<unsigned long long>(nav.moves()), static_cast<unsigned long long>(playing.paneSteps(i)),
                  nav.agent().x, nav.agent().y, std::string(phaseName(nav.phase())).c_str());
    lines[i] += buf + note + "\n";
  };
  session::Playback playback(session::RunSpec::fromLesson(lesson), observer);
  while (playback.stepOnce()) {
  }
  for (size_t i = 0; i < n; ++i) {
    print("pane %zu: %s\n", i + 1, lesson.panes[i].planner.c_str());
    const session::RunSession* s = playback.session(i);
    if (!s) {
      print("  cannot run: %s\n", playback.error(i).c_str());
      continue;
    }
    printText(lines[i]);
    const Navigator& nav = s->navigator();
    const NavigationResult r = nav.result();
    print("  %s: moves %llu, cost %.3f, expanded %llu, searches %llu, steps %llu\n",
          playback.failed(i) ? ("error: " + playback.error(i)).c_str() : std::string(phaseName(nav.phase())).c_str(),
          static_cast<unsigned long long>(r.moves), r.cost, static_cast<unsigned long long>(r.expanded),
          static_cast<unsigned long long>(r.searches), static_cast<unsigned long long>(playback.paneSteps(i)));
    if (trail) printText(picture(nav, scripted[i]));
  }
}

}  // namespace

int cmdLesson(int argc, char** argv) {
  Args args("lesson",
            "Reads and validates a .lesson file (the map, start and goal, 1-4 planner panes, settings, and the\n"
            "scripted changes, captions and pauses) and prints its summary. A bad lesson is exit 2 with\n"
            "FILE:LINE: reason on stderr.");
  args.required("check", "FILE", "the .lesson file")
      .flag("run", "also play every pane headlessly: where each event fires (move, step, agent) and the outcome")
      .flag("trail", "with --run: draw each pane's trail on the final world (@ wall, + scripted wall, * trail)");
  args.note("--run plays the lesson as the GUI and `render --lesson` do (session/playback.h): events at one moment in "
            "file order, every pause passed. Events a pane never reached (its run ended first) are not listed.");
  return runCommand(args, argc, argv, [&] {
    const Lesson lesson = loadLesson(args.str("check"));
    printText(lessonSummary(lesson));
    if (args.isSet("run")) playThrough(lesson, args.isSet("trail"));
    return 0;
  });
}

}  // namespace replan::cli
