// The panels, imgui_demo style: free functions that draw one window, menu or
// prompt for one ImGui frame from the App's public state and act through its
// public actions (the same the shortcuts and the tests call). What only the
// panels need between frames (which windows are open, a dialog's fields) is
// PanelState, which the App keeps.
#pragma once

#include <string>
#include <vector>

#include "file_dialog.h"
#include "replan/generators.h"
#include "replan/grid.h"
#include "replan/render/view.h"
#include "shortcuts.h"

namespace replan::ui {

class App;

// What the file dialog was opened for: its choice goes to App::fileChosen.
enum class FileAction : uint8_t { None, Open, Save, SaveRun, RecordDir, Costs };

struct PanelState {
  FileDialog fileDialog;
  FileAction fileAction = FileAction::None;
  bool openUnsavedPopup = false;    // the next frame opens the "Unsaved changes" prompt
  bool openOverwritePopup = false;  // ... the "Overwrite?" prompt
  bool openAutosavePopup = false;   // ... the "Restore unsaved map?" question
  bool openNewGridPopup = false;
  GeneratorParams genParams;        // the New grid dialog's fields
  bool showHelp = false;
  std::vector<HelpRow> helpDrawn;   // the rows the Help window drew in the last frame
  bool showSummary = false;         // the run summary below a comparison
  bool summaryShownForRun = false;  // it opens once per run by itself
  render::Rect summaryRect;         // its strip below the panes (empty when hidden)
  bool showTerrain = false;
  char newLetter[2] = {0, 0};       // the terrain window's "add a letter" fields
  int newLetterCost = 2;

  void chooseFile(FileAction action, FileDialog::Mode mode, std::string title, const std::string& start,
                  std::string extension = ".map", std::vector<std::string> alsoListed = {}) {
    fileAction = action;
    fileDialog.open(mode, std::move(title), start, std::move(extension), std::move(alsoListed));
  }
};

// panel_menu.cpp, panel_controls.cpp, panel_algorithm.cpp, panel_dialogs.cpp
void drawMenuBar(App& app);
void drawControls(App& app, const render::Rect& area);  // planner, run, edit and metrics sections
void drawSidePanel(App& app, const render::Rect& area);  // pseudo-code, messages and the run's log
void drawNewGridDialog(App& app);
void drawHelp(App& app);
void drawSummary(App& app);
// The run summary's lines: who did best on each metric, and the panes that did not arrive.
std::vector<std::string> summaryLines(const App& app);
// panel_compare.cpp: the grid window's comparison table and a cell's tooltip.
void drawCompareTable(const App& app, float width);
void drawCellTooltip(const App& app, int pane, Point cell);
// panel_terrain.cpp
void drawTerrainWindow(App& app);
// panel_prompts.cpp: the file dialog, and the questions that guard the user's
// files (unsaved changes, overwrite, restore the autosave).
void drawFilePrompts(App& app);

}  // namespace replan::ui
