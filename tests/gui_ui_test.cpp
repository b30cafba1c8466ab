// The real UI (replan_ui) under OSMesa, driven by synthetic mouse and key
// input frame by frame.
#include <catch2/catch.hpp>
#include <imgui_internal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "gui_harness.h"
#include "png.h"
#include "replan/registry.h"
#include "replan/render/theme.h"

using namespace replan;
using gui_test::Harness;
using gui_test::emptyGrid;
namespace key = replan::ui::key;
namespace fs = std::filesystem;

namespace {

// A 20x12 empty map, start (1,5), goal (18,5): `planner` runs `moves` agent moves (M key).
const Navigator* runFewMoves(Harness& h, const std::string& planner, bool knownWorld, uint64_t moves) {
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setPanePlanner(0, planner);
  h.app().setKnownWorld(knownWorld);
  h.moveTo(h.cellCenter({0, 0}));
  for (uint64_t i = 0; i < moves; ++i) h.key('M');
  const Navigator* nav = h.app().pane(0).navigator();
  REQUIRE(nav);
  REQUIRE(nav->moves() == moves);
  return nav;
}

int blockedIn(const Grid& g, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) n += g.blocked(x, y);
  return n;
}

fs::path outputDir() {
  fs::create_directories(REPLAN_TEST_OUTPUT_DIR);
  return REPLAN_TEST_OUTPUT_DIR;
}

}  // namespace

TEST_CASE("a left drag paints the cells under the pointer, undo and redo restore them") {
  Harness h;
  emptyGrid(h, 20, 12, {0, 0}, {19, 11});
  h.drag({3, 5}, {8, 5});
  const Grid& g = h.app().document().grid;
  for (int x = 3; x <= 8; ++x) REQUIRE(g.blocked(x, 5));
  REQUIRE(g.blockedCount() == 6);
  REQUIRE(h.app().document().dirty);

  h.key('Z', true);  // Ctrl+Z
  REQUIRE(h.app().document().grid.blockedCount() == 0);
  h.key('Y', true);  // Ctrl+Y
  REQUIRE(h.app().document().grid.blockedCount() == 6);
  h.key('Z', true);
  h.key('Z', true, true);  // Ctrl+Shift+Z redoes too
  REQUIRE(h.app().document().grid.blockedCount() == 6);
  REQUIRE(h.app().document().grid.blocked(8, 5));
}

TEST_CASE("a right drag erases, the brush paints squares, start and goal are never painted over") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 1}, {18, 10});
  h.app().setBrush(3);
  h.drag({5, 5}, {5, 5});
  REQUIRE(blockedIn(h.app().document().grid, 4, 4, 6, 6) == 9);
  REQUIRE(h.app().document().grid.blockedCount() == 9);
  h.drag({4, 5}, {6, 5}, 1);  // right button, brush 3: erases rows 4..6
  REQUIRE(h.app().document().grid.blockedCount() == 0);

  h.app().setBrush(1);
  h.drag({0, 1}, {3, 1});  // passes over the start at (1,1)
  REQUIRE(!h.app().document().grid.blocked(1, 1));
  REQUIRE(h.app().document().grid.blocked(0, 1));
  REQUIRE(h.app().document().grid.blocked(2, 1));
}

TEST_CASE("dragging the goal moves it, and undo moves it back") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 1}, {18, 10});
  h.drag({18, 10}, {12, 4});
  REQUIRE(h.app().document().goal == Point{12, 4});
  REQUIRE(h.app().document().grid.blockedCount() == 0);  // a move, not a stroke
  h.key('Z', true);
  REQUIRE(h.app().document().goal == Point{18, 10});
}

TEST_CASE("dragging the goal mid-run: the agent keeps its place and knowledge and heads for the new goal") {
  Harness h;
  const Navigator* nav = runFewMoves(h, "forward-astar", false, 3);
  const Point agent = nav->agent();
  const size_t trail = nav->trail().size();
  const uint64_t searches = h.app().pane(0).result().searches;

  h.drag({18, 5}, {10, 10});
  REQUIRE(h.app().document().goal == Point{10, 10});
  REQUIRE(h.app().pane(0).navigator() == nav);  // the same run, not a new one
  REQUIRE(nav->goal() == Point{10, 10});
  REQUIRE(nav->agent() == agent);
  REQUIRE(nav->trail().size() == trail);
  REQUIRE(nav->moves() == 3);
  REQUIRE(h.app().pane(0).result().searches == searches + 1);

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(nav->phase() == NavPhase::Reached);
  REQUIRE(nav->agent() == Point{10, 10});

  h.key('Z', true);  // undo: the goal goes back, the finished run continues toward it
  REQUIRE(h.app().document().goal == Point{18, 5});
  REQUIRE(nav->goal() == Point{18, 5});
  REQUIRE(!nav->done());
  h.key(key::End);
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(nav->phase() == NavPhase::Reached);
  REQUIRE(nav->agent() == Point{18, 5});
}

TEST_CASE("dragging the start mid-run puts the agent there, D* Lite repairs keeping its search") {
  Harness h;
  const Navigator* nav = runFewMoves(h, "dstar-lite", true, 2);
  const uint64_t searches = h.app().pane(0).result().searches;
  const uint64_t expanded = h.app().pane(0).result().expanded;

  h.drag({1, 5}, {4, 10});
  REQUIRE(h.app().document().start == Point{4, 10});
  REQUIRE(h.app().pane(0).navigator() == nav);
  REQUIRE(nav->agent() == Point{4, 10});
  REQUIRE(nav->start() == Point{4, 10});
  REQUIRE(nav->trail().size() == 1);  // a new trajectory from the new start
  REQUIRE(nav->moves() == 0);
  REQUIRE(h.app().pane(0).result().searches == searches + 1);
  REQUIRE(h.app().pane(0).result().expanded >= expanded);  // cumulative
  const auto& log = h.app().pane(0).log();
  REQUIRE(std::any_of(log.begin(), log.end(), [](const std::string& l) { return l.find("repairs") != std::string::npos; }));

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(nav->phase() == NavPhase::Reached);
  REQUIRE(h.app().pane(0).result().cost == Approx(14 + 5 * (std::sqrt(2.0) - 1)));  // octile (4,10) -> (18,5): no detour
}

TEST_CASE("the wheel zooms around the cursor, F fits the grid again") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 1}, {18, 10});
  const ImVec2 at = h.cellCenter({14, 3});
  h.moveTo(at);
  h.wheel(3.0f);
  h.frame();
  REQUIRE(h.app().view().zoom > 1.5f);
  REQUIRE(h.app().paneTransform(0).screenToCell(at) == Point{14, 3});
  h.key('F');
  REQUIRE(h.app().view().zoom == 1.0f);
}

TEST_CASE("Space starts and pauses a run, N steps one expansion, R resets") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.moveTo(h.cellCenter({10, 10}));
  REQUIRE(!h.app().playing());
  h.key(key::Space);
  REQUIRE(h.app().playing());
  REQUIRE(h.app().pane(0).active());
  h.key(key::Space);
  REQUIRE(!h.app().playing());

  const uint64_t before = h.app().pane(0).result().expanded;
  h.key('N');
  REQUIRE(h.app().pane(0).result().expanded == before + 1);
  h.key(key::Right);
  REQUIRE(h.app().pane(0).result().expanded == before + 2);
  REQUIRE(!h.app().pane(0).log().empty());

  h.app().setSpeed(1e6f);
  h.key(key::End);  // run to the end, spread over frames
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(h.app().pane(0).navigator()->phase() == NavPhase::Reached);
  REQUIRE(h.app().pane(0).result().cost == Approx(17.0));

  h.key('R');
  REQUIRE(!h.app().pane(0).active());
}

TEST_CASE("painting on the plan mid-run: known world repairs at once (D* Lite)") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setPanePlanner(0, "dstar-lite");
  h.app().setKnownWorld(true);
  h.app().settings().showNumbers = false;
  h.moveTo(h.cellCenter({0, 0}));
  h.key('M');  // first search, then one move
  const Navigator* nav = h.app().pane(0).navigator();
  REQUIRE(nav);
  REQUIRE(nav->moves() == 1);
  const uint64_t searches = h.app().pane(0).result().searches;
  const std::vector<Cell> plan = nav->plan();
  const Cell onPlan = h.app().document().grid.index(10, 5);
  REQUIRE(std::find(plan.begin(), plan.end(), onPlan) != plan.end());

  h.drag({10, 2}, {10, 8});  // a wall across the plan
  REQUIRE(nav->trueWorld().blocked(10, 5));
  REQUIRE(nav->belief().blocked(10, 5));                   // known world: told at once
  REQUIRE(h.app().pane(0).result().searches > searches);  // the repair counts as a search
  REQUIRE(h.app().pane(0).lastStep() == StepKind::WorldChanged);

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(nav->phase() == NavPhase::Reached);
  for (Cell c : nav->trail()) REQUIRE(!nav->trueWorld().blocked(c));
  REQUIRE(h.app().pane(0).result().cost > 17.0);  // the detour

  // Snapshot of the result: the panes as exported, written next to the build.
  const std::string shot = h.app().screenshot((outputDir() / "gui_dstar_repair.png").string());
  REQUIRE(!shot.empty());
  int w = 0, hh = 0;
  const std::vector<uint8_t> rgba = headless::readPng(shot, w, hh);
  REQUIRE(w > 100);
  REQUIRE(hh > 100);
  // Not a blank image: the exported frame has many colours.
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 3 < rgba.size(); i += 4 * 97) colours.insert(rgba[i] | rgba[i + 1] << 8 | rgba[i + 2] << 16);
  REQUIRE(colours.size() > 5);
  // On screen the painted wall is drawn in the theme's blocked colour.
  const render::Theme theme = render::Theme::dark();
  const ImVec2 wall = h.app().paneTransform(0).cellMin({10, 3});
  REQUIRE(h.pixel(ImVec2(wall.x + 3, wall.y + 3)) == theme.blockedCell);
  const ImVec2 free = h.app().paneTransform(0).cellMin({19, 0});
  REQUIRE(h.pixel(ImVec2(free.x + 3, free.y + 3)) != theme.blockedCell);
}

TEST_CASE("painting mid-run in an unknown world changes the true world only, undo restores it") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setPanePlanner(0, "lpa");
  h.app().setKnownWorld(false);
  h.moveTo(h.cellCenter({0, 0}));
  h.key('M');
  const Navigator* nav = h.app().pane(0).navigator();
  REQUIRE(nav);
  const uint64_t searches = h.app().pane(0).result().searches;
  h.drag({12, 3}, {12, 7});
  REQUIRE(nav->trueWorld().blocked(12, 5));
  REQUIRE(!nav->belief().blocked(12, 5));                   // not sensed yet
  REQUIRE(h.app().pane(0).result().searches == searches);  // nothing to repair yet
  h.key('Z', true);
  REQUIRE(!nav->trueWorld().blocked(12, 5));
  REQUIRE(h.app().document().grid.blockedCount() == 0);
  h.key('Y', true);
  REQUIRE(nav->trueWorld().blocked(12, 5));

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 200 && h.app().playing(); ++i) h.frame();
  REQUIRE(nav->phase() == NavPhase::Reached);
  REQUIRE(nav->belief().blocked(12, 5));  // sensed on the way
  REQUIRE(h.app().pane(0).result().searches > searches);
}

TEST_CASE("compare mode steps all panes together and paints the world of all") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.moveTo(h.cellCenter({0, 0}));
  h.key('C');
  REQUIRE(h.app().paneCount() == 2);
  h.app().setPaneCount(3);
  h.app().setPanePlanner(0, "astar");
  h.app().setPanePlanner(1, "dstar-lite");
  h.app().setPanePlanner(2, "bfs");
  h.frames(2);
  h.key('N');  // starts the runs
  for (int i = 0; i < 5; ++i) h.key('N');
  for (int i = 0; i < 3; ++i) REQUIRE(h.app().pane(i).result().expanded == 5);

  // A wall painted in the second pane reaches every pane's world.
  h.drag({14, 2}, {14, 8}, 0, 1);
  for (int i = 0; i < 3; ++i) REQUIRE(h.app().pane(i).navigator()->trueWorld().blocked(14, 5));

  h.app().setGranularity(ui::Granularity::Move);
  h.key('M');
  for (int i = 0; i < 3; ++i) REQUIRE(h.app().pane(i).result().moves == 1);

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 300 && h.app().playing(); ++i) h.frame();
  for (int i = 0; i < 3; ++i) REQUIRE(h.app().pane(i).navigator()->phase() == NavPhase::Reached);
  h.frame();
  REQUIRE(h.app().summaryVisible());
  // All three are optimal in a known world: the same trajectory cost.
  REQUIRE(h.app().pane(0).result().cost == Approx(h.app().pane(1).result().cost));
  REQUIRE(h.app().pane(0).result().cost == Approx(h.app().pane(2).result().cost).epsilon(0.3));
  const std::string shot = h.app().screenshot((outputDir() / "gui_compare.png").string());
  REQUIRE(!shot.empty());
}

TEST_CASE("hovering a cell shows a tooltip with its values") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.moveTo(h.cellCenter({0, 0}));
  for (int i = 0; i < 4; ++i) h.key('N');
  h.moveTo(h.cellCenter({2, 5}));
  h.frames(2);
  ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
  REQUIRE(tip);
  REQUIRE(tip->Active);
}

TEST_CASE("on a 4-connected grid a planner that needs 8 moves does not run: an error in the pane, no crash") {
  Harness h;
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    emptyGrid(h, 12, 8, {1, 1}, {10, 6}, Connectivity::Four);
    h.app().setPanePlanner(0, info.id);  // as settings or --planner would, past the disabled combo entry
    h.moveTo(h.cellCenter({0, 7}));
    h.key(key::Space);
    h.frames(3);
    if (info.supports(Connectivity::Four)) {
      CHECK(h.app().pane(0).active());
      CHECK_FALSE(h.app().pane(0).failed());
    } else {
      CHECK_FALSE(h.app().pane(0).active());
      CHECK_FALSE(h.app().playing());
      CHECK(h.app().paneScene(0).status == "error: needs 8-connected grids (set Moves to 8)");
      CHECK_THAT(h.app().message(), Catch::Contains("cannot start " + info.name + ": needs 8-connected grids"));
      h.app().setConnectivity(Connectivity::Eight);  // the remedy the message names
      h.key(key::Space);
      h.frames(2);
      CHECK(h.app().pane(0).active());
      CHECK_FALSE(h.app().pane(0).failed());
    }
    h.key('R');
  }
}

TEST_CASE("recording writes one PNG per step into the chosen folder") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  const fs::path dir = outputDir() / "record";
  fs::remove_all(dir);
  h.app().startRecording(dir.string());
  REQUIRE(h.app().recording());
  h.moveTo(h.cellCenter({0, 0}));
  h.key('N');  // starts the run: one frame
  h.key('N');
  h.key('N');
  h.app().stopRecording();
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  REQUIRE(n == h.app().framesRecorded());
  REQUIRE(n >= 3);
  int w = 0, hh = 0;
  const std::vector<uint8_t> first = headless::readPng((dir / "frame_00000.png").string(), w, hh);
  REQUIRE(w >= 64);
  REQUIRE(first.size() == static_cast<size_t>(w) * hh * 4);
}

TEST_CASE("a map saved and opened again keeps its walls, start and goal") {
  Harness h;
  emptyGrid(h, 20, 12, {2, 3}, {17, 9});
  h.drag({6, 1}, {6, 10});
  const fs::path file = outputDir() / "saved.map";
  fs::remove(file);
  REQUIRE(h.app().saveFile(file.string()));
  REQUIRE(!h.app().document().dirty);
  REQUIRE(fs::exists(ui::sidecarPath(file.string())));
  const Grid saved = h.app().document().grid;
  h.app().newGrid({GeneratorKind::DepthFirst, 31, 21, 7});
  REQUIRE(h.app().openFile(file.string()));
  REQUIRE(h.app().document().grid == saved);
  REQUIRE(h.app().document().start == Point{2, 3});
  REQUIRE(h.app().document().goal == Point{17, 9});
  REQUIRE(!h.app().openFile((outputDir() / "missing.map").string()));
  REQUIRE(h.app().document().grid == saved);  // a failed open keeps the map
}

TEST_CASE("new grids from generators are undoable and place start and goal on free cells") {
  Harness h;
  const Grid before = h.app().document().grid;
  h.app().newGrid({GeneratorKind::RecursiveDivision, 41, 31, 42});
  const ui::Document& d = h.app().document();
  REQUIRE(d.grid.width() == 41);
  REQUIRE(!d.grid.blocked(d.start));
  REQUIRE(!d.grid.blocked(d.goal));
  h.key('Z', true);
  REQUIRE(h.app().document().grid == before);
}

TEST_CASE("a 1024x1024 grid draws and a long run is spread over frames") {
  Harness h;
  h.app().newGrid({GeneratorKind::Random, 1024, 1024, 3, 0.2});
  h.app().setPanePlanner(0, "dijkstra");
  h.app().setSpeed(1e6f);
  h.frame();
  const auto t0 = std::chrono::steady_clock::now();
  h.key(key::Space);
  int frames = 2;
  while (h.app().playing() && frames < 2000) {
    h.frame();
    ++frames;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "1024x1024 Dijkstra run: %d frames, %.1f ms per frame (OSMesa, drawing included)\n", frames,
               ms / frames);
  REQUIRE(frames > 3);  // not all in one frame: the UI kept drawing
  REQUIRE(h.app().pane(0).done());
}

TEST_CASE("settings persist between runs, unsaved changes are autosaved on quit and offered on the next start") {
  const fs::path config = outputDir() / "persist-config";
  fs::remove_all(config);
  Grid painted;
  {
    Harness h(1280, 800, config.string());
    emptyGrid(h, 20, 12, {1, 1}, {18, 10});
    h.drag({4, 4}, {9, 4});
    h.app().setSpeed(123.0f);
    h.key('T');  // light theme
    painted = h.app().document().grid;
    REQUIRE(h.app().document().dirty);
  }  // the app shuts down: settings + autosave
  REQUIRE(fs::exists(config / "settings.ini"));
  REQUIRE(fs::exists(config / "autosave.map"));
  {
    Harness h(1280, 800, config.string());
    REQUIRE(h.app().settings().speed == Approx(123.0f));
    REQUIRE(h.app().settings().theme == "light");
    REQUIRE(h.app().autosaveOffered());
    ImGuiWindow* popup = ImGui::FindWindowByName("Restore unsaved map?");
    REQUIRE(popup);
    REQUIRE(popup->Active);
    h.app().answerAutosave(true);
    h.frame();
    REQUIRE(h.app().document().grid == painted);
    REQUIRE(h.app().document().start == Point{1, 1});
    REQUIRE(h.app().document().dirty);
    REQUIRE(fs::exists(config / "autosave.map"));  // kept until the map is saved or discarded (a crash loses nothing)
    REQUIRE(h.app().saveFile((config / "kept.map").string()));
    REQUIRE(!fs::exists(config / "autosave.map"));  // saved: not offered again
  }
  {
    Harness h(1280, 800, config.string());
    REQUIRE(!h.app().autosaveOffered());  // saved before quitting: nothing to restore
    REQUIRE(h.app().settings().recentFiles.front() == (config / "kept.map").string());
  }
}

TEST_CASE("Ctrl+O opens the file dialog and Escape closes it, Ctrl+N makes a new grid from the dialog") {
  Harness h;
  h.moveTo(ImVec2(600, 400));
  h.key('O', true);
  ImGuiWindow* open = ImGui::FindWindowByName("Open map");
  REQUIRE(open);
  REQUIRE(open->Active);
  const uint64_t before = h.app().document().history.undoCount();
  h.key('N');  // shortcuts are off while a dialog is open
  REQUIRE(!h.app().pane(0).active());
  h.key(key::Escape);
  h.frame();
  REQUIRE(!ImGui::FindWindowByName("Open map")->Active);

  h.key('N', true);
  ImGuiWindow* dialog = ImGui::FindWindowByName("New grid");
  REQUIRE(dialog);
  REQUIRE(dialog->Active);
  h.key(key::Enter);
  h.frame();
  REQUIRE(!ImGui::FindWindowByName("New grid")->Active);
  REQUIRE(h.app().document().history.undoCount() == before + 1);
}

// --- the keyboard: menus, the key table, the planner / speed / world keys ---------------

namespace {

bool anyPopupOpen() { return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel); }

// Clicks "File" in the main menu bar; its menu is open afterwards.
void openFileMenu(Harness& h) {
  h.moveTo(ImVec2(20, ImGui::GetFrameHeight() * 0.5f));
  h.press(0);
  h.release(0);
  h.frame();
  REQUIRE(anyPopupOpen());
  ImGuiWindow* menu = ImGui::FindWindowByName("##Menu_00");
  REQUIRE(menu);
  REQUIRE(menu->Active);
}

const std::string& plannerOf(Harness& h, int pane = 0) { return h.app().pane(pane).config().plannerId; }

// The planners PageDown visits from the first, in order, on a grid of connectivity c.
std::vector<std::string> cycleOrder(Connectivity c) {
  std::vector<std::string> ids;
  for (const PlannerKind kind : {PlannerKind::Static, PlannerKind::Dynamic})  // the planner menu's groups
    for (const PlannerInfo& info : plannerRegistry())
      if (info.kind == kind && info.supports(c)) ids.push_back(info.id);
  return ids;
}

}  // namespace

TEST_CASE("Esc closes an open menu, any other key closes it and acts") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  openFileMenu(h);
  h.key(key::Escape);
  REQUIRE(!anyPopupOpen());
  REQUIRE(!ImGui::FindWindowByName("##Menu_00")->Active);
  h.frames(2);
  REQUIRE(!anyPopupOpen());  // hovering the menu bar does not open it again

  openFileMenu(h);
  h.key('N');  // step: the menu closes and the run starts
  REQUIRE(!anyPopupOpen());
  REQUIRE(h.app().pane(0).active());

  openFileMenu(h);
  h.key(key::Space);  // acts on release, also when pressed in a menu
  REQUIRE(!anyPopupOpen());
  REQUIRE(h.app().playing());
  h.key(key::Space);
  REQUIRE(!h.app().playing());

  // Esc closes what is open first: the menu, then the Help window, and only then stops a recording.
  const fs::path dir = outputDir() / "record-esc";
  fs::remove_all(dir);
  h.app().startRecording(dir.string());
  h.key(key::F1);
  REQUIRE(h.app().helpVisible());
  openFileMenu(h);
  h.key(key::Escape);
  REQUIRE(!anyPopupOpen());
  REQUIRE(h.app().helpVisible());
  REQUIRE(h.app().recording());
  h.key(key::Escape);
  REQUIRE(!h.app().helpVisible());
  REQUIRE(h.app().recording());
  h.key(key::Escape);
  REQUIRE(!h.app().recording());
}

TEST_CASE("Ctrl+Q while a menu is open quits, or asks first when there are unsaved changes") {
  {
    Harness h;
    openFileMenu(h);
    h.key('Q', true);
    REQUIRE(h.app().wantsQuit());
    REQUIRE(!anyPopupOpen());
  }
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.drag({5, 2}, {5, 8});
  REQUIRE(h.app().document().dirty);
  openFileMenu(h);
  h.key('Q', true);
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(h.app().unsavedPromptOpen());
  ImGuiWindow* prompt = ImGui::FindWindowByName("Unsaved changes");
  REQUIRE(prompt);
  REQUIRE(prompt->Active);
  REQUIRE(ImGui::FindWindowByName("##Menu_00")->Active == false);
  const bool known = h.app().pane(0).config().knownWorld;
  h.key('K');  // the prompt is modal: keys behind it do nothing
  REQUIRE(h.app().pane(0).config().knownWorld == known);
  h.key(key::Escape);  // = Cancel, never Discard
  REQUIRE(!h.app().unsavedPromptOpen());
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(h.app().document().dirty);
  REQUIRE(h.app().document().grid.blockedCount() == 7);
}

TEST_CASE("PageDown / PageUp cycle the selected pane's planner, wrapping, skipping what the grid cannot run") {
  Harness h;
  for (const Connectivity c : {Connectivity::Four, Connectivity::Eight}) {
    emptyGrid(h, 20, 12, {1, 5}, {18, 5}, c);
    const std::vector<std::string> order = cycleOrder(c);
    INFO("connectivity " << static_cast<int>(c) << ", " << order.size() << " planners");
    REQUIRE(order.size() >= 2);
    h.app().setPanePlanner(0, order.front());
    h.frame();
    for (size_t k = 1; k <= order.size(); ++k) {
      h.key(key::PageDown);
      REQUIRE(plannerOf(h) == order[k % order.size()]);  // the last press wraps to the first
    }
    for (size_t k = 1; k <= order.size(); ++k) {
      h.key(key::PageUp);
      REQUIRE(plannerOf(h) == order[(order.size() * 2 - k) % order.size()]);
    }
    if (c == Connectivity::Eight) REQUIRE(order.size() == plannerRegistry().size());
  }
  // The 4-connected walk above skipped something only if some planner needs 8 moves.
  REQUIRE(cycleOrder(Connectivity::Four).size() < plannerRegistry().size());

  // Mid-run the run is reset; a menu that is open closes first.
  const std::vector<std::string> order = cycleOrder(Connectivity::Eight);
  h.app().setPanePlanner(0, order[0]);
  h.key('N');
  REQUIRE(h.app().pane(0).active());
  openFileMenu(h);
  h.key(key::PageDown);
  REQUIRE(!anyPopupOpen());
  REQUIRE(plannerOf(h) == order[1]);
  REQUIRE(!h.app().pane(0).active());

  // In compare mode the key changes the selected pane only.
  h.app().setPaneCount(2);
  h.frames(2);
  const std::string first = plannerOf(h, 0), second = plannerOf(h, 1);
  h.moveToCell({10, 10}, 1);
  h.press(2);  // a middle click selects the pane without painting
  h.release(2);
  REQUIRE(h.app().selectedPane() == 1);
  h.key(key::PageUp);
  REQUIRE(plannerOf(h, 0) == first);
  REQUIRE(plannerOf(h, 1) != second);
  const auto at = std::find(order.begin(), order.end(), second);
  REQUIRE(at != order.end());
  REQUIRE(plannerOf(h, 1) == (at == order.begin() ? order.back() : *(at - 1)));
}

TEST_CASE("the period and comma keys double and halve the speed within the slider's range") {
  Harness h;
  h.app().setSpeed(20.0f);
  h.key(key::Period);
  REQUIRE(h.app().settings().speed == Approx(40.0f));
  h.key(key::Comma);
  h.key(key::Comma);
  REQUIRE(h.app().settings().speed == Approx(10.0f));
  REQUIRE_THAT(h.app().message(), Catch::Contains("10 steps/s"));
  h.app().setSpeed(ui::App::kMaxSpeed);
  h.key(key::Period);
  REQUIRE(h.app().settings().speed == Approx(ui::App::kMaxSpeed));
  h.app().setSpeed(1.5f);
  h.key(key::Comma);
  REQUIRE(h.app().settings().speed == Approx(ui::App::kMinSpeed));
  openFileMenu(h);
  h.key(key::Period);
  REQUIRE(!anyPopupOpen());
  REQUIRE(h.app().settings().speed == Approx(2.0f));
}

TEST_CASE("K switches every pane between the known and the unknown world") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setKnownWorld(true);
  h.app().setPaneCount(2);
  h.frames(2);
  h.key('K');
  for (int i = 0; i < 2; ++i) REQUIRE(!h.app().pane(i).config().knownWorld);
  REQUIRE(!h.app().settings().knownWorld);
  REQUIRE_THAT(h.app().message(), Catch::Contains("unknown world"));
  h.key('N');
  REQUIRE(h.app().pane(0).active());
  REQUIRE(!h.app().pane(0).navigator()->options().knownWorld);
  openFileMenu(h);
  h.key('K');
  REQUIRE(!anyPopupOpen());
  for (int i = 0; i < 2; ++i) REQUIRE(h.app().pane(i).config().knownWorld);
  REQUIRE(h.app().settings().knownWorld);
}

TEST_CASE("F1's help lists every binding of the key table the dispatcher reads, and the mouse") {
  using ui::kKeyBindings;
  // Every command has a key, and no key is bound twice.
  for (int c = 0; c <= static_cast<int>(ui::Command::Cancel); ++c)
    REQUIRE_NOTHROW(ui::bindingOf(static_cast<ui::Command>(c)));
  std::set<std::pair<int, int>> chords;
  for (const ui::KeyBinding& b : kKeyBindings)
    for (const ui::Chord& c : b.chords)
      if (c.key) REQUIRE(chords.insert({c.key, static_cast<int>(c.mods)}).second);

  Harness h;
  REQUIRE(h.app().helpDrawn().empty());
  h.key(key::F1);
  REQUIRE(h.app().helpVisible());
  ImGuiWindow* help = ImGui::FindWindowByName("Help");
  REQUIRE(help);
  REQUIRE(help->Active);
  const std::vector<ui::HelpRow>& rows = h.app().helpDrawn();
  REQUIRE(rows.size() == std::size(kKeyBindings) + std::size(ui::kMouseHints));
  for (const ui::KeyBinding& b : kKeyBindings) {
    INFO(b.action);
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const ui::HelpRow& r) { return r.action == b.action; });
    REQUIRE(row != rows.end());
    for (const ui::Chord& c : b.chords)
      if (c.key) REQUIRE_THAT(row->keys, Catch::Contains(ui::chordText(c)));
  }
  for (const ui::MouseHint& m : ui::kMouseHints)
    REQUIRE(std::any_of(rows.begin(), rows.end(), [&](const ui::HelpRow& r) { return r.keys == m.input; }));
  // The new keys are named as a keyboard shows them.
  REQUIRE(ui::shortcutText(ui::Command::NextPlanner) == std::string("PageDown"));
  REQUIRE(ui::shortcutText(ui::Command::Faster) == std::string(". (period)"));
  REQUIRE(ui::shortcutText(ui::Command::Redo) == std::string("Ctrl+Y or Ctrl+Shift+Z"));
  h.key(key::F1);
  REQUIRE(!h.app().helpVisible());
  h.frame();
  REQUIRE(h.app().helpDrawn().empty());
}

TEST_CASE("a text field keeps its keys, Ctrl+Q still reaches the app from it") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setPanePlanner(0, "wastar");  // a planner with a parameter: a number field under the planner combo
  h.frames(2);
  h.moveTo(ImVec2(40, 110));
  h.press(0);
  h.release(0);
  h.frame();
  REQUIRE(ImGui::GetIO().WantTextInput);  // the click landed in the weight's text field
  const bool known = h.app().pane(0).config().knownWorld;
  h.key('K');
  h.key('N');
  REQUIRE(h.app().pane(0).config().knownWorld == known);  // typed into the field, not run
  REQUIRE(!h.app().pane(0).active());
  REQUIRE(ImGui::GetIO().WantTextInput);
  h.key('Q', true);
  REQUIRE(h.app().unsavedPromptOpen());  // the new grid is unsaved: it asks first
}
