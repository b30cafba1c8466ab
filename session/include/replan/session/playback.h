// The one playback driver: the panes of a RunSpec (a RunSession each) stepped
// in lock-step, the spec's timeline (world changes, captions, pauses) applied
// to every pane at its own moments, edits during the run, and the export's
// frame rule. The GUI (ui::RunScheduler), `replan-cli render` (plain and
// --lesson) and `replan-cli lesson --run` all play runs through it, so they
// show the same scene at every step.
//
// The clock. step() counts the playback's steps since the start; nothing
// else moves a run, so the state after N steps is a function of the spec and
// its log (log()): the edits made so far, each stamped with the step it was
// made at, and the move and search units played (their steps step only the
// panes that have not made their move yet). replay(spec, log, N) re-creates
// it exactly (the coming timeline keeps keyframes and replays from the
// nearest one). One step:
//  1. Finished: nothing happens (stepOnce() returns false).
//  2. Paused: the pause is left; every pane held at it goes on with the
//     events after it at that moment; if another pause stops the playback
//     now, the step ends here.
//  3. Every pane that is not done and not held at a pause makes one expansion
//     step (RunSession::step(Expansion): until its planner expands once more
//     or its agent moves once); paneSteps(i) counts them.
//  4. Then each such pane takes the timeline events its run has now reached
//     (at_move <= its moves, at_step <= its steps), in file order: a change
//     is applied to that pane's world; a caption is passed; a pause holds the
//     pane (it makes no more steps, and the events after the pause wait).
//  5. Captions and pauses are shared: a caption shows once every pane still
//     running has passed it (and some pane has); a pause stops the playback
//     once every pane still running is held at it (and some pane is). A
//     finished pane does not wait. Should every running pane be held at
//     pauses none of the others reached (at_move and at_step pauses
//     crossing), the first of them in the file stops the playback; a pane
//     reaching a pause after it stopped the playback passes it.
// So: events at the same moment fire in file order; a pause shows the world
// as it is at that point of the file (a change written after it comes when
// the playback goes on); every pane sees every change at the same moment of
// its own run. Events at moment 0 are taken on construction.
//
// advance(unit) groups steps: one (Expansion); lock-step by agent move (Move:
// every pane until its agent has moved once, a pane that has moved waits for
// the others) or by search (Search: every pane until its search under way,
// or its next one, ended); until some pane's agent has moved (AnyMove, a
// lesson's play_by = "move": the panes keep stepping together); or until
// every run ended (ToEnd). Each stops early at a pause or the end. A lesson
// step is advance(lessonUnit()).
//
// Captions may hold live values ({pane1.expanded}, replan/caption_fields.h):
// caption() fills them from the panes as they are at the moment it is called.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "replan/lesson.h"
#include "replan/session/run_session.h"
#include "replan/session/run_spec.h"

namespace replan::session {

// An edit of one pane's run mid-run (the GUI's painting, moving start or goal).
struct RunEdit {
  enum class Kind : uint8_t { Block, Cost, MoveGoal, RelocateAgent };
  Kind kind = Kind::Cost;
  Point cell;
  bool blocked = false;  // Block: RunSession::setTrueCell(cell, blocked)
  uint8_t cost = 1;      // Cost: RunSession::setTrueCost(cell, cost), 0 = blocked
  friend bool operator==(const RunEdit&, const RunEdit&) = default;
};

// An edit as the playback took it: after `step` steps, to pane `pane`.
struct StampedEdit {
  uint64_t step = 0;
  size_t pane = 0;
  RunEdit edit;
  friend bool operator==(const StampedEdit&, const StampedEdit&) = default;
};

enum class PlayUnit : uint8_t { Expansion, Move, AnyMove, Search, ToEnd };

// A Move or Search unit as the playback played it: from step `step` on.
struct StampedUnit {
  uint64_t step = 0;
  PlayUnit unit = PlayUnit::Move;
  friend bool operator==(const StampedUnit&, const StampedUnit&) = default;
};

// What re-creates a run from its spec: its edits and its per-pane units.
struct RunLog {
  std::vector<StampedEdit> edits;
  std::vector<StampedUnit> units;
  friend bool operator==(const RunLog&, const RunLog&) = default;
};

class Playback {
 public:
  // What a client may follow (all optional).
  struct Observer {
    // Pane `pane` made a step (its events of the step taken): RunSession::lastEvents
    // holds the step's events and those of the changes that came with it.
    std::function<void(size_t pane, uint64_t movesBefore, NavPhase phaseBefore)> stepped;
    // Pane `pane` took timeline event `event` (a pause: is held at it);
    // `refused`: a change's refused part. Also called on construction.
    std::function<void(const Playback&, size_t pane, const LessonEvent& event, const std::vector<WorldChange>& refused)>
        event;
    // Pane `pane` stopped on an error thrown by its planner (error(pane)).
    std::function<void(size_t pane)> failed;
  };

  // Creates every pane's session; a pane that cannot run (an unknown planner,
  // the connectivity) is failed() from the start with error() saying why.
  explicit Playback(RunSpec spec, Observer observer = {});
  Playback(const Playback&) = delete;
  Playback& operator=(const Playback&) = delete;
  ~Playback();

  // `spec` played from the start, the log's edits made again at their steps
  // and its units played again, until step() == `step` (or the end): the same
  // state as live, and log() == the part of `log` up to `step`.
  static std::unique_ptr<Playback> replay(RunSpec spec, const RunLog& log, uint64_t step, Observer observer = {});

  const RunSpec& spec() const { return spec_; }
  size_t paneCount() const { return panes_.size(); }
  // Pane i's run; nullptr if it never started (error(i)).
  RunSession* session(size_t i) { return panes_[i].session.get(); }
  const RunSession* session(size_t i) const { return panes_[i].session.get(); }
  bool failed(size_t i) const { return !panes_[i].error.empty(); }
  const std::string& error(size_t i) const { return panes_[i].error; }

  // --- the moment -----------------------------------------------------------------
  uint64_t step() const { return step_; }
  uint64_t paneSteps(size_t i) const { return panes_[i].steps; }
  uint64_t totalMoves() const;  // every pane's agent's moves, added up
  bool paused() const { return pause_ != kNone; }
  int pauseLine() const { return paused() ? spec_.timeline[pause_].line : 0; }
  // The step() at which each pause so far stopped the playback, in order.
  const std::vector<uint64_t>& pauseSteps() const { return pauseSteps_; }
  bool done(size_t i) const;  // pane i's run ended (or failed)
  bool allDone() const;
  // Every run ended and the timeline has nothing left to show.
  bool finished() const;
  // The caption now (the last caption or pause text shown), live values
  // filled from the panes as they are now; captionText() as written.
  std::string caption() const;
  const std::string& captionText() const { return caption_; }

  // --- playing --------------------------------------------------------------------
  // One step (the rule above); false if finished.
  bool stepOnce();
  // Steps until `unit` is complete, a pause or the end, at most `maxSteps`;
  // returns the steps made.
  uint64_t advance(PlayUnit unit, uint64_t maxSteps = std::numeric_limits<uint64_t>::max());
  PlayUnit lessonUnit() const { return spec_.playBy == LessonMoment::Move ? PlayUnit::AnyMove : PlayUnit::Expansion; }
  // Clears every pane's highlighted cells (before a client's step or after its frame).
  void clearUpdated();

  // --- edits ----------------------------------------------------------------------
  // Applies `e` to pane `pane` now and logs it at step(); false if the run
  // refused it (still logged: replaying refuses it again) or has failed.
  bool edit(size_t pane, const RunEdit& e);
  const std::vector<StampedEdit>& edits() const { return log_.edits; }
  const RunLog& log() const { return log_; }

  // --- exporting ------------------------------------------------------------------
  struct ExportRule {
    uint64_t every = 1;          // a frame every `every` lesson steps
    uint64_t maxFrames = 10000;  // at most; the last one is the final state
    uint64_t pauseFrames = 1;    // a pause's frame is held this many frames (its own included)
    uint64_t titleFrames = 0;    // frames of the title card first (lessons)
  };
  struct Frame {
    uint64_t index = 0;     // from 0
    bool titleCard = false;  // draw the lesson's title card over the panes
    bool held = false;       // at a pause: the highlights of the step that reached it stay
    bool last = false;       // the final state
  };
  // Plays to the end by lesson steps, calling `frame` for every frame: the
  // title card, the initial state, every `every` lesson steps and every
  // pause (held), and the final state without highlights (so the last frame
  // is the same whatever `every` and `maxFrames` are). Highlights are cleared
  // after each frame. Returns the frames.
  uint64_t play(const ExportRule& rule, const std::function<void(const Frame&)>& frame);

 private:
  static constexpr size_t kNone = static_cast<size_t>(-1);
  struct Pane {
    std::unique_ptr<RunSession> session;
    std::string error;
    uint64_t steps = 0;
    std::vector<uint8_t> passed;  // per timeline event
    size_t heldAt = kNone;        // the pause (timeline index) it waits at
  };
  bool reached(const Pane& p, const LessonEvent& e) const;
  bool canStep(size_t i) const;
  // One step; panes with `parked` set wait (a lock-step unit's panes that are through).
  bool stepOnce(const std::vector<uint8_t>* parked);
  // Move / Search: every pane through its own unit, lock-step.
  uint64_t advancePanes(PlayUnit unit, uint64_t maxSteps);
  void stepPane(size_t i);
  // Pane i takes the events it has reached, in file order, up to a pause.
  void takeEvents(size_t i);
  // The due captions and pauses; `force`: every running pane is held at pauses the others never reached.
  void fireShared(bool force);
  void fail(size_t i, const std::string& what);
  bool applyEdit(const StampedEdit& e);

  RunSpec spec_;
  Observer observer_;
  std::vector<Pane> panes_;
  std::vector<size_t> fileOrder_;  // timeline indices in file order
  std::vector<uint8_t> fired_;     // per timeline event: a caption shown, a pause that stopped the playback
  std::string caption_;
  size_t pause_ = kNone;  // the pause the playback is stopped at
  uint64_t step_ = 0;
  std::vector<uint64_t> pauseSteps_;
  RunLog log_;
};

// `text` with its live values ({paneN.FIELD}) filled from `playback`'s panes now.
std::string fillCaption(const std::string& text, const Playback& playback);

}  // namespace replan::session
