// File > Save run and opening a .run file: the GUI's state (map with terrain,
// start, goal, the panes' planners and parameters, the run options, an open
// lesson's timeline) goes into a run file and comes back exactly: the same
// RunSpec, the same runs; an existing file is only replaced after the
// overwrite prompt says so.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gui_harness.h"
#include "replan/session/run_spec.h"

namespace fs = std::filesystem;
using gui_test::emptyGrid;
using gui_test::Harness;
using replan::ui::App;

namespace {

fs::path scratchDir() {
  const fs::path d = fs::temp_directory_path() / ("replan-gui-run-file-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("Save run writes the GUI's runs, opening the file gives the same spec and the same runs", "[gui]") {
  Harness h;
  App& app = h.app();
  emptyGrid(h, 22, 12, {1, 6}, {20, 6});
  h.drag({9, 1}, {9, 10});          // a wall
  app.setTerrainLetter('s');         // and a stroke of terrain
  h.drag({4, 3}, {4, 8});
  app.setPaneCount(2);
  app.setPanePlanner(0, "rtaa");
  app.setPaneParam(0, "lookahead", 3);
  app.setPanePlanner(1, "dstar-lite");
  app.setKnownWorld(false);
  app.setSensorRadius(2);
  app.setTieBreak(replan::TieBreak::SmallerG);
  const replan::session::RunSpec before = app.runSpec();
  REQUIRE_FALSE(before.world.unitCosts());
  const fs::path file = scratchDir() / "state.run";
  fs::remove(file);
  REQUIRE(app.saveRunFile(file.string()));
  CHECK(replan::session::sameSpec(replan::session::loadRunSpec(file.string()), before));
  std::vector<replan::NavigationResult> first;
  app.runToEnd();
  for (int i = 0; i < 2000 && app.playing(); ++i) h.frame();
  for (int i = 0; i < 2; ++i) first.push_back(app.pane(i).result());

  // Another map, then the file: the same map, panes and options, and the same runs.
  emptyGrid(h, 5, 5, {0, 0}, {4, 4});
  app.setPaneCount(1);
  REQUIRE(app.openFile(file.string()));
  CHECK(app.lesson() == nullptr);  // a plain run: no title card
  REQUIRE(app.paneCount() == 2);
  CHECK(app.pane(0).config().plannerId == "rtaa");
  for (const replan::ParamSpec& spec : replan::findPlanner("rtaa")->params)
    if (spec.id == "lookahead") CHECK(app.pane(0).config().param(spec) == 3);
  CHECK_FALSE(app.pane(1).config().knownWorld);
  CHECK(app.pane(1).config().sensorRadius == 2);
  CHECK(app.document().grid == before.world);
  CHECK(replan::session::sameSpec(app.runSpec(), before));
  app.runToEnd();
  for (int i = 0; i < 2000 && app.playing(); ++i) h.frame();
  for (int i = 0; i < 2; ++i) {
    INFO("pane " << i + 1);
    CHECK(app.pane(i).result().moves == first[static_cast<size_t>(i)].moves);
    CHECK(app.pane(i).result().expanded == first[static_cast<size_t>(i)].expanded);
    CHECK(app.pane(i).result().cost == first[static_cast<size_t>(i)].cost);
  }
}

TEST_CASE("a lesson saved as a run opens again as the lesson, on its title card", "[gui][lesson]") {
  Harness h;
  App& app = h.app();
  REQUIRE(app.openFile(REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson"));
  h.key(replan::ui::key::PageDown);  // at the first pause
  const replan::session::RunSpec lesson = app.runSpec();
  const fs::path file = scratchDir() / "lesson.run";
  fs::remove(file);
  REQUIRE(app.saveRunFile(file.string()));
  REQUIRE(app.openFile(file.string()));
  REQUIRE(app.lesson() != nullptr);
  CHECK(app.atTitleCard());
  CHECK(app.windowTitle() == "replan - Forward A* starts over, D* Lite repairs");
  CHECK(replan::session::sameSpec(app.runSpec(), lesson));
  h.key(replan::ui::key::PageDown);
  REQUIRE(app.lessonPlayback()->paused());
  CHECK(app.pane(0).result().moves == 2);
}

TEST_CASE("Save run over an existing file asks first, Cancel keeps the file", "[gui]") {
  Harness h;
  App& app = h.app();
  const fs::path file = scratchDir() / "existing.run";
  std::ofstream(file) << "not a run\n";
  app.requestSaveRun(file.string());
  REQUIRE(app.overwritePromptOpen());
  CHECK(app.overwriteIsRun());
  h.frame();  // the prompt is drawn
  app.answerOverwrite(false);
  CHECK(slurp(file) == "not a run\n");
  app.requestSaveRun(file.string());
  app.answerOverwrite(true);
  CHECK(slurp(file).find("[[pane]]") != std::string::npos);
  CHECK_NOTHROW(replan::session::loadRunSpec(file.string()));
}

TEST_CASE("a run with options the panels do not hold opens as its spec says", "[gui]") {
  replan::session::RunSpec spec = replan::session::RunSpec::plain(replan::Grid(10, 4, replan::Connectivity::Four),
                                                                  {0, 1}, {9, 1}, {{"astar", {}}});
  spec.panes[0].search.order = replan::NeighborOrder::parse("DRUL");
  spec.navigation.maxMoves = 40;
  const fs::path file = scratchDir() / "order.run";
  replan::session::saveRunSpec(file.string(), spec);
  Harness h;
  App& app = h.app();
  REQUIRE(app.openFile(file.string()));
  REQUIRE(app.lesson() != nullptr);  // played from its spec, not from the panels' options
  CHECK(replan::session::sameSpec(app.runSpec(), replan::session::loadRunSpec(file.string())));
  CHECK(app.runSpec().panes[0].search.order.str() == "DRUL");
}
