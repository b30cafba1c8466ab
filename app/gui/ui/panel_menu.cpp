// The main menu bar: every item runs the command its key runs (shortcuts.h).
#include <imgui.h>

#include <string>

#include "app.h"
#include "panel_widgets.h"
#include "panels.h"

namespace replan::ui {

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
    if (ImGui::MenuItem("Save run...")) app.saveRunAs();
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

}  // namespace replan::ui
