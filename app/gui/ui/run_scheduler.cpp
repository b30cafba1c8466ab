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

// What the panels show for a lesson pane (the run itself gets the lesson's options).
RunConfig configOf(const Lesson& lesson, const LessonPane& pane) {
  RunConfig c;
  c.plannerId = pane.planner;
  c.heuristic = pane.search.heuristic;
  c.tieBreak = pane.search.tieBreak;
  c.sensorRadius = lesson.navigation.sensorRadius;
  c.knownWorld = lesson.navigation.knownWorld;
  if (const PlannerInfo* info = findPlanner(pane.planner))
    for (const ParamSpec& spec : info->params) c.setParam(spec.id, spec.get(pane.search));
  return c;
}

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
    pause();
    notes_.status("options changed: the run was reset");
  }
}

// --- running -------------------------------------------------------------------

bool RunScheduler::anyActive() const {
  return std::any_of(runs_.begin(), runs_.end(), [](const auto& r) { return r->active(); });
}

bool RunScheduler::allDone() const {
  return std::all_of(runs_.begin(), runs_.end(), [](const auto& r) { return r->done(); });
}

void RunScheduler::startRuns() {
  if (lesson_) {
    startLessonRuns();
  } else {
    for (auto& r : runs_)
      if (!r->start(doc_.grid, doc_.start, doc_.goal))
        notes_.status("cannot start " + r->displayName() + ": " + r->error());
  }
  pacer_.dropOwed();
  if (hooks_.started) hooks_.started();
}

void RunScheduler::play() {
  runToEnd_ = false;
  if (player_ && player_->paused()) {  // Space at a lesson's pause: go on from there
    resumeLesson();
    playing_ = !allDone() && !player_->paused();
    return;
  }
  if (!anyActive() || allDone()) startRuns();
  playing_ = !allDone() && !(player_ && player_->paused());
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
    if (g == Granularity::Expansion) return;  // starting shows the first search's initial state
  }
  if (player_) {  // a lesson steps through its player: its changes, captions and pauses
    const uint64_t before = player_->totalMoves();
    do stepLesson();
    while (g == Granularity::Move && !player_->paused() && !player_->finished() && player_->totalMoves() == before);
    stepped();
    return;
  }
  for (auto& r : runs_) r->beginTick();
  for (auto& r : runs_) {
    r->setNarrate(true);
    r->step(g);
  }
  stepped();
}

void RunScheduler::runToEnd() {
  if (!anyActive() || allDone()) startRuns();
  runToEnd_ = !allDone();
  playing_ = false;
}

void RunScheduler::reset() {
  pause();
  player_.reset();
  for (auto& r : runs_) r->stop();
}

void RunScheduler::tick(float dt, float stepsPerSecond) {
  if (!playing()) return;
  const int steps = runToEnd_ ? 1 << 30 : pacer_.stepsOwed(static_cast<double>(stepsPerSecond), dt);
  if (steps > 0) advance(steps, steps <= kNarrateMaxSteps);
  if (allDone()) pause();
}

void RunScheduler::advance(int steps, bool narrate) {
  const auto t0 = std::chrono::steady_clock::now();
  const double budget = pacer_.budgetMillis();
  const Granularity g = runToEnd_ ? Granularity::Move : granularity_;
  for (auto& r : runs_) r->setNarrate(narrate);
  for (int i = 0; i < steps; ++i) {
    if (player_) {  // one lesson step (by the lesson's play_by); a pause stops the playback
      advanceLesson();
      noteLessonPause();
      if (player_->paused() || player_->finished()) break;
      continue;
    }
    for (auto& r : runs_) {
      r->beginTick();  // highlight what the last step changed, not the whole frame's work
      r->step(g);
    }
    if (allDone()) break;
    if ((i & 7) == 7 &&
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() > budget) {
      pacer_.dropOwed();  // drop what did not fit; the slider asks for more than the machine gives
      break;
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
    if (!ok) {
      r->start(doc_.grid, doc_.start, doc_.goal);  // what the run cannot follow starts over
      anyRefused = true;
    }
  }
  if (anyRefused) noteAll("a run could not follow the moved start/goal and starts over");
  return anyRefused;
}

void RunScheduler::noteAll(const std::string& line) {
  for (auto& r : runs_)
    if (r->active()) r->note(line);
}

// --- lessons -------------------------------------------------------------------

void RunScheduler::openLesson(std::unique_ptr<Lesson> lesson) {
  reset();
  lesson_.reset();
  runs_.clear();
  for (const LessonPane& p : lesson->panes) runs_.push_back(std::make_unique<RunController>(configOf(*lesson, p)));
  lessonSpeed_ = static_cast<float>(lesson->speed);
  granularity_ = Granularity::Expansion;
  lesson_ = std::move(lesson);
  play();
}

void RunScheduler::closeLesson(const std::string& why) {
  if (!lesson_) return;
  player_.reset();
  lesson_.reset();
  lessonSpeed_.reset();
  if (!why.empty()) notes_.status("lesson closed: " + why);
}

void RunScheduler::startLessonRuns() {
  player_.reset();
  // The lesson's world as the map now is (edits since it was opened stay).
  Lesson played = *lesson_;
  played.world = doc_.grid;
  played.start = doc_.start;
  played.goal = doc_.goal;
  std::vector<session::RunSession*> sessions;
  for (size_t i = 0; i < runs_.size() && i < played.panes.size(); ++i) {
    RunController& r = *runs_[i];
    const LessonPane& p = played.panes[i];
    if (!r.start(played.world, played.start, played.goal, p.search, played.navigation, played.changesByMove())) {
      notes_.error("cannot start " + r.displayName() + ": " + r.error());
      return;
    }
    sessions.push_back(r.lessonSession());
  }
  session::LessonPlayer::Driver driver;
  driver.step = [this](size_t i) { runs_[i]->step(Granularity::Expansion); };
  driver.done = [this](size_t i) { return runs_[i]->done(); };
  player_ = std::make_unique<session::LessonPlayer>(std::move(played), std::move(sessions), std::move(driver));
  refusalsNoted_.assign(runs_.size(), {});
  noteLessonPause();
}

void RunScheduler::stepLesson() {
  if (!player_) return;
  if (player_->paused()) resumeLesson();
  advanceLesson();
  noteLessonPause();
}

void RunScheduler::advanceLesson() {
  // Highlight what this lesson step changed: one expansion step, or with
  // play_by = "move" every expansion of the move.
  for (auto& r : runs_) r->beginTick();
  player_->advance();
}

void RunScheduler::resumeLesson() {
  if (!player_ || !player_->paused()) return;
  player_->resume();
  notes_.status("");
  noteLessonPause();  // the next pause may be at the same moment
}

void RunScheduler::noteRefusals() {
  if (!player_ || !lesson_) return;
  refusalsNoted_.resize(runs_.size());
  const std::string file = fs::path(lesson_->file).filename().string();
  for (size_t i = 0; i < runs_.size() && i < player_->paneCount(); ++i) {
    const session::RunSession* session = runs_[i]->session();
    if (!session) continue;
    auto report = [&](const std::vector<WorldChange>& refused, size_t& noted) {
      for (; noted < refused.size(); ++noted) {
        const WorldChange& c = refused[noted];
        const std::string line = runs_[i]->displayName() + ": the change at " + file + ":" + std::to_string(c.line) +
                                 " was refused: (" + std::to_string(c.cell.x) + "," + std::to_string(c.cell.y) +
                                 ") is the agent's cell or the goal";
        runs_[i]->note(line);
        notes_.inform(line);
      }
    };
    report(session->refused(), refusalsNoted_[i].atMove);
    report(player_->refusedAtStep(i), refusalsNoted_[i].atStep);
  }
}

void RunScheduler::noteLessonPause() {
  noteRefusals();
  if (!player_ || !player_->paused()) return;
  pause();
  notes_.status("paused at " + fs::path(lesson_->file).filename().string() + ":" +
                std::to_string(player_->pauseLine()) + ": Space continues");
}

}  // namespace replan::ui
