// Readable at a distance, on a 1280 x 720 screen: compare mode's panes sit
// side by side and the run summary never covers them, presentation mode
// enlarges the markers and still lets T switch the theme, and the side
// panel's pseudo-code, log and the help wrap instead of being cut off.
#include <catch2/catch.hpp>
#include <imgui_internal.h>

#include <string>

#include "gui_harness.h"
#include "replan/registry.h"
#include "replan/render/theme.h"

using namespace replan;
using gui_test::Harness;
using gui_test::emptyGrid;
namespace key = replan::ui::key;

namespace {

bool overlap(const render::Rect& a, const render::Rect& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

render::Rect windowRect(const ImGuiWindow* w) { return {w->Pos, {w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}}; }

// Pixels of colour `col` in a square of side 2 * r around `c`.
int pixelsOf(const Harness& h, ImVec2 c, int r, ImU32 col) {
  int n = 0;
  for (int y = static_cast<int>(c.y) - r; y < static_cast<int>(c.y) + r; ++y)
    for (int x = static_cast<int>(c.x) - r; x < static_cast<int>(c.x) + r; ++x)
      if (x >= 0 && y >= 0 && x < h.width() && y < h.height() && h.pixel(ImVec2(float(x), float(y))) == col) ++n;
  return n;
}

// The child window of `parent` whose name starts with "<parent>/<child>".
ImGuiWindow* childWindow(const char* parent, const char* child) {
  const std::string prefix = std::string(parent) + "/" + child;
  for (ImGuiWindow* w : GImGui->Windows)
    if (std::string(w->Name).rfind(prefix, 0) == 0) return w;
  return nullptr;
}

}  // namespace

TEST_CASE("1280x720 compare mode: two panes side by side, the run summary below them, over none") {
  Harness h(1280, 720);
  emptyGrid(h, 30, 30, {1, 1}, {28, 28});
  h.app().setPaneCount(2);
  h.app().setPanePlanner(0, "astar");
  h.app().setPanePlanner(1, "dijkstra");
  h.frames(2);
  const render::Rect a = h.app().paneRect(0), b = h.app().paneRect(1);
  CHECK(a.min.y == b.min.y);  // one row
  CHECK(b.min.x >= a.max.x);
  CHECK(a.width() > 250.0f);
  CHECK(a.height() > 200.0f);
  CHECK(h.app().paneTransform(0).cellSize >= 8.0f);  // stacked, a 30 x 30 map would get ~7 px cells

  h.app().setSpeed(1e6f);
  h.key(key::End);
  for (int i = 0; i < 300 && h.app().playing(); ++i) h.frame();
  h.frames(2);
  REQUIRE(h.app().pane(0).done());
  REQUIRE(h.app().pane(1).done());
  REQUIRE(h.app().summaryVisible());
  const render::Rect strip = h.app().summaryRect();
  REQUIRE(strip.height() > 20.0f);
  ImGuiWindow* summary = ImGui::FindWindowByName("Run summary");
  REQUIRE(summary);
  REQUIRE(summary->Active);
  const render::Rect shown = windowRect(summary);
  CHECK(shown.max.y <= static_cast<float>(h.height()));
  for (int i = 0; i < 2; ++i) {
    INFO("pane " << i);
    CHECK(!overlap(h.app().paneRect(i), strip));
    CHECK(!overlap(h.app().paneRect(i), shown));
  }
  // Still side by side with the summary open.
  CHECK(h.app().paneRect(1).min.x >= h.app().paneRect(0).max.x);
  // Esc closes it and the panes take the room back.
  const float before = h.app().paneRect(0).height();
  h.key(key::Escape);
  h.frame();
  REQUIRE(!h.app().summaryVisible());
  CHECK(h.app().paneRect(0).height() > before);
}

TEST_CASE("presentation mode: larger markers, and T still switches the theme") {
  Harness h(1280, 720);
  emptyGrid(h, 200, 200, {20, 180}, {180, 20});
  const Point free{100, 100};
  const render::Theme dark = render::Theme::dark(), light = render::Theme::light();
  REQUIRE(h.app().settings().theme == "dark");
  // On a 200 x 200 map the cells are ~3 px; the start marker is still a readable square.
  REQUIRE(h.app().paneTransform(0).cellSize < 4.0f);
  const int normal = pixelsOf(h, h.cellCenter({20, 180}), 30, dark.start);
  CHECK(normal >= 10 * 10);

  h.key('P');
  REQUIRE(h.app().settings().presentation);
  REQUIRE(h.app().settings().theme == "light");
  CHECK(h.pixel(h.cellCenter(free)) == light.freeCell);
  const int large = pixelsOf(h, h.cellCenter({20, 180}), 30, light.start);
  CHECK(large >= normal * 3 / 2);

  h.key('T');
  CHECK(h.app().settings().presentation);
  CHECK(h.app().settings().theme == "dark");
  CHECK(h.pixel(h.cellCenter(free)) == dark.freeCell);
  h.key('T');
  CHECK(h.app().settings().theme == "light");
  CHECK(h.pixel(h.cellCenter(free)) == light.freeCell);

  // Leaving presentation brings back the theme from before it.
  h.key('P');
  CHECK(!h.app().settings().presentation);
  CHECK(h.app().settings().theme == "dark");
}

TEST_CASE("1280x720: pseudo-code, log and help wrap at their window's edge") {
  Harness h(1280, 720);
  emptyGrid(h, 30, 16, {1, 8}, {28, 8});
  h.app().setPanePlanner(0, "dstar-lite");
  h.frames(2);
  for (int i = 0; i < 40; ++i) h.key('N');  // log lines
  h.key(key::F1);
  REQUIRE(h.app().helpVisible());
  h.frames(2);

  ImGuiWindow* code = childWindow("Algorithm", "code");
  ImGuiWindow* log = childWindow("Algorithm", "log");
  ImGuiWindow* help = ImGui::FindWindowByName("Help");
  REQUIRE(code);
  REQUIRE(log);
  REQUIRE(help);
  // The test means something: the longest pseudo-code line is wider than its panel.
  float longest = 0.0f;
  for (const std::string& line : findPlanner("dstar-lite")->pseudo.lines)
    longest = std::max(longest, ImGui::CalcTextSize(line.c_str()).x);
  REQUIRE(longest > code->InnerRect.GetWidth());
  for (ImGuiWindow* w : {code, log, help}) {
    INFO(w->Name);
    CHECK(w->ContentSize.x <= w->InnerRect.GetWidth() + 1.0f);
    CHECK(w->ScrollMax.x == 0.0f);
    CHECK(windowRect(w).max.x <= static_cast<float>(h.width()));
    CHECK(windowRect(w).max.y <= static_cast<float>(h.height()));
  }
}

TEST_CASE("1280x720 presentation mode: a long status line wraps inside the window, below the panes") {
  Harness h(1280, 720);
  emptyGrid(h, 30, 30, {1, 1}, {28, 28});
  h.key('P');
  REQUIRE(h.app().settings().presentation);
  const std::string missing = "/no/such/folder/with/a/rather/long/name/for/a/class/of/students/lesson-map-42.map";
  REQUIRE_FALSE(h.app().openFile(missing));
  h.frames(2);
  const std::string status = h.app().statusText();
  REQUIRE(status.find(missing) != std::string::npos);
  const render::Rect line = h.app().statusRect();
  // The test means something: on one line the status would run past the window.
  REQUIRE(ImGui::CalcTextSize(status.c_str()).x > line.width());
  CHECK(line.height() >= 2 * ImGui::GetTextLineHeight());
  CHECK(ImGui::CalcTextSize(status.c_str(), nullptr, false, line.width()).y <= line.height());
  CHECK(line.max.y <= static_cast<float>(h.height()));
  CHECK(line.max.x <= static_cast<float>(h.width()));
  CHECK(!overlap(h.app().paneRect(0), line));
  // A short message takes one line again, and the pane grows back.
  const float paneH = h.app().paneRect(0).height();
  h.app().resetRun();  // "run reset"
  h.frames(2);
  INFO(h.app().statusText());
  CHECK(h.app().statusRect().height() < line.height());
  CHECK(h.app().paneRect(0).height() > paneH);
}

TEST_CASE("1280x720 with both panels: Play and Pause do not make the panes jump", "[gui]") {
  Harness h(1280, 720);
  emptyGrid(h, 60, 40, {1, 1}, {58, 38});
  h.app().setPaneCount(2);
  h.frames(2);
  const float width = h.app().statusRect().width();
  // A message long enough that the status fits one line only without the
  // frame rate (which playing adds when there is room).
  const std::string perf = "  60 fps (steps 0.0 ms, UI 0.0 ms)";
  bool found = false;
  for (int n = 1; n < 200 && !found; n += 3) {
    h.app().openFile("/no/" + std::string(static_cast<size_t>(n), 'x') + ".map");
    const std::string status = h.app().statusText(width);
    found = ImGui::CalcTextSize(status.c_str()).x < width - 20.0f &&
            ImGui::CalcTextSize((status + perf).c_str()).x > width + 20.0f;
  }
  REQUIRE(found);
  h.frames(2);
  const render::Rect paused = h.app().paneRect(0);
  h.app().setSpeed(30.0f);
  h.app().play();
  REQUIRE(h.app().playing());
  for (int i = 0; i < 5; ++i) {
    h.frame();
    CHECK(h.app().paneRect(0).height() == paused.height());
  }
  h.app().pause();
  h.frame();
  CHECK(h.app().paneRect(0).height() == paused.height());
}
