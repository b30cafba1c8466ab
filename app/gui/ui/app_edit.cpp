// The App's edits of the document: strokes ending, the terrain brush, moving
// start and goal (also mid-run), undo and redo, and replacing the grid (new
// grid, clear, connectivity), each told to the runs that depend on it.
#include <algorithm>
#include <string>

#include "app.h"

namespace replan::ui {

namespace {
std::string pointText(Point p) { return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; }
}  // namespace

void App::endStroke() {
  const bool erase = drag_ == Drag::Erase;
  if (!doc_.history.inStroke()) return;
  if (!doc_.history.commit()) return;
  noteDroppedHistory();
  const size_t n = doc_.history.peekUndo()->cells.size();
  std::string line = std::string(erase ? "erased " : "painted ") + std::to_string(n) + (n == 1 ? " cell" : " cells");
  if (!erase && strokeCost_ > 1) {
    const char letter = doc_.costs.letterFor(strokeCost_);
    line += " with terrain " + (letter ? std::string("'") + letter + "' " : std::string()) + "(cost " +
            std::to_string(strokeCost_) + ")";
  }
  if (anyActive()) {
    const bool known = pane(0).config().knownWorld;
    line += known ? ": the planner is told at once" : ": the agent notices when it senses them";
  }
  noteAll(line);
  setMessage(line);
}

bool App::setTerrainLetter(char letter) {
  const int cost = doc_.costs.costOf(letter);
  if (cost == TerrainCosts::kNone || cost == 0) {
    setMessage(std::string("terrain brush: '") + letter + "' is not a passable letter of the costs table");
    return false;
  }
  terrainLetter_ = letter;
  tool_ = Tool::Terrain;
  setMessage(std::string("terrain brush: '") + letter + "' cost " + std::to_string(cost));
  return true;
}

void App::cycleTerrainLetter() {
  std::string passable;
  for (char l : doc_.costs.letters())
    if (doc_.costs.costOf(l) > 0) passable += l;
  if (passable.empty()) return;
  const size_t at = passable.find(terrainLetter_);
  if (tool_ != Tool::Terrain && at != std::string::npos) setTerrainLetter(terrainLetter_);
  else setTerrainLetter(passable[at == std::string::npos ? 0 : (at + 1) % passable.size()]);
}

void App::moveEndpoint(bool isStart, Point to) {
  Point& target = isStart ? doc_.start : doc_.goal;
  const Point other = isStart ? doc_.goal : doc_.start;
  if (to == target) return;
  if (!doc_.grid.passable(to.x, to.y) || to == other) {
    setMessage(std::string("cannot put the ") + (isStart ? "start" : "goal") + " on " + pointText(to));
    return;
  }
  Edit e;
  e.label = isStart ? "move start" : "move goal";
  (isStart ? e.startBefore : e.goalBefore) = target;
  (isStart ? e.startAfter : e.goalAfter) = to;
  doc_.history.push(e);
  noteDroppedHistory();
  target = to;
  markEdited();
  const bool active = anyActive();
  endpointsMoved(isStart, !isStart);
  setMessage(std::string(isStart ? "start" : "goal") + " moved to " + pointText(to) +
             (!active   ? ""
              : isStart ? "; the agent is put there and the runs go on from it"
                        : "; the runs go on toward it"));
}

void App::endpointsMoved(bool startMoved, bool goalMoved) {
  scheduler_.endpointsMoved(startMoved, goalMoved);
  panels_.showSummary = false;
}

void App::applyHistory(const Edit& e, EditSide side) {
  const bool after = side == EditSide::After;
  if (const auto& costs = after ? e.costsAfter : e.costsBefore) doc_.costs = *costs;
  if (e.gridBefore || e.gridAfter) {
    applyEdit(e, side, doc_.grid);
    if (const auto& s = after ? e.startAfter : e.startBefore) doc_.start = *s;
    if (const auto& g = after ? e.goalAfter : e.goalBefore) doc_.goal = *g;
    placeEndpoints(doc_.grid, doc_.start, doc_.goal);
    resetRun();
    view_ = {};
    markEdited();
    return;
  }
  const size_t skipped = editor_.applyCells(e, side);
  bool endpointMoved = false;
  if (const auto& s = after ? e.startAfter : e.startBefore; s && doc_.grid.passable(s->x, s->y)) {
    endpointMoved = endpointMoved || !(doc_.start == *s);
    doc_.start = *s;
  }
  if (const auto& g = after ? e.goalAfter : e.goalBefore; g && doc_.grid.passable(g->x, g->y)) {
    endpointMoved = endpointMoved || !(doc_.goal == *g);
    doc_.goal = *g;
  }
  markEdited();
  if (endpointMoved) {
    const bool startMoved = e.startAfter.has_value() || e.startBefore.has_value();
    const bool goalMoved = e.goalAfter.has_value() || e.goalBefore.has_value();
    endpointsMoved(startMoved, goalMoved);
  }
  std::string line = std::string(after ? "redo " : "undo ") + e.label;
  if (skipped) line += " (" + std::to_string(skipped) + " cells kept free: the agent or goal is there)";
  if (!e.cells.empty()) noteAll(line);
  setMessage(line);
}

void App::undo() {
  if (doc_.history.inStroke()) return;
  if (auto e = doc_.history.undo()) applyHistory(*e, EditSide::Before);
  else setMessage("nothing to undo");
}

void App::redo() {
  if (doc_.history.inStroke()) return;
  if (auto e = doc_.history.redo()) applyHistory(*e, EditSide::After);
  else setMessage("nothing to redo");
}

void App::replaceGrid(Grid g, Point start, Point goal, const std::string& label,
                      const std::optional<TerrainCosts>& costs) {
  closeLesson("the map was replaced (" + label + ")");
  placeEndpoints(g, start, goal);
  Edit e;
  e.label = label;
  if (costs) {
    e.costsBefore = doc_.costs;
    e.costsAfter = *costs;
  }
  e.gridBefore = doc_.grid;
  e.gridAfter = g;
  e.startBefore = doc_.start;
  e.startAfter = start;
  e.goalBefore = doc_.goal;
  e.goalAfter = goal;
  doc_.history.push(e);
  noteDroppedHistory();
  doc_.grid = std::move(g);
  if (costs) doc_.costs = *costs;
  doc_.start = start;
  doc_.goal = goal;
  resetRun();
  view_ = {};
  markEdited();
}

void App::newGrid(const GeneratorParams& p) {
  try {
    Grid g = generate(p);
    Point start, goal;
    placeConnectedEndpoints(g, start, goal);
    replaceGrid(std::move(g), start, goal, "new grid");
    doc_.path.clear();  // a new map: Save asks for a name instead of writing over the file opened before
    setMessage("new " + std::to_string(p.width) + "x" + std::to_string(p.height) + " grid: " +
               std::string(generatorLabel(p.kind)) +
               (p.kind == GeneratorKind::Empty ? std::string() : ", seed " + std::to_string(p.seed)));
  } catch (const std::exception& e) {
    reportError(std::string("cannot create the grid: ") + e.what());
  }
}

void App::clearWalls() {
  Grid g(doc_.grid.width(), doc_.grid.height(), doc_.grid.connectivity());
  replaceGrid(std::move(g), doc_.start, doc_.goal, "clear");
}

void App::setConnectivity(Connectivity c) {
  if (doc_.grid.connectivity() == c) return;
  Grid g = doc_.grid;
  g.setConnectivity(c);
  replaceGrid(std::move(g), doc_.start, doc_.goal, c == Connectivity::Four ? "4-connected" : "8-connected");
}

}  // namespace replan::ui
