// Lessons in the GUI (replan/lesson.h): opening one (command line, File >
// Open, recent files: all through openFile) sets up the map, the panes, the
// run options and the speed as the lesson says and plays it through
// session::LessonPlayer, the same stepping as `replan-cli render --lesson`.
// A bad lesson is an error message (file:line) and changes nothing.
#include <filesystem>
#include <utility>

#include "app.h"
#include "replan/render/caption.h"

namespace fs = std::filesystem;

namespace replan::ui {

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
  closeLesson("");
  d.grid = lesson->world;
  d.start = lesson->start;
  d.goal = lesson->goal;  // untitled: Save asks for a map name, never writes over the lesson
  doc_ = std::move(d);
  view_ = {};
  editor_.replaced();
  autosave_.markSaved(editor_.serial());
  selected_ = 0;
  settings_.addRecent(fs::absolute(path).lexically_normal().string());
  inform("opened lesson " + path + (lesson->title.empty() ? "" : ": " + lesson->title) + " (" +
         std::to_string(lesson->panes.size()) + " pane" + (lesson->panes.size() == 1 ? "" : "s") +
         "; Space pauses and resumes)");
  scheduler_.openLesson(std::move(lesson));  // its panes, options and speed; it starts playing
  syncPaneViews();
  return true;
}

float App::drawLessonCaption(ImDrawList* dl, const render::Rect& area, const render::DrawStyle& style) {
  const float h = render::captionHeight(style);
  const std::string text = lessonPlayer() ? lessonPlayer()->caption() : std::string();
  lastCaptionDrawn_ = text;
  render::drawCaption(dl, {area.min, {area.max.x, area.min.y + h}}, text, style);
  return area.min.y + h + 4.0f;
}

}  // namespace replan::ui
