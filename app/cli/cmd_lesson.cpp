// replan-cli lesson: checks a .lesson file (replan/lesson.h) and prints its
// summary; --run plays every pane headlessly with the lesson's changes, so a
// teacher sees where each event fires and whether the agents get there.
#include <memory>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "output.h"
#include "replan/lesson.h"
#include "replan/navigator.h"
#include "replan/registry.h"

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

void dryRun(const Lesson& lesson, size_t index, bool trail) {
  const LessonPane& pane = lesson.panes[index];
  std::unique_ptr<Planner> planner = makePlanner(pane.planner);
  Navigator nav(lesson.world, lesson.start, lesson.goal, *planner, pane.search, lesson.navigation);
  LessonCursor cursor(lesson);
  std::vector<uint8_t> scripted(static_cast<size_t>(lesson.world.cellCount()), 0);
  uint64_t steps = 0;
  print("pane %zu: %s\n", index + 1, pane.planner.c_str());
  for (;;) {
    for (const LessonEvent* e : cursor.due(nav.moves(), steps)) {
      std::string note;
      if (e->kind == LessonEvent::Kind::Change) {
        const AppliedChanges a = applyLessonChanges(nav, *e);
        for (const WorldChange& c : e->changes) scripted[static_cast<size_t>(lesson.world.index(c.cell))] = 1;
        if (!a.refused.empty()) note = " (" + std::to_string(a.refused.size()) + " refused by the navigator)";
      } else if (!e->text.empty()) {
        note = " \"" + e->text + "\"";
      }
      print("  line %d: %s at move %llu, step %llu, agent (%d,%d), %s%s\n", e->line, kindName(e->kind),
            static_cast<unsigned long long>(nav.moves()), static_cast<unsigned long long>(steps), nav.agent().x,
            nav.agent().y, std::string(phaseName(nav.phase())).c_str(), note.c_str());
    }
    if (nav.done()) break;
    nav.stepExpansion();
    ++steps;
  }
  const NavigationResult r = nav.result();
  print("  %s: moves %llu, cost %.3f, expanded %llu, searches %llu, steps %llu\n",
        std::string(phaseName(nav.phase())).c_str(), static_cast<unsigned long long>(r.moves), r.cost,
        static_cast<unsigned long long>(r.expanded), static_cast<unsigned long long>(r.searches),
        static_cast<unsigned long long>(steps));
  if (trail) printText(picture(nav, scripted));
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
  args.note("Events left in the timeline when a pane's run ends (a moment it never reached) are not listed.");
  return runCommand(args, argc, argv, [&] {
    const Lesson lesson = loadLesson(args.str("check"));
    printText(lessonSummary(lesson));
    if (args.isSet("run"))
      for (size_t i = 0; i < lesson.panes.size(); ++i) dryRun(lesson, i, args.isSet("trail"));
    return 0;
  });
}

}  // namespace replan::cli
