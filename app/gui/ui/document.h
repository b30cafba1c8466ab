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
#include "replan/grid.h"

namespace replan::ui {

struct Document {
  Document();  // a seeded rooms-with-doors demo map, start top-left, goal bottom-right
  Grid grid;
  Point start;
  Point goal;
  std::string path;  // empty = not saved yet
  bool dirty = false;
  EditHistory history;
  // Changes with every change of `grid` (call touch()); a new Document has a
  // fresh one. The editor's pane uses it to skip redrawing an unchanged map.
  uint64_t revision = 0;

  void touch();
  std::string displayName() const;  // file name or "untitled"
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

// Throws MapError "path: is a named pipe (FIFO) ..." unless `path` is a regular
// file (or a link to one): checked before opening, since opening a FIFO or a
// device for reading can block for ever.
void requireRegularFile(const std::string& path);

// Reads a .map (MapError on failure; only regular files, see requireRegularFile) and takes start/goal from its sidecar,
// else from the first entry of "<map>.scen", when they fit the map; otherwise
// start/goal are placed automatically.
Document loadDocument(const std::string& path);
// Writes the map and the sidecar as a pair (writeFilesTogether: both or
// neither); clears dirty. Throws on failure and leaves the old files as they were.
void saveDocument(Document& doc, const std::string& path);

}  // namespace replan::ui
