// Weighted terrain in the GUI: the terrain brush (H) paints and erases like
// walls with the same undo, also mid-run (the run's true world changes);
// cells, legend and tooltip show the costs; File > Terrain costs loads and
// edits the table; the map and its costs file are saved and opened together.
// Driven like gui_ui_test.
#include <catch2/catch.hpp>
#include <imgui_internal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gui_harness.h"
#include "scratch_files.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "replan/render/draw.h"
#include "replan/render/theme.h"

using namespace replan;
using gui_test::Harness;
using gui_test::emptyGrid;
using scratch_files::slurp;
using scratch_files::writeText;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return scratch_files::freshFolder("terrain", name); }

int costIn(const Grid& g, int x0, int x1, int y, int cost) {
  int n = 0;
  for (int x = x0; x <= x1; ++x) n += g.cost(Point{x, y}) == cost;
  return n;
}

}  // namespace

TEST_CASE("the terrain brush paints a letter's cost, undo, walls over terrain and erasing give it back") {
  Harness h;
  emptyGrid(h, 20, 12, {0, 0}, {19, 11});
  h.moveTo(h.cellCenter({0, 11}));
  h.key('H');  // the terrain brush with the palette's first heavier letter
  REQUIRE(h.app().tool() == ui::Tool::Terrain);
  REQUIRE(h.app().terrainLetter() == 'g');
  h.key('H');  // again: the next letter
  REQUIRE(h.app().terrainLetter() == 's');
  const int sCost = h.app().document().costs.costOf('s');
  REQUIRE(sCost == 3);

  h.drag({3, 5}, {8, 5});
  const Grid& g = h.app().document().grid;
  REQUIRE(costIn(g, 3, 8, 5, sCost) == 6);
  REQUIRE(!g.unitCosts());
  REQUIRE(g.blockedCount() == 0);
  REQUIRE(h.app().document().dirty);

  h.key('Z', true);
  REQUIRE(h.app().document().grid.unitCosts());
  h.key('Y', true);
  REQUIRE(costIn(h.app().document().grid, 3, 8, 5, sCost) == 6);

  // A wall over terrain, undone: the terrain comes back, not plain ground.
  h.key('B');
  h.drag({5, 5}, {5, 5});
  REQUIRE(h.app().document().grid.blocked(5, 5));
  h.key('Z', true);
  REQUIRE(h.app().document().grid.cost(Point{5, 5}) == sCost);

  // A right drag erases terrain to plain ground (cost 1); undo restores it.
  h.drag({7, 5}, {8, 5}, 1);
  REQUIRE(costIn(h.app().document().grid, 3, 8, 5, 1) == 2);
  h.key('Z', true);
  REQUIRE(costIn(h.app().document().grid, 3, 8, 5, sCost) == 6);
}

TEST_CASE("terrain cells are drawn on the theme's ramp, the legend lists letter and cost, the tooltip the cost") {
  Harness h;
  emptyGrid(h, 20, 12, {0, 0}, {19, 11});
  REQUIRE(h.app().setTerrainLetter('g'));  // cost 2
  h.drag({2, 2}, {4, 2});
  REQUIRE(h.app().setTerrainLetter('w'));  // cost 7
  h.drag({2, 6}, {4, 6});
  h.moveTo(h.cellCenter({3, 6}));
  h.frames(2);

  const render::Theme th = render::Theme::dark();
  auto pixelOf = [&](Point p) {
    const ImVec2 a = h.app().paneTransform(0).cellMin(p);
    return h.pixel(ImVec2(a.x + 3, a.y + 3));
  };
  REQUIRE(pixelOf({3, 2}) == render::terrainColor(th, 2, 2, 7));  // the cheapest: the light end
  REQUIRE(pixelOf({3, 6}) == render::terrainColor(th, 7, 2, 7));  // the dearest: the heavy end
  REQUIRE(pixelOf({3, 2}) != pixelOf({3, 6}));
  REQUIRE(pixelOf({10, 9}) == th.freeCell);

  render::LegendKeys keys;
  keys.addTerrain(h.app().document().grid, &h.app().document().costs);
  REQUIRE(keys.terrain.size() == 2);
  std::vector<std::string> labels;
  for (const render::LegendEntry& e : render::legendEntries(th, keys)) labels.push_back(e.label);
  REQUIRE(std::find(labels.begin(), labels.end(), "g 2") != labels.end());
  REQUIRE(std::find(labels.begin(), labels.end(), "w 7") != labels.end());

  REQUIRE(h.app().hoverText(0, {3, 6}) == "(3,6)  free, cost 7 'w'");
  REQUIRE(h.app().hoverText(0, {10, 9}) == "(10,9)  free, cost 1 '.'");
  ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
  REQUIRE(tip);
  REQUIRE(tip->Active);
}

TEST_CASE("a map with terrain saves .map and .costs together and opens again the same, table edits are undoable") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 1}, {18, 10});
  REQUIRE(h.app().setTerrainLetter('m'));  // cost 4
  h.drag({5, 2}, {5, 9});
  h.app().setTool(ui::Tool::Wall);
  h.drag({9, 2}, {9, 9});
  const fs::path dir = scratch("roundtrip");
  const fs::path file = dir / "mud.map";
  REQUIRE(h.app().saveFile(file.string()));
  REQUIRE(!h.app().document().dirty);
  const fs::path costs = ui::costsSidecarPath(file.string());
  REQUIRE(h.app().document().costsPath == costs.string());
  REQUIRE(slurp(costs).find("m 4\n") != std::string::npos);
  const std::string mapText = slurp(file);
  REQUIRE(mapText.find("\n.....m...@..........\n") != std::string::npos);
  // The files read back by the core's reader give the same grid.
  const Grid saved = h.app().document().grid;
  REQUIRE(loadMap(file.string(), costs.string()) == saved);

  h.app().newGrid({GeneratorKind::DepthFirst, 31, 21, 7});
  REQUIRE(h.app().openFile(file.string()));
  REQUIRE(h.app().document().grid == saved);
  REQUIRE(h.app().document().costsPath == costs.string());
  REQUIRE(h.app().document().costs.costOf('m') == 4);
  REQUIRE(h.app().document().start == Point{1, 1});

  // The table window lists the letters with their cell counts.
  h.app().showTerrainWindow(true);
  h.frames(3);
  ImGuiWindow* table = ImGui::FindWindowByName("Terrain costs");
  REQUIRE(table);
  REQUIRE(table->Active);

  // The table: m costs 6 now; its cells follow, undo takes them back.
  REQUIRE(h.app().setLetterCost('m', 6));
  REQUIRE(h.app().document().grid.cost(Point{5, 4}) == 6);
  REQUIRE(h.app().document().dirty);
  h.key('Z', true);
  REQUIRE(h.app().document().grid.cost(Point{5, 4}) == 4);

  // Saving again writes both files; nothing else is left beside them.
  REQUIRE(h.app().setLetterCost('m', 5));
  REQUIRE(h.app().saveFile(file.string()));
  REQUIRE(slurp(costs).find("m 5\n") != std::string::npos);
  REQUIRE(loadMap(file.string(), costs.string()).cost(Point{5, 4}) == 5);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  REQUIRE(files == 3);  // .map, .map.start.scen, .map.costs
}

TEST_CASE("a costs file is loaded for the map, letters it lacks and bad lines are file:line errors, never a crash") {
  Harness h;
  const fs::path dir = scratch("costs");
  const fs::path map = dir / "swamp.map";
  writeText(map, "type octile\nheight 3\nwidth 6\nmap\n......\n.SSSS.\n......\n");
  // Without a costs file the MovingAI reading: S is blocked.
  REQUIRE(h.app().openFile(map.string()));
  REQUIRE(h.app().document().grid.blocked(2, 1));

  // A costs file that does not give S: the map's row is named.
  writeText(dir / "partial.costs", ". 1\n");
  REQUIRE(!h.app().loadCostsFile((dir / "partial.costs").string()));
  REQUIRE(h.app().message().find("swamp.map:6") != std::string::npos);
  // A bad line in the costs file: its line.
  writeText(dir / "bad.costs", ". 1\nS three\n");
  REQUIRE(!h.app().loadCostsFile((dir / "bad.costs").string()));
  REQUIRE(h.app().message().find("bad.costs:2") != std::string::npos);
  REQUIRE(h.app().document().grid.blocked(2, 1));  // nothing changed
  REQUIRE(h.app().document().costsPath.empty());

  // A good one: the unchanged map is read again with it.
  writeText(dir / "good.costs", ". 1\nS 3\n");
  REQUIRE(h.app().loadCostsFile((dir / "good.costs").string()));
  REQUIRE(h.app().document().grid.cost(Point{2, 1}) == 3);
  REQUIRE(h.app().document().costsPath == (dir / "good.costs").string());
  REQUIRE(h.app().document().dirty);  // the map now saves with that file
  h.frames(2);

  // Opening a map whose own <map>.costs lacks a letter: an error, the map stays as it was.
  const Grid before = h.app().document().grid;
  const fs::path other = dir / "other.map";
  writeText(other, "type octile\nheight 1\nwidth 3\nmap\n.W.\n");
  writeText(ui::costsSidecarPath(other.string()), ". 1\n");
  REQUIRE(!h.app().openFile(other.string()));
  REQUIRE(h.app().message().find("other.map:5") != std::string::npos);
  REQUIRE(h.app().document().grid == before);
}

TEST_CASE("painting terrain mid-run reaches the run's true world") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  h.app().setPanePlanner(0, "astar");
  h.app().setKnownWorld(true);
  h.moveTo(h.cellCenter({0, 0}));
  h.key('M');
  const Navigator* nav = h.app().pane(0).navigator();
  REQUIRE(nav);
  REQUIRE(nav->moves() == 1);
  const uint64_t searches = h.app().pane(0).result().searches;
  REQUIRE(h.app().setTerrainLetter('w'));  // cost 7, across the plan
  h.drag({10, 1}, {10, 9});
  REQUIRE(nav->trueWorld().cost(Point{10, 5}) == 7);
  REQUIRE(nav->belief().cost(Point{10, 5}) == 7);  // known world: told at once
  REQUIRE(h.app().pane(0).result().searches > searches);
  h.key('Z', true);
  REQUIRE(nav->trueWorld().cost(Point{10, 5}) == 1);
  h.key('Y', true);
  REQUIRE(nav->trueWorld().cost(Point{10, 5}) == 7);

}

TEST_CASE("unsaved terrain goes to the autosave with its letters and comes back on restore") {
  const fs::path config = scratch("autosave-config");
  Grid painted;
  {
    Harness h(1280, 800, config.string());
    emptyGrid(h, 20, 12, {1, 1}, {18, 10});
    REQUIRE(h.app().setTerrainLetter('w'));  // cost 7
    h.drag({4, 4}, {9, 4});
    painted = h.app().document().grid;
    REQUIRE(!painted.unitCosts());
  }  // shuts down: the autosave
  REQUIRE(fs::exists(config / "autosave.map.costs"));
  Harness h(1280, 800, config.string());
  REQUIRE(h.app().autosaveOffered());
  h.app().answerAutosave(true);
  h.frame();
  REQUIRE(h.app().document().grid == painted);
  REQUIRE(h.app().document().costs.costOf('w') == 7);
  REQUIRE(h.app().document().dirty);
  REQUIRE(h.app().saveFile((config / "kept.map").string()));
  REQUIRE(!fs::exists(config / "autosave.map.costs"));  // saved: the autosave and its costs are gone
  REQUIRE(fs::exists(config / "kept.map.costs"));
}
