#include "replan/session/playback.h"

#include <algorithm>
#include <exception>
#include <utility>

#include "replan/caption_fields.h"

namespace replan::session {

Playback::Playback(RunSpec spec, Observer observer)
    : spec_(std::move(spec)), observer_(std::move(observer)), fileOrder_(timelineFileOrder(spec_.timeline)) {
  fired_.assign(spec_.timeline.size(), 0);
  panes_.resize(spec_.panes.size());
  for (size_t i = 0; i < panes_.size(); ++i) {
    panes_[i].passed.assign(spec_.timeline.size(), 0);
    try {
      panes_[i].session = std::make_unique<RunSession>(spec_, i);
    } catch (const std::exception& e) {
      panes_[i].error = e.what();
    }
  }
  for (size_t i = 0; i < panes_.size(); ++i) takeEvents(i);  // moment 0
  fireShared(false);
}

Playback::~Playback() = default;

std::unique_ptr<Playback> Playback::replay(RunSpec spec, const RunLog& log, uint64_t step, Observer observer) {
  auto p = std::make_unique<Playback>(std::move(spec), std::move(observer));
  size_t edit = 0, unit = 0;
  auto editsDue = [&] {
    for (; edit < log.edits.size() && log.edits[edit].step <= p->step_; ++edit) p->applyEdit(log.edits[edit]);
  };
  editsDue();
  while (p->step_ < step) {
    const bool more = unit < log.units.size() && log.units[unit].step == p->step_
                          ? p->advance(log.units[unit++].unit, step - p->step_) > 0
                          : p->stepOnce();
    if (!more) break;
    editsDue();
  }
  return p;
}

// --- the moment -------------------------------------------------------------------

uint64_t Playback::totalMoves() const {
  uint64_t moves = 0;
  for (const Pane& p : panes_)
    if (p.session) moves += p.session->navigator().moves();
  return moves;
}

bool Playback::done(size_t i) const {
  const Pane& p = panes_[i];
  return !p.session || !p.error.empty() || p.session->done();
}

bool Playback::allDone() const {
  for (size_t i = 0; i < panes_.size(); ++i)
    if (!done(i)) return false;
  return true;
}

bool Playback::finished() const {
  if (paused() || !allDone()) return false;
  return std::none_of(panes_.begin(), panes_.end(), [](const Pane& p) { return p.heldAt != kNone; });
}

std::string Playback::caption() const { return fillCaption(caption_, *this); }

// --- playing ------------------------------------------------------------------------

bool Playback::reached(const Pane& p, const LessonEvent& e) const {
  if (!p.session) return false;
  return (e.moment == LessonMoment::Move ? p.session->navigator().moves() : p.steps) >= e.at;
}

bool Playback::canStep(size_t i) const { return !done(i) && panes_[i].heldAt == kNone; }

void Playback::fail(size_t i, const std::string& what) {
  panes_[i].error = what.empty() ? "the planner failed" : what;
  if (observer_.failed) observer_.failed(i);
}

void Playback::stepPane(size_t i) {
  RunSession& s = *panes_[i].session;
  const uint64_t moves = s.navigator().moves();
  const NavPhase phase = s.navigator().phase();
  try {
    s.step(StepSize::Expansion);
    ++panes_[i].steps;
    takeEvents(i);
  } catch (const std::exception& e) {  // a planner bug ends that pane's run, not the others'
    fail(i, e.what());
    return;
  }
  if (observer_.stepped) observer_.stepped(i, moves, phase);
}

void Playback::takeEvents(size_t i) {
  Pane& p = panes_[i];
  if (!p.session || !p.error.empty() || p.heldAt != kNone) return;
  for (const size_t k : fileOrder_) {
    const LessonEvent& e = spec_.timeline[k];
    if (p.passed[k] || !reached(p, e)) continue;
    if (e.kind == LessonEvent::Kind::Pause && !fired_[k]) {
      p.heldAt = k;
      if (observer_.event) observer_.event(*this, i, e, {});
      return;  // the events after it wait until the playback goes on
    }
    p.passed[k] = 1;
    std::vector<WorldChange> refused;
    if (e.kind == LessonEvent::Kind::Change) {
      try {
        refused = p.session->applyChanges(e.changes);  // a known world repairs at once
      } catch (const std::exception& ex) {
        fail(i, ex.what());
        return;
      }
    }
    if (observer_.event) observer_.event(*this, i, e, refused);
  }
}

void Playback::fireShared(bool force) {
  for (const size_t k : fileOrder_) {
    const LessonEvent& e = spec_.timeline[k];
    if (fired_[k] || e.kind == LessonEvent::Kind::Change) continue;
    // Every running pane is there, and some pane (running or not) is.
    bool some = false, all = true;
    for (size_t i = 0; i < panes_.size(); ++i) {
      const bool there = e.kind == LessonEvent::Kind::Pause ? panes_[i].heldAt == k : panes_[i].passed[k] != 0;
      some = some || there;
      all = all && (there || done(i));
    }
    if (!some || !(all || force)) continue;
    fired_[k] = 1;
    if (e.kind == LessonEvent::Kind::Caption || !e.text.empty()) caption_ = e.text;
    if (e.kind == LessonEvent::Kind::Pause) {
      pause_ = k;
      pauseSteps_.push_back(step_);
      return;
    }
  }
  if (force || paused()) return;
  // Every running pane held, at pauses none of the others reached: the first
  // of those pauses in the file is due.
  bool held = false;
  for (size_t i = 0; i < panes_.size(); ++i) {
    if (canStep(i)) return;
    held = held || panes_[i].heldAt != kNone;
  }
  if (held) fireShared(true);
}

bool Playback::stepOnce() { return stepOnce(nullptr); }

bool Playback::stepOnce(const std::vector<uint8_t>* parked) {
  if (finished()) return false;
  ++step_;  // the step's events and pauses are at its end
  if (paused()) {  // leave the pause: the panes held at it take the events after it
    const size_t k = pause_;
    pause_ = kNone;
    for (Pane& p : panes_)
      if (p.heldAt == k) {
        p.heldAt = kNone;
        p.passed[k] = 1;
      }
    for (size_t i = 0; i < panes_.size(); ++i) takeEvents(i);
    fireShared(false);
    if (paused()) return true;
  }
  std::vector<size_t> stepping;
  for (size_t i = 0; i < panes_.size(); ++i)
    if (canStep(i) && !(parked && (*parked)[i])) stepping.push_back(i);
  for (const size_t i : stepping) stepPane(i);
  fireShared(false);
  return true;
}

uint64_t Playback::advance(PlayUnit unit, uint64_t maxSteps) {
  if (unit == PlayUnit::Move || unit == PlayUnit::Search) return advancePanes(unit, maxSteps);
  const uint64_t movesBefore = totalMoves();
  uint64_t made = 0;
  while (made < maxSteps && stepOnce()) {
    ++made;
    if (paused() || finished() || unit == PlayUnit::Expansion) break;
    // != rather than >: a relocated agent's count starts over.
    if (unit == PlayUnit::AnyMove && totalMoves() != movesBefore) break;
  }
  return made;
}

uint64_t Playback::advancePanes(PlayUnit unit, uint64_t maxSteps) {
  if (maxSteps == 0 || finished()) return 0;
  log_.units.push_back({step_, unit});
  const size_t n = panes_.size();
  std::vector<uint8_t> parked(n, 0), planning(n, 0);
  std::vector<uint64_t> moves(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (panes_[i].session) moves[i] = panes_[i].session->navigator().moves();
  uint64_t made = 0;
  for (;;) {
    for (size_t i = 0; i < n; ++i)
      planning[i] = panes_[i].session && panes_[i].session->navigator().phase() == NavPhase::Planning;
    if (!stepOnce(&parked)) break;
    ++made;
    bool waiting = false;  // a pane still on its way
    for (size_t i = 0; i < n; ++i) {
      if (parked[i] || !canStep(i)) continue;
      const Navigator& nav = panes_[i].session->navigator();
      parked[i] = unit == PlayUnit::Move ? nav.moves() != moves[i] : planning[i] && nav.phase() != NavPhase::Planning;
      waiting = waiting || !parked[i];
    }
    if (!waiting || paused() || finished() || made >= maxSteps) break;
  }
  return made;
}

void Playback::clearUpdated() {
  for (Pane& p : panes_)
    if (p.session) p.session->clearUpdated();
}

// --- edits --------------------------------------------------------------------------

bool Playback::edit(size_t pane, const RunEdit& e) { return pane < panes_.size() && applyEdit({step_, pane, e}); }

bool Playback::applyEdit(const StampedEdit& stamped) {
  if (stamped.pane >= panes_.size()) return false;
  log_.edits.push_back(stamped);
  Pane& p = panes_[stamped.pane];
  if (!p.session || !p.error.empty()) return false;
  const RunEdit& e = stamped.edit;
  try {
    switch (e.kind) {
      case RunEdit::Kind::Block: return p.session->setTrueCell(e.cell, e.blocked);
      case RunEdit::Kind::Cost: return p.session->setTrueCost(e.cell, e.cost);
      case RunEdit::Kind::MoveGoal: return p.session->moveGoal(e.cell);
      case RunEdit::Kind::RelocateAgent: return p.session->relocateAgent(e.cell);
    }
  } catch (const std::exception& ex) {  // a planner bug ends that pane's run
    fail(stamped.pane, ex.what());
  }
  return false;
}

// --- exporting ----------------------------------------------------------------------

uint64_t Playback::play(const ExportRule& rule, const std::function<void(const Frame&)>& frame) {
  const uint64_t every = std::max<uint64_t>(1, rule.every);
  uint64_t frames = 0;
  auto emit = [&](bool title, bool held, bool last) {
    frame({frames, title, held, last});
    ++frames;
    if (!held) clearUpdated();
  };
  auto room = [&] { return frames + 1 < rule.maxFrames; };  // the final frame always has its place
  auto hold = [&] {
    if (!paused()) return;
    for (uint64_t k = 1; k < rule.pauseFrames && room(); ++k) emit(false, true, false);
    clearUpdated();
  };
  for (uint64_t k = 0; k < rule.titleFrames && room(); ++k) emit(true, true, false);
  uint64_t steps = 0, sinceFrame = 1;
  if (rule.maxFrames > 1) {
    emit(false, paused(), false);
    sinceFrame = 0;
  }
  hold();
  while (!finished()) {
    advance(lessonUnit());
    ++steps;
    ++sinceFrame;
    const bool atPause = paused();
    if ((steps % every == 0 || atPause) && room() && !finished()) {
      emit(false, atPause, false);
      sinceFrame = 0;
    }
    hold();
  }
  if (sinceFrame > 0 || frames == 0) {
    clearUpdated();  // the final state: the whole trajectory, without step highlights
    emit(false, false, true);
  }
  return frames;
}

// --- captions -----------------------------------------------------------------------

std::string fillCaption(const std::string& text, const Playback& playback) {
  return fillCaptionFields(text, [&](size_t pane, std::string_view field) -> std::string {
    if (pane >= playback.paneCount()) return "?";
    const RunSession* s = playback.session(pane);
    if (field == "steps") return std::to_string(playback.paneSteps(pane));
    if (!s) return field == "planner" ? playback.spec().panes[pane].planner : "-";
    const RunCounters c = s->counters();
    if (field == "name") return s->info().name;
    if (field == "planner") return s->info().id;
    if (field == "expanded") return std::to_string(c.expansions);
    if (field == "searches") return std::to_string(c.searches);
    if (field == "moves") return std::to_string(c.moves);
    if (field == "cost") return formatValue(c.cost);
    if (field == "status") return s->statusText();
    return "?";
  });
}

}  // namespace replan::session
