#include "replan/session/lesson_player.h"

#include <stdexcept>
#include <utility>

#include "replan/registry.h"

namespace replan::session {

std::unique_ptr<RunSession> LessonPlayer::makeSession(const Lesson& lesson, size_t i) {
  const LessonPane& pane = lesson.panes.at(i);
  const PlannerInfo* info = findPlanner(pane.planner);
  if (!info) throw std::invalid_argument(lesson.file + ":" + std::to_string(pane.line) + ": unknown planner '" +
                                         pane.planner + "'");
  return std::make_unique<RunSession>(*info, lesson.world, lesson.start, lesson.goal, pane.search, lesson.navigation,
                                      lesson.changesByMove());
}

LessonPlayer::LessonPlayer(Lesson lesson) : lesson_(std::move(lesson)) {
  for (size_t i = 0; i < lesson_.panes.size(); ++i) {
    owned_.push_back(makeSession(lesson_, i));
    sessions_.push_back(owned_.back().get());
  }
  init();
}

LessonPlayer::LessonPlayer(Lesson lesson, std::vector<RunSession*> sessions, Driver driver)
    : lesson_(std::move(lesson)), sessions_(std::move(sessions)), driver_(std::move(driver)) {
  if (sessions_.size() != lesson_.panes.size()) throw std::invalid_argument("one session per lesson pane");
  init();
}

void LessonPlayer::init() {
  panes_.resize(sessions_.size());
  fired_.assign(lesson_.timeline.size(), false);
  for (const LessonEvent& e : lesson_.timeline)
    if (e.kind == LessonEvent::Kind::Change && e.moment == LessonMoment::Step) stepChanges_.push_back(&e);
  for (size_t i = 0; i < panes_.size(); ++i) applyStepChanges(i);  // at_step = 0
  fireSharedEvents(false);
}

bool LessonPlayer::paneDone(size_t i) const { return driver_.done ? driver_.done(i) : sessions_[i]->done(); }

bool LessonPlayer::reached(size_t i, const LessonEvent& e) const {
  return e.moment == LessonMoment::Move ? sessions_[i]->navigator().moves() >= e.at : panes_[i].steps >= e.at;
}

bool LessonPlayer::held(size_t i) const {
  for (size_t k = 0; k < lesson_.timeline.size(); ++k)
    if (!fired_[k] && lesson_.timeline[k].kind == LessonEvent::Kind::Pause && reached(i, lesson_.timeline[k]))
      return true;
  return false;
}

bool LessonPlayer::canStep(size_t i) const { return !paneDone(i) && !held(i); }

bool LessonPlayer::finished() const {
  if (paused_) return false;
  for (size_t i = 0; i < sessions_.size(); ++i)
    if (!paneDone(i)) return false;
  return true;
}

void LessonPlayer::step() {
  if (paused_ || finished()) return;
  std::vector<size_t> stepping;
  for (size_t i = 0; i < sessions_.size(); ++i)
    if (canStep(i)) stepping.push_back(i);
  for (size_t i : stepping) {
    if (driver_.step) driver_.step(i);
    else sessions_[i]->step(StepSize::Expansion);
    ++panes_[i].steps;
    applyStepChanges(i);
  }
  if (!stepping.empty()) ++playerSteps_;
  fireSharedEvents(false);
  if (paused_) return;
  bool any = false;
  for (size_t i = 0; i < sessions_.size(); ++i) any = any || canStep(i);
  if (!any) fireSharedEvents(true);  // every running pane held by pauses the others never reach
}

uint64_t LessonPlayer::totalMoves() const {
  uint64_t moves = 0;
  for (const RunSession* s : sessions_) moves += s->navigator().moves();
  return moves;
}

void LessonPlayer::advance() {
  if (lesson_.playBy != LessonMoment::Move) {
    step();
    return;
  }
  const uint64_t before = totalMoves();
  for (;;) {
    const uint64_t stepsBefore = playerSteps_;
    step();
    // != rather than >: a relocated agent's count starts over. A step() that
    // stepped no pane ends it too (it fires the pauses holding every pane).
    if (paused_ || finished() || totalMoves() != before || playerSteps_ == stepsBefore) return;
  }
}

void LessonPlayer::resume() {
  if (!paused_) return;
  paused_ = false;
  fireSharedEvents(false);  // those after the pause at its moment
}

void LessonPlayer::applyStepChanges(size_t i) {
  PaneState& pane = panes_[i];
  RunSession& s = *sessions_[i];
  for (; pane.nextChange < stepChanges_.size() && stepChanges_[pane.nextChange]->at <= pane.steps; ++pane.nextChange)
    for (const WorldChange& c : stepChanges_[pane.nextChange]->changes)
      if (!(c.cost ? s.setTrueCost(c.cell, *c.cost) : s.setTrueCell(c.cell, c.blocked))) pane.refused.push_back(c);
}

void LessonPlayer::fireSharedEvents(bool force) {
  std::vector<size_t> running;
  for (size_t i = 0; i < sessions_.size(); ++i)
    if (!paneDone(i)) running.push_back(i);
  const bool anyReach = force || running.empty();
  for (size_t k = 0; k < lesson_.timeline.size(); ++k) {
    const LessonEvent& e = lesson_.timeline[k];
    if (fired_[k] || e.kind == LessonEvent::Kind::Change) continue;
    bool due = false;
    if (anyReach) {
      for (size_t i = 0; i < sessions_.size() && !due; ++i) due = reached(i, e);
    } else {
      due = true;
      for (size_t i : running) due = due && reached(i, e);
    }
    if (!due) continue;
    fired_[k] = true;
    if (e.kind == LessonEvent::Kind::Caption || !e.text.empty()) caption_ = e.text;
    if (e.kind == LessonEvent::Kind::Pause) {
      paused_ = true;
      pauseLine_ = e.line;
      return;  // the events after it, even at the same moment, wait for resume()
    }
  }
}

}  // namespace replan::session
