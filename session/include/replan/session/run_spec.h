// One run as a value: the world (cells, terrain costs and their letters,
// connectivity), start and goal, how the agent navigates (known or unknown
// world, sensor, replan rule, move bound), 1 to 4 panes (a planner with its
// parameters, tie-break, heuristic and direction order each), and the
// timeline: world changes (the change script, at_move / at_step), captions
// and pauses, with a lesson's title, speed and play_by. The GUI, `replan-cli
// render` and `lesson --run` all build their runs from one (RunSession,
// Playback), so "the same run" means the same RunSpec.
//
// Its text form is the lesson format (replan/lesson.h) with the map and its
// costs inline (map_ascii, costs_ascii) and every pane's parameters written
// out, so writeRunSpec -> readRunSpec gives the same spec back (all but the
// source line numbers) and a saved .run file opens as a lesson does.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "replan/grid.h"
#include "replan/lesson.h"
#include "replan/navigator.h"
#include "replan/planner.h"
#include "replan/registry.h"
#include "replan/terrain_costs.h"

namespace replan::session {

// One pane: a planner from the registry and its search options.
struct PaneSpec {
  std::string planner = defaultPlanner().id;  // a registry id
  // Tie-break, heuristic, order, and the planner's ParamSpec values.
  SearchOptions search;

  // The planner's ParamSpec `id`, or nullopt if it has none of that id.
  std::optional<double> param(const std::string& id) const;
  // False if the planner has no such parameter (nothing changes).
  bool setParam(const std::string& id, double value);
  // Its parameters, id -> value, in the registry's order.
  std::vector<std::pair<std::string, double>> params() const;
  const PlannerInfo* info() const { return findPlanner(planner); }

  // Equal when they run the same: planner, tie-break, heuristic, order and
  // every parameter of that planner (options it does not read are ignored).
  friend bool operator==(const PaneSpec& a, const PaneSpec& b);
};

struct RunSpec {
  std::string title;  // a lesson's; "" for a plain run
  Grid world;         // the true world at the start
  // The letters the world's costs are written with (a map's costs file); empty:
  // lettersForGrid picks them. Only read when written or shown.
  TerrainCosts letters;
  Point start, goal;
  NavigatorOptions navigation;  // known world, sensor radius, replan rule, max moves
  std::vector<PaneSpec> panes;  // 1 to kMaxLessonPanes
  // Changes, captions and pauses, in Lesson::timeline's order: sorted by
  // moment (at_move first), then `at`, then file order (`line`; for events
  // made in code, the order they were added in).
  std::vector<LessonEvent> timeline;
  double speed = 20.0;                      // lesson steps per second
  LessonMoment playBy = LessonMoment::Step;  // what one lesson step is

  // Where it came from, for messages: a file, and its map file if it had one.
  std::string file;
  std::string mapPath;

  // A lesson (title card, caption strip): a title, a caption or a pause.
  bool isLesson() const;
  // Adds changes by move (a --changes file) as one [[change]] per move count.
  void addChanges(const std::vector<WorldChange>& changes);

  // From a lesson: everything it sets.
  static RunSpec fromLesson(const Lesson& lesson);
  // A plain run: one pane per planner, the same options for all.
  static RunSpec plain(Grid world, Point start, Point goal, const std::vector<PaneSpec>& panes,
                       const NavigatorOptions& navigation = {});
};

// The timeline's indices in file order: by line, events made in code (line
// 0) in the timeline's order. The order events at one moment fire in.
std::vector<size_t> timelineFileOrder(const std::vector<LessonEvent>& timeline);

// Equal in everything a run depends on and everything the text form holds;
// source file names and line numbers are not compared.
bool sameSpec(const RunSpec& a, const RunSpec& b);

// The text form. Throws GridError if the map is too large for it (the
// lesson reader's bounds: kMaxLessonBytes, kMaxLessonLines, 4096 cells a row).
std::string runSpecText(const RunSpec& spec);
// Reads a .run or .lesson text; MapError "name:line: reason" on any problem.
RunSpec readRunSpec(std::istream& in, const std::string& name, const std::string& baseDir = "");
RunSpec loadRunSpec(const std::string& path);
// Writes the text form through a temporary file and a rename (writeFileAtomically).
void saveRunSpec(const std::string& path, const RunSpec& spec);

}  // namespace replan::session
