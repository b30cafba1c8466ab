#include "document.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "replan/generators.h"
#include "replan/map_io.h"
#include "replan/session/scene.h"

namespace replan::ui {

Document::Document() : grid(roomsWithDoors(40, 28, 42)), start{1, 1}, goal{38, 26} {
  placeEndpoints(grid, start, goal);
  touch();
}

void Document::touch() { revision = session::nextSceneRevision(); }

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

void placeConnectedEndpoints(const Grid& g, Point& start, Point& goal) {
  const int w = g.width(), h = g.height();
  std::vector<int> region(static_cast<size_t>(g.cellCount()), -1);
  std::vector<Cell> queue;
  int best = -1;
  size_t bestSize = 0;
  Point bestStart{0, 0}, bestGoal{0, 0};
  for (Cell seed = 0; seed < g.cellCount(); ++seed) {
    if (g.blocked(seed) || region[static_cast<size_t>(seed)] >= 0) continue;
    const int id = seed;  // any unique number
    queue.assign(1, seed);
    region[static_cast<size_t>(seed)] = id;
    Point lo = g.point(seed), hi = lo;
    for (size_t k = 0; k < queue.size(); ++k) {
      const Point p = g.point(queue[k]);
      if (p.x + p.y < lo.x + lo.y) lo = p;
      if (p.x + p.y > hi.x + hi.y) hi = p;
      const Point next[4] = {{p.x, p.y - 1}, {p.x - 1, p.y}, {p.x, p.y + 1}, {p.x + 1, p.y}};
      for (Point q : next) {
        if (q.x < 0 || q.y < 0 || q.x >= w || q.y >= h) continue;
        const Cell c = g.index(q);
        if (g.blocked(c) || region[static_cast<size_t>(c)] >= 0) continue;
        region[static_cast<size_t>(c)] = id;
        queue.push_back(c);
      }
    }
    if (queue.size() > bestSize) {
      best = id;
      bestSize = queue.size();
      bestStart = lo;
      bestGoal = hi;
    }
  }
  if (best < 0 || bestSize < 2) {
    placeEndpoints(g, start, goal);
    return;
  }
  start = bestStart;
  goal = bestGoal;
}

std::string sidecarPath(const std::string& mapPath) { return mapPath + ".start.scen"; }
std::string costsSidecarPath(const std::string& mapPath) { return mapPath + ".costs"; }

void requireRegularFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) throw MapError(path, 0, ec.message());
  if (fs::is_regular_file(st)) return;
  const char* what = fs::is_directory(st)                               ? "is a folder"
                     : fs::is_fifo(st)                                  ? "is a named pipe (FIFO)"
                     : fs::is_character_file(st) || fs::is_block_file(st) ? "is a device"
                     : fs::is_socket(st)                                ? "is a socket"
                                                                        : "is not a regular file";
  throw MapError(path, 0, std::string(what) + ", not a map file; only regular files are opened");
}

Document loadDocument(const std::string& path, const std::string& costsPath) {
  requireRegularFile(path);
  Document doc;
  std::string costs = costsPath;
  if (std::error_code ec; costs.empty() && std::filesystem::is_regular_file(costsSidecarPath(path), ec))
    costs = costsSidecarPath(path);
  if (costs.empty()) {
    doc.grid = loadMap(path);
  } else {
    requireRegularFile(costs);
    doc.costs = loadTerrainCosts(costs);
    doc.grid = loadMap(path, costs);
    doc.costsPath = costs;
  }
  doc.path = path;
  bool named = false;
  for (const std::string& scen : {sidecarPath(path), path + ".scen"}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(scen, ec)) continue;  // missing, or a FIFO that would block
    try {
      const auto entries = loadScenario(scen, &doc.grid);  // checks the cells against the map
      if (!entries.empty()) {
        doc.start = entries.front().start;
        doc.goal = entries.front().goal;
        named = true;
        break;
      }
    } catch (const std::exception&) {
      // A stale scenario must not stop the map from opening; endpoints are placed below.
    }
  }
  if (named) placeEndpoints(doc.grid, doc.start, doc.goal);  // keeps free cells where they are
  else placeConnectedEndpoints(doc.grid, doc.start, doc.goal);
  doc.dirty = false;
  return doc;
}

void saveDocument(Document& doc, const std::string& path) {
  std::ostringstream map;
  const bool terrain = doc.hasTerrain();
  const std::string costsPath = path == doc.path && !doc.costsPath.empty() ? doc.costsPath : costsSidecarPath(path);
  const TerrainCosts letters = terrain ? lettersForGrid(doc.grid, doc.costs) : TerrainCosts{};
  if (terrain) writeMap(map, doc.grid, letters);
  else writeMap(map, doc.grid);
  ScenarioEntry e;
  e.map = std::filesystem::path(path).filename().string();
  e.mapWidth = doc.grid.width();
  e.mapHeight = doc.grid.height();
  e.start = doc.start;
  e.goal = doc.goal;
  std::ostringstream scen;
  writeScenario(scen, {e});
  std::vector<FileWrite> files = {{path, map.str()}, {sidecarPath(path), scen.str()}};
  if (terrain) files.push_back({costsPath, terrainCostsText(letters)});
  writeFilesTogether(files);
  if (terrain) {
    doc.costs = letters;
    doc.costsPath = costsPath;
  }
  doc.path = path;
  doc.dirty = false;
}

}  // namespace replan::ui
