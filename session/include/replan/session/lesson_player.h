// Plays a lesson (replan/lesson.h): one RunSession per pane, the lesson's
// timeline applied to each pane at its own moves and steps, the caption of
// the moment, pauses and the end. The GUI and `replan-cli render --lesson`
// both step lessons through it, so both show the same runs and captions.
//
// The stepping rule (one step()):
//  1. If paused or finished, nothing happens.
//  2. Every pane that is not done and not held makes one expansion step
//     (RunSession::step(Expansion), the GUI's Step) and counts it; then its
//     at_step changes now due are applied through the session
//     (setTrueCell/setTrueCost: highlighted, refusals kept). Its at_move
//     changes are the session's own script, applied as soon as the move is
//     made, so a pane's run is the same as `replan-cli lesson --run` shows.
//  3. Captions and pauses are shared by all panes: one is due when every
//     pane still running has reached its moment (moves >= at_move or
//     steps >= at_step; a finished pane does not wait, and once all are
//     finished those some pane reached are due). A pane that has reached a
//     pause not yet due is held (does not step) until the others catch up,
//     so at a pause every pane stands at the same moment. (Should every
//     running pane be held by pauses none of the others reached, an at_move
//     and an at_step pause crossing, those pauses are due at once.)
//  4. The due captions and pauses in timeline order: a caption replaces the
//     current one ("" clears it), a pause with text too; a pause stops the
//     playback until resume(), and the events after it (also those at the
//     same moment) are handed out by resume().
// Events at moment 0 are due on construction (a pause at 0 pauses at once).
//
// advance() is one lesson step as the lesson's play_by says: one step(), or
// (play_by = "move") step() until some pane's agent has moved, the playback
// pauses or every run has ended. It only groups step() calls, so events,
// pauses and captions come at the same moments either way.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "replan/lesson.h"
#include "replan/session/run_session.h"

namespace replan::session {

class LessonPlayer {
 public:
  // How the player steps a pane it does not own (the GUI routes stepping
  // through its own bookkeeping). Defaults: session.step(Expansion), session.done().
  struct Driver {
    std::function<void(size_t pane)> step;
    std::function<bool(size_t pane)> done;
  };

  // Creates one session per pane. Throws std::invalid_argument if a pane
  // cannot run (an unknown planner, the grid's connectivity).
  explicit LessonPlayer(Lesson lesson);
  // Plays over sessions made elsewhere by makeSession() (one per pane, in
  // order), which must outlive the player.
  LessonPlayer(Lesson lesson, std::vector<RunSession*> sessions, Driver driver = {});
  LessonPlayer(const LessonPlayer&) = delete;
  LessonPlayer& operator=(const LessonPlayer&) = delete;

  // Pane `i`'s session as the lesson sets it up: the world, start, goal, the
  // pane's planner and options, the lesson's navigation and its at_move changes.
  static std::unique_ptr<RunSession> makeSession(const Lesson& lesson, size_t i);

  void step();     // the rule above
  void advance();  // one lesson step: step(), or steps until a move (play_by)
  void resume();  // leaves a pause; the next step() goes on
  bool paused() const { return paused_; }
  // Every pane's run has ended (and so has the timeline).
  bool finished() const;
  const std::string& caption() const { return caption_; }
  // The line of the pause that stopped the playback (0 when not paused).
  int pauseLine() const { return paused_ ? pauseLine_ : 0; }

  const Lesson& lesson() const { return lesson_; }
  size_t paneCount() const { return sessions_.size(); }
  RunSession& session(size_t i) { return *sessions_[i]; }
  const RunSession& session(size_t i) const { return *sessions_[i]; }
  uint64_t steps(size_t i) const { return panes_[i].steps; }
  // at_step changes pane i's navigator refused (the agent's cell or the goal);
  // its at_move refusals are session(i).refused().
  const std::vector<WorldChange>& refusedAtStep(size_t i) const { return panes_[i].refused; }
  uint64_t playerSteps() const { return playerSteps_; }  // step() calls that did something
  uint64_t totalMoves() const;  // the moves of every pane's agent, added up

 private:
  struct PaneState {
    uint64_t steps = 0;
    size_t nextChange = 0;  // stepChanges_[nextChange..] not applied yet
    std::vector<WorldChange> refused;
  };
  void init();
  bool paneDone(size_t i) const;
  bool reached(size_t i, const LessonEvent& e) const;
  bool held(size_t i) const;
  void applyStepChanges(size_t i);
  bool canStep(size_t i) const;
  // Fires the due captions and pauses; `force`: those any pane reached.
  void fireSharedEvents(bool force);

  Lesson lesson_;
  std::vector<std::unique_ptr<RunSession>> owned_;
  std::vector<RunSession*> sessions_;
  Driver driver_;
  std::vector<PaneState> panes_;
  std::vector<const LessonEvent*> stepChanges_;  // the at_step changes, in timeline order
  std::vector<bool> fired_;  // per timeline event: a caption or pause handed out
  std::string caption_;
  bool paused_ = false;
  int pauseLine_ = 0;
  uint64_t playerSteps_ = 0;
};

}  // namespace replan::session
