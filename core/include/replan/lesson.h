// Lessons: a teacher's script for a run, one TOML file (*.lesson) written in
// an editor and played by the GUI and `replan-cli render --lesson`.
//
//   title = "D* Lite repairs, A* starts over"
//   map_ascii = '''              # or map = "maps/room.map" (relative to the lesson's folder)
//   ........
//   ...@....
//   '''
//   costs = "terrain.costs"      # optional: the map's letters take these costs
//   costs_ascii = '''            # or the costs file's lines inline (with map_ascii)
//   . 1
//   S 3
//   '''
//   start = [0, 1]               # x = column, y = row, origin top-left
//   goal = [7, 1]
//   world = "unknown"            # "known": the agent knows the whole map
//   sensor = 1                   # sensor radius in cells
//   connectivity = 4             # 4 or 8
//   tie_break = "larger-g"       # or "smaller-g" (also per pane)
//   heuristic = "manhattan"      # optional (also per pane); default by connectivity
//   order = "ULDR"               # optional (also per pane)
//   replan = "when-invalidated"  # or "every-change"
//   max_moves = 500              # optional
//   speed = 8                    # lesson steps per second
//   play_by = "step"             # a lesson step is one expansion step; "move": one agent move
//
//   [[pane]]                     # 1 to 4 panes, side by side
//   planner = "rtaa"             # a registry id
//   lookahead = 1                # any ParamSpec id of that planner
//
//   [[change]]                   # the true world changes
//   at_move = 2                  # when the agent has made 2 moves (or at_step = N)
//   do = ["block 3,1", "block 3,2"]   # lines as in a --changes file, without 'at STEP'
//
//   [[caption]]                  # one line over the panes, until the next caption
//   at_step = 0
//   text = "Every pane starts searching."   # may hold live values: {pane1.expanded} (caption_fields.h)
//
//   [[pause]]                    # playback stops until Space
//   at_move = 2
//   text = "A wall appears."     # optional caption shown with the pause
//
// Moments: at_move = N is when the agent has made N moves (0 = before the
// first); at_step = N is after N expansion steps of the run, the GUI's Step
// (Navigator::stepExpansion: until the planner expands once more or the
// agent moves once more).
// Events at one moment fire in file order, a pause shows the world as it is
// at that point of the file, and every pane takes every change at the same
// moment of its own run: session/playback.h plays a lesson by these rules.
// play_by says what one lesson step of playback is (what `speed` counts and
// what the GUI's Step and each exported frame show): "step", one expansion
// step of every pane, or "move", expansion steps until some pane's agent has
// moved (or a pause or the end comes first). It only groups the steps: the
// moments above, and so every event, are the same either way.
// Every problem (TOML syntax, an unknown key, a wrong type, a value out of
// range, a planner or parameter the registry does not know, a cell outside
// the map or blocked) is a MapError "file:line: reason"; the file is read
// with bounded work (ASCII only, lines and size bounded), so any bytes give a
// message, never a crash.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "replan/grid.h"
#include "replan/map_io.h"
#include "replan/navigator.h"
#include "replan/planner.h"
#include "replan/terrain_costs.h"
#include "replan/world_changes.h"

namespace replan {

inline constexpr size_t kMaxLessonBytes = 1 << 20;
inline constexpr int kMaxLessonLines = 20'000;
inline constexpr size_t kMaxLessonPanes = 4;
inline constexpr size_t kMaxLessonEvents = 10'000;
inline constexpr size_t kMaxCaptionLength = 200;
inline constexpr double kMinLessonSpeed = 1.0, kMaxLessonSpeed = 1e6;  // the GUI slider's range

struct LessonPane {
  std::string planner;  // a registry id
  SearchOptions search;
  int line = 0;  // of its [[pane]] header
};

enum class LessonMoment : uint8_t { Move, Step };  // at_move or at_step

struct LessonEvent {
  enum class Kind : uint8_t { Change, Caption, Pause };
  Kind kind = Kind::Caption;
  LessonMoment moment = LessonMoment::Move;
  uint64_t at = 0;
  // Change: the changes, in `do` order (atMove == at for at_move; 0 for at_step).
  std::vector<WorldChange> changes;
  // Caption: its text ("" clears the caption); Pause: the optional caption.
  std::string text;
  int line = 0;  // of its [[change]] / [[caption]] / [[pause]] header
  friend bool operator==(const LessonEvent&, const LessonEvent&) = default;
};

struct Lesson {
  std::string file;   // the lesson's path (or name), for messages
  std::string title;  // "" if none
  Grid world;         // the true world, with the lesson's connectivity
  Point start, goal;
  std::string mapPath;    // the resolved map file; "" for map_ascii
  std::string costsPath;  // the resolved costs file; "" if none
  TerrainCosts costs;     // the letters the map was read with (costs or costs_ascii); empty if none
  std::vector<LessonPane> panes;  // 1..kMaxLessonPanes
  NavigatorOptions navigation;
  double speed = 20.0;  // lesson steps per second
  // What one lesson step is: Step = one expansion step, Move = one agent move.
  LessonMoment playBy = LessonMoment::Step;
  // Sorted by moment (all at_move events first), then `at`, then file order.
  std::vector<LessonEvent> timeline;

  // The changes by move in the form of a --changes file (WorldChangeScript);
  // at_step changes are left to the player.
  std::vector<WorldChange> changesByMove() const;
};

// Parses and validates a lesson. `name` is used in messages; relative map and
// costs paths resolve against `baseDir` ("" = the working directory). With
// allowFiles false, `map` and `costs` keys are errors (for fuzzing).
Lesson readLesson(std::istream& in, const std::string& name, const std::string& baseDir, bool allowFiles = true);
// Opens `path` (a regular file) and reads it; paths resolve against its folder.
Lesson loadLesson(const std::string& path);

// Hands out each timeline event once, as soon as the run reaches its moment:
// the player calls due() with the current move and step counts (at any rate)
// and gets the events now due, in timeline order. One cursor per consumer
// (e.g. one per pane for changes, one for captions and pauses). It points
// into the lesson, which must outlive it and not move.
class LessonCursor {
 public:
  explicit LessonCursor(const Lesson& lesson) : timeline_(&lesson.timeline) {}
  std::vector<const LessonEvent*> due(uint64_t moves, uint64_t steps);
  void rewind() { handed_.assign(handed_.size(), false); }

 private:
  const std::vector<LessonEvent>* timeline_;
  std::vector<bool> handed_;
};

// Applies a Change event's changes to a navigator's true world (as
// applyWorldChanges does for a --changes file).
AppliedChanges applyLessonChanges(Navigator& navigator, const LessonEvent& change);

// A few lines describing the lesson: map, panes, settings, events.
std::string lessonSummary(const Lesson& lesson);

}  // namespace replan
