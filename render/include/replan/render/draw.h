// The drawing entry points: a grid with its planner state, a pane (title bar
// with counters + grid), a legend. Everything goes into an ImDrawList, so the
// GUI (GLFW + libGL) and the headless exporter / tests (OSMesa) draw exactly
// the same pixels through the ImGui OpenGL2 backend. render/ creates no
// window or context: a GL context must be current when drawing.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "replan/registry.h"
#include "replan/render/fonts.h"
#include "replan/session/scene.h"
#include "replan/render/theme.h"
#include "replan/render/view.h"

namespace replan::render {

// The scene model lives in the GL-free session layer; render draws it.
using session::Counters;
using session::GridScene;
using session::formatValue;


struct DrawStyle {
  Theme theme = Theme::dark();
  ImFont* uiFont = nullptr;    // titles, counters, legend; nullptr = ImGui's current font
  ImFont* cellFont = nullptr;  // per-cell numbers; nullptr = uiFont
  // Native small sizes of the cell font (Fonts::cellSizes, ascending); used
  // for numbers up to their size, so small cells stay legible.
  std::vector<ImFont*> cellFontSizes;
  float uiFontSize = 15.0f;
  float minTextCellPx = 28.0f;   // cells at least this big show f / g / h (and rhs)
  // Cell numbers fill most of the cell (their block of lines), between these
  // sizes in pixels (the cap times `scale`); where they would be smaller
  // than the minimum they are left out.
  float minCellTextPx = 8.0f;
  float maxCellTextPx = 40.0f;
  // Start, goal and agent markers are at least this many pixels across
  // (times `scale`) at any zoom, overflowing small cells.
  float minMarkerPx = 14.0f;
  // Presentation mode enlarges cell text, markers and lines by this factor.
  float scale = 1.0f;
  float minGridLinePx = 6.0f;    // cells at least this big get grid lines
  bool showCellText = true;
  bool showGridLines = true;
  bool showPlan = true;
  bool showTrail = true;
  bool showUpdated = true;
  bool dimUnknown = true;
  // Fill the background (drawFrame: its whole area; drawPane: around the
  // grid). Turn off when the target was just cleared to theme.background:
  // every covered pixel costs time in a software rasteriser (headless export).
  bool fillBackground = true;

  // Takes the fonts (and the ui font's size) from addFonts(); callable
  // before the atlas is built.
  void setFonts(const Fonts& fonts);
};

// The font and size cell numbers are drawn at in a cell of `cellPx` pixels
// holding `lines` (top to bottom): the largest native size of the cell font
// that lets the block fill most of the cell, up to the style's cap. size 0:
// the text would be below the readable minimum and is not drawn. Needs the
// font atlas built (a frame begun).
struct CellTextFit {
  ImFont* font = nullptr;
  float size = 0.0f;
};
CellTextFit fitCellText(const DrawStyle& style, float cellPx, std::span<const std::string> lines);

// Owns the GL texture that holds one colour per cell (one quad draws the whole
// grid, so a 1024 x 1024 grid costs one texture upload and a handful of
// vertices). One per pane. Create, draw and destroy it with a GL context
// current; the texture must stay alive until the frame is rendered.
class GridRenderer {
 public:
  GridRenderer() = default;
  ~GridRenderer();
  GridRenderer(const GridRenderer&) = delete;
  GridRenderer& operator=(const GridRenderer&) = delete;
  GridRenderer(GridRenderer&& other) noexcept;
  GridRenderer& operator=(GridRenderer&& other) noexcept;

  // Draws the grid of `scene` with `xf` into `dl`, clipped to `clip`.
  void drawGrid(ImDrawList* dl, const Rect& clip, const GridScene& scene, const GridTransform& xf,
                const DrawStyle& style);

  // The per-cell colours of the last drawGrid (RGBA, row-major), for tests.
  const std::vector<uint32_t>& cellColors() const { return colors_; }
  // The cells the planner marks (kMarked) as of the last recolour, for tests.
  const std::vector<Cell>& markedCells() const { return marked_; }
  // At most this many marked cells get a ring on a zoomed-out grid.
  static constexpr size_t kMaxMarkedRings = 16;
  // How many times the texture was (partly) re-sent; unchanged frames send nothing.
  uint64_t uploads() const { return uploads_; }
  void releaseTexture();  // frees the GL texture now (a context must be current)

 private:
  // Everything the cell colours depend on besides the scene's contents.
  struct ColorKey {
    uint64_t revision = 0;
    const void* world = nullptr;
    const void* belief = nullptr;
    const void* planner = nullptr;
    int w = 0, h = 0;
    bool dim = false, tintUpdated = false;
    ImU32 freeCell = 0, blockedCell = 0, unknownFree = 0, unknownBlocked = 0, open = 0, closed = 0, inconsistent = 0,
          updated = 0, openBackward = 0, closedBackward = 0, scanned = 0, marked = 0, terrainLight = 0, terrainMid = 0,
          terrainHeavy = 0;
    friend bool operator==(const ColorKey&, const ColorKey&) = default;
  };
  void recolor(const GridScene& scene, const Theme& theme, bool dim, bool beliefOk, bool mask, bool usePlanner,
               bool tintUpdated);
  void recolorTerrain(const GridScene& scene, const Theme& theme, bool useBelief, const uint8_t* sensedBits,
                      const uint8_t* flagBits);
  void upload(int w, int h);

  unsigned texture_ = 0;
  int texW_ = 0, texH_ = 0;
  std::vector<uint32_t> colors_;
  std::vector<uint32_t> uploaded_;
  std::vector<uint8_t> flags_;  // the planner's cell flags, scratch for recolor
  std::vector<Cell> marked_;    // cells with kMarked, found by recolor
  ColorKey colorKey_;
  uint64_t uploads_ = 0;
};

struct PaneResult {
  Rect gridArea;          // where the grid is drawn (pane minus title bar)
  GridTransform transform;  // for hover and painting in the GUI
};

// Height of a pane's title bar for a style.
float paneTitleHeight(const DrawStyle& style);

// A pane: title bar (scene.title, counters, status) above the grid.
PaneResult drawPane(ImDrawList* dl, const Rect& pane, const GridScene& scene, const ViewState& view,
                    GridRenderer& renderer, const DrawStyle& style);

// Which planner-specific entries the legend shows: what the planners on
// screen can produce, from their descriptors' capabilities.
struct LegendKeys {
  bool rhs = false;       // kCapHasRhs: rhs in the cell-number key
  bool inconsistent = false;  // kCapHasRhs or kCapAnytime (ARA*'s INCONS): the inconsistent swatch
  bool backward = false;  // kCapBidirectional: backward open / closed, meeting cell
  bool jumps = false;     // kCapJumps: scanned by a jump, jump point
  std::vector<std::string> cells;  // each registered planner's fieldLabels, once
  // Weighted terrain: the letters and costs above 1 on the grid, by cost, and
  // the cost range the ramp spans (empty on a unit-cost grid).
  struct TerrainKey {
    char letter;
    int cost;
    friend bool operator==(const TerrainKey&, const TerrainKey&) = default;
  };
  std::vector<TerrainKey> terrain;
  int terrainLo = 0, terrainHi = 0;
  // The costs on `grid` with their letters (`letters` where it has the cost,
  // else lettersForGrid's); nothing for a unit-cost grid. Replaces earlier terrain.
  void addTerrain(const Grid& grid, const TerrainCosts* letters = nullptr);
  void add(const PlannerInfo& info);
  // describe(planner)'s capabilities; an unregistered planner adds hasRhs() only.
  // nullptr adds nothing.
  void add(const Planner* planner);
  friend bool operator==(const LegendKeys&, const LegendKeys&) = default;
};

struct LegendEntry {
  enum class Kind { Fill, Line, Outline, Circle, Text };
  Kind kind;
  ImU32 col;
  std::string label;
};
// The legend's entries in order, for a theme and the keys.
std::vector<LegendEntry> legendEntries(const Theme& theme, const LegendKeys& keys);

// The colour key, entries flowing left to right and wrapping at `maxWidth`.
// Returns its size; draws nothing (only measures) when dl is null.
ImVec2 drawLegend(ImDrawList* dl, ImVec2 topLeft, float maxWidth, const DrawStyle& style, const LegendKeys& keys);

// One pane of a frame: what drawFrame draws into each pane rectangle.
struct PaneInput {
  const GridScene* scene = nullptr;
  GridRenderer* renderer = nullptr;
  ViewState view;
};

// A whole frame: background, 1 to 4 panes laid out by layoutPanes(), and the
// legend as a strip along the bottom when `legend` is set (left out when it
// would take more than 40% of the height). The exporter and
// the snapshot tests use it; the GUI may too. Returns one result per pane.
std::vector<PaneResult> drawFrame(ImDrawList* dl, const Rect& area, std::span<const PaneInput> panes,
                                  const DrawStyle& style, bool legend);

}  // namespace replan::render
