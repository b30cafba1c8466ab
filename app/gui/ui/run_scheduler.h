// The panes' runs and how they advance together: one session::Playback (the
// driver `replan-cli render` and `lesson --run` use) over the document and
// the panes' options, played, paused, run to the end or stepped by
// expansion or agent move at the pace of the frame budget (StepPacer). A
// lesson (or a saved run with a timeline) plays through the same playback:
// it opens paused on its title card, Space starts it, its pauses stop the
// playback, PageUp / PageDown jump to the previous / next pause, and at its
// end Space does nothing (R replays from the title card). It runs on the
// document the App edits and never draws.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document.h"
#include "notes.h"
#include "replan/session/playback.h"
#include "replan/session/run_spec.h"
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
  // The run the document and the panes' options make now: a lesson's own
  // (its timeline on the document's map) while one is open.
  session::RunSpec spec() const;

  // --- running -------------------------------------------------------------------
  void play();    // from the start when nothing runs or all are done (a lesson: Space)
  void pause();
  void togglePlay();
  void stepOnce(Granularity g);
  void runToEnd();  // as fast as the frame budget allows (a lesson: to its next pause)
  void reset();     // back to the plain map (a lesson: back to its title card)
  bool playing() const { return playing_ || runToEnd_; }
  bool runningToEnd() const { return runToEnd_; }
  bool anyActive() const;
  bool allDone() const;
  // One frame's worth of steps at `stepsPerSecond` after `dt` seconds (a
  // lesson's steps are its own: expansion steps, or moves with play_by = "move").
  void tick(float dt, float stepsPerSecond);
  // The document's start and/or goal moved mid-run: the runs follow; if one
  // cannot, they all start over. True if they started over.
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

  // The runs' playback; nullptr while nothing runs.
  const session::Playback* playback() const { return playback_.get(); }

  // --- lessons -------------------------------------------------------------------
  // Takes an opened lesson (or a saved run with a timeline): its panes,
  // options and speed, on the document (which the caller has set to its
  // map); it opens paused on its title card.
  void openLesson(session::RunSpec lesson);
  // Ends the lesson (another map, planner or options); `why` goes to the status line.
  void closeLesson(const std::string& why);
  const session::RunSpec* lesson() const { return lesson_.get(); }
  // The lesson's playback; nullptr while no lesson is open.
  const session::Playback* lessonPlayback() const { return lesson_ ? playback_.get() : nullptr; }
  // The lesson waits on its title card (opened or reset; Space starts it).
  bool atTitleCard() const { return lesson_ && titleCard_; }
  // PageUp / PageDown: the lesson's previous pause (replayed from its start
  // to that moment) or its next one (played to it). False (a status note) if
  // there is none.
  bool previousPause();
  bool nextPause();

 private:
  void startRuns();
  void advance(int steps, bool narrate);
  // One lesson step (or one move with g = Move); a pause is left first.
  void stepPlayback(session::PlayUnit unit);
  session::PlayUnit unitOf(Granularity g) const;
  void leaveTitleCard();
  // The playback stopped at a pause: playback stops, the status line says so.
  void noteLessonPause();
  // Changes a pane's navigator refused since the last call (the agent's cell
  // or the goal): a line in that pane's log and in Messages.
  void noteRefusals();
  session::Playback::Observer observer();
  void stepped() {
    if (hooks_.stepped) hooks_.stepped();
  }

  const Document& doc_;
  Notes notes_;
  Hooks hooks_;
  std::vector<std::unique_ptr<RunController>> runs_;
  std::unique_ptr<session::Playback> playback_;
  bool playing_ = false;
  bool runToEnd_ = false;
  Granularity granularity_ = Granularity::Expansion;
  std::optional<float> lessonSpeed_;
  StepPacer pacer_;
  std::unique_ptr<session::RunSpec> lesson_;
  bool titleCard_ = false;
  std::vector<size_t> refusalsNoted_;  // per pane: the refused changes reported so far
};

}  // namespace replan::ui
