// The controls panel: the planner (per pane, with its parameters), the run
// (play, step, speed), editing (tools, terrain palette, brush) and the metrics.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "replan/session/scene.h"

#include "app.h"
#include "panel_widgets.h"
#include "panels.h"

namespace replan::ui {

namespace {

std::string optimalityText(const PlannerInfo& info) {
  switch (info.optimality) {
    case Optimality::Optimal: return "optimal: always a shortest path";
    case Optimality::Bounded: {
      std::string bound = info.optimalityBound;
      for (const ParamSpec& p : info.params)
        if (p.id == info.optimalityBound) bound = p.name;
      return "bounded: at most " + bound + " x the shortest path";
    }
    case Optimality::None: return "not optimal: valid paths, no bound on their length";
  }
  return "";
}

// A planner's descriptor as a tooltip: summary, optimality, and why it is
// disabled on this grid.
void plannerTooltip(const PlannerInfo& info, Connectivity grid, bool terrain = false) {
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
  ImGui::TextUnformatted(info.name.c_str());
  if (!info.summary.empty()) ImGui::TextUnformatted(info.summary.c_str());
  ImGui::TextDisabled("%s", optimalityText(info).c_str());
  if (!info.supports(grid)) ImGui::TextUnformatted("Needs 8-connected grids: set Moves to 8 to use it.");
  if (terrain && info.has(kCapCostBlind))
    ImGui::TextUnformatted("Ignores the terrain costs (fewest moves); the path is priced by the terrain.");
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

const char* heuristicLabel(std::optional<Heuristic> h) {
  if (!h) return "default (tightest admissible)";
  static std::string s;
  s = std::string(heuristicName(*h));
  return s.c_str();
}

void drawPlannerSection(App& app) {
  const Document& doc = app.document();
  for (int i = 0; i < app.paneCount(); ++i) {
    ImGui::PushID(i);
    RunController& run = app.pane(i);
    const std::string label = app.paneCount() == 1 ? "Planner" : "Pane " + std::to_string(i + 1);
    const bool terrain = !doc.grid.unitCosts();
    const bool comboOpen = ImGui::BeginCombo(label.c_str(), run.displayName().c_str());
    if (!comboOpen && ImGui::IsItemHovered())
      if (const PlannerInfo* info = run.info()) plannerTooltip(*info, doc.grid.connectivity(), terrain);
    if (comboOpen) {
      // Grouped by kind (PageUp / PageDown go through the same order).
      std::optional<PlannerKind> group;
      for (const PlannerInfo* info : plannersInMenuOrder()) {
        if (info->kind != group) {
          group = info->kind;
          ImGui::TextDisabled(info->kind == PlannerKind::Static ? "classic" : "dynamic (the paper)");
        }
        // A planner that cannot run on this grid is shown, disabled, with the reason.
        const bool usable = info->supports(doc.grid.connectivity());
        if (ImGui::Selectable(info->name.c_str(), info->id == run.config().plannerId,
                              usable ? ImGuiSelectableFlags_None : ImGuiSelectableFlags_Disabled))
          app.setPanePlanner(i, info->id);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
          plannerTooltip(*info, doc.grid.connectivity(), terrain);
      }
      ImGui::EndCombo();
    }
    if (const PlannerInfo* info = run.info())
      for (const ParamSpec& spec : info->params) {
        RunConfig c = run.config();
        const std::string pl = spec.name + "##" + spec.id;
        bool changed = false;
        if (spec.integer) {
          // 64-bit: a work bound goes up to 1e12. Step buttons only where a
          // step of one means something (a lookahead, not ten million expansions).
          const long long lo = std::llround(spec.min), hi = std::llround(spec.max);
          long long v = std::llround(c.param(spec));
          const long long one = 1, ten = 10;
          const bool small = hi - lo <= 1'000'000;
          if (ImGui::InputScalar(pl.c_str(), ImGuiDataType_S64, &v, small ? &one : nullptr, small ? &ten : nullptr,
                                 "%lld")) {
            c.setParam(spec.id, static_cast<double>(std::clamp(v, lo, hi)));
            changed = true;
          }
        } else {
          double v = c.param(spec);
          if (ImGui::InputDouble(pl.c_str(), &v, 0.1, 1.0, "%.2f")) {
            c.setParam(spec.id, std::clamp(v, spec.min, spec.max));
            changed = true;
          }
        }
        helpMarker(spec.help.c_str());
        if (changed) app.setPaneParam(i, spec.id, c.param(spec));
      }
    ImGui::PopID();
  }
  if (app.paneCount() == 1 && ImGui::Button("Compare planners...")) app.setPaneCount(2);
  else if (app.paneCount() > 1) {
    int n = app.paneCount();
    if (ImGui::SliderInt("Panes", &n, 1, 4)) app.setPaneCount(n);
  }

  ImGui::Separator();
  const RunConfig& c = app.pane(0).config();
  if (ImGui::BeginCombo("Heuristic", heuristicLabel(c.heuristic))) {
    if (ImGui::Selectable("default (tightest admissible)", !c.heuristic)) app.setHeuristic(std::nullopt);
    for (Heuristic h : {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Euclidean, Heuristic::Chebyshev,
                        Heuristic::Zero}) {
      std::string name(heuristicName(h));
      if (!isAdmissible(h, doc.grid.connectivity())) name += " (inadmissible here)";
      if (ImGui::Selectable(name.c_str(), c.heuristic == h)) app.setHeuristic(h);
    }
    ImGui::EndCombo();
  }
  int tie = c.tieBreak == TieBreak::LargerG ? 0 : 1;
  if (ImGui::Combo("Tie-break", &tie, "larger g first\0smaller g first\0"))
    app.setTieBreak(tie == 0 ? TieBreak::LargerG : TieBreak::SmallerG);
  int conn = doc.grid.connectivity() == Connectivity::Four ? 0 : 1;
  ImGui::TextUnformatted("Moves");
  ImGui::SameLine();
  if (ImGui::RadioButton("4", &conn, 0)) app.setConnectivity(Connectivity::Four);
  ImGui::SameLine();
  if (ImGui::RadioButton("8 (no corner cutting)", &conn, 1)) app.setConnectivity(Connectivity::Eight);
  int known = c.knownWorld ? 0 : 1;
  ImGui::TextUnformatted("World");
  ImGui::SameLine();
  if (ImGui::RadioButton("known", &known, 0)) app.setKnownWorld(true);
  ImGui::SameLine();
  if (ImGui::RadioButton("unknown", &known, 1)) app.setKnownWorld(false);
  helpMarker("Known: the agent knows the true world; painting tells the planner at once.\n"
             "Unknown: the agent assumes unknown cells are free and senses the cells within the sensor radius "
             "after every move; painting changes the true world and the agent notices when it senses it.");
  if (!c.knownWorld) {
    int r = c.sensorRadius;
    if (ImGui::SliderInt("Sensor radius", &r, 1, 10)) app.setSensorRadius(r);
  }
}

void drawRunSection(App& app) {
  PanelState& ui = app.panels();
  const float bw = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button(app.playing() ? "Pause" : "Play", ImVec2(bw, 0))) app.togglePlay();
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(bw, 0))) app.stepOnce(Granularity::Expansion);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one expansion (N or Right)");
  ImGui::SameLine();
  if (ImGui::Button("Step move", ImVec2(bw, 0))) app.stepOnce(Granularity::Move);
  if (ImGui::Button("Run to end", ImVec2(bw, 0))) app.runToEnd();
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(bw, 0))) app.resetRun();
  ImGui::SameLine();
  if (ImGui::Button(app.recording() ? "Stop rec" : "Record", ImVec2(bw, 0))) {
    if (app.recording()) app.stopRecording();
    else {
      ui.chooseFile(FileAction::RecordDir, FileDialog::Mode::Folder, kRecordDialogTitle, app.settings().recordDir);
    }
  }
  float stepsPerSecond = app.speed();
  const std::string unit = std::string("%.0f ") + app.stepUnit() + "/s";
  if (ImGui::SliderFloat("Speed", &stepsPerSecond, App::kMinSpeed, App::kMaxSpeed, unit.c_str(), ImGuiSliderFlags_Logarithmic))
    app.setSpeed(stepsPerSecond);
  helpMarker("From one step per second to thousands per frame; big runs are spread over frames. "
             "The , and . keys halve and double it.");
  int g = app.granularity() == Granularity::Expansion ? 0 : 1;
  ImGui::TextUnformatted(app.paneCount() > 1 ? "Step panes by" : "Play by");
  ImGui::SameLine();
  if (ImGui::RadioButton("expansion", &g, 0)) app.setGranularity(Granularity::Expansion);
  ImGui::SameLine();
  if (ImGui::RadioButton("agent move", &g, 1)) app.setGranularity(Granularity::Move);
}

void drawEditSection(App& app) {
  PanelState& ui = app.panels();
  const Document& doc = app.document();
  int t = static_cast<int>(app.tool());
  if (ImGui::RadioButton("Wall (B)", &t, 0)) app.setTool(Tool::Wall);
  ImGui::SameLine();
  if (ImGui::RadioButton("Erase (E)", &t, 1)) app.setTool(Tool::Erase);
  ImGui::SameLine();
  if (ImGui::RadioButton("Terrain (H)", &t, 2)) app.setTerrainLetter(app.terrainLetter());
  // The palette: the costs table's passable letters, the brush's one highlighted.
  int shown = 0;
  for (char l : doc.costs.letters()) {
    const int cost = doc.costs.costOf(l);
    if (cost <= 0) continue;
    const std::string label = std::string(1, l) + " " + std::to_string(cost) + "##terrain" + std::to_string(shown);
    if (shown++ % 7) ImGui::SameLine();
    if (ImGui::Selectable(label.c_str(), app.tool() == Tool::Terrain && l == app.terrainLetter(), 0,
                          ImVec2(ImGui::GetFontSize() * 2.6f, 0)))
      app.setTerrainLetter(l);
  }
  if (ImGui::SmallButton("Terrain costs...")) ui.showTerrain = true;
  int b = app.settings().brush;
  if (ImGui::SliderInt("Brush", &b, 1, 15)) app.setBrush(b);
  if (ImGui::Button("New grid...")) ui.openNewGridPopup = true;
  ImGui::SameLine();
  if (ImGui::Button("Undo")) app.undo();
  ImGui::SameLine();
  if (ImGui::Button("Redo")) app.redo();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("Left drag paints, right drag erases; drag S / G to move them. Wheel zooms.");
  ImGui::PopTextWrapPos();
}

void drawMetrics(App& app) {
  const RunController& run = app.pane(app.selectedPane());
  const NavigationResult r = run.result();
  if (app.paneCount() > 1) ImGui::Text("Pane %d: %s", app.selectedPane() + 1, run.displayName().c_str());
  if (ImGui::BeginTable("metrics", 2, ImGuiTableFlags_RowBg)) {
    auto row = [](const char* k, const std::string& v) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(v.c_str());
    };
    row("Status", run.failed() ? "error: " + run.error() : run.statusText());
    row("Expansions", std::to_string(r.expanded));
    row("Generated", std::to_string(r.generated));
    row("Searches", std::to_string(r.searches));
    row("Moves", std::to_string(r.moves));
    row("Trajectory cost", session::formatValue(r.cost));
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.3f ms", r.planningMillis);
    row("Planning time", ms);
    if (const Planner* p = run.planner()) {
      row("Heuristic updates", std::to_string(p->stats().heuristicUpdates));
      row("Plan left", std::to_string(run.plan().empty() ? 0 : run.plan().size() - 1) + " moves");
    }
    ImGui::EndTable();
  }
  const std::vector<float>& per = run.expansionsPerSearch();
  ImGui::TextUnformatted("Expansions per search");
  if (per.empty()) {
    ImGui::TextDisabled("  (no search yet)");
  } else {
    const float maxV = *std::max_element(per.begin(), per.end());
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%zu searches, max %.0f", per.size(), maxV);
    ImGui::PlotHistogram("##per-search", per.data(), static_cast<int>(per.size()), 0, overlay, 0.0f,
                         std::max(1.0f, maxV * 1.1f), ImVec2(ImGui::GetContentRegionAvail().x, 80));
  }
}

}  // namespace

std::vector<const PlannerInfo*> plannersInMenuOrder() {
  std::vector<const PlannerInfo*> order;
  for (const PlannerKind kind : {PlannerKind::Static, PlannerKind::Dynamic})
    for (const PlannerInfo& info : plannerRegistry())
      if (info.kind == kind) order.push_back(&info);
  return order;
}

void drawControls(App& app, const render::Rect& area) {
  fixedWindow("Controls", area);
  if (ImGui::CollapsingHeader("Planner", ImGuiTreeNodeFlags_DefaultOpen)) drawPlannerSection(app);
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) drawRunSection(app);
  if (ImGui::CollapsingHeader("Edit", ImGuiTreeNodeFlags_DefaultOpen)) drawEditSection(app);
  if (ImGui::CollapsingHeader("Metrics", ImGuiTreeNodeFlags_DefaultOpen)) drawMetrics(app);
  ImGui::End();
}

}  // namespace replan::ui
