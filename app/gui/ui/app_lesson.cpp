// Lessons in the GUI (replan/lesson.h): opening one (command line, File >
// Open, recent files: all through openFile) sets up the map, the panes, the
// run options and the speed as the lesson says and plays it through
// render::LessonPlayer, the same stepping as `replan-cli render --lesson`.
// A bad lesson is an error message (file:line) and changes nothing.
#include <filesystem>
#include <utility>

#include "app.h"
#include "replan/render/caption.h"

namespace fs = std::filesystem;

namespace replan::ui {

namespace {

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

bool App::openLesson(const std::string& path) {
  std::unique_ptr<Lesson> lesson;
  Document d;
  try {
    lesson = std::make_unique<Lesson>(loadLesson(path));
    if (!lesson->costsPath.empty()) d.costs = loadTerrainCosts(lesson->costsPath);  // the letters of its terrain
  } catch (const std::exception& e) {  // MapError "file:line: reason"; the document stays as it was
    reportError(std::string("cannot open lesson: ") + e.what());
    return false;
  }
  resetRun();
  lesson_.reset();
  player_.reset();
  d.grid = lesson->world;
  d.start = lesson->start;
  d.goal = lesson->goal;  // untitled: Save asks for a map name, never writes over the lesson
  doc_ = std::move(d);
  view_ = {};
  editor_.replaced();
  autosave_.markSaved(editor_.serial());
  panes_.clear();
  for (const LessonPane& p : lesson->panes) {
    panes_.push_back(std::make_unique<Pane>());
    panes_.back()->run.setConfig(configOf(*lesson, p));
  }
  selected_ = 0;
  settings_.speed = static_cast<float>(lesson->speed);
  granularity_ = Granularity::Expansion;
  settings_.addRecent(fs::absolute(path).lexically_normal().string());
  lesson_ = std::move(lesson);
  inform("opened lesson " + path + (lesson_->title.empty() ? "" : ": " + lesson_->title) + " (" +
         std::to_string(lesson_->panes.size()) + " pane" + (lesson_->panes.size() == 1 ? "" : "s") +
         "; Space pauses and resumes)");
  play();
  return true;
}

void App::closeLesson(const std::string& why) {
  if (!lesson_) return;
  player_.reset();
  lesson_.reset();
  if (!why.empty()) setMessage("lesson closed: " + why);
}

void App::startLessonRuns() {
  player_.reset();
  // The lesson's world as the map now is (edits since it was opened stay).
  Lesson played = *lesson_;
  played.world = doc_.grid;
  played.start = doc_.start;
  played.goal = doc_.goal;
  std::vector<render::RunSession*> sessions;
  for (size_t i = 0; i < panes_.size() && i < played.panes.size(); ++i) {
    RunController& run = panes_[i]->run;
    const LessonPane& p = played.panes[i];
    if (!run.start(played.world, played.start, played.goal, p.search, played.navigation, played.changesByMove())) {
      reportError("cannot start " + run.displayName() + ": " + run.error());
      return;
    }
    sessions.push_back(run.lessonSession());
  }
  render::LessonPlayer::Driver driver;
  driver.step = [this](size_t i) {
    RunController& run = panes_[i]->run;
    run.beginTick();
    run.step(Granularity::Expansion);
  };
  driver.done = [this](size_t i) { return panes_[i]->run.done(); };
  player_ = std::make_unique<render::LessonPlayer>(std::move(played), std::move(sessions), std::move(driver));
  noteLessonPause();
}

void App::stepLesson() {
  if (!player_) return;
  if (player_->paused()) resumeLesson();
  player_->step();
  noteLessonPause();
}

void App::resumeLesson() {
  if (!player_ || !player_->paused()) return;
  player_->resume();
  setMessage("");
  noteLessonPause();  // the next pause may be at the same moment
}

void App::noteLessonPause() {
  if (!player_ || !player_->paused()) return;
  playing_ = false;
  runToEnd_ = false;
  setMessage("paused at " + fs::path(lesson_->file).filename().string() + ":" + std::to_string(player_->pauseLine()) +
             ": Space continues");
}

float App::drawLessonCaption(ImDrawList* dl, const render::Rect& area, const render::DrawStyle& style) {
  const float h = render::captionHeight(style);
  const std::string text = player_ ? player_->caption() : std::string();
  lastCaptionDrawn_ = text;
  render::drawCaption(dl, {area.min, {area.max.x, area.min.y + h}}, text, style);
  return area.min.y + h + 4.0f;
}

}  // namespace replan::ui
