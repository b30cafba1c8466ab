// The per-cell states of the newer planners as the renderer shows them: the
// backward search's open/closed (kReverse), cells scanned by a jump
// (kScanned), the marked (meeting) cell; the legend entries a planner's
// descriptor calls for; and plans with straight segments drawn as lines.
//
// No registered planner sets these flags yet, so FlagPlanner below stands in
// for one: a test double of the renderer's input (a Planner reporting given
// flags and a given path), not of anything the renderer runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "offscreen.h"
#include "random_worlds.h"
#include "replan/grid_geometry.h"
#include "replan/registry.h"
#include "replan/render/draw.h"
#include "replan/render/plan_line.h"
#include "test_scale.h"

using namespace replan;
using namespace replan::render;

namespace {

class FlagPlanner final : public Planner {
 public:
  std::vector<uint8_t> flags;  // one per cell of the problem's grid
  std::vector<Cell> route;     // what path() returns

  std::string_view id() const override { return "test-flags"; }
  Status step() override { return status_; }
  std::vector<Cell> path() const override { return route; }
  CellView cellView(Cell c) const override {
    CellView v;
    if (c >= 0 && static_cast<size_t>(c) < flags.size()) {
      v.flags = flags[static_cast<size_t>(c)];
      v.g = 1;
      v.h = 2;
    }
    return v;
  }

 protected:
  void startSearch() override {
    ++stats_.searches;
    status_ = Status::Found;
  }
};

ImU32 pixelAt(const std::vector<uint8_t>& px, int width, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  return IM_COL32(px[i], px[i + 1], px[i + 2], px[i + 3]);
}

int colorDistance(ImU32 a, ImU32 b) {
  int d = 0;
  for (int shift : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT})
    d = std::max(d, std::abs(static_cast<int>((a >> shift) & 0xFF) - static_cast<int>((b >> shift) & 0xFF)));
  return d;
}

size_t countColor(const std::vector<uint8_t>& px, ImU32 col) {
  size_t n = 0;
  for (size_t i = 0; i + 3 < px.size(); i += 4) n += IM_COL32(px[i], px[i + 1], px[i + 2], px[i + 3]) == col;
  return n;
}

PlannerInfo infoWith(uint32_t capabilities) {
  PlannerInfo info;
  info.id = "test";
  info.capabilities = capabilities;
  return info;
}

bool hasLabel(const std::vector<LegendEntry>& entries, const std::string& label, ImU32 col) {
  return std::any_of(entries.begin(), entries.end(),
                     [&](const LegendEntry& e) { return label == e.label && e.col == col; });
}

bool hasLabel(const std::vector<LegendEntry>& entries, const std::string& label) {
  return std::any_of(entries.begin(), entries.end(), [&](const LegendEntry& e) { return label == e.label; });
}

}  // namespace

TEST_CASE("themes: the backward pair, scanned and marked differ from each other and from the other states",
          "[render]") {
  for (const Theme& t : {Theme::dark(), Theme::light()}) {
    INFO(t.name);
    const ImU32 cols[] = {t.freeCell,     t.blockedCell,    t.unknownFree, t.unknownBlocked, t.open,
                          t.closed,       t.inconsistent,   t.path,        t.openBackward,   t.closedBackward,
                          t.scanned,      t.marked,         t.start,       t.goal};
    for (size_t i = 0; i < std::size(cols); ++i)
      for (size_t j = i + 1; j < std::size(cols); ++j) {
        INFO(i << " vs " << j);
        CHECK(colorDistance(cols[i], cols[j]) >= 24);  // distinguishable, not merely different bits
      }
  }
}

TEST_CASE("cell colours: backward open/closed, scanned and marked cells, in the texture and on screen", "[render]") {
  headless::OffscreenContext gl(160, 20);
  Grid world(8, 1);
  FlagPlanner planner;
  planner.flags = {0,
                   kOpen,
                   kClosed,
                   static_cast<uint8_t>(kOpen | kReverse),
                   static_cast<uint8_t>(kClosed | kReverse),
                   kScanned,
                   static_cast<uint8_t>(kMarked | kClosed | kReverse),
                   static_cast<uint8_t>(kScanned | kClosed | kOnPath)};  // closed wins over scanned
  planner.reset({&world, {0, 0}, {7, 0}, {}});
  GridScene scene;
  scene.world = &world;
  scene.planner = &planner;
  scene.revision = session::nextSceneRevision();
  const Rect area{{0, 0}, {160, 20}};
  const GridTransform xf = GridTransform::fit(area, 8, 1);
  for (const Theme& theme : {Theme::dark(), Theme::light()}) {
    INFO(theme.name);
    DrawStyle st;
    st.theme = theme;
    st.showGridLines = false;
    st.showCellText = false;
    GridRenderer r;
    ImDrawList* dl = gl.beginFrame();
    r.drawGrid(dl, area, scene, xf, st);
    const std::vector<uint8_t>& px = gl.endFrame(theme.background);
    const ImU32 expected[] = {theme.freeCell,     theme.open,           theme.closed, theme.openBackward,
                              theme.closedBackward, theme.scanned,      theme.marked, theme.closed};
    REQUIRE(r.cellColors().size() == 8);
    for (int x = 0; x < 8; ++x) {
      INFO("cell " << x);
      CHECK(r.cellColors()[static_cast<size_t>(x)] == expected[x]);
      const ImVec2 c = xf.cellCenter({x, 0});
      CHECK(pixelAt(px, 160, static_cast<int>(c.x), static_cast<int>(c.y)) == expected[x]);
    }
    CHECK(r.markedCells() == std::vector<Cell>{6});
  }
}

TEST_CASE("new states: cells the agent has not sensed are dimmed, and the revision contract holds", "[render]") {
  headless::OffscreenContext gl(64, 16);
  Grid world(4, 1);
  FlagPlanner planner;
  planner.flags = {static_cast<uint8_t>(kOpen | kReverse), static_cast<uint8_t>(kOpen | kReverse), kScanned, 0};
  planner.reset({&world, {0, 0}, {3, 0}, {}});
  const std::vector<uint8_t> sensed = {1, 0, 1, 1};
  GridScene scene;
  scene.world = &world;
  scene.planner = &planner;
  scene.sensedMask = sensed;
  scene.revision = session::nextSceneRevision();
  DrawStyle st;
  GridRenderer r;
  const Rect area{{0, 0}, {64, 16}};
  auto draw = [&] {
    ImDrawList* dl = gl.beginFrame();
    r.drawGrid(dl, area, scene, GridTransform::fit(area, 4, 1), st);
    gl.endFrame(st.theme.background);
  };
  draw();
  const auto& c = r.cellColors();
  CHECK(c[0] == st.theme.openBackward);
  CHECK(c[1] != st.theme.openBackward);  // not sensed: dimmed, still not plain unknown
  CHECK(c[1] != st.theme.unknownFree);
  CHECK(c[2] == st.theme.scanned);
  CHECK(r.markedCells().empty());
  const uint64_t uploads = r.uploads();

  // The planner now marks the last cell. Under the same revision nothing is
  // recoloured (the client's promise); a new revision shows it.
  planner.flags[3] = kMarked;
  draw();
  CHECK(r.uploads() == uploads);
  CHECK(r.cellColors()[3] == st.theme.freeCell);
  CHECK(r.markedCells().empty());
  scene.revision = session::nextSceneRevision();
  draw();
  CHECK(r.uploads() == uploads + 1);
  CHECK(r.cellColors()[3] == st.theme.marked);
  CHECK(r.markedCells() == std::vector<Cell>{3});
}

TEST_CASE("a marked cell on a zoomed-out grid gets a ring, many marked cells do not", "[render]") {
  const int side = 300, px = 150;  // half a pixel per cell
  headless::OffscreenContext gl(px, px);
  Grid world(side, side);
  FlagPlanner planner;
  planner.flags.assign(static_cast<size_t>(world.cellCount()), 0);
  planner.reset({&world, {0, 0}, {side - 1, side - 1}, {}});
  GridScene scene;
  scene.world = &world;
  scene.planner = &planner;
  DrawStyle st;
  const Rect area{{0, 0}, {static_cast<float>(px), static_cast<float>(px)}};
  const GridTransform xf = GridTransform::fit(area, side, side);
  REQUIRE(xf.cellSize < st.minGridLinePx);
  const Point at{150, 150};
  // Pixels 4..6 px from the cell's centre (the cell itself is never there).
  auto ringPixels = [&](const std::vector<uint8_t>& img, Point p) {
    const ImVec2 c = xf.cellCenter(p);
    size_t n = 0;
    for (int y = 0; y < px; ++y)
      for (int x = 0; x < px; ++x) {
        const float d = std::hypot(static_cast<float>(x) + 0.5f - c.x, static_cast<float>(y) + 0.5f - c.y);
        if (d >= 4.0f && d <= 6.0f && colorDistance(pixelAt(img, px, x, y), st.theme.marked) <= 40) ++n;
      }
    return n;
  };
  auto draw = [&]() -> std::vector<uint8_t> {
    GridRenderer r;
    ImDrawList* dl = gl.beginFrame();
    r.drawGrid(dl, area, scene, xf, st);
    const std::vector<uint8_t> img = gl.endFrame(st.theme.background);
    r.releaseTexture();
    return img;
  };
  CHECK(ringPixels(draw(), at) == 0);
  planner.flags[static_cast<size_t>(world.index(at))] = kMarked;
  CHECK(ringPixels(draw(), at) >= 10);
  // A jump planner marking every tenth cell of a row: no ring clutter.
  for (int x = 0; x < side; x += 10) planner.flags[static_cast<size_t>(world.index(x, 100))] = kMarked;
  CHECK(ringPixels(draw(), at) == 0);
}

TEST_CASE("legend: the entries follow the planners' capabilities", "[render]") {
  const Theme th = Theme::dark();
  const std::vector<LegendEntry> plain = legendEntries(th, {});
  CHECK(hasLabel(plain, "open", th.open));
  CHECK(hasLabel(plain, "closed", th.closed));
  for (const char* label : {"backward open", "backward closed", "meeting cell", "scanned by a jump", "jump point",
                            "inconsistent"})
    CHECK_FALSE(hasLabel(plain, label));

  LegendKeys bidir;
  bidir.add(infoWith(kCapBidirectional));
  CHECK(bidir.backward);
  const std::vector<LegendEntry> b = legendEntries(th, bidir);
  CHECK(hasLabel(b, "forward open", th.open));
  CHECK(hasLabel(b, "forward closed", th.closed));
  CHECK(hasLabel(b, "backward open", th.openBackward));
  CHECK(hasLabel(b, "backward closed", th.closedBackward));
  CHECK(hasLabel(b, "meeting cell", th.marked));
  CHECK_FALSE(hasLabel(b, "scanned by a jump"));

  LegendKeys jumps;
  jumps.add(infoWith(kCapJumps | kCapEightOnly));
  const std::vector<LegendEntry> j = legendEntries(th, jumps);
  CHECK(hasLabel(j, "scanned by a jump", th.scanned));
  CHECK(hasLabel(j, "jump point", th.marked));
  CHECK_FALSE(hasLabel(j, "backward open"));

  CHECK(hasLabel(plain, "cell: f / g / h"));
  CHECK(hasLabel(legendEntries(th, bidir), "cell: f / g / h"));
  // A planner naming its own cell numbers (Stentz's D*: h and k) gets them in the key,
  // next to the others' in compare mode.
  PlannerInfo named = infoWith(0);
  named.cellFields = {{CellValue::G, "h"}, {CellValue::KeyK1, "k"}};
  LegendKeys mixed = bidir;
  mixed.add(named);
  mixed.add(named);
  CHECK(hasLabel(legendEntries(th, mixed), "cell: f / g / h | h / k"));

  // The real planners: each adds exactly what its descriptor promises.
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    const std::unique_ptr<Planner> p = info.make();
    LegendKeys k;
    k.add(p.get());
    CHECK(k.rhs == info.has(kCapHasRhs));
    CHECK(k.backward == info.has(kCapBidirectional));
    CHECK(k.jumps == info.has(kCapJumps));
    CHECK(k.inconsistent == (info.has(kCapHasRhs) || info.has(kCapAnytime)));
    CHECK(hasLabel(legendEntries(th, k), "inconsistent") == k.inconsistent);
  }
  CHECK(findPlanner("dstar-lite")->has(kCapHasRhs));  // so the loop covers the rhs entry
  // An unregistered planner: only what its interface tells (hasRhs).
  FlagPlanner unknown;
  LegendKeys u;
  u.add(&unknown);
  CHECK(u == LegendKeys{});
  u.add(nullptr);
  CHECK(u == LegendKeys{});
}

TEST_CASE("legend: the swatches of the new states are drawn only when asked for", "[render]") {
  headless::OffscreenContext gl(1200, 120);
  DrawStyle st;
  st.setFonts(gl.fonts());
  auto draw = [&](const LegendKeys& keys) {
    ImDrawList* dl = gl.beginFrame();
    const ImVec2 size = drawLegend(dl, {0, 0}, 1200, st, keys);
    REQUIRE(size.y <= 120);
    return gl.endFrame(st.theme.background);
  };
  LegendKeys all;
  all.add(infoWith(kCapBidirectional | kCapJumps));
  const std::vector<uint8_t> with = draw(all);
  const std::vector<uint8_t> without = draw({});
  for (ImU32 col : {st.theme.openBackward, st.theme.closedBackward, st.theme.scanned, st.theme.marked}) {
    CHECK(countColor(with, col) >= 25);  // a filled swatch
    CHECK(countColor(without, col) == 0);
  }
}

TEST_CASE("describeFlags and describeCell name the new states", "[render]") {
  const PlannerInfo bidir = infoWith(kCapBidirectional), jumps = infoWith(kCapJumps);
  CHECK(session::describeFlags(&bidir, kOpen | kReverse) == "backward open");
  CHECK(session::describeFlags(&bidir, kClosed | kReverse) == "backward closed");
  CHECK(session::describeFlags(&bidir, kClosed) == "closed");
  CHECK(session::describeFlags(&bidir, kClosed | kReverse | kMarked) == "backward closed meeting cell");
  CHECK(session::describeFlags(&jumps, kScanned) == "scanned by a jump");
  CHECK(session::describeFlags(&jumps, kClosed | kMarked) == "closed jump point");
  CHECK(session::describeFlags(nullptr, kMarked | kOnPath) == "marked on-path");
  CHECK(session::describeFlags(nullptr, 0).empty());

  Grid world(3, 1);
  FlagPlanner planner;
  planner.flags = {static_cast<uint8_t>(kOpen | kReverse), kScanned, 0};
  planner.reset({&world, {0, 0}, {2, 0}, {}});
  GridScene scene;
  scene.world = &world;
  scene.planner = &planner;
  CHECK(session::describeCell(scene, {0, 0}) == "(0,0) free f=3 g=1 h=2 backward open");
  CHECK(session::describeCell(scene, {1, 0}) == "(1,0) free f=3 g=1 h=2 scanned by a jump");
  // A real planner: its flags in the same words.
  auto astar = makePlanner("astar");
  astar->reset({&world, {0, 0}, {2, 0}, {}});
  astar->step();
  scene.planner = astar.get();
  CHECK(session::describeCell(scene, {0, 0}).find(" closed") != std::string::npos);
  CHECK(session::describeCell(scene, {1, 0}).find(" open") != std::string::npos);
}

TEST_CASE("planPolyline: a dense path stays, a walked segment path gives back its corners", "[render]") {
  Grid g(12, 6);
  auto cells = [&](std::initializer_list<Point> pts) {
    std::vector<Cell> out;
    for (Point p : pts) out.push_back(g.index(p));
    return out;
  };
  const std::vector<Cell> dense = cells({{0, 0}, {1, 1}, {2, 1}, {3, 1}});
  CHECK(planPolyline(g.width(), dense, dense) == dense);
  CHECK(planPolyline(g.width(), dense, {}) == dense);

  const std::vector<Cell> path = cells({{0, 0}, {7, 3}, {11, 3}});
  const std::vector<Cell> walk = densePath(g, path).cells;
  REQUIRE(walk.size() > 8);
  CHECK(planPolyline(g.width(), walk, path) == path);
  // The agent part way along the first segment: from it, the rest.
  const std::vector<Cell> rest(walk.begin() + 3, walk.end());
  CHECK(planPolyline(g.width(), rest, path) == cells({g.point(walk[3]), {7, 3}, {11, 3}}));
  // Not a walk of that path: drawn as it is.
  const std::vector<Cell> detour = cells({{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 0}});
  CHECK(planPolyline(g.width(), detour, cells({{0, 0}, {4, 0}})) == detour);  // a cell's width off the line
  const std::vector<Cell> close = cells({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 3}});
  CHECK(planPolyline(g.width(), close, cells({{0, 0}, {4, 3}})) == cells({{0, 0}, {4, 3}}));  // touches it
  CHECK(planPolyline(g.width(), walk, cells({{0, 0}, {7, 3}, {11, 4}})) == walk);  // another end
}

TEST_CASE("planPolyline recovers the corners of string-pulled paths on random grids, from every agent cell",
          "[render]") {
  int checked = 0;
  for (const auto& w : test_worlds::randomWorlds(test_scale::scaled(120), 4242, {8, 40, 0.0, 0.3})) {
    auto astar = makePlanner("astar");
    astar->reset({&w.grid, w.start, w.goal, {}});
    if (astar->run() != Status::Found) continue;
    const std::vector<Cell> grid = astar->path();
    // Greedy string pulling: from each corner, the farthest cell in sight.
    std::vector<Cell> corners{grid.front()};
    for (size_t i = 0; i + 1 < grid.size();) {
      size_t j = grid.size() - 1;
      while (j > i + 1 && !lineOfSight(w.grid, w.grid.point(grid[i]), w.grid.point(grid[j]))) --j;
      corners.push_back(grid[j]);
      i = j;
    }
    const std::vector<Cell> walk = densePath(w.grid, corners).cells;
    // Where each corner lies in the walk.
    std::vector<size_t> at;
    for (size_t i = 0, k = 0; i < walk.size() && k < corners.size(); ++i)
      if (walk[i] == corners[k]) {
        at.push_back(i);
        ++k;
      }
    REQUIRE(at.size() == corners.size());
    for (size_t agent = 0; agent + 1 < walk.size(); ++agent) {
      const std::vector<Cell> rest(walk.begin() + static_cast<std::ptrdiff_t>(agent), walk.end());
      std::vector<Cell> expected{walk[agent]};
      for (size_t k = 0; k < corners.size(); ++k)
        if (at[k] > agent) expected.push_back(corners[k]);
      INFO("world " << w.grid.width() << "x" << w.grid.height() << ", agent at walk index " << agent);
      REQUIRE(planPolyline(w.grid.width(), rest, corners) == expected);
    }
    ++checked;
  }
  CHECK(checked >= test_scale::scaled(120) / 2);
}

TEST_CASE("the plan of a segment path draws as straight lines, not as the walked staircase", "[render]") {
  const int size = 240;
  headless::OffscreenContext gl(size, size);
  Grid world(24, 24);
  FlagPlanner planner;
  planner.flags.assign(static_cast<size_t>(world.cellCount()), 0);
  planner.route = {world.index(1, 1), world.index(20, 9), world.index(22, 22)};
  planner.reset({&world, {1, 1}, {22, 22}, {}});
  const std::vector<Cell> walk = densePath(world, planner.route).cells;
  DrawStyle st;
  st.showGridLines = false;
  const Rect area{{0, 0}, {static_cast<float>(size), static_cast<float>(size)}};
  auto draw = [&](std::span<const Cell> plan, const Planner* p) {
    GridScene scene;
    scene.world = &world;
    scene.planner = p;
    scene.plan = plan;
    GridRenderer r;
    ImDrawList* dl = gl.beginFrame();
    r.drawGrid(dl, area, scene, GridTransform::fit(area, 24, 24), st);
    const std::vector<uint8_t> img = gl.endFrame(st.theme.background);
    r.releaseTexture();
    return img;
  };
  const std::vector<uint8_t> fromWalk = draw(walk, &planner);
  const std::vector<uint8_t> fromCorners = draw(planner.route, &planner);
  CHECK(fromWalk == fromCorners);  // the Navigator's dense plan shows as the planner's segments
  // Without the planner's path the walk is all there is: a staircase, other pixels.
  FlagPlanner noPath = planner;
  noPath.route.clear();
  CHECK(draw(walk, &noPath) != fromCorners);
}

TEST_CASE("while the planner repairs, the last plan is drawn dimmed instead of vanishing", "[render]") {
  headless::OffscreenContext gl(200, 40);
  Grid world(10, 2);
  GridScene scene;
  scene.world = &world;
  scene.revision = session::nextSceneRevision();
  const std::vector<Cell> path = {world.index(0, 0), world.index(1, 0), world.index(2, 0), world.index(3, 0),
                                  world.index(4, 0), world.index(5, 0), world.index(6, 0)};
  const Rect area{{0, 0}, {200, 40}};
  const GridTransform xf = GridTransform::fit(area, 10, 2);
  DrawStyle st;
  st.showGridLines = false;
  st.showCellText = false;
  auto draw = [&](std::span<const Cell> plan, std::span<const Cell> previous) {
    scene.plan = plan;
    scene.previousPlan = previous;
    GridRenderer r;
    ImDrawList* dl = gl.beginFrame();
    r.drawGrid(dl, area, scene, xf, st);
    return gl.endFrame(st.theme.background);
  };
  const std::vector<uint8_t> followed = draw(path, {});
  const std::vector<uint8_t> repairing = draw({}, path);
  const std::vector<uint8_t> nothing = draw({}, {});
  CHECK(countColor(followed, st.theme.path) >= 50);
  CHECK(countColor(repairing, st.theme.path) == 0);  // not the live plan's colour...
  CHECK(repairing != nothing);                        // ...but drawn
  // A live plan wins over the previous one.
  CHECK(draw(path, path) == followed);
}
