// Weighted terrain in the GUI: loading a costs file for the current map, and
// changing a letter's cost (panel_terrain.cpp draws the costs table).
#include <algorithm>
#include <array>
#include <cstring>

#include "app.h"
#include "replan/map_io.h"

namespace replan::ui {

Grid App::remapTerrain(const Grid& g, const TerrainCosts& to) const {
  std::array<int, 256> next{};
  for (int k = 0; k < 256; ++k) {
    next[static_cast<size_t>(k)] = k;
    const char letter = doc_.costs.letterFor(k);
    if (letter && to.costOf(letter) != TerrainCosts::kNone) next[static_cast<size_t>(k)] = to.costOf(letter);
  }
  Grid out = g;
  for (Cell c = 0; c < g.cellCount(); ++c) {
    const int k = next[g.cost(c)];
    if (k != g.cost(c)) out.setCost(c, static_cast<uint8_t>(k));
  }
  return out;
}

bool App::loadCostsFile(const std::string& path) {
  try {
    requireRegularFile(path);
    const TerrainCosts costs = loadTerrainCosts(path);
    Grid g;
    std::string how;
    if (!doc_.path.empty() && !doc_.dirty) {
      // The map as saved, its letters read with the new costs (a letter the file lacks: "map:line: ...").
      g = loadMap(doc_.path, path, doc_.grid.connectivity());
      how = "read " + doc_.displayName() + " again with them";
    } else {
      g = remapTerrain(doc_.grid, costs);
      how = "each cell's letter takes its new cost";
    }
    const bool changed = !(g == doc_.grid);
    replaceGrid(std::move(g), doc_.start, doc_.goal, "terrain costs", costs);
    doc_.costsPath = path;
    if (doc_.costs.costOf(terrainLetter_) <= 0)
      for (char l : doc_.costs.letters())
        if (doc_.costs.costOf(l) > 0) {
          terrainLetter_ = l;
          break;
        }
    markEdited();  // the map now saves with this costs file
    inform("terrain costs from " + path + ": " + std::to_string(costs.letters().size()) + " letters" +
           (changed ? "; " + how : ""));
    return true;
  } catch (const std::exception& e) {
    reportError(std::string("cannot load the terrain costs: ") + e.what());
    return false;
  }
}

bool App::setLetterCost(char letter, int cost) {
  if (letter <= ' ' || letter > '~') {
    setMessage("a terrain letter is one printable character");
    return false;
  }
  if (cost < 0 || cost > 255) {
    setMessage("a terrain cost is 0..255 (0 = blocked)");
    return false;
  }
  const int old = doc_.costs.costOf(letter);
  if (old == cost) return true;
  TerrainCosts next = doc_.costs;
  next.set(letter, static_cast<uint8_t>(cost));
  // The cells drawn with this letter (the first letter of their cost) take the new cost.
  Grid g = doc_.grid;
  if (old != TerrainCosts::kNone && doc_.costs.letterFor(old) == letter) {
    TerrainCosts only;
    only.set(letter, static_cast<uint8_t>(cost));
    g = remapTerrain(doc_.grid, only);
  }
  bool refused = false;
  if (cost == 0)  // never a wall under the start, the goal or an agent
    for (const Point p : {doc_.start, doc_.goal})
      if (g.blocked(p)) {
        g.setCost(p, doc_.grid.cost(p));
        refused = true;
      }
  // One undoable edit for the table and its cells (the run restarts: its costs changed).
  replaceGrid(std::move(g), doc_.start, doc_.goal, "terrain cost", next);
  setMessage(std::string("terrain '") + letter + "' costs " + std::to_string(cost) +
             (refused ? " (the start and goal keep their cost)" : ""));
  return true;
}

}  // namespace replan::ui
