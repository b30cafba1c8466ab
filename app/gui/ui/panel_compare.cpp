// Two parts of the grid window: the comparison table under compare mode's
// panes (the paper's metrics, the best of each marked), and a cell's tooltip
// (what the cell is, and the planner's values for it).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app.h"
#include "panels.h"
#include "replan/session/scene.h"

namespace replan::ui {

namespace {
std::string fmt(double v) { return session::formatValue(v); }
}  // namespace

void drawCellTooltip(const App& app, int i, Point cell) {
  ImGui::BeginTooltip();
  const Cell c = app.document().grid.index(cell);
  ImGui::TextUnformatted(app.hoverText(i, cell).c_str());
  const Planner* planner = app.pane(i).planner();
  if (planner && planner->status() != Status::Idle) {
    const CellView v = planner->cellView(c);
    std::string values;
    for (const CellField& f : cellFieldsOf(*planner))
      values += (values.empty() ? "" : "   ") + f.label + " = " + fmt(cellValue(v, f.value));
    ImGui::TextUnformatted(values.c_str());
    if (planner->hasRhs()) {
      if (v.flags & kOpen) ImGui::Text("key = [%s; %s]", fmt(v.key.k1).c_str(), fmt(v.key.k2).c_str());
      else ImGui::TextDisabled("key: not in the queue");
    }
    const std::string flags = session::describeFlags(*planner, v.flags);
    if (!flags.empty()) ImGui::TextDisabled("%s", flags.c_str());
  }
  ImGui::EndTooltip();
}

void drawCompareTable(const App& app, float width) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("compare", 7, flags, ImVec2(width, 0))) return;
  for (const char* h : {"Planner", "Status", "Expansions", "Searches", "Moves", "Trajectory cost", "Planning ms"})
    ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  // The best value of each of the paper's metrics among the panes that reached the goal.
  double bestExp = kInf, bestCost = kInf, bestMs = kInf;
  for (int i = 0; i < app.paneCount(); ++i) {
    const NavigationResult r = app.pane(i).result();
    if (!r.reached) continue;
    bestExp = std::min(bestExp, static_cast<double>(r.expanded));
    bestCost = std::min(bestCost, r.cost);
    bestMs = std::min(bestMs, r.planningMillis);
  }
  const ImVec4 best(0.35f, 0.85f, 0.45f, 1.0f);
  for (int i = 0; i < app.paneCount(); ++i) {
    const RunController& run = app.pane(i);
    const NavigationResult r = run.result();
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(run.displayName().c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(run.statusText().c_str());
    auto cell = [&](const std::string& text, bool isBest) {
      ImGui::TableNextColumn();
      if (isBest) ImGui::TextColored(best, "%s", text.c_str());
      else ImGui::TextUnformatted(text.c_str());
    };
    cell(std::to_string(r.expanded), r.reached && static_cast<double>(r.expanded) == bestExp);
    cell(std::to_string(r.searches), false);
    cell(std::to_string(r.moves), false);
    cell(fmt(r.cost), r.reached && r.cost == bestCost);
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.2f", r.planningMillis);
    cell(ms, r.reached && r.planningMillis == bestMs);
  }
  ImGui::EndTable();
}

}  // namespace replan::ui
