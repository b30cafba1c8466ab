// Colour themes for the grid view. Open / closed / path / inconsistent use the
// Okabe-Ito palette (distinguishable with the common colour-vision deficiencies).
// A bidirectional search's backward frontier: bluish green open, light reddish
// purple closed (paler than inconsistent, which no bidirectional planner
// shows; not vermillion, so the goal marker stays visible on its closed cells).
#pragma once

#include <imgui.h>

#include <optional>
#include <string_view>

namespace replan::render {

struct Theme {
  const char* name = "dark";
  ImU32 background;    // behind panes and outside the grid
  ImU32 paneTitleBg;   // title bar of a pane
  ImU32 text;          // titles, counters, legend
  ImU32 textMuted;     // secondary text (status, units)
  ImU32 freeCell;
  ImU32 blockedCell;
  ImU32 unknownFree;   // free cell the agent has not sensed yet (dimmed)
  ImU32 unknownBlocked;  // blocked in the world, not yet sensed by the agent
  ImU32 gridLine;
  ImU32 open;          // in the open list / priority queue
  ImU32 closed;        // expanded in the current search
  ImU32 inconsistent;  // g != rhs (LPA*, D* Lite)
  ImU32 openBackward;    // in the backward search's open list (bidirectional planners)
  ImU32 closedBackward;  // expanded by the backward search
  ImU32 scanned;         // passed over by a jump without being generated (JPS): a light tint
  ImU32 marked;          // highlighted cell: the meeting cell, a jump point
  ImU32 path;          // current plan (polyline and cell tint)
  ImU32 trail;         // where the agent has been (opaque)
  ImU32 start;
  ImU32 goal;
  ImU32 agent;
  ImU32 updated;       // outline of the cells touched by the last step
  ImU32 cellText;      // numbers inside cells
  ImU32 cellTextBg;    // behind numbers, for contrast on coloured cells
  ImU32 legendBg;
  // Weighted terrain (passable cells costing more than 1): a sequential
  // olive-green ramp from `terrainLight` (the grid's cheapest such cost)
  // through `terrainMid` to `terrainHeavy` (its dearest), lightness changing
  // monotonically so it reads without colour vision (dark theme: heavier is
  // lighter; light theme: darker). Muted and green, it stays apart from the
  // search colours (blue open, ochre closed), which win over it on searched
  // cells, and under the plan (yellow on dark olive; blue on pale green).
  ImU32 terrainLight;
  ImU32 terrainMid;
  ImU32 terrainHeavy;

  static Theme dark();
  static Theme light();  // high contrast, for projectors
};

// The colour of a passable cell costing `cost` on a grid whose costs above 1
// span lo..hi (cost 1: theme.freeCell).
ImU32 terrainColor(const Theme& theme, int cost, int lo, int hi);
// WCAG 2 relative luminance of an sRGB colour (alpha ignored), 0 to 1.
float relativeLuminance(ImU32 c);
// WCAG 2 contrast ratio, 1 to 21 (3 is the minimum for graphics and large text).
float contrastRatio(ImU32 a, ImU32 b);
// Black or white, whichever contrasts more with `fill` (a marker's letter).
ImU32 textColorOn(ImU32 fill);

// "dark" or "light"; nullopt otherwise.
std::optional<Theme> themeByName(std::string_view name);

}  // namespace replan::render
