// Menus, the controls panel (planner, run, edit, metrics), the side panel
// (pseudo-code, narration), and the dialogs.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>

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

void App::applyStyle() {
  const bool light = settings_.theme == "light";
  const std::string theme = light ? "light" : "dark";
  if (styleApplied_ && appliedTheme_ == theme && appliedPresentation_ == settings_.presentation) return;
  if (light) ImGui::StyleColorsLight();
  else ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0.0f;
  st.FrameRounding = 3.0f;
  const render::Fonts& f = settings_.presentation ? options_.largeFonts : options_.fonts;
  if (f.ui) ImGui::GetIO().FontDefault = f.ui;
  appliedTheme_ = theme;
  appliedPresentation_ = settings_.presentation;
  styleApplied_ = true;
}

void App::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  // A menu item and its key run the same command; the key column comes from the key table.
  auto item = [&](const char* label, Command c, bool selected = false, bool enabled = true) {
    if (ImGui::MenuItem(label, shortcutText(c), selected, enabled)) runCommand(c);
  };
  if (ImGui::BeginMenu("File")) {
    item("New grid...", Command::NewGrid);
    item("Open...", Command::Open);
    if (ImGui::BeginMenu("Open recent", !settings_.recentFiles.empty())) {
      std::string chosen;
      for (const std::string& f : settings_.recentFiles)
        if (ImGui::MenuItem(f.c_str())) chosen = f;
      ImGui::EndMenu();
      if (!chosen.empty()) requestOpen(chosen);
    }
    item("Save", Command::Save);
    item("Save as...", Command::SaveAs);
    if (ImGui::MenuItem("Terrain costs...", nullptr, showTerrain_)) showTerrain_ = !showTerrain_;
    ImGui::Separator();
    if (ImGui::MenuItem(recorder_.active() ? "Stop recording" : "Record...",
                        recorder_.active() ? shortcutText(Command::Cancel) : nullptr)) {
      if (recorder_.active()) stopRecording();
      else {
        fileAction_ = FileAction::RecordDir;
        fileDialog_.open(FileDialog::Mode::Folder, kRecordDialogTitle, settings_.recordDir);
      }
    }
    item("Screenshot", Command::Screenshot);
    ImGui::Separator();
    item("Quit", Command::Quit);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    item("Undo", Command::Undo, false, doc_.history.canUndo());
    item("Redo", Command::Redo, false, doc_.history.canRedo());
    ImGui::Separator();
    item("Wall tool", Command::WallTool, tool_ == Tool::Wall);
    item("Erase tool", Command::EraseTool, tool_ == Tool::Erase);
    item("Terrain brush", Command::TerrainTool, tool_ == Tool::Terrain);
    item("Smaller brush", Command::SmallerBrush, false, settings_.brush > 1);
    item("Larger brush", Command::LargerBrush, false, settings_.brush < 15);
    if (ImGui::MenuItem("Clear all walls")) {
      Grid g(doc_.grid.width(), doc_.grid.height(), doc_.grid.connectivity());
      replaceGrid(std::move(g), doc_.start, doc_.goal, "clear");
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Run")) {
    item(playing() ? "Pause" : "Play", Command::PlayPause);
    item("Step expansion", Command::StepExpansion);
    item("Step move", Command::StepMove);
    item("Run to end", Command::RunToEnd);
    item("Reset", Command::Reset);
    ImGui::Separator();
    item("Faster", Command::Faster, false, speed() < kMaxSpeed);
    item("Slower", Command::Slower, false, speed() > kMinSpeed);
    ImGui::Separator();
    item("Next planner", Command::NextPlanner);
    item("Previous planner", Command::PreviousPlanner);
    item("Known world", Command::ToggleWorld, pane(0).config().knownWorld);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    item("Fit to window", Command::Fit);
    item("Zoom in", Command::ZoomIn);
    item("Zoom out", Command::ZoomOut);
    ImGui::MenuItem("Cell numbers", nullptr, &settings_.showNumbers);
    item("Light theme", Command::Theme, settings_.theme == "light");
    item("Presentation mode", Command::Presentation, settings_.presentation);
    item("Controls panel", Command::ToggleControls, settings_.showControls);
    item("Algorithm panel", Command::ToggleAlgorithm, settings_.showAlgorithm);
    ImGui::Separator();
    if (ImGui::MenuItem("Single planner", shortcutText(Command::Compare), paneCount() == 1)) setPaneCount(1);
    for (int n = 2; n <= 4; ++n) {
      const std::string label = "Compare " + std::to_string(n) + " planners";
      if (ImGui::MenuItem(label.c_str(), n == 2 ? shortcutText(Command::Compare) : nullptr, paneCount() == n))
        setPaneCount(n);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    item("Shortcuts", Command::Help, showHelp_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::drawControls(const render::Rect& area) {
  fixedWindow("Controls", area);
  if (ImGui::CollapsingHeader("Planner", ImGuiTreeNodeFlags_DefaultOpen)) drawPlannerSection();
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) drawRunSection();
  if (ImGui::CollapsingHeader("Edit", ImGuiTreeNodeFlags_DefaultOpen)) drawEditSection();
  if (ImGui::CollapsingHeader("Metrics", ImGuiTreeNodeFlags_DefaultOpen)) drawMetrics();
  ImGui::End();
}

std::vector<const PlannerInfo*> plannersInMenuOrder() {
  std::vector<const PlannerInfo*> order;
  for (const PlannerKind kind : {PlannerKind::Static, PlannerKind::Dynamic})
    for (const PlannerInfo& info : plannerRegistry())
      if (info.kind == kind) order.push_back(&info);
  return order;
}

void App::drawPlannerSection() {
  for (int i = 0; i < paneCount(); ++i) {
    ImGui::PushID(i);
    RunController& run = pane(i);
    const std::string label = paneCount() == 1 ? "Planner" : "Pane " + std::to_string(i + 1);
    const bool terrain = !doc_.grid.unitCosts();
    const bool comboOpen = ImGui::BeginCombo(label.c_str(), run.displayName().c_str());
    if (!comboOpen && ImGui::IsItemHovered())
      if (const PlannerInfo* info = run.info()) plannerTooltip(*info, doc_.grid.connectivity(), terrain);
    if (comboOpen) {
      // Grouped by kind (PageUp / PageDown go through the same order).
      std::optional<PlannerKind> group;
      for (const PlannerInfo* info : plannersInMenuOrder()) {
        if (info->kind != group) {
          group = info->kind;
          ImGui::TextDisabled(info->kind == PlannerKind::Static ? "classic" : "dynamic (the paper)");
        }
        // A planner that cannot run on this grid is shown, disabled, with the reason.
        const bool usable = info->supports(doc_.grid.connectivity());
        if (ImGui::Selectable(info->name.c_str(), info->id == run.config().plannerId,
                              usable ? ImGuiSelectableFlags_None : ImGuiSelectableFlags_Disabled))
          setPanePlanner(i, info->id);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
          plannerTooltip(*info, doc_.grid.connectivity(), terrain);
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
        if (changed) {
          const bool wasActive = anyActive();
          run.setConfig(c);
          if (wasActive) resetRun();
        }
      }
    ImGui::PopID();
  }
  if (paneCount() == 1 && ImGui::Button("Compare planners...")) setPaneCount(2);
  else if (paneCount() > 1) {
    int n = paneCount();
    if (ImGui::SliderInt("Panes", &n, 1, 4)) setPaneCount(n);
  }

  ImGui::Separator();
  const RunConfig& c = pane(0).config();
  if (ImGui::BeginCombo("Heuristic", heuristicLabel(c.heuristic))) {
    if (ImGui::Selectable("default (tightest admissible)", !c.heuristic)) setHeuristic(std::nullopt);
    for (Heuristic h : {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Euclidean, Heuristic::Chebyshev,
                        Heuristic::Zero}) {
      std::string name(heuristicName(h));
      if (!isAdmissible(h, doc_.grid.connectivity())) name += " (inadmissible here)";
      if (ImGui::Selectable(name.c_str(), c.heuristic == h)) setHeuristic(h);
    }
    ImGui::EndCombo();
  }
  int tie = c.tieBreak == TieBreak::LargerG ? 0 : 1;
  if (ImGui::Combo("Tie-break", &tie, "larger g first\0smaller g first\0"))
    setTieBreak(tie == 0 ? TieBreak::LargerG : TieBreak::SmallerG);
  int conn = doc_.grid.connectivity() == Connectivity::Four ? 0 : 1;
  ImGui::TextUnformatted("Moves");
  ImGui::SameLine();
  if (ImGui::RadioButton("4", &conn, 0)) setConnectivity(Connectivity::Four);
  ImGui::SameLine();
  if (ImGui::RadioButton("8 (no corner cutting)", &conn, 1)) setConnectivity(Connectivity::Eight);
  int known = c.knownWorld ? 0 : 1;
  ImGui::TextUnformatted("World");
  ImGui::SameLine();
  if (ImGui::RadioButton("known", &known, 0)) setKnownWorld(true);
  ImGui::SameLine();
  if (ImGui::RadioButton("unknown", &known, 1)) setKnownWorld(false);
  helpMarker("Known: the agent knows the true world; painting tells the planner at once.\n"
             "Unknown: the agent assumes unknown cells are free and senses the cells within the sensor radius "
             "after every move; painting changes the true world and the agent notices when it senses it.");
  if (!c.knownWorld) {
    int r = c.sensorRadius;
    if (ImGui::SliderInt("Sensor radius", &r, 1, 10)) setSensorRadius(r);
  }
}

void App::drawRunSection() {
  const float bw = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button(playing() ? "Pause" : "Play", ImVec2(bw, 0))) togglePlay();
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(bw, 0))) stepOnce(Granularity::Expansion);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one expansion (N or Right)");
  ImGui::SameLine();
  if (ImGui::Button("Step move", ImVec2(bw, 0))) stepOnce(Granularity::Move);
  if (ImGui::Button("Run to end", ImVec2(bw, 0))) runToEnd();
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(bw, 0))) resetRun();
  ImGui::SameLine();
  if (ImGui::Button(recorder_.active() ? "Stop rec" : "Record", ImVec2(bw, 0))) {
    if (recorder_.active()) stopRecording();
    else {
      fileAction_ = FileAction::RecordDir;
      fileDialog_.open(FileDialog::Mode::Folder, kRecordDialogTitle, settings_.recordDir);
    }
  }
  float stepsPerSecond = speed();
  if (ImGui::SliderFloat("Speed", &stepsPerSecond, kMinSpeed, kMaxSpeed, "%.0f steps/s", ImGuiSliderFlags_Logarithmic))
    setSpeed(stepsPerSecond);
  helpMarker("From one step per second to thousands per frame; big runs are spread over frames. "
             "The , and . keys halve and double it.");
  int g = granularity() == Granularity::Expansion ? 0 : 1;
  ImGui::TextUnformatted(paneCount() > 1 ? "Step panes by" : "Play by");
  ImGui::SameLine();
  if (ImGui::RadioButton("expansion", &g, 0)) setGranularity(Granularity::Expansion);
  ImGui::SameLine();
  if (ImGui::RadioButton("agent move", &g, 1)) setGranularity(Granularity::Move);
}

void App::drawEditSection() {
  int t = static_cast<int>(tool_);
  if (ImGui::RadioButton("Wall (B)", &t, 0)) tool_ = Tool::Wall;
  ImGui::SameLine();
  if (ImGui::RadioButton("Erase (E)", &t, 1)) tool_ = Tool::Erase;
  ImGui::SameLine();
  if (ImGui::RadioButton("Terrain (H)", &t, 2)) setTerrainLetter(terrainLetter_);
  // The palette: the costs table's passable letters, the brush's one highlighted.
  int shown = 0;
  for (char l : doc_.costs.letters()) {
    const int cost = doc_.costs.costOf(l);
    if (cost <= 0) continue;
    const std::string label = std::string(1, l) + " " + std::to_string(cost) + "##terrain" + std::to_string(shown);
    if (shown++ % 7) ImGui::SameLine();
    if (ImGui::Selectable(label.c_str(), tool_ == Tool::Terrain && l == terrainLetter_, 0,
                          ImVec2(ImGui::GetFontSize() * 2.6f, 0)))
      setTerrainLetter(l);
  }
  if (ImGui::SmallButton("Terrain costs...")) showTerrain_ = true;
  int b = settings_.brush;
  if (ImGui::SliderInt("Brush", &b, 1, 15)) setBrush(b);
  if (ImGui::Button("New grid...")) openNewGridPopup_ = true;
  ImGui::SameLine();
  if (ImGui::Button("Undo")) undo();
  ImGui::SameLine();
  if (ImGui::Button("Redo")) redo();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("Left drag paints, right drag erases; drag S / G to move them. Wheel zooms.");
  ImGui::PopTextWrapPos();
}

void App::drawMetrics() {
  const RunController& run = pane(selected_);
  const NavigationResult r = run.result();
  if (paneCount() > 1) ImGui::Text("Pane %d: %s", selected_ + 1, run.displayName().c_str());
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

void App::drawSidePanel(const render::Rect& area) {
  fixedWindow("Algorithm", area);
  const RunController& run = pane(selected_);
  const float avail = ImGui::GetContentRegionAvail().y;
  // Long lines wrap at the panel's edge (nothing is cut off on a small screen).
  ImGui::BeginChild("code", ImVec2(0, avail * 0.55f), true);
  ImGui::PushTextWrapPos(0.0f);
  drawPseudoCode(run);
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  if (!messages_.empty()) {
    // Files and errors, in full (the status line clips them).
    ImGui::TextUnformatted("Messages");
    const float lineH = ImGui::GetTextLineHeightWithSpacing();
    const float h = std::min(static_cast<float>(messages_.size()), 4.0f) * lineH + lineH * 0.6f;
    ImGui::BeginChild("messages", ImVec2(0, h), true);
    for (const AppMessage& m : messages_) {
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

void App::drawPseudoCode(const RunController& run) {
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

void App::drawLog(const RunController& run) {
  const bool atBottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2.0f;
  if (run.log().empty()) ImGui::TextDisabled("Press Space to run, N to step one expansion.");
  // Wrapped lines differ in height, which a list clipper cannot skip over:
  // every line is laid out (the log keeps at most kMaxLogLines).
  for (const std::string& line : run.log()) ImGui::TextUnformatted(line.c_str());
  if (atBottom) ImGui::SetScrollHereY(1.0f);
}

void App::drawNewGridDialog() {
  if (openNewGridPopup_) {
    ImGui::OpenPopup("New grid");
    openNewGridPopup_ = false;
    genParams_.width = doc_.grid.width();
    genParams_.height = doc_.grid.height();
    genParams_.connectivity = doc_.grid.connectivity();
  }
  if (!ImGui::BeginPopupModal("New grid", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputInt("Width", &genParams_.width);
  ImGui::InputInt("Height", &genParams_.height);
  genParams_.width = std::clamp(genParams_.width, 2, 2048);
  genParams_.height = std::clamp(genParams_.height, 2, 2048);
  if (ImGui::BeginCombo("Generator", std::string(generatorLabel(genParams_.kind)).c_str())) {
    for (GeneratorKind k : kGeneratorKinds)
      if (ImGui::Selectable(std::string(generatorLabel(k)).c_str(), k == genParams_.kind)) genParams_.kind = k;
    ImGui::EndCombo();
  }
  if (genParams_.kind != GeneratorKind::Empty) {
    ImGui::InputScalar("Seed", ImGuiDataType_U64, &genParams_.seed);
    helpMarker("The same seed gives the same map on every machine: a class can share \"seed 42\".");
  }
  if (genParams_.kind == GeneratorKind::Random) {
    float d = static_cast<float>(genParams_.density);
    if (ImGui::SliderFloat("Density", &d, 0.0f, 0.6f, "%.2f")) genParams_.density = d;
  }
  int conn = genParams_.connectivity == Connectivity::Four ? 0 : 1;
  if (ImGui::RadioButton("4-connected", &conn, 0)) genParams_.connectivity = Connectivity::Four;
  ImGui::SameLine();
  if (ImGui::RadioButton("8-connected", &conn, 1)) genParams_.connectivity = Connectivity::Eight;
  if (ImGui::Button("Create") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
    newGrid(genParams_);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void App::drawDialogs() {
  drawFilePrompts();
  drawTerrainWindow();
  drawNewGridDialog();
  if (openAutosavePopup_) {
    ImGui::OpenPopup("Restore unsaved map?");
    openAutosavePopup_ = false;
  }
  if (ImGui::BeginPopupModal("Restore unsaved map?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The last session ended with unsaved changes.\nRestore that map?");
    if (!offerAutosave_) ImGui::CloseCurrentPopup();  // answered, also through answerAutosave()
    if (ImGui::Button("Restore")) answerAutosave(true);
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answerAutosave(false);
    ImGui::EndPopup();
  }
}

void App::drawHelp() {
  helpDrawn_.clear();
  if (!showHelp_) return;
  // Inside the screen at any size: its rows wrap instead of running off the edge.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 most(std::max(200.0f, display.x - 40.0f), std::max(150.0f, display.y - 60.0f));
  ImGui::SetNextWindowSize(ImVec2(std::min(ImGui::GetFontSize() * 36.0f, most.x), std::min(560.0f, most.y)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowSizeConstraints(ImVec2(160, 120), most);
  if (ImGui::Begin("Help", &showHelp_)) {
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
        helpDrawn_.push_back(row);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

std::vector<std::string> App::summaryLines() {
  std::vector<std::string> lines;
  // Who did best on each of the paper's metrics, among the panes that reached the goal.
  auto best = [&](const char* what, auto value) {
    int bi = -1;
    double bv = kInf;
    for (int i = 0; i < paneCount(); ++i) {
      const NavigationResult r = pane(i).result();
      if (r.reached && value(r) < bv) {
        bv = value(r);
        bi = i;
      }
    }
    if (bi >= 0) lines.push_back(std::string(what) + ": " + pane(bi).displayName() + " (" + render::formatValue(bv) + ")");
  };
  best("Fewest expansions", [](const NavigationResult& r) { return static_cast<double>(r.expanded); });
  best("Cheapest trajectory", [](const NavigationResult& r) { return r.cost; });
  best("Least planning time (ms)", [](const NavigationResult& r) { return r.planningMillis; });
  for (int i = 0; i < paneCount(); ++i)
    if (!pane(i).result().reached) lines.push_back(pane(i).displayName() + ": " + pane(i).statusText());
  return lines;
}

// The summary sits in a strip the grid window keeps free below the panes and
// the comparison table (summaryRect_), so it never covers a pane.
void App::drawSummary() {
  if (!showSummary_ || summaryRect_.height() < 1.0f) return;
  ImGui::SetNextWindowPos(summaryRect_.min);
  ImGui::SetNextWindowSize(ImVec2(summaryRect_.width(), summaryRect_.height()));
  if (ImGui::Begin("Run summary", &showSummary_,
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar)) {
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& line : summaryLines()) ImGui::BulletText("%s", line.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

}  // namespace replan::ui
