// Snapshot tests: fixed scenes drawn through OSMesa with the same render/
// code as the GUI, compared with assets/golden/*.png. Also proves the
// comparison catches a changed colour and a changed number in a cell.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>

#include "nav_pane.h"
#include "offscreen.h"
#include "render_golden.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "replan/render/draw.h"

using namespace replan;

namespace {

constexpr int kSize = 256;

Grid gridFrom(const std::vector<std::string>& rows, Connectivity conn = Connectivity::Four) {
  std::ostringstream text;
  text << "type octile\nheight " << rows.size() << "\nwidth " << rows[0].size() << "\nmap\n";
  for (const std::string& r : rows) text << r << "\n";
  std::istringstream in(text.str());
  return readMap(in, "test", conn);
}

// A 7 x 7 maze, 4-connected: integer g/h/f in every cell.
Grid maze() {
  return gridFrom({"...@...",
                   ".@.@.@.",
                   ".@...@.",
                   ".@@@.@.",
                   "...@.@.",
                   "@@.@...",
                   "....@@."});
}
constexpr Point kMazeStart{0, 0};
constexpr Point kMazeGoal{6, 6};

std::unique_ptr<headless::OffscreenContext> makeContext(int width = kSize, int height = kSize) {
  auto gl = std::make_unique<headless::OffscreenContext>(width, height);
  INFO("snapshot tests need DejaVu Sans: apt-get install fonts-dejavu-core");
  REQUIRE(gl->fonts().fromTtf);
  return gl;
}

render::DrawStyle styleFor(const headless::OffscreenContext& gl, render::Theme theme = render::Theme::dark()) {
  render::DrawStyle st;
  st.theme = theme;
  st.setFonts(gl.fonts());
  st.uiFontSize = 13.0f;
  return st;
}

golden::Image draw(headless::OffscreenContext& gl, const std::vector<const session::GridScene*>& scenes,
                   const render::DrawStyle& st, bool legend = false, render::ViewState view = {}) {
  std::vector<render::GridRenderer> renderers(scenes.size());
  std::vector<render::PaneInput> panes;
  for (size_t i = 0; i < scenes.size(); ++i) panes.push_back({scenes[i], &renderers[i], view});
  ImDrawList* dl = gl.beginFrame();
  render::drawFrame(dl, {{0, 0}, {float(gl.width()), float(gl.height())}}, panes, st, legend);
  golden::Image im;
  im.width = gl.width();
  im.height = gl.height();
  im.rgba = gl.endFrame(st.theme.background);
  return im;
}

// The maze with weighted terrain: g 2 (light) and r 7 (heavy) cells, the
// letters read through a costs table like a .map with its costs file.
TerrainCosts terrainLetters() {
  TerrainCosts costs;
  costs.set('.', 1);
  costs.set('g', 2);
  costs.set('s', 4);
  costs.set('r', 7);
  costs.set('@', 0);
  return costs;
}
Grid terrainMaze() {
  std::istringstream in("type octile\nheight 7\nwidth 7\nmap\n"
                        "..g@...\n"
                        ".@g@.@.\n"
                        ".@sss@.\n"
                        ".@@@r@.\n"
                        "gg.@r@.\n"
                        "@@.@rrr\n"
                        "....@@.\n");
  return readMap(in, "terrain", terrainLetters(), "terrain.costs", Connectivity::Four);
}

// A finished static search on the maze, as a scene.
struct SolvedMaze {
  Grid grid = maze();
  std::unique_ptr<Planner> planner;
  std::vector<Cell> path;
  session::GridScene scene;

  explicit SolvedMaze(const char* id, Grid g = maze()) : grid(std::move(g)), planner(makePlanner(id)) {
    planner->reset({&grid, kMazeStart, kMazeGoal, {}});
    planner->run();
    path = planner->path();
    scene.world = &grid;
    scene.planner = planner.get();
    scene.start = kMazeStart;
    scene.goal = kMazeGoal;
    scene.plan = path;
    scene.title = findPlanner(id)->name;
    scene.counters = session::Counters{planner->stats().expanded, planner->stats().searches, 0, planner->pathCost()};
    scene.status = std::string(statusName(planner->status()));
  }
};

// Shows `inner` but with one cell's view replaced: a "different number in a cell".
class ViewOverride : public Planner {
 public:
  ViewOverride(const Planner& inner, Cell cell, CellView view) : inner_(inner), cell_(cell), view_(view) {
    problem_ = inner.problem();
    status_ = inner.status();
    stats_ = inner.stats();
  }
  std::string_view id() const override { return inner_.id(); }
  bool hasRhs() const override { return inner_.hasRhs(); }
  Status step() override { return status_; }
  std::vector<Cell> path() const override { return inner_.path(); }
  CellView cellView(Cell c) const override { return c == cell_ ? view_ : inner_.cellView(c); }

 protected:
  void startSearch() override {}

 private:
  const Planner& inner_;
  Cell cell_;
  CellView view_;
};

void requireMatches(const std::string& name, const golden::Image& actual) {
  const std::string problem = golden::check(name, actual);
  INFO(problem);
  REQUIRE(problem.empty());
}

// An empty 8 x 8 grid, start bottom-left, goal top-right, no run.
session::GridScene emptyScene(const Grid& grid, std::string title) {
  session::GridScene scene;
  scene.world = &grid;
  scene.start = Point{1, 6};
  scene.goal = Point{6, 1};
  scene.title = std::move(title);
  return scene;
}

}  // namespace

TEST_CASE("snapshot: empty grid with start and goal", "[render][snapshot]") {
  auto gl = makeContext();
  const Grid grid(8, 8);
  const session::GridScene scene = emptyScene(grid, "empty 8x8");
  requireMatches("empty_start_goal", draw(*gl, {&scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: A* finished on a maze, f/g/h in every cell", "[render][snapshot]") {
  auto gl = makeContext();
  SolvedMaze m("astar");
  REQUIRE(m.planner->status() == Status::Found);
  requireMatches("astar_maze_fgh", draw(*gl, {&m.scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: D* Lite after a repair, with rhs", "[render][snapshot]") {
  auto gl = makeContext();
  // The agent cannot see the wall in column 3 until it is next to it.
  const Grid world = gridFrom({".......",
                               "...@...",
                               "...@...",
                               "...@...",
                               "...@...",
                               ".......",
                               "......."});
  headless::NavPane pane(session::RunSpec::plain(world, {0, 3}, {6, 3}, {{"dstar-lite", {}}}), 0);
  // Walk until the first repair has finished and the agent moved on.
  while (!pane.done() && !(pane.planner().stats().searches >= 2 && pane.navigator().phase() == NavPhase::Moving &&
                           pane.navigator().moves() >= 3))
    pane.step();
  REQUIRE(pane.planner().stats().searches >= 2);
  pane.clearUpdated();
  pane.step();  // one more move: highlights what it touched
  session::GridScene scene = pane.scene();
  requireMatches("dstar_lite_repair_rhs", draw(*gl, {&scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: two panes side by side", "[render][snapshot]") {
  auto gl = makeContext();
  SolvedMaze a("astar"), b("dijkstra");
  requireMatches("two_panes", draw(*gl, {&a.scene, &b.scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: light theme with legend", "[render][snapshot]") {
  auto gl = makeContext();
  SolvedMaze m("astar");
  requireMatches("light_theme_legend", draw(*gl, {&m.scene}, styleFor(*gl, render::Theme::light()), true));
}

TEST_CASE("snapshot: cell numbers grow with the cell, at two zoom levels", "[render][snapshot]") {
  auto gl = makeContext();
  SolvedMaze m("astar");
  // Zoom 2.5 around the start's corner: the numbers fill most of each (now ~80 px) cell.
  requireMatches("cell_text_zoom_1", draw(*gl, {&m.scene}, styleFor(*gl)));
  const render::ViewState zoomed{2.5f, {185.0f, 185.0f}};
  requireMatches("cell_text_zoom_2_5", draw(*gl, {&m.scene}, styleFor(*gl), false, zoomed));
}

TEST_CASE("snapshot: start, goal and agent keep a minimum size on a 200 x 200 map", "[render][snapshot]") {
  auto gl = makeContext();
  Grid grid(200, 200);
  std::vector<Cell> trail;
  for (int y = 20; y < 180; ++y) grid.setBlocked(Point{100, y}, true);
  session::GridScene scene;
  scene.world = &grid;
  scene.start = Point{10, 190};
  scene.goal = Point{190, 10};
  scene.agent = Point{60, 120};
  for (int x = 10; x <= 60; ++x) trail.push_back(grid.index(x, 190));
  for (int y = 189; y >= 120; --y) trail.push_back(grid.index(60, y));
  scene.trail = trail;
  scene.title = "200x200";
  requireMatches("markers_200x200", draw(*gl, {&scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: three panes side by side in a wide frame", "[render][snapshot]") {
  auto gl = makeContext(600, 240);
  SolvedMaze a("astar"), b("dijkstra"), c("bfs");
  requireMatches("three_panes_wide", draw(*gl, {&a.scene, &b.scene, &c.scene}, styleFor(*gl)));
}

TEST_CASE("snapshot: weighted terrain on the ramp with its letters in the legend", "[render][snapshot]") {
  // Bigger than the others, so the legend (with the terrain letters) fits under the grid.
  auto gl = makeContext(384, 384);
  const Grid grid = terrainMaze();
  REQUIRE(!grid.unitCosts());
  // A* part way: searched cells in the search colours, the others on the ramp, numbers on both.
  std::unique_ptr<Planner> astar = makePlanner("astar");
  astar->reset({&grid, kMazeStart, kMazeGoal, {}});
  for (int i = 0; i < 9; ++i) astar->step();
  REQUIRE(astar->status() == Status::Searching);
  session::GridScene scene;
  scene.world = &grid;
  scene.planner = astar.get();
  scene.start = kMazeStart;
  scene.goal = kMazeGoal;
  scene.title = "A* on terrain";
  const TerrainCosts letters = terrainLetters();
  scene.terrainLetters = &letters;  // the legend names the map's letters
  requireMatches("terrain_legend", draw(*gl, {&scene}, styleFor(*gl), true));
  requireMatches("terrain_light_legend", draw(*gl, {&scene}, styleFor(*gl, render::Theme::light()), true));
}

TEST_CASE("snapshot: drawing the same scene twice gives the same pixels", "[render][snapshot]") {
  auto gl = makeContext();
  SolvedMaze m("astar");
  const golden::Image a = draw(*gl, {&m.scene}, styleFor(*gl));
  const golden::Image b = draw(*gl, {&m.scene}, styleFor(*gl));
  REQUIRE(a.rgba == b.rgba);
}

TEST_CASE("snapshot comparison fails when a theme colour changes", "[render][snapshot]") {
  if (golden::updating()) return;
  auto gl = makeContext();
  SolvedMaze m("astar");
  render::Theme t = render::Theme::dark();
  // A slightly different red in the closed colour (+32 of 255).
  const ImU32 red = (t.closed >> IM_COL32_R_SHIFT) & 0xFF;
  t.closed = (t.closed & ~(0xFFu << IM_COL32_R_SHIFT)) | (std::min<ImU32>(red + 32, 255) << IM_COL32_R_SHIFT);
  const golden::Comparison c = golden::compare(golden::load(golden::goldenPath("astar_maze_fgh")),
                                               draw(*gl, {&m.scene}, styleFor(*gl, t)));
  CHECK(c.differing > 10 * golden::kMaxDiffering);
  REQUIRE_FALSE(c.passed());
}

TEST_CASE("snapshot comparison fails when one number in one cell changes", "[render][snapshot]") {
  if (golden::updating()) return;
  auto gl = makeContext();
  SolvedMaze m("astar");
  // Pick a closed cell off the path and raise its g by one (f follows).
  Cell target = kNoCell;
  for (Cell c = 0; c < m.grid.cellCount() && target == kNoCell; ++c) {
    const CellView v = m.planner->cellView(c);
    if ((v.flags & kClosed) && !(v.flags & kOnPath) && std::isfinite(v.g) && v.g >= 2) target = c;
  }
  REQUIRE(target != kNoCell);
  CellView changed = m.planner->cellView(target);
  changed.g += 1;
  ViewOverride perturbed(*m.planner, target, changed);
  session::GridScene scene = m.scene;
  scene.planner = &perturbed;
  const golden::Comparison c = golden::compare(golden::load(golden::goldenPath("astar_maze_fgh")),
                                               draw(*gl, {&scene}, styleFor(*gl)));
  INFO("differing pixels: " << c.differing);
  CHECK(c.differing > 2 * golden::kMaxDiffering);
  REQUIRE_FALSE(c.passed());
}

TEST_CASE("a narrow pane keeps its status in the title bar: counters shorten, then drop", "[render]") {
  const Grid grid(8, 8);
  session::GridScene scene = emptyScene(grid, "Forward A*");
  scene.status = "repairing";
  scene.counters = session::Counters{123456, 789, 4321, 98765.0};
  for (const int width : {256, 200, 150}) {
    INFO("pane width " << width);
    auto gl = makeContext(width, 120);
    const render::DrawStyle st = styleFor(*gl);
    const golden::Image im = draw(*gl, {&scene}, st);
    // Pixels of the status colour where the right-aligned status sits, at the
    // title bar's right end (dark theme: the counters are drawn darker, muted).
    const int threshold = (int(st.theme.text & 0xff) + int(st.theme.textMuted & 0xff)) / 2;
    REQUIRE(int(st.theme.text & 0xff) > int(st.theme.textMuted & 0xff) + 40);
    const int statusW = static_cast<int>(st.uiFont->CalcTextSizeA(st.uiFontSize, 1e9f, 0.0f, "repairing").x);
    int n = 0;
    for (int y = 0; y < static_cast<int>(render::paneTitleHeight(st)); ++y)
      for (int x = width - 8 - statusW; x < width - 8; ++x) {
        const uint8_t* p = &im.rgba[(static_cast<size_t>(y) * static_cast<size_t>(im.width) + static_cast<size_t>(x)) * 4];
        if (p[0] > threshold) ++n;  // brighter than any muted counter pixel: the status
      }
    if (n <= 20) replan::headless::writePng(golden::outputPath("narrow_status.actual.png"), im.rgba.data(), im.width, im.height);
    CHECK(n > 20);
  }
}
