// The map being edited: the true world, start and goal, its file, and the
// undo history. Files are MovingAI .map with start/goal in a one-entry
// scenario sidecar "<map>.start.scen", written together (both or neither). A benchmark
// scenario "<map>.scen" next to a map (the MovingAI naming) is only read, for
// its first problem when there is no sidecar, and never written.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "replan/edit_history.h"
#include "replan/generators.h"
#include "replan/grid.h"
#include "replan/terrain_costs.h"

namespace replan::ui {

struct Document {
  Document();  // a seeded rooms-with-doors demo map, start top-left, goal bottom-right
  Grid grid;
  Point start;
  Point goal;
  std::string path;  // empty = not saved yet
  // Weighted terrain: the map letters of the costs (what the map was read
  // with, else the default palette) and the costs file it was read from or
  // is saved to (empty: none yet; a map with terrain then saves to
  // costsSidecarPath). The terrain brush paints these letters (by default
  // the letters `replan-cli paint-terrain` writes).
  TerrainCosts costs = defaultTerrainPalette();
  std::string costsPath;
  bool dirty = false;
  EditHistory history;
  // Changes with every change of `grid` (call touch()); a new Document has a
  // fresh one. The editor's pane uses it to skip redrawing an unchanged map.
  uint64_t revision = 0;

  void touch();
  std::string displayName() const;  // file name or "untitled"
  // Saved with a costs file: the grid has terrain, or the map was read with one.
  bool hasTerrain() const { return !grid.unitCosts() || !costsPath.empty(); }
};

// Nearest free cell to p (by grid distance, scanning rings), or nullopt if every cell is blocked.
std::optional<Point> nearestFree(const Grid& g, Point p, std::optional<Point> avoid = std::nullopt);
// Moves start/goal onto free cells: kept where free, else the nearest free
// cell (start near the top-left, goal near the bottom-right when unset).
void placeEndpoints(const Grid& g, Point& start, Point& goal);
// Start and goal for a map that names none: the most top-left and most
// bottom-right cells (by x + y) of the largest 4-connected free region, so a
// new or opened map is solvable whenever two free cells touch. Falls back to
// placeEndpoints when that region is a single cell.
void placeConnectedEndpoints(const Grid& g, Point& start, Point& goal);

// Path of the start/goal sidecar of a map file.
std::string sidecarPath(const std::string& mapPath);
// Path of the terrain costs file a map is opened with when it exists, and
// saved with when it has terrain and no costs file yet: "<map>.costs".
std::string costsSidecarPath(const std::string& mapPath);

// Throws MapError "path: is a named pipe (FIFO) ..." unless `path` is a regular
// file (or a link to one): checked before opening, since opening a FIFO or a
// device for reading can block for ever.
void requireRegularFile(const std::string& path);

// Reads a .map (MapError on failure; only regular files, see requireRegularFile) and takes start/goal from its sidecar,
// else from the first entry of "<map>.scen", when they fit the map; otherwise
// start/goal are placed automatically. The letters are looked up in
// `costsPath` when given, else in costsSidecarPath(path) when that exists
// (MapError "file:line: ..." for a letter it does not give).
Document loadDocument(const std::string& path, const std::string& costsPath = "");
// Writes the map and the sidecar as a pair (writeFilesTogether: both or
// neither), with terrain (hasTerrain) the costs file too, all three or none:
// doc.costsPath when saving over doc.path, else costsSidecarPath(path);
// clears dirty. Throws on failure and leaves the old files as they were.
void saveDocument(Document& doc, const std::string& path);

}  // namespace replan::ui
