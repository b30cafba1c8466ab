// No frame aborts or draws garbage past ImGui's 16-bit vertex indices: a
// 1024x1024 fully expanded run with numbers, drawn at every zoom step, a
// 100,000-cell trail, and `replan-cli render` of 80,400-cell and 2 x 8,448-cell
// paths on serpentine maps. Every draw command must address vertices its own
// VtxOffset can reach (render::renderDrawData splits lists past 65,536).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "offscreen.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "run_cli.h"
#include "replan/render/draw.h"

using namespace replan;
using namespace replan::render;

namespace {

struct MeshStats {
  size_t lists = 0, largestList = 0, commands = 0, splits = 0;
  bool indicesInRange = true;
};

// What ImGui::Render() produced for the last frame.
MeshStats inspectDrawData() {
  MeshStats s;
  const ImDrawData* d = ImGui::GetDrawData();
  REQUIRE(d);
  for (int n = 0; n < d->CmdListsCount; ++n) {
    const ImDrawList* list = d->CmdLists[n];
    ++s.lists;
    s.largestList = std::max(s.largestList, static_cast<size_t>(list->VtxBuffer.Size));
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) continue;
      ++s.commands;
      if (cmd.VtxOffset > 0) ++s.splits;
      for (unsigned k = cmd.IdxOffset; k < cmd.IdxOffset + cmd.ElemCount; ++k) {
        const unsigned at = cmd.VtxOffset + list->IdxBuffer[static_cast<int>(k)];
        if (at >= static_cast<unsigned>(list->VtxBuffer.Size)) s.indicesInRange = false;
      }
    }
  }
  return s;
}

ImU32 pixelAt(const std::vector<uint8_t>& px, int width, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  return IM_COL32(px[i], px[i + 1], px[i + 2], 255);
}

}  // namespace

TEST_CASE("large meshes: a 1024x1024 expanded run with numbers at every zoom step stays in index range",
          "[render][large]") {
  Grid grid(1024, 1024, Connectivity::Four);
  auto planner = makePlanner("dijkstra");
  planner->reset(Problem{&grid, {0, 0}, {1023, 1023}, {}});
  while (planner->step() == Status::Searching) {
  }
  REQUIRE(planner->status() == Status::Found);
  const std::vector<Cell> path = planner->path();
  REQUIRE(path.size() == 2047);

  GridScene scene;
  scene.world = &grid;
  scene.planner = planner.get();
  scene.start = Point{0, 0};
  scene.goal = Point{1023, 1023};
  scene.plan = path;
  scene.trail = path;
  scene.title = "Dijkstra";

  constexpr int kW = 1920, kH = 1080;
  headless::OffscreenContext gl(kW, kH);
  DrawStyle style;
  style.setFonts(gl.fonts());
  GridRenderer renderer;
  size_t largest = 0, splitFrames = 0;
  // The GUI's wheel: x1.15 per step from the fitted view to the 256x limit, centred on the middle.
  for (int k = 0; k <= 40; ++k) {
    ViewState view;
    view.zoom = std::min(256.0f, std::pow(1.15f, static_cast<float>(k)));
    ImDrawList* dl = gl.beginFrame();
    drawPane(dl, {{0, 0}, {static_cast<float>(kW), static_cast<float>(kH)}}, scene, view, renderer, style);
    const std::vector<uint8_t>& px = gl.endFrame(style.theme.background);
    const MeshStats s = inspectDrawData();
    INFO("zoom step " << k << ": " << s.largestList << " vertices in the largest list, " << s.splits << " splits");
    CHECK(s.indicesInRange);
    largest = std::max(largest, s.largestList);
    if (s.splits > 0) ++splitFrames;
    // The frame is drawn: the middle of the grid shows a closed cell or its numbers, not the background.
    CHECK(pixelAt(px, kW, kW / 2, kH / 2) != style.theme.background);
  }
  // The test reaches the case it is about: numbers past one list's 65,536 vertices.
  CHECK(largest > 65536);
  CHECK(splitFrames > 0);
}

TEST_CASE("large meshes: a 100,000-cell trail and plan draw whole, to their last cell", "[render][large]") {
  // A serpentine walk over a 400x250 empty grid: every row, alternating direction.
  Grid grid(400, 250, Connectivity::Four);
  std::vector<Cell> walk;
  for (int y = 0; y < grid.height(); ++y)
    for (int i = 0; i < grid.width(); ++i) walk.push_back(grid.index(y % 2 == 0 ? i : grid.width() - 1 - i, y));
  REQUIRE(walk.size() == 100000);
  GridScene scene;
  scene.world = &grid;
  scene.trail = walk;
  scene.plan = std::span<const Cell>(walk).subspan(walk.size() / 2);
  scene.start = Point{0, 0};
  scene.goal = grid.point(walk.back());

  constexpr int kW = 1600, kH = 1000;
  headless::OffscreenContext gl(kW, kH);
  DrawStyle style;
  style.setFonts(gl.fonts());
  GridRenderer renderer;
  ImDrawList* dl = gl.beginFrame();
  const PaneResult r = drawPane(dl, {{0, 0}, {static_cast<float>(kW), static_cast<float>(kH)}}, scene, {}, renderer, style);
  const std::vector<uint8_t>& px = gl.endFrame(style.theme.background);
  const MeshStats s = inspectDrawData();
  CHECK(s.indicesInRange);
  CHECK(s.largestList > 65536);
  // The plan's colour on the last rows (drawn by the last pieces of the polyline).
  const ImVec2 nearEnd = r.transform.cellCenter({grid.width() / 2, grid.height() - 3});
  CHECK(pixelAt(px, kW, static_cast<int>(nearEnd.x), static_cast<int>(nearEnd.y)) == (style.theme.path | IM_COL32_A_MASK));
}

namespace {

// Even rows open, odd rows walls with one gap at alternating ends: the only
// path from (0,0) to the last row walks every open row.
Grid serpentine(int n) {
  Grid g(n, n, Connectivity::Eight);
  for (int y = 1; y < n; y += 2)
    for (int x = 0; x < n; ++x) g.setBlocked({x, y}, x != ((y / 2) % 2 == 0 ? n - 1 : 0));
  return g;
}

}  // namespace

TEST_CASE("large meshes: replan-cli render exports long plans and trails (serpentine maps)", "[render][large][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = cli_test::scratch() / "serpentine";
  fs::create_directories(dir);
  struct Case {
    int n;
    const char* planners;
    int panes;
  };
  for (const Case c : {Case{401, "astar", 1}, Case{129, "astar,dijkstra", 2}}) {
    const fs::path map = dir / ("serp" + std::to_string(c.n) + ".map");
    saveMap(map.string(), serpentine(c.n));
    const fs::path out = dir / ("frames" + std::to_string(c.n));
    const cli_test::Run r =
        cli_test::cli({"render", "--map", map.string(), "--start", "0,0", "--goal", "0," + std::to_string(c.n - 1),
                       "--planner", c.planners, "--known", "--max-frames", "3", "--out", out.string()});
    INFO(r.err);
    REQUIRE(r.code == 0);
    const long long rows = (c.n + 1) / 2;  // open rows; each but the last is walked across, then 2 steps down
    const long long cells = (rows - 1) * (c.n + 1);
    CHECK(r.err.find("reached, " + std::to_string(cells) + " moves") != std::string::npos);
    CHECK(fs::exists(out / "frame_00002.png"));
  }
}
