// The New grid dialog, the Help window (the key table), and the run summary
// that closes a comparison.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "replan/session/scene.h"

#include "app.h"
#include "panel_widgets.h"
#include "panels.h"

namespace replan::ui {

void drawNewGridDialog(App& app) {
  PanelState& ui = app.panels();
  const Document& doc = app.document();
  if (ui.openNewGridPopup) {
    ImGui::OpenPopup("New grid");
    ui.openNewGridPopup = false;
    ui.genParams.width = doc.grid.width();
    ui.genParams.height = doc.grid.height();
    ui.genParams.connectivity = doc.grid.connectivity();
  }
  if (!ImGui::BeginPopupModal("New grid", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputInt("Width", &ui.genParams.width);
  ImGui::InputInt("Height", &ui.genParams.height);
  ui.genParams.width = std::clamp(ui.genParams.width, 2, 2048);
  ui.genParams.height = std::clamp(ui.genParams.height, 2, 2048);
  if (ImGui::BeginCombo("Generator", std::string(generatorLabel(ui.genParams.kind)).c_str())) {
    for (GeneratorKind k : kGeneratorKinds)
      if (ImGui::Selectable(std::string(generatorLabel(k)).c_str(), k == ui.genParams.kind)) ui.genParams.kind = k;
    ImGui::EndCombo();
  }
  if (ui.genParams.kind != GeneratorKind::Empty) {
    ImGui::InputScalar("Seed", ImGuiDataType_U64, &ui.genParams.seed);
    helpMarker("The same seed gives the same map on every machine: a class can share \"seed 42\".");
  }
  if (ui.genParams.kind == GeneratorKind::Random) {
    float d = static_cast<float>(ui.genParams.density);
    if (ImGui::SliderFloat("Density", &d, 0.0f, 0.6f, "%.2f")) ui.genParams.density = d;
  }
  int conn = ui.genParams.connectivity == Connectivity::Four ? 0 : 1;
  if (ImGui::RadioButton("4-connected", &conn, 0)) ui.genParams.connectivity = Connectivity::Four;
  ImGui::SameLine();
  if (ImGui::RadioButton("8-connected", &conn, 1)) ui.genParams.connectivity = Connectivity::Eight;
  if (ImGui::Button("Create") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
    app.newGrid(ui.genParams);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void drawHelp(App& app) {
  PanelState& ui = app.panels();
  ui.helpDrawn.clear();
  if (!ui.showHelp) return;
  // Inside the screen at any size: its rows wrap instead of running off the edge.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 most(std::max(200.0f, display.x - 40.0f), std::max(150.0f, display.y - 60.0f));
  ImGui::SetNextWindowSize(ImVec2(std::min(ImGui::GetFontSize() * 36.0f, most.x), std::min(560.0f, most.y)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowSizeConstraints(ImVec2(160, 120), most);
  if (ImGui::Begin("Help", &ui.showHelp)) {
    ImGui::TextWrapped("replan animates grid path planners one expansion at a time. Paint walls, move S and G, "
                       "pick a planner and press Space. Paint while it runs to watch LPA* and D* Lite repair "
                       "their plans.");
    ImGui::Separator();
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableSetupColumn("Keys", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 9.0f);
      ImGui::TableSetupColumn("Action", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableHeadersRow();
      for (const HelpRow& row : helpRows()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", row.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", row.action.c_str());
        ui.helpDrawn.push_back(row);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

std::vector<std::string> summaryLines(const App& app) {
  std::vector<std::string> lines;
  // Who did best on each of the paper's metrics, among the panes that reached the goal.
  auto best = [&](const char* what, auto value) {
    int bi = -1;
    double bv = kInf;
    for (int i = 0; i < app.paneCount(); ++i) {
      const NavigationResult r = app.pane(i).result();
      if (r.reached && value(r) < bv) {
        bv = value(r);
        bi = i;
      }
    }
    if (bi >= 0) lines.push_back(std::string(what) + ": " + app.pane(bi).displayName() + " (" + session::formatValue(bv) + ")");
  };
  best("Fewest expansions", [](const NavigationResult& r) { return static_cast<double>(r.expanded); });
  best("Cheapest trajectory", [](const NavigationResult& r) { return r.cost; });
  best("Least planning time (ms)", [](const NavigationResult& r) { return r.planningMillis; });
  for (int i = 0; i < app.paneCount(); ++i)
    if (!app.pane(i).result().reached) lines.push_back(app.pane(i).displayName() + ": " + app.pane(i).statusText());
  return lines;
}

// The summary sits in a strip the grid window keeps free below the panes and
// the comparison table (ui.summaryRect), so it never covers a pane.
void drawSummary(App& app) {
  PanelState& ui = app.panels();
  if (!ui.showSummary || ui.summaryRect.height() < 1.0f) return;
  ImGui::SetNextWindowPos(ui.summaryRect.min);
  ImGui::SetNextWindowSize(ImVec2(ui.summaryRect.width(), ui.summaryRect.height()));
  if (ImGui::Begin("Run summary", &ui.showSummary,
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar)) {
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& line : summaryLines(app)) ImGui::BulletText("%s", line.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

}  // namespace replan::ui
