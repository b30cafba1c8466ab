// Lessons in the GUI (replan/lesson.h): opening one (command line, File >
// Open, recent files: all through openFile) sets up the map, the panes, the
// run options and the speed as the lesson says; it opens paused on its title
// card and plays through session::Playback, the same playback as `replan-cli
// render --lesson`. A .run file (File > Save run) opens the same way: as a
// lesson if it has a title or a timeline, else as the map and panes it holds.
// A bad file is an error message (file:line) and changes nothing.
#include <algorithm>
#include <filesystem>
#include <utility>

#include "app.h"
#include "replan/render/caption.h"
#include "replan/render/title_card.h"
#include "replan/session/title_card.h"

namespace fs = std::filesystem;

namespace replan::ui {

bool App::openLesson(const std::string& path) {
  session::RunSpec spec;
  try {
    spec = session::loadRunSpec(path);
  } catch (const std::exception& e) {  // MapError "file:line: reason"; the document stays as it was
    reportError(std::string("cannot open ") + (fs::path(path).extension() == ".lesson" ? "lesson: " : "run: ") +
                e.what());
    return false;
  }
  resetRun();
  closeLesson("");
  Document d;
  d.grid = spec.world;
  d.costs = spec.letters;  // the letters of its terrain
  d.start = spec.start;
  d.goal = spec.goal;  // untitled: Save asks for a map name, never writes over the lesson
  doc_ = std::move(d);
  view_ = {};
  editor_.replaced();
  autosave_.markSaved(editor_.serial());
  selected_ = 0;
  settings_.addRecent(fs::absolute(path).lexically_normal().string());
  const size_t panes = spec.panes.size();
  // The panels hold planners, parameters, tie-break, heuristic, world and
  // sensor; a run with more (an order, a replan rule, a move bound) plays as
  // its spec says, like a lesson.
  const bool panelsHoldIt =
      spec.navigation.replan == NavigatorOptions::Replan::WhenInvalidated && spec.navigation.maxMoves == 0 &&
      std::all_of(spec.panes.begin(), spec.panes.end(),
                  [](const session::PaneSpec& p) { return p.search.order.cardinal == NeighborOrder{}.cardinal; });
  const bool asLesson =
      fs::path(path).extension() == ".lesson" || spec.isLesson() || !spec.timeline.empty() || !panelsHoldIt;
  if (!asLesson) {  // a saved GUI state: its panes and options
    setPaneCount(static_cast<int>(panes));
    for (size_t i = 0; i < panes; ++i) pane(static_cast<int>(i)).setConfig(RunConfig::of(spec.panes[i], spec.navigation));
    syncPaneViews();
    inform("opened run " + path + " (" + std::to_string(panes) + (panes == 1 ? " pane)" : " panes)"));
    return true;
  }
  inform("opened lesson " + path + (spec.title.empty() ? "" : ": " + spec.title) + " (" + std::to_string(panes) +
         " pane" + (panes == 1 ? "" : "s") + "; Space starts it and pauses it, PageUp / PageDown: previous / next pause)");
  scheduler_.openLesson(std::move(spec));  // its panes, options and speed, on its title card
  syncPaneViews();
  return true;
}

float App::drawLessonCaption(ImDrawList* dl, const render::Rect& area, const render::DrawStyle& style) {
  const float h = render::captionHeight(style);
  const session::Playback* p = lessonPlayback();
  // On the title card the strip has the title (the card holds the first caption).
  const std::string text = !p ? std::string() : atTitleCard() ? p->spec().title : p->caption();
  lastCaptionDrawn_ = text;
  render::drawCaption(dl, {area.min, {area.max.x, area.min.y + h}}, text, style);
  return area.min.y + h + 4.0f;
}

void App::drawLessonTitleCard(ImDrawList* dl, const render::Rect& panesArea, const render::DrawStyle& style,
                              bool interactive) {
  const session::Playback* p = lessonPlayback();
  if (!p || !atTitleCard()) return;
  session::TitleCard card = session::titleCardOf(*p);
  if (interactive) card.hint = "Space starts the lesson";
  render::drawTitleCard(dl, panesArea, card, style);
}

}  // namespace replan::ui
