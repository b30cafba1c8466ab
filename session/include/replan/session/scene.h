// What one grid pane shows. Any client (GUI, exporter, tests) fills a
// GridScene per frame; every pointer is borrowed for the draw call only.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "replan/grid.h"
#include "replan/planner.h"
#include "replan/registry.h"
#include "replan/terrain_costs.h"

namespace replan::session {

struct Counters {
  uint64_t expansions = 0;
  uint64_t searches = 0;
  uint64_t moves = 0;
  double cost = 0.0;  // trajectory cost so far (or path cost for a static search)
};

struct GridScene {
  // Cells always show the true world; a cell the agent does not know (not
  // sensed, or its belief differs from the world) is drawn dimmed.
  const Grid* world = nullptr;   // required: the true world (free / blocked)
  const Grid* belief = nullptr;  // optional: the agent's knowledge (same size as world)
  // optional: one byte per cell of world, nonzero = the agent has sensed it
  // (Navigator::sensedMask). Empty (or another size) = every cell sensed.
  std::span<const uint8_t> sensedMask;
  const Planner* planner = nullptr;  // optional: open/closed/inconsistent colours, cell numbers, rhs

  std::optional<Point> start;
  std::optional<Point> goal;
  std::optional<Point> agent;
  std::span<const Cell> trail;    // cells visited, in order
  std::span<const Cell> plan;     // the path being followed (from the agent on)
  // While a repair or replan runs (plan empty): the last plan, drawn dimmed
  // (Navigator::previousPlan).
  std::span<const Cell> previousPlan;
  std::span<const Cell> updated;  // cells touched by the last step (events), highlighted

  // Nonzero: the client's promise that the cell colours' inputs (world,
  // belief, sensed cells, planner state, updated cells) are unchanged while
  // this number is, so the renderer may skip recolouring a big grid. 0 = no
  // promise: recolour every frame. Unique across runs (see nextSceneRevision).
  uint64_t revision = 0;

  // optional: the map letters of the terrain costs (legend, describeCell);
  // nullptr = the legend takes lettersForGrid's, describeCell names none.
  const TerrainCosts* terrainLetters = nullptr;

  std::string title;              // pane title, e.g. the planner's display name
  std::string status;             // short status after the counters, e.g. "searching", "reached"
  std::optional<Counters> counters;  // shown in the pane's title bar when set
};

// A fresh nonzero revision number, never returned twice in a process.
uint64_t nextSceneRevision();

// Formats a planner value the way cells and tooltips print it:
// "inf" for infinity, integers without decimals, otherwise one decimal.
std::string formatValue(double v);

// A cell's flags in words, space-separated, e.g. "open", "backward closed
// scanned by a jump", "meeting cell" (kMarked: "meeting cell" for a
// bidirectional planner, "jump point" for a jump planner, else "marked").
std::string describeFlags(const Planner& planner, uint8_t flags);
// The same for a descriptor (nullptr: an unregistered planner).
std::string describeFlags(const PlannerInfo* info, uint8_t flags);

// One line describing a cell for a hover tooltip, e.g.
// "(3,4) g=2 h=5 f=7 rhs=2 key=[7;2] open"; on a grid with terrain a free
// cell adds its cost and letter (scene.terrainLetters), "(3,4) free cost=3 's'".
std::string describeCell(const GridScene& scene, Point p);

}  // namespace replan::session
