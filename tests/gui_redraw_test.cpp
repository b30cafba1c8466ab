// The GUI redraws a pane's cell colours only when its scene revision changes
// (session::GridScene::revision). These tests drive real runs, edits, undo and
// resets frame by frame and check after every frame that each pane shows
// exactly what a fresh renderer computes from the current state: a missed
// revision bump would leave stale colours and fail here.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "gui_harness.h"

using namespace replan;
using gui_test::Harness;
namespace key = replan::ui::key;

namespace {

int checkedFrames = 0;

void requirePanesFresh(Harness& h, const std::string& when) {
  ImDrawList dl(ImGui::GetDrawListSharedData());
  for (int i = 0; i < h.app().paneCount(); ++i) {
    session::GridScene scene = h.app().paneScene(i);
    scene.revision = 0;  // recolour everything
    dl._ResetForNewFrame();
    dl.PushClipRectFullScreen();
    dl.PushTextureID(ImGui::GetIO().Fonts->TexID);
    render::GridRenderer fresh;
    fresh.drawGrid(&dl, h.app().paneGridArea(i), scene, h.app().paneTransform(i), render::DrawStyle{});
    const bool same = fresh.cellColors() == h.app().paneRenderer(i).cellColors();
    fresh.releaseTexture();
    INFO(when << ", pane " << i << " (" << scene.title << ")");
    REQUIRE(same);
  }
  ++checkedFrames;
}

void framesChecked(Harness& h, int n, const std::string& when) {
  for (int i = 0; i < n; ++i) {
    h.frame();
    requirePanesFresh(h, when + ", frame " + std::to_string(i));
  }
}

void exercise(Harness& h, const std::vector<std::string>& planners, bool knownWorld) {
  h.app().newGrid({GeneratorKind::Random, 48, 32, 11, 0.22});
  h.app().setPaneCount(static_cast<int>(planners.size()));
  for (size_t i = 0; i < planners.size(); ++i) h.app().setPanePlanner(static_cast<int>(i), planners[i]);
  h.app().setKnownWorld(knownWorld);
  h.app().setSpeed(120.0f);  // a couple of steps per frame
  framesChecked(h, 2, "before the run");
  h.key(key::Space);
  requirePanesFresh(h, "after Space");
  framesChecked(h, 25, "playing");
  // Paint a wall across the middle while the run plays, then erase part of it.
  const Point a{10, 16}, b{38, 16};
  h.drag(a, b, 0);
  framesChecked(h, 10, "after painting mid-run");
  h.drag({20, 16}, {24, 16}, 1);
  framesChecked(h, 10, "after erasing mid-run");
  h.key('Z', true);
  requirePanesFresh(h, "after undo");
  framesChecked(h, 5, "after undo");
  h.key(key::Space);  // pause, then single steps
  for (int i = 0; i < 6; ++i) {
    h.key('N');
    requirePanesFresh(h, "after N");
  }
  h.drag({30, 8}, {36, 8}, 0);  // paint while paused
  framesChecked(h, 2, "after painting while paused");
  h.key('R');
  requirePanesFresh(h, "after reset");
  h.drag({5, 5}, {9, 9}, 0);  // an edit with no run
  framesChecked(h, 2, "editing without a run");
  h.key('Z', true);
  requirePanesFresh(h, "undo without a run");
  h.app().runToEnd();
  framesChecked(h, 60, "run to end");
}

}  // namespace

TEST_CASE("panes redraw exactly when their state changes: unknown world, D* Lite and LRTA*") {
  Harness h;
  checkedFrames = 0;
  exercise(h, {"dstar-lite", "lrta"}, false);
  REQUIRE(checkedFrames > 100);
}

TEST_CASE("panes redraw exactly when their state changes: known world, LPA*, A* and Dijkstra") {
  Harness h;
  checkedFrames = 0;
  exercise(h, {"lpa", "astar", "dijkstra"}, true);
  REQUIRE(checkedFrames > 100);
}

TEST_CASE("the editor redraws after opening a map and after new grids, and skips unchanged frames") {
  Harness h;
  h.app().newGrid({GeneratorKind::DepthFirst, 41, 31, 5});
  framesChecked(h, 2, "new maze");
  const uint64_t uploads = h.app().paneRenderer(0).uploads();
  framesChecked(h, 5, "idle");
  REQUIRE(h.app().paneRenderer(0).uploads() == uploads);  // nothing changed, nothing sent
  REQUIRE(h.app().openFile(std::string(REPLAN_ASSETS_DIR) + "/maps/demo.map"));
  framesChecked(h, 2, "opened demo.map");
  h.app().newGrid({GeneratorKind::Rooms, 50, 40, 8});
  framesChecked(h, 2, "rooms");
  h.key('Z', true);
  requirePanesFresh(h, "undo new grid");
}
