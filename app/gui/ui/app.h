// The GUI's logic: one object that builds the whole interface for an ImGui
// frame (menus, panels, the grid panes and their mouse editing, shortcuts,
// stepping the runs). It knows nothing about GLFW: the host (main.cpp, or a
// test under OSMesa) owns the window/context, feeds ImGui its input, calls
// frame() between ImGui::NewFrame() and ImGui::Render(), and renders.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autosave.h"
#include "document.h"
#include "editor.h"
#include "panels.h"
#include "recorder.h"
#include "replan/generators.h"
#include "replan/lesson.h"
#include "replan/render/draw.h"
#include "replan/render/fonts.h"
#include "replan/session/playback.h"
#include "replan/session/run_spec.h"
#include "run_controller.h"
#include "run_scheduler.h"
#include "settings.h"
#include "shortcuts.h"

namespace replan::ui {

struct AppOptions {
  std::string configDir;           // settings.ini and the autosave; empty = defaultConfigDir()
  std::vector<std::string> files;  // from the command line: a .map (or a .scen naming its map, or a .lesson)
  render::Fonts fonts;             // normal size (render::addFonts)
  render::Fonts largeFonts;        // presentation mode; may equal `fonts`
  bool persist = true;             // false: never write settings or autosave (tests)
  std::vector<std::string> planners;  // registry ids: one = that planner, 2-4 = compare mode
  std::optional<bool> knownWorld;     // overrides the saved setting
  double autosaveSeconds = 30.0;      // while there are unsaved changes
};

// A line of the Log panel's "Messages": what happened to files, and errors in full.
struct AppMessage {
  std::string text;
  bool error = false;
};

// The answers of the "unsaved changes" prompt (before quitting or opening another map).
enum class UnsavedAnswer : uint8_t { Save, Discard, Cancel };

enum class Tool : uint8_t { Wall, Erase, Terrain };

// The registry's planners as the planner menu lists them: classic first, then
// dynamic, registry order within each group. The PageUp/PageDown keys cycle in it.
std::vector<const PlannerInfo*> plannersInMenuOrder();
// "planners that do: astar, dijkstra, ..." (those that run on weighted terrain), for refusals.

class App {
 public:
  // The speed slider's range (steps per second).
  static constexpr float kMinSpeed = 1.0f, kMaxSpeed = 1e6f;
  // Presentation mode: how much larger cell numbers, markers and lines get (render::DrawStyle::scale).
  static constexpr float kPresentationScale = 1.5f;

  explicit App(AppOptions options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // The whole UI for one frame. A GL context must be current.
  void frame();

  // --- quitting (app_files.cpp) ----------------------------------------------
  // Ctrl+Q, File > Quit and the host's window close: with unsaved changes
  // this asks Save / Discard / Cancel first. Quitting writes the settings; if
  // that fails the user is told once and the app keeps running.
  void requestQuit();
  // The session ends without asking (SIGTERM, SIGHUP, Ctrl+C in the
  // terminal): unsaved changes go to the autosave, offered at the next start.
  // If the autosave cannot be written the app keeps running and says so.
  void quitToAutosave();
  // True once quitting may go ahead: the host closes the window.
  bool wantsQuit() const { return quitRequested_; }
  // Writes what quitting did not write yet (a host that ends without
  // requestQuit, a test): the settings, and the autosave of unsaved changes;
  // failures go to stderr. Call once before the GL context goes away.
  void shutdown();

  Settings& settings() { return settings_; }
  // "replan - maze.map*" (* = unsaved changes), or "replan - TITLE" while a
  // lesson is open, for the host's window title.
  std::string windowTitle() const;
  const std::string& configDir() const { return configDir_; }

  // --- actions (menus, shortcuts and tests use the same entry points) ------
  void togglePlay() { scheduler_.togglePlay(); }
  void play() { scheduler_.play(); }
  void pause() { scheduler_.pause(); }
  bool playing() const { return scheduler_.playing(); }
  void stepOnce(Granularity g) { scheduler_.stepOnce(g); }
  void runToEnd() { scheduler_.runToEnd(); }
  void resetRun();
  void undo();
  void redo();
  // Steps per second: the saved setting, or an open lesson's own speed
  // (which the slider and the keys then change, not the saved one).
  float speed() const { return scheduler_.lessonSpeed().value_or(settings_.speed); }
  const char* stepUnit() const { return scheduler_.stepUnit(); }  // "steps", or "moves" in a lesson played by move
  void setSpeed(float stepsPerSecond);
  // The , and . keys: the speed times `factor`, within the slider's range.
  void scaleSpeed(float factor);
  void setGranularity(Granularity g) { scheduler_.setGranularity(g); }
  Granularity granularity() const { return scheduler_.granularity(); }
  void setTool(Tool t) { tool_ = t; }
  Tool tool() const { return tool_; }
  // The terrain brush: paints `letter` of the document's costs table with its
  // cost (selects the Terrain tool). False (a message) for a letter the table
  // does not give or gives cost 0.
  bool setTerrainLetter(char letter);
  char terrainLetter() const { return terrainLetter_; }
  // The H key: the Terrain tool, or with it already chosen the next letter of the table.
  void cycleTerrainLetter();
  // --- terrain costs (app_terrain.cpp) ------------------------------------------
  // Reads a costs file for the current map: an unchanged map with a file is
  // read again with it (its letters take the file's costs); an untitled or
  // edited one keeps its cells, each cost following its letter to the file's
  // cost. The map remembers the file and saves to it. False + message
  // ("file:line: ...") on failure, nothing changed.
  bool loadCostsFile(const std::string& path);
  // Sets (or adds) a letter's cost in the table; the cells drawn with that
  // letter take the new cost (undoable). False + message when refused.
  bool setLetterCost(char letter, int cost);
  void showTerrainWindow(bool on) { panels_.showTerrain = on; }
  bool terrainWindowVisible() const { return panels_.showTerrain; }
  void setBrush(int size);
  // 1 = single planner; 2..4 = compare mode with that many panes.
  void setPaneCount(int n);
  void setPanePlanner(int pane, const std::string& plannerId);
  // One of a pane's planner parameters (ParamSpec id); a running comparison restarts.
  void setPaneParam(int pane, const std::string& paramId, double value);
  // The selected pane's next (+1) or previous (-1) planner in the planner
  // menu's order, wrapping, skipping those this grid's connectivity cannot run.
  void cyclePlanner(int direction);
  void setKnownWorld(bool known);
  void setSensorRadius(int r);
  void setHeuristic(std::optional<Heuristic> h);
  void setTieBreak(TieBreak t);
  void setConnectivity(Connectivity c);
  void newGrid(const GeneratorParams& p);  // undoable; the new map is untitled
  void clearWalls();                       // undoable; keeps size, start and goal
  // --- files (app_files.cpp) ---------------------------------------------------
  // What the menus and shortcuts do: asks before unsaved changes or another
  // file would be lost.
  void requestOpen(const std::string& path);  // unsaved changes: asks first
  void save();                                // Ctrl+S: the document's file, or Save As when untitled
  void saveAs();                              // the file dialog
  void requestSave(const std::string& path);  // another existing file: asks before overwriting it
  void requestRecording(const std::string& dir);  // a folder holding frames: asks before overwriting them
  // Direct actions, no questions (the prompts end in these).
  bool openFile(const std::string& path);  // false + message on failure; a .lesson opens and plays the lesson
  bool saveFile(const std::string& path);
  // --- run files (app_run_file.cpp) --------------------------------------------
  // File > Save run...: the file dialog; the map, start, goal, panes, options
  // and an open lesson's timeline as a .run file (session::RunSpec's text),
  // which File > Open (and `replan-cli render --spec`) opens again as it was.
  void saveRunAs();
  void requestSaveRun(const std::string& path);  // an existing file: asks before overwriting it
  bool saveRunFile(const std::string& path);      // false + message on failure
  // The file dialog's answer for what it was opened for (the request* above).
  void fileChosen(FileAction action, const std::string& path);
  void fileDialogCancelled(FileAction action);
  void startRecording(const std::string& dir);
  void stopRecording();
  bool recording() const { return recorder_.active(); }
  // Writes the panes as one PNG; returns its path ("" on failure).
  std::string screenshot(const std::string& path = "");
  void setPresentation(bool on);
  void setTheme(const std::string& name);
  // What a key binding does (shortcuts.h); the menus call the same actions.
  void runCommand(Command c);

  // --- state, for panels and tests ------------------------------------------
  Document& document() { return doc_; }
  const Document& document() const { return doc_; }
  int paneCount() const { return scheduler_.paneCount(); }
  RunController& pane(int i) { return scheduler_.run(i); }
  const RunController& pane(int i) const { return scheduler_.run(i); }
  // Where pane i's grid was drawn in the last frame (screen pixels).
  const render::GridTransform& paneTransform(int i) const { return paneView(i).xf; }
  const render::Rect& paneGridArea(int i) const { return paneView(i).gridArea; }
  // What pane i draws now, and its renderer (cell colours of the last frame).
  session::GridScene paneScene(int i) const { return sceneFor(i); }
  const render::GridRenderer& paneRenderer(int i) const { return paneView(i).renderer; }
  const render::ViewState& view() const { return view_; }
  // The first line of the hover tooltip over pane i's cell: "(3,4)  free, cost 3 's', start".
  std::string hoverText(int pane, Point cell) const;
  int selectedPane() const { return selected_; }
  const std::string& message() const { return message_; }
  bool summaryVisible() const { return panels_.showSummary; }
  int framesRecorded() const { return recorder_.frames(); }
  // Time the last frame() spent stepping the runs.
  double lastStepMillis() const { return scheduler_.pacer().stepMillis(); }
  bool autosaveOffered() const { return offerAutosave_; }
  // Waits for a background autosave still running and takes its outcome.
  void settleAutosave() { autosave_.settle(); }
  // UI-thread time of the last background autosave's start (the grid copy).
  double lastAutosaveUiMillis() const { return autosave_.lastUiMillis(); }
  // The answer to "restore the unsaved map of the last session?".
  void answerAutosave(bool restore);
  // The prompts that guard the user's files, and their answers (the buttons call these).
  bool unsavedPromptOpen() const { return unsavedPromptOpen_; }
  void answerUnsaved(UnsavedAnswer a);
  // What the unsaved prompt waits to do: open pendingPath() (else quit).
  bool pendingOpen() const { return pending_ == Pending::Open; }
  const std::string& pendingPath() const { return pendingPath_; }
  bool overwritePromptOpen() const { return !overwriteTarget_.empty(); }
  const std::string& overwriteTarget() const { return overwriteTarget_; }
  bool overwriteIsRecording() const { return overwriteRecording_; }  // else a map or a run file
  bool overwriteIsRun() const { return overwriteRun_; }
  void answerOverwrite(bool overwrite);
  // File and system messages of this session, oldest first.
  const std::deque<AppMessage>& messages() const { return messages_; }
  bool fileDialogOpen() const { return panels_.fileDialog.isOpen(); }
  bool helpVisible() const { return panels_.showHelp; }
  // The lesson being played (app_lesson.cpp; a .lesson, or a .run with a
  // timeline): nullptr when none is open. Editing the map keeps it (a replay
  // starts on the edited map); another map, a new grid, other planners or
  // options close it.
  const session::RunSpec* lesson() const { return scheduler_.lesson(); }
  const session::Playback* lessonPlayback() const { return scheduler_.lessonPlayback(); }
  // The lesson waits on its title card (opened, or R): Space starts it.
  bool atTitleCard() const { return scheduler_.atTitleCard(); }
  // The runs' playback (any run, lesson or not); nullptr while nothing runs.
  const session::Playback* playback() const { return scheduler_.playback(); }
  // The run the map and the panes make now (what Save run writes).
  session::RunSpec runSpec() const { return scheduler_.spec(); }
  // The caption line the last frame drew over the panes.
  const std::string& captionDrawn() const { return lastCaptionDrawn_; }
  // The rows the Help window drew in the last frame (empty when it is closed).
  const std::vector<HelpRow>& helpDrawn() const { return panels_.helpDrawn; }
  // What the panels keep between frames (panels.h).
  PanelState& panels() { return panels_; }
  const PanelState& panels() const { return panels_; }
  // Pane rectangles and the run summary's strip from the last frame (tests:
  // the summary never covers a pane).
  const render::Rect& paneRect(int i) const { return paneView(i).rect; }
  const render::Rect& summaryRect() const { return panels_.summaryRect; }
  // The status line below the panes: the document, the recording, the frame
  // rate (while playing, when it fits `width` on one line) and the message;
  // the window wraps it.
  std::string statusText(float width = 0.0f) const;
  const render::Rect& statusRect() const { return statusRect_; }

 private:
  // What the GUI keeps of pane i besides its run (scheduler_.run(i)).
  struct PaneView {
    render::GridRenderer renderer;
    render::GridTransform xf;
    render::Rect gridArea;
    render::Rect rect;
  };
  enum class Drag : uint8_t { None, Paint, Erase, MoveStart, MoveGoal, Pan };

  // app.cpp: the panes, run options, messages, drawing style
  bool anyActive() const { return scheduler_.anyActive(); }
  bool allDone() const { return scheduler_.allDone(); }
  // One PaneView per pane of the scheduler (a removed pane's texture is released).
  void syncPaneViews();
  const PaneView& paneView(int i) const { return *views_[static_cast<size_t>(i)]; }
  PaneView& paneView(int i) { return *views_[static_cast<size_t>(i)]; }
  void noteAll(const std::string& line) { scheduler_.noteAll(line); }
  void setMessage(std::string m);      // the status line only
  void inform(std::string m);          // status line and Messages
  void reportError(std::string m);     // status line, Messages and stderr, in full
  void applyRunConfig(const std::function<void(RunConfig&)>& change);
  session::GridScene sceneFor(int pane) const;
  render::DrawStyle drawStyle() const;
  Notes notes();  // the status line, Messages and stderr, for the parts
  void applyStyle();

  // app_edit.cpp
  void endStroke();
  void moveEndpoint(bool isStart, Point to);
  // Tells the active runs that doc_'s start and/or goal moved (mid-run).
  void endpointsMoved(bool startMoved, bool goalMoved);
  void applyHistory(const Edit& e, EditSide side);
  // `costs`: the new terrain letters table, undone with the grid.
  void replaceGrid(Grid g, Point start, Point goal, const std::string& label,
                   const std::optional<TerrainCosts>& costs = std::nullopt);
  void markEdited() { editor_.markEdited(); }
  void noteDroppedHistory() { editor_.noteDroppedHistory(); }

  // app_capture.cpp
  void captureRecordingFrame();
  void writePanesPng(const std::string& path);  // throws on failure
  // RGBA of what writePanesPng writes; width x height when both are given (>= 64), else the window's size.
  std::vector<uint8_t> capturePanes(int& width, int& height);

  // app_files.cpp
  enum class Pending : uint8_t { None, Quit, Open };  // what waits for the unsaved changes to be dealt with
  void askUnsaved(Pending what, const std::string& path = "");
  void continuePending();
  void dropPending(const std::string& why);
  bool finishQuit(bool discard);
  void restoreAutosave();
  bool writeSettingsFile();
  std::string settingsPath() const;

  // app_terrain.cpp
  // Every cell whose cost has a letter in doc_.costs takes that letter's cost in `to` (when it has it).
  Grid remapTerrain(const Grid& g, const TerrainCosts& to) const;

  // app_view.cpp: the grid window
  void drawGridWindow(const render::Rect& area);
  void handleGridMouse(int paneIndex, const render::Rect& area, bool hovered);

  // app_lesson.cpp
  // A .lesson or a .run file: a run with a timeline or a title plays as a
  // lesson; a plain one sets up the map, the panes and their options.
  bool openLesson(const std::string& path);
  void closeLesson(const std::string& why) { scheduler_.closeLesson(why); }
  // The caption strip at the top of `area`; returns where the panes begin.
  float drawLessonCaption(ImDrawList* dl, const render::Rect& area, const render::DrawStyle& style);
  // The title card over the panes while the lesson waits on it; `interactive`
  // adds the window's hint (Space starts it).
  void drawLessonTitleCard(ImDrawList* dl, const render::Rect& panesArea, const render::DrawStyle& style,
                           bool interactive);

  // app_keys.cpp: the key bindings
  void handleShortcuts();
  void openFileDialogForMap();
  void zoomCentre(float factor);

  AppOptions options_;
  std::string configDir_;
  Autosave autosave_;
  Settings settings_;
  Document doc_;
  Editor editor_;
  RunScheduler scheduler_;
  std::vector<std::unique_ptr<PaneView>> views_;
  render::ViewState view_;
  render::Rect statusRect_;
  render::Rect captureArea_;  // the panes' area of the last frame, a lesson's caption strip included
  int selected_ = 0;

  Tool tool_ = Tool::Wall;
  char terrainLetter_ = 'g';
  uint8_t strokeCost_ = 0;         // what the stroke being dragged paints (0 = wall)

  Drag drag_ = Drag::None;
  int dragPane_ = -1;
  Point lastCell_{-1, -1};
  int dragButton_ = 0;
  std::optional<Point> dragTarget_;  // where a dragged start/goal would land
  bool spaceDown_ = false;  // a kOnRelease key (Space) is held: a left drag pans
  int releaseKey_ = 0;
  bool spacePanned_ = false;

  PanelState panels_;
  Pending pending_ = Pending::None;
  std::string pendingPath_;          // the file to open after the prompt
  bool unsavedPromptOpen_ = false;   // the prompt shows (pending_ may also wait for a Save As)
  std::string overwriteTarget_;      // a file (or frames folder) the user is asked about
  bool overwriteRecording_ = false;  // the target is a recording's folder or video, else a map
  bool overwriteRun_ = false;        // ... a run file
  bool offerAutosave_ = false;
  bool quitRequested_ = false;
  bool persisted_ = false;                // quitting wrote settings and autosave (or discarded it)
  bool settingsFailureShown_ = false;     // a second Quit goes ahead without the settings
  bool styleApplied_ = false;
  bool appliedPresentation_ = false;
  std::string appliedTheme_;
  std::string themeBeforePresentation_;  // restored when presentation mode ends

  Recorder recorder_;
  bool screenshotRequested_ = false;
  std::vector<std::unique_ptr<render::GridRenderer>> captureRenderers_;

  std::string lastCaptionDrawn_;

  std::string message_;
  std::deque<AppMessage> messages_;
  bool shutDown_ = false;
};

}  // namespace replan::ui
