// The grid window: panes drawn through render/, mouse editing, hover
// tooltips and the comparison table.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app.h"
#include "panels.h"
#include "replan/session/scene.h"

namespace replan::ui {

void App::frame() {
  const auto t0 = std::chrono::steady_clock::now();
  ImGuiIO& io = ImGui::GetIO();
  applyStyle();
  handleShortcuts();
  syncPaneViews();
  scheduler_.pacer().frameStarted();
  scheduler_.tick(io.DeltaTime, speed());

  drawMenuBar(*this);
  const float top = ImGui::GetFrameHeight();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const float scale = settings_.presentation ? 1.35f : 1.0f;
  const float left = settings_.showControls ? std::min(330.0f * scale, w * 0.32f) : 0.0f;
  const float right = settings_.showAlgorithm ? std::min(390.0f * scale, w * 0.30f) : 0.0f;
  if (settings_.showControls) drawControls(*this, {{0, top}, {left, h}});
  if (settings_.showAlgorithm) drawSidePanel(*this, {{w - right, top}, {w, h}});
  drawGridWindow({{left, top}, {w - right, h}});
  drawFilePrompts(*this);
  drawTerrainWindow(*this);
  drawNewGridDialog(*this);
  drawHelp(*this);
  drawSummary(*this);
  const double frameMillis = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  scheduler_.pacer().frameEnded(frameMillis);

  if (options_.persist && !quitRequested_) autosave_.tick(doc_, editor_.serial(), options_.autosaveSeconds);
  else autosave_.poll();
}

void App::drawGridWindow(const render::Rect& area) {
  ImGui::SetNextWindowPos(area.min);
  ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::Begin("##grid", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoNavFocus);
  ImGui::PopStyleVar(2);
  const render::DrawStyle style = drawStyle();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(area.min, area.max, style.theme.background);

  const float pad = 6.0f;
  // The status line wraps (up to three lines) rather than run off a narrow
  // or presentation-sized window; it keeps its room below the panes.
  const float statusW = std::max(1.0f, area.width() - 2 * pad);
  const std::string status = statusText(statusW);
  const float lineH = ImGui::GetTextLineHeightWithSpacing();
  const float statusH =
      std::min(ImGui::CalcTextSize(status.c_str(), nullptr, false, statusW).y + ImGui::GetStyle().ItemSpacing.y, 3 * lineH) +
      4.0f;
  const float tableH = paneCount() > 1 ? ImGui::GetTextLineHeightWithSpacing() * (paneCount() + 1.6f) + 8.0f : 0.0f;
  // A finished comparison opens the run summary once, in a strip of its own.
  if (paneCount() > 1 && anyActive() && allDone() && !panels_.summaryShownForRun) {
    panels_.showSummary = true;
    panels_.summaryShownForRun = true;
  }
  const ImGuiStyle& gs = ImGui::GetStyle();
  const float summaryH =
      panels_.showSummary ? ImGui::GetFrameHeight() + gs.WindowPadding.y * 2.0f +
                         ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(std::max<size_t>(1, summaryLines(*this).size()))
                   : 0.0f;
  render::LegendKeys legendKeys;
  for (int i = 0; i < paneCount(); ++i)  // the selected planners, also before a run starts
    if (const PlannerInfo* info = pane(i).info()) legendKeys.add(*info);
  legendKeys.addTerrain(doc_.grid, &doc_.costs);
  const float legendW = area.width() - 2 * pad;
  const float legendH = render::drawLegend(nullptr, ImVec2(0, 0), legendW, style, legendKeys).y;
  render::Rect panesArea{{area.min.x + pad, area.min.y + pad},
                         {area.max.x - pad, area.max.y - statusH - tableH - summaryH - legendH - 2 * pad}};
  captureArea_ = panesArea;  // screenshots and recorded frames: this area, the caption included
  if (lesson()) panesArea.min.y = drawLessonCaption(dl, panesArea, style);  // the lesson's caption line
  const std::vector<render::Rect> rects = render::layoutPanes(panesArea, paneCount());
  for (int i = 0; i < paneCount(); ++i) {
    PaneView& p = paneView(i);
    p.rect = rects[static_cast<size_t>(i)];
    const session::GridScene scene = [&] {
      session::GridScene s = sceneFor(i);
      // Show a dragged start/goal where it would land.
      if (dragPane_ >= 0 && dragTarget_ && drag_ == Drag::MoveStart) s.start = *dragTarget_;
      if (dragPane_ >= 0 && dragTarget_ && drag_ == Drag::MoveGoal) s.goal = *dragTarget_;
      return s;
    }();
    const render::PaneResult r = render::drawPane(dl, p.rect, scene, view_, p.renderer, style);
    p.gridArea = r.gridArea;
    p.xf = r.transform;
    if (paneCount() > 1 && i == selected_)
      dl->AddRect(p.rect.min, p.rect.max, style.theme.path, 0.0f, 0, 2.0f);

    ImGui::SetCursorScreenPos(p.rect.min);
    ImGui::PushID(i);
    ImGui::InvisibleButton("pane", ImVec2(std::max(1.0f, p.rect.width()), std::max(1.0f, p.rect.height())),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
    ImGui::PopID();
    handleGridMouse(i, p.gridArea, hovered);
    if (hovered && drag_ == Drag::None)
      if (auto cell = p.xf.screenToCell(ImGui::GetIO().MousePos)) drawCellTooltip(*this, i, *cell);
  }

  drawLessonTitleCard(dl, panesArea, style, true);
  float y = panesArea.max.y + pad;
  render::drawLegend(dl, ImVec2(area.min.x + pad, y), legendW, style, legendKeys);
  y += legendH + pad;
  if (paneCount() > 1) {
    ImGui::SetCursorScreenPos(ImVec2(area.min.x + pad, y));
    drawCompareTable(*this, area.width() - 2 * pad);
    y += tableH;
  }
  panels_.summaryRect = panels_.showSummary ? render::Rect{{area.min.x + pad, y}, {area.max.x - pad, y + summaryH}} : render::Rect{};
  statusRect_ = {{area.min.x + pad, area.max.y - statusH + 2.0f}, {area.max.x - pad, area.max.y}};
  ImGui::SetCursorScreenPos(statusRect_.min);
  ImGui::PushStyleColor(ImGuiCol_Text, style.theme.text);
  ImGui::PushTextWrapPos(statusRect_.max.x - area.min.x);  // window-local
  ImGui::TextUnformatted(status.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  ImGui::End();
}

std::string App::statusText(float width) const {
  std::string status = doc_.displayName() + (doc_.dirty ? "*" : "") + "  " + std::to_string(doc_.grid.width()) + "x" +
                       std::to_string(doc_.grid.height()) + "  " +
                       (doc_.grid.connectivity() == Connectivity::Four ? "4-conn" : "8-conn");
  if (recorder_.active()) status += "  [REC " + std::to_string(recorder_.frames()) + "]";
  const std::string message = message_.empty() ? "" : "  |  " + message_;
  if (playing()) {
    // How the machine keeps up (frame rate, where a frame's time goes), when
    // it fits on one line: Play and Pause must not make the panes jump.
    char perf[96];
    std::snprintf(perf, sizeof perf, "  %.0f fps (steps %.1f ms, UI %.1f ms)", ImGui::GetIO().Framerate,
                  scheduler_.pacer().stepMillis(), scheduler_.pacer().uiMillis());
    if (width <= 0.0f || ImGui::CalcTextSize((status + perf + message).c_str()).x <= width) status += perf;
  }
  return status + message;
}

void App::handleGridMouse(int i, const render::Rect& area, bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  PaneView& p = paneView(i);
  const std::optional<Point> cell = p.xf.screenToCell(io.MousePos);
  const int w = doc_.grid.width(), h = doc_.grid.height();

  if (hovered) {
    if (io.MouseWheel != 0.0f) render::zoomAt(view_, area, w, h, io.MousePos, std::pow(1.15f, io.MouseWheel));
    for (int b = 0; b < 3; ++b)
      if (ImGui::IsMouseClicked(b)) selected_ = i;
    if (drag_ == Drag::None) {
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && spaceDown_)) {
        drag_ = Drag::Pan;
        dragPane_ = i;
        spacePanned_ = spacePanned_ || spaceDown_;
      } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && cell) {
        dragPane_ = i;
        if (*cell == doc_.start) drag_ = Drag::MoveStart;
        else if (*cell == doc_.goal) drag_ = Drag::MoveGoal;
        else drag_ = tool_ == Tool::Erase ? Drag::Erase : Drag::Paint;
        dragButton_ = ImGuiMouseButton_Left;
      } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && cell) {
        dragPane_ = i;
        drag_ = Drag::Erase;
        dragButton_ = ImGuiMouseButton_Right;
      }
      if (dragPane_ == i && (drag_ == Drag::Paint || drag_ == Drag::Erase)) {
        // Walls are cost 0; erasing leaves plain ground (cost 1); the terrain brush its letter's cost.
        const int terrain = doc_.costs.costOf(terrainLetter_);
        strokeCost_ = drag_ == Drag::Erase                       ? 1
                      : tool_ == Tool::Terrain && terrain > 0 ? static_cast<uint8_t>(terrain)
                                                                 : 0;
        doc_.history.begin(drag_ == Drag::Erase ? "erase" : strokeCost_ > 1 ? "paint terrain" : "paint");
        editor_.paintBrush(*cell, strokeCost_, settings_.brush);
        lastCell_ = *cell;
      }
      if (dragPane_ == i && (drag_ == Drag::MoveStart || drag_ == Drag::MoveGoal)) dragTarget_ = cell;
    }
  }
  if (dragPane_ != i) return;

  switch (drag_) {
    case Drag::Pan:
      view_.pan.x += io.MouseDelta.x;
      view_.pan.y += io.MouseDelta.y;
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        drag_ = Drag::None;
        dragPane_ = -1;
      }
      break;
    case Drag::Paint:
    case Drag::Erase:
      if (cell && !(*cell == lastCell_)) {
        editor_.paintLine(lastCell_, *cell, strokeCost_, settings_.brush);
        lastCell_ = *cell;
      }
      if (!ImGui::IsMouseDown(dragButton_)) {
        endStroke();
        drag_ = Drag::None;
        dragPane_ = -1;
      }
      break;
    case Drag::MoveStart:
    case Drag::MoveGoal:
      if (cell) dragTarget_ = cell;
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (dragTarget_) moveEndpoint(drag_ == Drag::MoveStart, *dragTarget_);
        drag_ = Drag::None;
        dragPane_ = -1;
        dragTarget_.reset();
      }
      break;
    case Drag::None: dragPane_ = -1; break;
  }
}

std::string App::hoverText(int pane, Point cell) const {
  const Cell c = doc_.grid.index(cell);
  const Navigator* nav = this->pane(pane).navigator();
  const Grid& world = nav ? nav->trueWorld() : doc_.grid;
  std::string what = world.blocked(c) ? "blocked" : "free";
  if (!world.blocked(c) && doc_.hasTerrain()) {
    const char letter = doc_.costs.letterFor(world.cost(c));
    what += ", cost " + std::to_string(world.cost(c));
    if (letter) what += std::string(" '") + letter + "'";
  }
  if (nav && !nav->options().knownWorld) {
    if (!nav->sensed(c)) what += ", not sensed yet";
    else if (nav->belief().cost(c) != world.cost(c)) what += ", agent believes otherwise";
  }
  if (cell == (nav ? nav->start() : doc_.start)) what += ", start";
  if (cell == (nav ? nav->goal() : doc_.goal)) what += ", goal";
  if (nav && cell == nav->agent()) what += ", agent";
  return "(" + std::to_string(cell.x) + "," + std::to_string(cell.y) + ")  " + what;
}

}  // namespace replan::ui
