// Unit tests of render/ geometry and formatting, the cell colours a scene
// produces, and the PNG encoder.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <filesystem>

#include "nav_pane.h"
#include "demo_map.h"
#include "offscreen.h"
#include "png.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "replan/render/draw.h"

using namespace replan;
using namespace replan::render;

TEST_CASE("values print as the cells show them, infinity as inf", "[render]") {
  CHECK(formatValue(kInf) == "inf");
  CHECK(formatValue(-kInf) == "-inf");
  CHECK(formatValue(0) == "0");
  CHECK(formatValue(12) == "12");
  CHECK(formatValue(kSqrt2) == "1.4");
  CHECK(formatValue(3 + 2 * kSqrt2) == "5.8");
  CHECK(formatValue(1e300) == "1e+300");  // finite: never a wall of digits, never "inf"
  CHECK(formatValue(123456.25) == "123456.2");
}

TEST_CASE("fit centres the grid with whole-pixel cells", "[render]") {
  const Rect area{{10, 20}, {410, 320}};  // 400 x 300
  const GridTransform xf = GridTransform::fit(area, 20, 10);
  CHECK(xf.cellSize == 20.0f);  // min(400/20, 300/10)
  CHECK(xf.origin.x == 10.0f);
  CHECK(xf.origin.y == 20.0f + 50.0f);  // (300 - 200) / 2
  const Rect g = xf.gridRect();
  CHECK(g.max.x == 410.0f);
  CHECK(g.max.y == 270.0f);
}

TEST_CASE("screenToCell inverts cellMin and rejects points outside", "[render]") {
  const GridTransform xf = GridTransform::fit({{0, 0}, {300, 300}}, 10, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      const ImVec2 c = xf.cellCenter({x, y});
      const auto p = xf.screenToCell(c);
      REQUIRE(p);
      CHECK(*p == Point{x, y});
      const auto corner = xf.screenToCell(xf.cellMin({x, y}));
      REQUIRE(corner);
      CHECK(*corner == Point{x, y});
    }
  CHECK_FALSE(xf.screenToCell({-1, 5}));
  CHECK_FALSE(xf.screenToCell({5, 300.5f}));
}

TEST_CASE("zoomAt keeps the grid point under the cursor fixed", "[render]") {
  const Rect area{{0, 0}, {640, 480}};
  ViewState view;
  const ImVec2 cursor{123, 321};
  const GridTransform before = GridTransform::fit(area, 64, 48, view);
  const float gx = (cursor.x - before.origin.x) / before.cellSize, gy = (cursor.y - before.origin.y) / before.cellSize;
  zoomAt(view, area, 64, 48, cursor, 2.5f);
  CHECK(view.zoom == Approx(2.5f));
  const GridTransform after = GridTransform::fit(area, 64, 48, view);
  CHECK(after.cellSize == Approx(before.cellSize * 2.5f));
  // Within one pixel: origins are snapped to whole pixels.
  CHECK(std::fabs(after.origin.x + gx * after.cellSize - cursor.x) <= 1.0f);
  CHECK(std::fabs(after.origin.y + gy * after.cellSize - cursor.y) <= 1.0f);
  zoomAt(view, area, 64, 48, cursor, 1e6f);
  CHECK(view.zoom == 256.0f);
}

TEST_CASE("visibleCells is clamped to the grid and empty when off-screen", "[render]") {
  const GridTransform xf = GridTransform::fit({{0, 0}, {100, 100}}, 10, 10);  // 10 px cells
  int x0, y0, x1, y1;
  xf.visibleCells({{15, 25}, {42, 1000}}, x0, y0, x1, y1);
  CHECK(x0 == 1);
  CHECK(x1 == 4);
  CHECK(y0 == 2);
  CHECK(y1 == 9);
  xf.visibleCells({{200, 200}, {300, 300}}, x0, y0, x1, y1);
  CHECK(x0 > x1);
}

TEST_CASE("layoutPanes splits 1 to 4 panes without overlap", "[render]") {
  const Rect area{{0, 0}, {806, 600}};
  for (int n = 1; n <= 4; ++n) {
    const auto rects = layoutPanes(area, n, 6.0f);
    REQUIRE(rects.size() == static_cast<size_t>(n));
    for (size_t i = 0; i < rects.size(); ++i) {
      CHECK(rects[i].min.x >= area.min.x);
      CHECK(rects[i].max.x <= area.max.x);
      CHECK(rects[i].max.y <= area.max.y);
      CHECK(rects[i].width() > 100);
      for (size_t j = i + 1; j < rects.size(); ++j) {
        const bool apart = rects[i].max.x <= rects[j].min.x || rects[j].max.x <= rects[i].min.x ||
                           rects[i].max.y <= rects[j].min.y || rects[j].max.y <= rects[i].min.y;
        CHECK(apart);
      }
    }
  }
  CHECK(layoutPanes(area, 2)[0].height() == 600.0f);  // side by side
  CHECK(layoutPanes(area, 4)[3].min.y > 290.0f);       // 2 x 2
}

TEST_CASE("layoutPanes: side by side when the area is wider than tall, stacked when taller", "[render]") {
  const Rect wide{{0, 0}, {1200, 500}}, tall{{0, 0}, {500, 1200}};
  for (int n : {2, 3}) {
    const auto w = layoutPanes(wide, n), t = layoutPanes(tall, n);
    for (int i = 1; i < n; ++i) {
      CHECK(w[i].min.y == w[0].min.y);  // one row
      CHECK(w[i].min.x >= w[i - 1].max.x);
      CHECK(t[i].min.x == t[0].min.x);  // one column
      CHECK(t[i].min.y >= t[i - 1].max.y);
    }
  }
  for (const Rect& a : {wide, tall}) {
    const auto four = layoutPanes(a, 4);
    CHECK(four[1].min.y == four[0].min.y);
    CHECK(four[2].min.x == four[0].min.x);
    CHECK(four[2].min.y >= four[0].max.y);
  }
}

TEST_CASE("themes: both exist and open / closed / path / inconsistent are distinct", "[render]") {
  for (const char* name : {"dark", "light"}) {
    const auto t = themeByName(name);
    REQUIRE(t);
    const ImU32 cols[] = {t->freeCell, t->blockedCell, t->open, t->closed, t->inconsistent, t->path, t->unknownFree};
    for (size_t i = 0; i < std::size(cols); ++i)
      for (size_t j = i + 1; j < std::size(cols); ++j) CHECK(cols[i] != cols[j]);
  }
  CHECK_FALSE(themeByName("neon"));
}

namespace {
// WCAG 2.x relative luminance and contrast ratio, written out here from the
// definition (not through render/), so a wrong helper cannot hide a bad colour.
double wcagLuminance(ImU32 c) {
  auto lin = [](unsigned v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin((c >> IM_COL32_R_SHIFT) & 0xFF) + 0.7152 * lin((c >> IM_COL32_G_SHIFT) & 0xFF) +
         0.0722 * lin((c >> IM_COL32_B_SHIFT) & 0xFF);
}
double wcagContrast(ImU32 a, ImU32 b) {
  const double la = wcagLuminance(a), lb = wcagLuminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}
}  // namespace

TEST_CASE("themes: plan, trail and markers contrast 3:1 with walls and free cells", "[render]") {
  for (const Theme& t : {Theme::dark(), Theme::light()}) {
    INFO("theme " << t.name);
    const struct {
      const char* name;
      ImU32 col;
    } shown[] = {{"plan", t.path}, {"trail", t.trail}, {"start", t.start}, {"goal", t.goal}, {"agent", t.agent}};
    for (const auto& s : shown) {
      INFO(s.name);
      CHECK(((s.col >> IM_COL32_A_SHIFT) & 0xFF) == 0xFF);  // opaque: the contrast is what is drawn
      CHECK(wcagContrast(s.col, t.blockedCell) >= 3.0);
      CHECK(wcagContrast(s.col, t.freeCell) >= 3.0);
      CHECK(contrastRatio(s.col, t.freeCell) == Approx(wcagContrast(s.col, t.freeCell)).epsilon(1e-3));
    }
    // A marker's letter contrasts with the marker.
    for (ImU32 marker : {t.start, t.goal}) CHECK(wcagContrast(textColorOn(marker), marker) >= 4.5);
  }
  CHECK(wcagContrast(IM_COL32(0, 0, 0, 255), IM_COL32(255, 255, 255, 255)) == Approx(21.0));
  CHECK(wcagContrast(IM_COL32(0x76, 0x76, 0x76, 255), IM_COL32(255, 255, 255, 255)) == Approx(4.54).epsilon(0.01));
}

TEST_CASE("cell numbers fill most of the cell up to a cap and disappear below a readable size", "[render]") {
  headless::OffscreenContext gl(64, 64);
  gl.beginFrame();  // builds the font atlas
  DrawStyle st;
  st.setFonts(gl.fonts());
  REQUIRE(gl.fonts().fromTtf);
  const std::vector<std::string> three = {"12", "5", "7"}, four = {"12", "5", "5", "7"};
  const CellTextFit small = fitCellText(st, 32.0f, three), big = fitCellText(st, 120.0f, three);
  REQUIRE(small.font);
  REQUIRE(big.font);
  CHECK(small.size >= st.minCellTextPx);
  CHECK(small.size * 3 <= 32.0f * 0.9f);
  CHECK(small.size * 3 >= 32.0f * 0.6f);  // most of the cell
  CHECK(big.size * 3 >= 120.0f * 0.6f);
  CHECK(big.size * 3 <= 120.0f * 0.9f);
  CHECK(big.font->FontSize == big.size);  // a native raster: crisp
  CHECK(small.font->FontSize == small.size);
  // Capped, and larger in presentation mode.
  const CellTextFit huge = fitCellText(st, 1000.0f, three);
  CHECK(huge.size == Approx(st.maxCellTextPx).margin(3.0f));
  DrawStyle large = st;
  large.scale = 1.5f;
  CHECK(fitCellText(large, 1000.0f, three).size > huge.size * 1.3f);
  // Below the readable minimum: nothing.
  CHECK(!fitCellText(st, 22.0f, three).font);
  CHECK(!fitCellText(st, 32.0f, four).font);
  CHECK(fitCellText(st, 48.0f, four).font);
  // A long number fits the width: smaller than a short one in the same cell.
  const CellTextFit wide = fitCellText(st, 60.0f, std::vector<std::string>{"12345678", "5", "7"});
  REQUIRE(wide.font);
  INFO("wide " << wide.size << " width " << wide.font->CalcTextSizeA(wide.size, FLT_MAX, 0.0f, "12345678").x << " short " << fitCellText(st, 60.0f, three).size);
  CHECK(wide.size < fitCellText(st, 60.0f, three).size);
  CHECK(wide.font->CalcTextSizeA(wide.size, FLT_MAX, 0.0f, "12345678").x <= 60.0f * 0.9f);
}

TEST_CASE("describeCell reports values, rhs and key, and inf", "[render]") {
  Grid grid(5, 1, Connectivity::Four);
  auto planner = makePlanner("dstar-lite");
  planner->reset({&grid, {0, 0}, {4, 0}, {}});
  planner->run();
  GridScene scene;
  scene.world = &grid;
  scene.planner = planner.get();
  const std::string s = session::describeCell(scene, {0, 0});
  INFO(s);
  CHECK(s.find("(0,0) free") == 0);
  CHECK(s.find(" g=") != std::string::npos);
  CHECK(s.find("rhs=4") != std::string::npos);  // distance to the goal
  // A cell the search never reached: infinite values print as inf.
  Grid wide(40, 1, Connectivity::Four);
  auto far = makePlanner("dstar-lite");
  far->reset({&wide, {0, 0}, {1, 0}, {}});
  far->run();
  GridScene farScene;
  farScene.world = &wide;
  farScene.planner = far.get();
  CHECK(session::describeCell(farScene, {39, 0}).find("g=inf") != std::string::npos);
  grid.setBlocked(Point{2, 0}, true);
  std::vector<uint8_t> sensed(static_cast<size_t>(grid.cellCount()), 1);
  sensed[3] = 0;
  scene.sensedMask = sensed;
  CHECK(session::describeCell(scene, {2, 0}).find("blocked") != std::string::npos);
  CHECK(session::describeCell(scene, {3, 0}).find("not sensed") != std::string::npos);
}

TEST_CASE("describeCell gives a terrain cell's cost and letter", "[render]") {
  Grid grid(4, 1, Connectivity::Four);
  grid.setCost(Point{1, 0}, 3);
  TerrainCosts letters;
  letters.set('.', 1);
  letters.set('s', 3);
  GridScene scene;
  scene.world = &grid;
  CHECK(session::describeCell(scene, {1, 0}) == "(1,0) free cost=3");
  scene.terrainLetters = &letters;
  CHECK(session::describeCell(scene, {1, 0}) == "(1,0) free cost=3 's'");
  CHECK(session::describeCell(scene, {0, 0}) == "(0,0) free cost=1 '.'");
  Grid unit(4, 1);
  scene.world = &unit;
  CHECK(session::describeCell(scene, {1, 0}) == "(1,0) free");  // unit costs: as before
}

TEST_CASE("cell colours: flags, unknown cells dimmed, belief differences dimmed", "[render]") {
  headless::OffscreenContext gl(64, 64);
  Grid world(4, 1, Connectivity::Four);
  world.setBlocked(Point{3, 0}, true);
  Grid belief(4, 1, Connectivity::Four);  // the agent believes (3,0) is free
  auto planner = makePlanner("astar");
  planner->reset({&belief, {0, 0}, {2, 0}, {}});
  planner->step();  // expands (0,0), generates (1,0)
  GridScene scene;
  scene.world = &world;
  scene.belief = &belief;
  const std::vector<uint8_t> sensed = {1, 1, 0, 1};  // (2,0) not sensed
  scene.sensedMask = sensed;
  scene.planner = planner.get();
  DrawStyle st;
  GridRenderer r;
  ImDrawList* dl = gl.beginFrame();
  const Rect area{{0, 0}, {64, 64}};
  r.drawGrid(dl, area, scene, GridTransform::fit(area, 4, 1), st);
  gl.endFrame(st.theme.background);
  const auto& c = r.cellColors();
  REQUIRE(c.size() == 4);
  CHECK(c[0] == st.theme.closed);
  CHECK(c[1] == st.theme.open);
  CHECK(c[2] == st.theme.unknownFree);     // not sensed
  CHECK(c[3] == st.theme.unknownBlocked);  // sensed, but the belief says free
  scene.belief = nullptr;
  scene.sensedMask = {};
  dl = gl.beginFrame();
  r.drawGrid(dl, area, scene, GridTransform::fit(area, 4, 1), st);
  gl.endFrame(st.theme.background);
  CHECK(r.cellColors()[2] == st.theme.freeCell);
  CHECK(r.cellColors()[3] == st.theme.blockedCell);
}

TEST_CASE("the grid texture shows in the frame, one texel per cell", "[render]") {
  headless::OffscreenContext gl(100, 100);
  Grid world(10, 10);
  world.setBlocked(Point{4, 7}, true);
  GridScene scene;
  scene.world = &world;
  DrawStyle st;
  st.showGridLines = false;
  GridRenderer r;
  const Rect area{{0, 0}, {100, 100}};
  const GridTransform xf = GridTransform::fit(area, 10, 10);
  ImDrawList* dl = gl.beginFrame();
  r.drawGrid(dl, area, scene, xf, st);
  const std::vector<uint8_t>& px = gl.endFrame(st.theme.background);
  auto at = [&](ImVec2 p) {
    const size_t i = (static_cast<size_t>(p.y) * 100 + static_cast<size_t>(p.x)) * 4;
    return IM_COL32(px[i], px[i + 1], px[i + 2], px[i + 3]);
  };
  CHECK(at(xf.cellCenter({4, 7})) == st.theme.blockedCell);
  CHECK(at(xf.cellCenter({5, 7})) == st.theme.freeCell);
  CHECK(at(xf.cellMin({4, 7})) == st.theme.blockedCell);           // first pixel of the cell
  CHECK(at({xf.cellMax({4, 7}).x - 1, xf.cellMin({4, 7}).y}) == st.theme.blockedCell);  // last column
  CHECK(at({xf.cellMax({4, 7}).x, xf.cellMin({4, 7}).y}) == st.theme.freeCell);
}

TEST_CASE("an unchanged revision skips the recolour, changed rows reach the texture", "[render]") {
  headless::OffscreenContext gl(100, 100);
  Grid world(10, 10);
  GridScene scene;
  scene.world = &world;
  scene.revision = session::nextSceneRevision();
  DrawStyle st;
  st.showGridLines = false;
  GridRenderer r;
  const Rect area{{0, 0}, {100, 100}};
  const GridTransform xf = GridTransform::fit(area, 10, 10);
  auto draw = [&](GridRenderer& renderer) -> const std::vector<uint8_t>& {
    ImDrawList* dl = gl.beginFrame();
    renderer.drawGrid(dl, area, scene, xf, st);
    return gl.endFrame(st.theme.background);
  };
  auto at = [](const std::vector<uint8_t>& px, ImVec2 p) {
    const size_t i = (static_cast<size_t>(p.y) * 100 + static_cast<size_t>(p.x)) * 4;
    return IM_COL32(px[i], px[i + 1], px[i + 2], px[i + 3]);
  };
  draw(r);
  REQUIRE(r.uploads() == 1);
  draw(r);
  CHECK(r.uploads() == 1);  // same revision: nothing recoloured or sent

  // The client broke its promise: the stale colours stay (that is the contract).
  world.setBlocked(Point{4, 7}, true);
  CHECK(at(draw(r), xf.cellCenter({4, 7})) == st.theme.freeCell);
  // A new revision: only rows 7..7 change, and the frame shows them.
  scene.revision = session::nextSceneRevision();
  const std::vector<uint8_t> after = draw(r);
  CHECK(r.uploads() == 2);
  CHECK(at(after, xf.cellCenter({4, 7})) == st.theme.blockedCell);
  // Pixel for pixel what a fresh renderer draws.
  GridRenderer fresh;
  CHECK(draw(fresh) == after);
  // A new revision with the same colours sends nothing.
  scene.revision = session::nextSceneRevision();
  draw(r);
  CHECK(r.uploads() == 2);
  // Revision 0 always recolours: a change shows at once.
  scene.revision = 0;
  world.setBlocked(Point{0, 0}, true);
  world.setBlocked(Point{9, 9}, true);
  const std::vector<uint8_t> zero = draw(r);
  CHECK(at(zero, xf.cellCenter({0, 0})) == st.theme.blockedCell);
  CHECK(at(zero, xf.cellCenter({9, 9})) == st.theme.blockedCell);
  CHECK(r.uploads() == 3);
  // A theme change recolours even under the same revision.
  scene.revision = session::nextSceneRevision();
  draw(r);
  st.theme = Theme::light();
  CHECK(at(draw(r), xf.cellCenter({5, 5})) == st.theme.freeCell);
}

TEST_CASE("PNG encode / decode round trip, opaque and with alpha", "[render][png]") {
  const int w = 37, h = 23;
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>((i * 7919u) >> 3);
  for (bool opaque : {true, false}) {
    std::vector<uint8_t> in = px;
    if (opaque)
      for (size_t i = 3; i < in.size(); i += 4) in[i] = 255;
    const std::string path = (std::filesystem::temp_directory_path() / "replan_png_roundtrip.png").string();
    headless::writePng(path, in.data(), w, h, opaque ? 1 : 6);
    int rw = 0, rh = 0;
    const std::vector<uint8_t> out = headless::readPng(path, rw, rh);
    CHECK(rw == w);
    CHECK(rh == h);
    CHECK(out == in);
    std::filesystem::remove(path);
  }
}

TEST_CASE("PngWriter writes every queued frame and reports a failed write", "[render][png]") {
  const auto dir = std::filesystem::temp_directory_path() / "replan_pngwriter_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<uint8_t> px(16 * 16 * 4, 200);
  {
    headless::PngWriter writer(2, 1, 2);
    for (int i = 0; i < 10; ++i) writer.write((dir / ("f" + std::to_string(i) + ".png")).string(), px, 16, 16);
    writer.finish();
    CHECK(writer.written() == 10);
    writer.write((dir / "missing-folder" / "x.png").string(), px, 16, 16);
    CHECK_THROWS_WITH(writer.finish(), Catch::Contains("missing-folder"));
  }
  for (int i = 0; i < 10; ++i) CHECK(std::filesystem::exists(dir / ("f" + std::to_string(i) + ".png")));
  std::filesystem::remove_all(dir);
}

TEST_CASE("the built-in demo map equals assets/maps/demo.map", "[render]") {
  CHECK(headless::demoMap() == loadMap(std::string(REPLAN_ASSETS_DIR) + "/maps/demo.map"));
  const Grid g = headless::demoMap();
  CHECK_FALSE(g.blocked(headless::kDemoStart));
  CHECK_FALSE(g.blocked(headless::kDemoGoal));
}

TEST_CASE("NavPane: a run ends at the goal with the whole trail in the scene", "[render]") {
  const Grid world = headless::demoMap();
  headless::NavPane pane(session::RunSpec::plain(world, headless::kDemoStart, headless::kDemoGoal, {{"dstar-lite", {}}}), 0);
  int guard = 0;
  while (!pane.done() && ++guard < 100000) pane.step();
  REQUIRE(pane.navigator().phase() == NavPhase::Reached);
  const GridScene s = pane.scene();
  REQUIRE(s.agent);
  CHECK(*s.agent == headless::kDemoGoal);
  CHECK(s.trail.size() == pane.navigator().moves() + 1);
  CHECK(s.trail.front() == world.index(headless::kDemoStart));
  CHECK(s.trail.back() == world.index(headless::kDemoGoal));
  CHECK(pane.planner().stats().searches >= 3);  // the first search and a repair per hidden wall
  CHECK(s.status == "reached");
}

TEST_CASE("a 1024 x 1024 grid draws as one textured quad, not a rectangle per cell", "[render]") {
  headless::OffscreenContext gl(256, 256);
  Grid world(1024, 1024);
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 512; ++x) world.setBlocked(Point{x, y}, true);
  auto planner = makePlanner("astar");
  planner->reset({&world, {600, 10}, {1000, 1000}, {}});
  for (int i = 0; i < 5000; ++i) planner->step();
  std::vector<Cell> plan;
  for (int x = 600; x < 1000; ++x) plan.push_back(world.index(x, 500));
  GridScene scene;
  scene.world = &world;
  scene.planner = planner.get();
  scene.plan = plan;
  scene.start = Point{600, 10};
  scene.goal = Point{1000, 1000};
  DrawStyle st;
  GridRenderer r;
  const Rect area{{0, 0}, {256, 256}};
  const GridTransform xf = GridTransform::fit(area, 1024, 1024);
  ImDrawList* dl = gl.beginFrame();
  const int before = dl->VtxBuffer.Size;
  r.drawGrid(dl, area, scene, xf, st);
  CHECK(dl->VtxBuffer.Size - before < 4000);  // a quad, a polyline and two markers
  const std::vector<uint8_t>& px = gl.endFrame(st.theme.background);
  auto at = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * 256 + static_cast<size_t>(x)) * 4;
    return IM_COL32(px[i], px[i + 1], px[i + 2], px[i + 3]);
  };
  CHECK(at(60, 200) == st.theme.blockedCell);
  CHECK(at(200, 200) == st.theme.freeCell);
  CHECK(r.cellColors()[static_cast<size_t>(world.index(600, 11))] != st.theme.freeCell);  // searched near the start
}

TEST_CASE("setFonts takes the sizes before the font atlas is built", "[render]") {
  ImFontAtlas atlas;
  const Fonts f = addFonts(atlas, 17.0f);
  REQUIRE(f.fromTtf);
  DrawStyle st;
  st.setFonts(f);
  CHECK(st.uiFontSize == 17.0f);  // not ImFont::FontSize, which is 0 until the atlas is built
  CHECK(st.uiFont == f.ui);
  CHECK(st.cellFont == f.cell);
  REQUIRE(st.cellFontSizes.size() >= 3);
  atlas.Build();
  for (size_t i = 1; i < st.cellFontSizes.size(); ++i)
    CHECK(st.cellFontSizes[i - 1]->FontSize < st.cellFontSizes[i]->FontSize);
}
