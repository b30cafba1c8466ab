// Menus, the controls panel (planner, run, edit, metrics), the side panel
// (pseudo-code, narration), the New grid dialog, help and the run summary.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "panels.h"

#include "app.h"
#include "replan/pseudo_code.h"
#include "replan/render/scene.h"
#include "shortcuts.h"

namespace replan::ui {

namespace {

// A folder gets PNG frames; a typed file name ending in .mp4, .webm or .gif gets one video.
constexpr const char* kRecordDialogTitle = "Record frames into a folder, or into a .mp4, .webm or .gif file";

void fixedWindow(const char* name, const render::Rect& r) {
  ImGui::SetNextWindowPos(r.min);
  ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()));
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
}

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

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace

void drawMenuBar(App& app) {
  PanelState& ui = app.panels();
  const Document& doc = app.document();
  if (!ImGui::BeginMainMenuBar()) return;
  // A menu item and its key run the same command; the key column comes from the key table.
  auto item = [&](const char* label, Command c, bool selected = false, bool enabled = true) {
    if (ImGui::MenuItem(label, shortcutText(c), selected, enabled)) app.runCommand(c);
  };
  if (ImGui::BeginMenu("File")) {
    item("New grid...", Command::NewGrid);
    item("Open...", Command::Open);
    if (ImGui::BeginMenu("Open recent", !app.settings().recentFiles.empty())) {
      std::string chosen;
      for (const std::string& f : app.settings().recentFiles)
        if (ImGui::MenuItem(f.c_str())) chosen = f;
      ImGui::EndMenu();
      if (!chosen.empty()) app.requestOpen(chosen);
    }
    item("Save", Command::Save);
    item("Save as...", Command::SaveAs);
    if (ImGui::MenuItem("Terrain costs...", nullptr, ui.showTerrain)) ui.showTerrain = !ui.showTerrain;
    ImGui::Separator();
    if (ImGui::MenuItem(app.recording() ? "Stop recording" : "Record...",
                        app.recording() ? shortcutText(Command::Cancel) : nullptr)) {
      if (app.recording()) app.stopRecording();
      else {
        ui.chooseFile(FileAction::RecordDir, FileDialog::Mode::Folder, kRecordDialogTitle, app.settings().recordDir);
      }
    }
    item("Screenshot", Command::Screenshot);
    ImGui::Separator();
    item("Quit", Command::Quit);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    item("Undo", Command::Undo, false, doc.history.canUndo());
    item("Redo", Command::Redo, false, doc.history.canRedo());
    ImGui::Separator();
    item("Wall tool", Command::WallTool, app.tool() == Tool::Wall);
    item("Erase tool", Command::EraseTool, app.tool() == Tool::Erase);
    item("Terrain brush", Command::TerrainTool, app.tool() == Tool::Terrain);
    item("Smaller brush", Command::SmallerBrush, false, app.settings().brush > 1);
    item("Larger brush", Command::LargerBrush, false, app.settings().brush < 15);
    if (ImGui::MenuItem("Clear all walls")) app.clearWalls();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Run")) {
    item(app.playing() ? "Pause" : "Play", Command::PlayPause);
    item("Step expansion", Command::StepExpansion);
    item("Step move", Command::StepMove);
    item("Run to end", Command::RunToEnd);
    item("Reset", Command::Reset);
    ImGui::Separator();
    item("Faster", Command::Faster, false, app.speed() < App::kMaxSpeed);
    item("Slower", Command::Slower, false, app.speed() > App::kMinSpeed);
    ImGui::Separator();
    item("Next planner", Command::NextPlanner);
    item("Previous planner", Command::PreviousPlanner);
    item("Known world", Command::ToggleWorld, app.pane(0).config().knownWorld);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    item("Fit to window", Command::Fit);
    item("Zoom in", Command::ZoomIn);
    item("Zoom out", Command::ZoomOut);
    ImGui::MenuItem("Cell numbers", nullptr, &app.settings().showNumbers);
    item("Light theme", Command::Theme, app.settings().theme == "light");
    item("Presentation mode", Command::Presentation, app.settings().presentation);
    item("Controls panel", Command::ToggleControls, app.settings().showControls);
    item("Algorithm panel", Command::ToggleAlgorithm, app.settings().showAlgorithm);
    ImGui::Separator();
    if (ImGui::MenuItem("Single planner", shortcutText(Command::Compare), app.paneCount() == 1)) app.setPaneCount(1);
    for (int n = 2; n <= 4; ++n) {
      const std::string label = "Compare " + std::to_string(n) + " planners";
      if (ImGui::MenuItem(label.c_str(), n == 2 ? shortcutText(Command::Compare) : nullptr, app.paneCount() == n))
        app.setPaneCount(n);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    item("Shortcuts", Command::Help, ui.showHelp);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

std::vector<const PlannerInfo*> plannersInMenuOrder() {
  std::vector<const PlannerInfo*> order;
  for (const PlannerKind kind : {PlannerKind::Static, PlannerKind::Dynamic})
    for (const PlannerInfo& info : plannerRegistry())
      if (info.kind == kind) order.push_back(&info);
  return order;
}

static void drawPlannerSection(App& app) {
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

static void drawRunSection(App& app) {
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
  if (ImGui::SliderFloat("Speed", &stepsPerSecond, App::kMinSpeed, App::kMaxSpeed, "%.0f steps/s", ImGuiSliderFlags_Logarithmic))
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

static void drawEditSection(App& app) {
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

static void drawMetrics(App& app) {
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
    row("Trajectory cost", render::formatValue(r.cost));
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

void drawControls(App& app, const render::Rect& area) {
  fixedWindow("Controls", area);
  if (ImGui::CollapsingHeader("Planner", ImGuiTreeNodeFlags_DefaultOpen)) drawPlannerSection(app);
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) drawRunSection(app);
  if (ImGui::CollapsingHeader("Edit", ImGuiTreeNodeFlags_DefaultOpen)) drawEditSection(app);
  if (ImGui::CollapsingHeader("Metrics", ImGuiTreeNodeFlags_DefaultOpen)) drawMetrics(app);
  ImGui::End();
}

static void drawPseudoCode(const RunController& run) {
  const PlannerInfo* info = findPlanner(run.config().plannerId);
  if (!info) return;
  const PseudoCode& code = info->pseudo;
  ImGui::TextDisabled("%s", code.title.c_str());
  const int hl = run.hasLastStep() ? code.line(run.lastStep()) : -1;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 hlColor = ImGui::GetColorU32(ImGuiCol_Header);
  for (int i = 0; i < static_cast<int>(code.lines.size()); ++i) {
    const std::string& line = code.lines[static_cast<size_t>(i)];
    if (i == hl) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      const float wrap = std::max(1.0f, ImGui::GetContentRegionAvail().x);
      const ImVec2 size = ImGui::CalcTextSize(line.empty() ? " " : line.c_str(), nullptr, false, wrap);
      dl->AddRectFilled(ImVec2(p.x - 2, p.y), ImVec2(p.x + std::max(size.x, ImGui::GetContentRegionAvail().x), p.y + size.y),
                        hlColor);
      if (run.stepsTaken() != 0 && ImGui::GetScrollMaxY() > 0) ImGui::SetScrollHereY(0.5f);
    }
    ImGui::TextUnformatted(line.empty() ? " " : line.c_str());
  }
}

static void drawLog(const RunController& run) {
  const bool atBottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2.0f;
  if (run.log().empty()) ImGui::TextDisabled("Press Space to run, N to step one expansion.");
  // Wrapped lines differ in height, which a list clipper cannot skip over:
  // every line is laid out (the log keeps at most kMaxLogLines).
  for (const std::string& line : run.log()) ImGui::TextUnformatted(line.c_str());
  if (atBottom) ImGui::SetScrollHereY(1.0f);
}

void drawSidePanel(App& app, const render::Rect& area) {
  fixedWindow("Algorithm", area);
  const RunController& run = app.pane(app.selectedPane());
  const float avail = ImGui::GetContentRegionAvail().y;
  // Long lines wrap at the panel's edge (nothing is cut off on a small screen).
  ImGui::BeginChild("code", ImVec2(0, avail * 0.55f), true);
  ImGui::PushTextWrapPos(0.0f);
  drawPseudoCode(run);
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  if (!app.messages().empty()) {
    // Files and errors, in full (the status line clips them).
    ImGui::TextUnformatted("Messages");
    const float lineH = ImGui::GetTextLineHeightWithSpacing();
    const float h = std::min(static_cast<float>(app.messages().size()), 4.0f) * lineH + lineH * 0.6f;
    ImGui::BeginChild("messages", ImVec2(0, h), true);
    for (const AppMessage& m : app.messages()) {
      if (m.error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
      ImGui::TextWrapped("%s", m.text.c_str());
      if (m.error) ImGui::PopStyleColor();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2.0f) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
  }
  ImGui::TextUnformatted("Log");
  ImGui::BeginChild("log", ImVec2(0, 0), true);
  ImGui::PushTextWrapPos(0.0f);
  drawLog(run);
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  ImGui::End();
}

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
    if (bi >= 0) lines.push_back(std::string(what) + ": " + app.pane(bi).displayName() + " (" + render::formatValue(bv) + ")");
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
