#include "document.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "replan/generators.h"
#include "replan/map_io.h"
#include "replan/render/scene.h"

namespace replan::ui {

Document::Document() : grid(roomsWithDoors(40, 28, 42)), start{1, 1}, goal{38, 26} {
  placeEndpoints(grid, start, goal);
  touch();
}

void Document::touch() { revision = render::nextSceneRevision(); }

std::string Document::displayName() const {
  return path.empty() ? std::string("untitled") : std::filesystem::path(path).filename().string();
}

std::optional<Point> nearestFree(const Grid& g, Point p, std::optional<Point> avoid) {
  auto ok = [&](int x, int y) { return g.passable(x, y) && !(avoid && *avoid == Point{x, y}); };
  const int maxR = std::max(g.width(), g.height());
  for (int r = 0; r <= maxR; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        if (ok(p.x + dx, p.y + dy)) return Point{p.x + dx, p.y + dy};
      }
  return std::nullopt;
}

void placeEndpoints(const Grid& g, Point& start, Point& goal) {
  if (!g.passable(start.x, start.y)) start = nearestFree(g, g.inBounds(start) ? start : Point{0, 0}).value_or(Point{0, 0});
  if (!g.passable(goal.x, goal.y) || goal == start) {
    const Point want = g.inBounds(goal) ? goal : Point{g.width() - 1, g.height() - 1};
    goal = nearestFree(g, want, start).value_or(start);
  }
}

std::string sidecarPath(const std::string& mapPath) { return mapPath + ".start.scen"; }

Document loadDocument(const std::string& path) {
  Document doc;
  doc.grid = loadMap(path);
  doc.path = path;
  doc.start = {0, 0};
  doc.goal = {doc.grid.width() - 1, doc.grid.height() - 1};
  for (const std::string& scen : {sidecarPath(path), path + ".scen"}) {
    if (!std::filesystem::exists(scen)) continue;
    try {
      const auto entries = loadScenario(scen, &doc.grid);  // checks the cells against the map
      if (!entries.empty()) {
        doc.start = entries.front().start;
        doc.goal = entries.front().goal;
        break;
      }
    } catch (const std::exception&) {
      // A stale scenario must not stop the map from opening; endpoints are placed below.
    }
  }
  placeEndpoints(doc.grid, doc.start, doc.goal);  // keeps free cells where they are
  doc.dirty = false;
  return doc;
}

void saveDocument(Document& doc, const std::string& path) {
  std::ostringstream map;
  writeMap(map, doc.grid);
  ScenarioEntry e;
  e.map = std::filesystem::path(path).filename().string();
  e.mapWidth = doc.grid.width();
  e.mapHeight = doc.grid.height();
  e.start = doc.start;
  e.goal = doc.goal;
  std::ostringstream scen;
  writeScenario(scen, {e});
  writeFileAtomically(path, map.str());
  writeFileAtomically(sidecarPath(path), scen.str());
  doc.path = path;
  doc.dirty = false;
}

}  // namespace replan::ui
