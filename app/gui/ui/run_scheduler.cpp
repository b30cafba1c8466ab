#include "run_scheduler.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;

namespace replan::ui {

namespace {

// Narrate step by step only while a frame takes a few steps; beyond that the
// log would scroll faster than anyone can read.
constexpr int kNarrateMaxSteps = 20;
// Run to the end: steps between two looks at the frame budget.
constexpr uint64_t kStepsPerBudgetCheck = 64;

}  // namespace

RunScheduler::RunScheduler(const Document& doc, Notes notes, Hooks hooks)
    : doc_(doc), notes_(std::move(notes)), hooks_(std::move(hooks)) {
  runs_.push_back(std::make_unique<RunController>());
}

// --- panes ---------------------------------------------------------------------

void RunScheduler::setPaneCount(int n) {
  n = std::clamp(n, 1, 4);
  if (n == paneCount()) return;
  closeLesson("the number of panes changed");
  reset();
  const std::vector<std::string> defaults = defaultComparePlanners();
  while (paneCount() < n) {
    RunConfig c = runs_[0]->config();
    c.params.clear();
    const size_t k = runs_.size();
    std::string id = defaults[k % defaults.size()];
    for (const auto& r : runs_)
      if (r->config().plannerId == id) id = defaults[(k + 1) % defaults.size()];
    c.plannerId = id;
    runs_.push_back(std::make_unique<RunController>(c));
  }
  runs_.resize(static_cast<size_t>(n));
  notes_.status(n == 1 ? "single planner" : "compare mode: " + std::to_string(n) + " panes");
}

bool RunScheduler::setPlanner(int pane, const std::string& plannerId) {
  if (pane < 0 || pane >= paneCount() || !findPlanner(plannerId)) return false;
  RunController& r = run(pane);
  RunConfig c = r.config();
  if (c.plannerId == plannerId) return false;
  c.plannerId = plannerId;
  c.params.clear();
  closeLesson("another planner was chosen");
  const bool wasActive = anyActive();
  r.setConfig(c);
  if (wasActive) reset();  // panes step together, so changing one planner restarts them all
  return true;
}

bool RunScheduler::setParam(int pane, const std::string& paramId, double value) {
  if (pane < 0 || pane >= paneCount()) return false;
  RunController& r = run(pane);
  RunConfig c = r.config();
  c.setParam(paramId, value);
  if (c == r.config()) return false;
  r.setConfig(c);  // ends this pane's run; the caller resets the others (panes step together)
  return true;
}

void RunScheduler::applyConfig(const std::function<void(RunConfig&)>& change) {
  const bool wasActive = anyActive();
  for (auto& r : runs_) {
    RunConfig c = r->config();
    change(c);
    if (!(c == r->config())) closeLesson("the run options changed");
    r->setConfig(c);
  }
  if (wasActive && !anyActive()) {
    reset();
    notes_.status("options changed: the run was reset");
  }
}

session::RunSpec RunScheduler::spec() const {
  session::RunSpec s;
  if (lesson_) {
    s = *lesson_;  // the lesson's world as the map now is (edits since it was opened stay)
  } else {
    for (const auto& r : runs_) s.panes.push_back(r->config().paneSpec());
    s.navigation = runs_[0]->config().navigatorOptions();
    s.file = doc_.path;
  }
  s.world = doc_.grid;
  s.letters = doc_.costs;
  s.start = doc_.start;
  s.goal = doc_.goal;
  return s;
}

// --- running -------------------------------------------------------------------

bool RunScheduler::anyActive() const {
  return std::any_of(runs_.begin(), runs_.end(), [](const auto& r) { return r->active(); });
}

bool RunScheduler::allDone() const {
  return std::all_of(runs_.begin(), runs_.end(), [](const auto& r) { return r->done(); });
}

session::Playback::Observer RunScheduler::observer() {
  session::Playback::Observer o;
  o.stepped = [this](size_t i, uint64_t moves, NavPhase phase) {
    if (i < runs_.size()) runs_[i]->stepped(moves, phase);
  };
  o.failed = [this](size_t i) {
    if (i < runs_.size()) runs_[i]->noteFailure();
  };
  return o;
}

void RunScheduler::startRuns() {
  for (auto& r : runs_) r->stop();
  playback_ = std::make_unique<session::Playback>(spec(), observer());
  for (size_t i = 0; i < runs_.size(); ++i) {
    runs_[i]->attach(playback_.get(), i);
    if (runs_[i]->failed()) notes_.status("cannot start " + runs_[i]->displayName() + ": " + runs_[i]->error());
  }
  refusalsNoted_.assign(runs_.size(), 0);
  pacer_.dropOwed();
  noteLessonPause();  // a pause at moment 0
  if (hooks_.started) hooks_.started();
}

session::PlayUnit RunScheduler::unitOf(Granularity g) const {
  // A lesson's panes step together by expansion step (its at_step moments);
  // a Move is then until some agent has moved, as its play_by = "move" is.
  if (lesson_ && playback_) return g == Granularity::Move ? session::PlayUnit::AnyMove : playback_->lessonUnit();
  return g == Granularity::Move ? session::PlayUnit::Move : session::PlayUnit::Expansion;
}

void RunScheduler::leaveTitleCard() {
  if (!atTitleCard()) return;
  titleCard_ = false;
  notes_.status("");
}

void RunScheduler::play() {
  runToEnd_ = false;
  if (lesson_ && playback_) {
    if (playback_->finished()) {  // the end stays on screen: R replays
      notes_.status("the lesson has ended: R replays it");
      return;
    }
    // Space on the title card or at a pause: the first step now, then on at the lesson's speed.
    if (atTitleCard() || playback_->paused()) {
      leaveTitleCard();
      stepPlayback(playback_->lessonUnit());
      stepped();
      playing_ = !playback_->paused() && !playback_->finished();
      return;
    }
  }
  if (!anyActive() || allDone()) startRuns();
  playing_ = !allDone() && !(playback_ && playback_->paused());
}

void RunScheduler::pause() {
  playing_ = false;
  runToEnd_ = false;
}

void RunScheduler::togglePlay() {
  if (playing()) pause();
  else play();
}

void RunScheduler::stepOnce(Granularity g) {
  pause();
  if (!anyActive()) {
    startRuns();
    if (g == Granularity::Expansion && !lesson_) return;  // starting shows the first search's initial state
  }
  leaveTitleCard();
  if (playback_) stepPlayback(unitOf(g));
  stepped();
}

void RunScheduler::stepPlayback(session::PlayUnit unit) {
  // Highlight what this step changed: one expansion step, or every expansion of a move.
  playback_->clearUpdated();
  playback_->advance(unit);
  noteLessonPause();
}

void RunScheduler::runToEnd() {
  if (!anyActive() || (allDone() && !(playback_ && playback_->paused()))) startRuns();
  leaveTitleCard();
  runToEnd_ = playback_ && !playback_->finished();
  playing_ = false;
}

void RunScheduler::reset() {
  pause();
  playback_.reset();
  for (auto& r : runs_) r->stop();
  if (lesson_) {  // back to the lesson's start, on its title card
    startRuns();
    titleCard_ = true;
  }
}

void RunScheduler::tick(float dt, float stepsPerSecond) {
  if (!playing() || !playback_) return;
  const int steps = runToEnd_ ? 1 << 30 : pacer_.stepsOwed(static_cast<double>(stepsPerSecond), dt);
  if (steps > 0) advance(steps, !runToEnd_ && steps <= kNarrateMaxSteps);
  if (!playback_ || playback_->finished() || playback_->paused() || allDone()) pause();
}

void RunScheduler::advance(int steps, bool narrate) {
  const auto t0 = std::chrono::steady_clock::now();
  const double budget = pacer_.budgetMillis();
  auto overBudget = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() > budget;
  };
  for (auto& r : runs_) r->setNarrate(narrate);
  if (runToEnd_) {  // as far as the frame budget allows, to the end or a lesson's next pause
    do {
      playback_->clearUpdated();
      playback_->advance(session::PlayUnit::ToEnd, kStepsPerBudgetCheck);
      noteLessonPause();
    } while (!playback_->finished() && !playback_->paused() && !overBudget());
  } else {
    for (int i = 0; i < steps && !playback_->finished() && !playback_->paused(); ++i) {
      stepPlayback(unitOf(lesson_ ? Granularity::Expansion : granularity_));
      if ((i & 7) == 7 && overBudget()) {
        pacer_.dropOwed();  // drop what did not fit; the slider asks for more than the machine gives
        break;
      }
    }
  }
  pacer_.stepped(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  stepped();
}

bool RunScheduler::endpointsMoved(bool startMoved, bool goalMoved) {
  bool anyRefused = false;
  for (auto& r : runs_) {
    if (!r->active() || r->failed()) continue;
    bool ok = true;
    if (goalMoved) ok = r->moveGoal(doc_.goal) && ok;
    if (startMoved) ok = r->relocateAgent(doc_.start) && ok;
    anyRefused = anyRefused || !ok;
  }
  if (!anyRefused) return false;
  startRuns();  // what a run cannot follow starts over, and the panes step together
  noteAll("a run could not follow the moved start/goal: the runs start over");
  return true;
}

void RunScheduler::noteAll(const std::string& line) {
  for (auto& r : runs_)
    if (r->active()) r->note(line);
}

// --- lessons -------------------------------------------------------------------

void RunScheduler::openLesson(session::RunSpec lesson) {
  pause();
  playback_.reset();
  lesson_.reset();
  runs_.clear();
  for (const session::PaneSpec& p : lesson.panes)
    runs_.push_back(std::make_unique<RunController>(RunConfig::of(p, lesson.navigation)));
  lessonSpeed_ = static_cast<float>(lesson.speed);
  granularity_ = Granularity::Expansion;
  lesson_ = std::make_unique<session::RunSpec>(std::move(lesson));
  reset();  // its runs at their start, on the title card
  notes_.status("Space starts the lesson");
}

void RunScheduler::closeLesson(const std::string& why) {
  if (!lesson_) return;
  lesson_.reset();
  lessonSpeed_.reset();
  titleCard_ = false;
  if (!why.empty()) notes_.status("lesson closed: " + why);
}

bool RunScheduler::previousPause() {
  if (!lesson_ || !playback_) return false;
  pause();
  const std::vector<uint64_t>& at = playback_->pauseSteps();
  const uint64_t now = playback_->step();
  auto it = std::lower_bound(at.begin(), at.end(), now);  // the pauses before this moment
  if (it == at.begin()) {
    reset();
    notes_.status("the lesson's start: Space starts it");
    return true;
  }
  const uint64_t target = *std::prev(it);
  const session::RunLog log = playback_->log();
  for (auto& r : runs_) r->setNarrate(false);
  playback_ = session::Playback::replay(playback_->spec(), log, target, observer());
  for (size_t i = 0; i < runs_.size(); ++i) runs_[i]->attach(playback_.get(), i);
  refusalsNoted_.assign(runs_.size(), 0);
  for (auto& r : runs_) r->setNarrate(true);
  titleCard_ = false;
  noteLessonPause();
  stepped();
  return true;
}

bool RunScheduler::nextPause() {
  if (!lesson_ || !playback_) return false;
  pause();
  leaveTitleCard();
  if (playback_->finished()) {
    notes_.status("no later pause: the lesson has ended (R replays it)");
    return false;
  }
  for (auto& r : runs_) r->setNarrate(false);
  playback_->clearUpdated();
  playback_->advance(session::PlayUnit::ToEnd);
  for (auto& r : runs_) r->setNarrate(true);
  noteLessonPause();
  if (!playback_->paused()) notes_.status("no later pause: the lesson has ended (R replays it)");
  stepped();
  return true;
}

void RunScheduler::noteRefusals() {
  if (!playback_) return;
  refusalsNoted_.resize(runs_.size());
  const std::string file = fs::path(playback_->spec().file).filename().string();
  for (size_t i = 0; i < runs_.size() && i < playback_->paneCount(); ++i) {
    const session::RunSession* session = playback_->session(i);
    if (!session) continue;
    for (size_t& noted = refusalsNoted_[i]; noted < session->refused().size(); ++noted) {
      const WorldChange& c = session->refused()[noted];
      const std::string line = runs_[i]->displayName() + ": the change at " + file + ":" + std::to_string(c.line) +
                               " was refused: (" + std::to_string(c.cell.x) + "," + std::to_string(c.cell.y) +
                               ") is the agent's cell or the goal";
      runs_[i]->note(line);
      notes_.inform(line);
    }
  }
}

void RunScheduler::noteLessonPause() {
  noteRefusals();
  if (!playback_ || !playback_->paused()) return;
  pause();
  notes_.status("paused at " + fs::path(playback_->spec().file).filename().string() + ":" +
                std::to_string(playback_->pauseLine()) + ": Space continues, PageUp / PageDown: previous / next pause");
}

}  // namespace replan::ui
