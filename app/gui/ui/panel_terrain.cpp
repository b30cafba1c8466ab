// The terrain costs window (File > Terrain costs...): the costs file, each
// letter's cost and cell count, the brush, and adding a letter.
#include <imgui.h>

#include <algorithm>
#include <array>

#include "app.h"
#include "panels.h"
#include "replan/map_io.h"

namespace replan::ui {

void drawTerrainWindow(App& app) {
  PanelState& ui = app.panels();
  const Document& doc = app.document();
  if (!ui.showTerrain) return;
  ImGui::SetNextWindowSize(ImVec2(360, 420), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Terrain costs", &ui.showTerrain)) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("Costs file: %s", doc.costsPath.empty()
                                          ? (doc.path.empty() ? "none yet (saved next to the map as <map>.costs)"
                                                               : ("none yet (saved as " + costsSidecarPath(doc.displayName()) + ")").c_str())
                                          : doc.costsPath.c_str());
  if (ImGui::Button("Load costs file...")) {
    ui.chooseFile(FileAction::Costs, FileDialog::Mode::Open, "Load terrain costs",
                     doc.costsPath.empty() ? (doc.path.empty() ? std::string() : costsSidecarPath(doc.path))
                                            : doc.costsPath);
  }
  ImGui::TextDisabled("One 'LETTER COST' line per map letter, 1..255, 0 = blocked.");

  // How many cells of each cost the grid has, for the table.
  std::array<int, 256> count{};
  for (uint8_t k : doc.grid.costs()) ++count[k];
  if (ImGui::BeginTable("costs", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const char* h : {"Letter", "Cost", "Cells", "Brush"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const std::string letters = doc.costs.letters();  // a copy: editing a cost may add nothing, but stays safe
    for (size_t i = 0; i < letters.size(); ++i) {
      const char l = letters[i];
      const int cost = doc.costs.costOf(l);
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%c", l);
      ImGui::TableNextColumn();
      int edited = cost;
      ImGui::SetNextItemWidth(-1);
      if (ImGui::InputInt("##cost", &edited, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue))
        app.setLetterCost(l, std::clamp(edited, 0, 255));
      ImGui::TableNextColumn();
      const bool first = doc.costs.letterFor(cost) == l;  // the cells of that cost are drawn with this letter
      ImGui::Text("%d", first ? count[static_cast<size_t>(cost)] : 0);
      ImGui::TableNextColumn();
      if (cost > 0 && ImGui::Selectable("paint", app.tool() == Tool::Terrain && app.terrainLetter() == l)) app.setTerrainLetter(l);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 2.0f);
  ImGui::InputText("##newletter", ui.newLetter, sizeof ui.newLetter);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::InputInt("##newcost", &ui.newLetterCost);
  ui.newLetterCost = std::clamp(ui.newLetterCost, 0, 255);
  ImGui::SameLine();
  if (ImGui::Button("Add / set letter") && ui.newLetter[0]) app.setLetterCost(ui.newLetter[0], ui.newLetterCost);
  ImGui::TextDisabled("Saving the map writes the .map and its costs file together.");
  ImGui::End();
}

}  // namespace replan::ui
