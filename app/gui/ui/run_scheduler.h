// The panes' runs and how they advance together: play, pause, run to the
// end, single steps by expansion or agent move, compare mode's lockstep (every
// pane steps once per step), the frame budget (StepPacer), and a lesson's
// playback through session::LessonPlayer (its changes, captions and pauses).
// It runs on the document the App edits and never draws.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document.h"
#include "notes.h"
#include "replan/lesson.h"
#include "replan/session/lesson_player.h"
#include "run_controller.h"
#include "step_pacer.h"

namespace replan::ui {

class RunScheduler {
 public:
  struct Hooks {
    std::function<void()> started;  // the runs (re)started from the document
    std::function<void()> stepped;  // a step or a frame's batch of steps ended
  };

  RunScheduler(const Document& doc, Notes notes, Hooks hooks);

  // --- panes ---------------------------------------------------------------------
  int paneCount() const { return static_cast<int>(runs_.size()); }
  RunController& run(int i) { return *runs_[static_cast<size_t>(i)]; }
  const RunController& run(int i) const { return *runs_[static_cast<size_t>(i)]; }
  // 1..4 panes; new ones take the first pane's options and a compare planner
  // the others do not run. Stops the runs and closes a lesson.
  void setPaneCount(int n);
  // Pane `pane` runs `plannerId` with its default parameters; the runs stop
  // (panes step together). False for an unknown pane or planner, or no change.
  bool setPlanner(int pane, const std::string& plannerId);
  // One of pane `pane`'s planner parameters (ParamSpec id); its run ends. False: no change.
  bool setParam(int pane, const std::string& paramId, double value);
  // Changes every pane's options; a real change closes a lesson, and the
  // runs it stops are paused.
  void applyConfig(const std::function<void(RunConfig&)>& change);

  // --- running -------------------------------------------------------------------
  void play();    // from the start when nothing runs or all are done
  void pause();
  void togglePlay();
  void stepOnce(Granularity g);
  void runToEnd();  // as fast as the frame budget allows, by agent moves
  void reset();     // back to the plain map (a lesson stays open, from its start)
  bool playing() const { return playing_ || runToEnd_; }
  bool runningToEnd() const { return runToEnd_; }
  bool anyActive() const;
  bool allDone() const;
  // One frame's worth of steps at `stepsPerSecond` after `dt` seconds (a
  // lesson's steps are its own: expansion steps, or moves with play_by = "move").
  void tick(float dt, float stepsPerSecond);
  // The document's start and/or goal moved mid-run: the runs follow, and one
  // that cannot starts over. True if one started over.
  bool endpointsMoved(bool startMoved, bool goalMoved);
  // A line in the log of every active run.
  void noteAll(const std::string& line);

  Granularity granularity() const { return granularity_; }
  void setGranularity(Granularity g) { granularity_ = g; }
  // A lesson's own speed (steps per second) while it is open; the speed
  // slider changes this one then, and the saved setting stays as it was.
  std::optional<float> lessonSpeed() const { return lesson_ ? lessonSpeed_ : std::nullopt; }
  // What one step is: "steps" (expansion steps), or "moves" in a lesson played by move.
  const char* stepUnit() const { return lesson_ && lesson_->playBy == LessonMoment::Move ? "moves" : "steps"; }
  void setLessonSpeed(float stepsPerSecond) { lessonSpeed_ = stepsPerSecond; }
  const StepPacer& pacer() const { return pacer_; }
  StepPacer& pacer() { return pacer_; }

  // --- lessons -------------------------------------------------------------------
  // Takes an opened lesson: its panes, options and speed, and plays it on the
  // document (which the caller has set to the lesson's map).
  void openLesson(std::unique_ptr<Lesson> lesson);
  // Ends the lesson (another map, planner or options); `why` goes to the status line.
  void closeLesson(const std::string& why);
  const Lesson* lesson() const { return lesson_.get(); }
  // nullptr while no lesson runs (also before its runs start).
  const session::LessonPlayer* player() const { return player_.get(); }

 private:
  void startRuns();
  void startLessonRuns();
  void advance(int steps, bool narrate);
  void stepLesson();     // one lesson step (a pause is left first)
  void advanceLesson();  // LessonPlayer::advance: one expansion step, or one move (play_by)
  void resumeLesson();
  void noteLessonPause();  // a pause reached: playback stops, the status line says so
  // Scripted changes a pane's navigator refused since the last call (the
  // agent's cell or the goal): a line in that pane's log and in Messages.
  void noteRefusals();
  void stepped() {
    if (hooks_.stepped) hooks_.stepped();
  }

  const Document& doc_;
  Notes notes_;
  Hooks hooks_;
  std::vector<std::unique_ptr<RunController>> runs_;
  bool playing_ = false;
  bool runToEnd_ = false;
  Granularity granularity_ = Granularity::Expansion;
  std::optional<float> lessonSpeed_;
  StepPacer pacer_;
  std::unique_ptr<Lesson> lesson_;
  std::unique_ptr<session::LessonPlayer> player_;  // over the panes' sessions, while they run the lesson
  struct Reported {
    size_t atMove = 0, atStep = 0;
  };
  std::vector<Reported> refusalsNoted_;  // per pane: the refused scripted changes reported so far
};

}  // namespace replan::ui
