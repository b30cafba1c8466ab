// Everything that touches the user's files: opening and saving maps with the
// prompts that keep unsaved changes and other files from being lost, the
// autosave and its restore, the settings file, and quitting.
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <utility>

#include "app.h"
#include "replan/map_io.h"

namespace fs = std::filesystem;

namespace replan::ui {

namespace {

constexpr const char* kUnsavedPopup = "Unsaved changes";
constexpr const char* kOverwritePopup = "Overwrite?";

bool pathExists(const std::string& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

// The same file, also when it does not exist yet.
bool samePath(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

// frame_NNNNN.png files a recording into `dir` would overwrite.
int recordedFramesIn(const std::string& dir) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    n += name.rfind("frame_", 0) == 0 && it->path().extension() == ".png";
  }
  return n;
}

}  // namespace

std::string App::settingsPath() const { return configDir_ + "/settings.ini"; }
std::string App::autosavePath() const { return configDir_ + "/autosave.map"; }

// --- opening and saving --------------------------------------------------------

bool App::openFile(const std::string& path) {
  if (fs::path(path).extension() == ".lesson") return openLesson(path);
  try {
    Document d;
    if (fs::path(path).extension() == ".scen") {
      // A scenario: open the map it names (next to it) at its first problem.
      requireRegularFile(path);
      const auto entries = loadScenario(path);
      if (entries.empty()) throw std::runtime_error(path + ": no scenario entries");
      const fs::path map = fs::path(path).parent_path() / entries.front().map;
      d = loadDocument(map.string());
      if (d.grid.passable(entries.front().start.x, entries.front().start.y)) d.start = entries.front().start;
      if (d.grid.passable(entries.front().goal.x, entries.front().goal.y)) d.goal = entries.front().goal;
    } else {
      d = loadDocument(path);
    }
    resetRun();
    closeLesson("");
    doc_ = std::move(d);
    view_ = {};
    ++editSerial_;
    autosavedSerial_ = editSerial_;
    settings_.addRecent(doc_.path);
    inform("opened " + doc_.path + " (" + std::to_string(doc_.grid.width()) + "x" +
           std::to_string(doc_.grid.height()) + ")");
    return true;
  } catch (const std::exception& e) {
    reportError(std::string("cannot open: ") + e.what());
    return false;
  }
}

bool App::saveFile(const std::string& path) {
  try {
    saveDocument(doc_, path);
    settings_.addRecent(path);
    if (options_.persist) removeAutosave();
    autosavedSerial_ = editSerial_;
    inform("saved " + path + " (start/goal in " + sidecarPath(fs::path(path).filename().string()) +
           (doc_.hasTerrain() ? ", terrain costs in " + fs::path(doc_.costsPath).filename().string() : std::string()) +
           ")");
    return true;
  } catch (const std::exception& e) {
    reportError(std::string("cannot save: ") + e.what() + " (the file on disk is unchanged)");
    return false;
  }
}

void App::requestOpen(const std::string& path) {
  if (doc_.dirty) askUnsaved(Pending::Open, path);
  else openFile(path);
}

void App::save() {
  if (doc_.path.empty()) saveAs();
  else if (saveFile(doc_.path)) continuePending();
  else dropPending("the map was not saved");
}

void App::saveAs() {
  std::string start = doc_.path;
  if (start.empty()) {
    // Untitled: never the name of the map opened before; the folder of the last file used.
    const fs::path folder = settings_.recentFiles.empty() ? fs::path() : fs::path(settings_.recentFiles.front()).parent_path();
    start = (folder / "untitled.map").string();
  }
  fileAction_ = FileAction::Save;
  fileDialog_.open(FileDialog::Mode::Save, "Save map as", start);
}

void App::requestSave(const std::string& path) {
  if (!samePath(path, doc_.path) &&
      (pathExists(path) || pathExists(sidecarPath(path)) || (doc_.hasTerrain() && pathExists(costsSidecarPath(path))))) {
    overwriteTarget_ = path;
    overwriteAction_ = FileAction::Save;
    openOverwritePopup_ = true;
    return;
  }
  if (saveFile(path)) continuePending();
  else dropPending("the map was not saved");
}

void App::requestRecording(const std::string& dir) {
  std::error_code ec;
  const bool videoFile = video::formatForPath(dir) && !fs::is_directory(dir, ec);
  if (videoFile ? fs::exists(dir, ec) : recordedFramesIn(dir) > 0) {
    overwriteTarget_ = dir;
    overwriteAction_ = FileAction::RecordDir;
    openOverwritePopup_ = true;
    return;
  }
  startRecording(dir);
}

void App::answerOverwrite(bool overwrite) {
  if (overwriteTarget_.empty()) return;
  const std::string target = std::exchange(overwriteTarget_, std::string());
  const FileAction action = std::exchange(overwriteAction_, FileAction::None);
  if (!overwrite) {
    setMessage(target + " was left as it is");
    dropPending("the map was not saved");
    return;
  }
  if (action == FileAction::RecordDir) {
    startRecording(target);
  } else if (saveFile(target)) {
    continuePending();
  } else {
    dropPending("the map was not saved");
  }
}

// --- the unsaved-changes prompt --------------------------------------------------

void App::askUnsaved(Pending what, const std::string& path) {
  pending_ = what;
  pendingPath_ = path;
  unsavedPromptOpen_ = true;
  openUnsavedPopup_ = true;
}

void App::answerUnsaved(UnsavedAnswer a) {
  if (!unsavedPromptOpen_) return;
  unsavedPromptOpen_ = false;
  switch (a) {
    case UnsavedAnswer::Cancel:
      dropPending("");
      break;
    case UnsavedAnswer::Discard: {
      const Pending what = std::exchange(pending_, Pending::None);
      if (what == Pending::Quit) {
        finishQuit(true);
      } else if (what == Pending::Open && openFile(pendingPath_) && options_.persist) {
        removeAutosave();  // the discarded changes' autosave
      }
      break;
    }
    case UnsavedAnswer::Save:
      save();  // untitled: the Save As dialog, and pending_ waits for it
      break;
  }
}

void App::continuePending() {
  const Pending what = std::exchange(pending_, Pending::None);
  if (what == Pending::Quit) finishQuit(false);
  else if (what == Pending::Open) openFile(pendingPath_);
}

void App::dropPending(const std::string& why) {
  if (unsavedPromptOpen_) return;  // asked anew (its popup replaced this one): the answer decides
  const Pending what = std::exchange(pending_, Pending::None);
  if (what == Pending::None) return;
  inform(std::string(what == Pending::Quit ? "quit cancelled" : "open cancelled") + (why.empty() ? "" : ": " + why));
}

// --- quitting ----------------------------------------------------------------------

void App::requestQuit() {
  if (quitRequested_ || unsavedPromptOpen_) return;
  if (doc_.dirty) askUnsaved(Pending::Quit);
  else finishQuit(false);
}

void App::quitToAutosave() {
  if (!quitRequested_) finishQuit(false);
}

bool App::finishQuit(bool discard) {
  if (options_.persist) {
    if (doc_.dirty && !discard) {
      if (!autosaveNow()) {
        reportError("not quitting: the unsaved changes could not be autosaved (" + lastAutosaveError_ +
                    "); use File > Save as (e.g. on another disk), or quit and choose Discard");
        return false;
      }
    } else if (!offerAutosave_) {  // an autosave not yet answered stays for the next start
      removeAutosave();
    }
    if (!writeSettingsFile() && !settingsFailureShown_) {
      settingsFailureShown_ = true;
      reportError("not quitting yet, so you can read this: the settings were not saved; quit again to quit without them");
      return false;
    }
  }
  persisted_ = true;
  quitRequested_ = true;
  return true;
}

void App::shutdown() {
  if (shutDown_) return;
  shutDown_ = true;
  stopRecording();  // a video is written only now
  settleAutosave();
  if (options_.persist && !persisted_) {
    // Nobody can be asked any more (the host ended without requestQuit, or a
    // test): unsaved changes go to the autosave; failures reach stderr.
    if (doc_.dirty) autosaveNow();
    else if (!offerAutosave_) removeAutosave();
    writeSettingsFile();
  }
  for (auto& p : panes_) p->renderer.releaseTexture();
  for (auto& r : captureRenderers_) r->releaseTexture();
}

bool App::writeSettingsFile() {
  try {
    saveSettings(settingsPath(), settings_);
    return true;
  } catch (const std::exception& e) {
    reportError(std::string("cannot save the settings: ") + e.what());
    return false;
  }
}

// --- the autosave --------------------------------------------------------------------

// What an autosave writes, copied from the document so that a worker thread
// can format and write it while the UI goes on.
struct AutosaveData {
  Grid grid;
  TerrainCosts costs;  // the document's letters (a grid with terrain is written with them)
  std::string documentPath;
  Point start, goal;
  std::string configDir;
  std::string mapPath;
};

namespace {

void writeAutosaveFiles(const AutosaveData& d) {
  std::ostringstream map;
  const bool terrain = !d.grid.unitCosts();
  const TerrainCosts letters = terrain ? lettersForGrid(d.grid, d.costs) : TerrainCosts{};
  if (terrain) writeMap(map, d.grid, letters);
  else writeMap(map, d.grid);
  std::ostringstream info;
  info << "path=" << d.documentPath << "\nstart=" << d.start.x << "," << d.start.y << "\ngoal=" << d.goal.x << ","
       << d.goal.y << "\nconnectivity=" << static_cast<int>(d.grid.connectivity()) << "\n";
  if (terrain) info << "terrain=1\n";  // the letters are in <autosave>.costs
  fs::create_directories(d.configDir);
  std::vector<FileWrite> files = {{d.mapPath, map.str()}, {d.mapPath + ".info", info.str()}};
  if (terrain) files.push_back({d.mapPath + ".costs", terrainCostsText(letters)});
  writeFilesTogether(files);
}

}  // namespace

void App::writeAutosave() {
  settleAutosave();
  if (autosaveUnreadable_) setAsideUnreadableAutosave();
  writeAutosaveFiles({doc_.grid, doc_.costs, doc_.path, doc_.start, doc_.goal, configDir_, autosavePath()});
  autosavedSerial_ = editSerial_;
  lastAutosave_ = std::chrono::steady_clock::now();
}

bool App::autosaveNow() {
  try {
    writeAutosave();
    autosaveSucceeded();
    return true;
  } catch (const std::exception& e) {
    autosaveFailed(e.what());
    return false;
  }
}

void App::autosaveSucceeded() { lastAutosaveError_.clear(); }

void App::autosaveFailed(const std::string& why) {
  // Once per cause: the timer retries every few seconds.
  if (why != lastAutosaveError_) reportError("autosave failed: " + why + "; the unsaved changes are only in this window");
  lastAutosaveError_ = why;
}

// The periodic autosave: only the copy of the grid happens on the UI thread
// (a memcpy: about 10 ms at 8192x8192); formatting 64 MB of map text and
// writing it run on a worker, so painting goes on meanwhile.
void App::startBackgroundAutosave() {
  if (autosaveJob_.valid()) return;  // one at a time; the next tick tries again
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (autosaveUnreadable_) setAsideUnreadableAutosave();
  } catch (const std::exception& e) {
    autosaveFailed(e.what());
    return;
  }
  // The copy reuses the last one's memory: no page faults for 64 MB of new pages.
  if (!autosaveData_) autosaveData_ = std::make_shared<AutosaveData>();
  AutosaveData& d = *autosaveData_;
  d.grid = doc_.grid;
  d.costs = doc_.costs;
  d.documentPath = doc_.path;
  d.start = doc_.start;
  d.goal = doc_.goal;
  d.configDir = configDir_;
  d.mapPath = autosavePath();
  autosaveJobSerial_ = editSerial_;
  autosaveJob_ = std::async(std::launch::async, [data = autosaveData_]() -> std::string {
    try {
      writeAutosaveFiles(*data);
      return {};
    } catch (const std::exception& e) {
      return e.what()[0] ? e.what() : "unknown error";
    }
  });
  lastAutosaveUiMillis_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::pollAutosave() {
  if (autosaveJob_.valid() && autosaveJob_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    settleAutosave();
}

void App::settleAutosave() {
  if (!autosaveJob_.valid()) return;
  const std::string error = autosaveJob_.get();
  if (error.empty()) {
    autosavedSerial_ = autosaveJobSerial_;
    autosaveSucceeded();
  } else {
    autosaveFailed(error);
  }
}

void App::setAsideUnreadableAutosave() {
  // A new autosave must not overwrite the one that could not be restored.
  fs::path aside;
  for (int i = 1;; ++i) {
    aside = fs::path(configDir_) / ("autosave-unreadable" + (i > 1 ? "-" + std::to_string(i) : "") + ".map");
    if (!pathExists(aside.string()) && !pathExists(aside.string() + ".info")) break;
  }
  for (const std::string& suffix : {std::string(), std::string(".info"), std::string(".costs")}) {
    std::error_code ec;
    if (!pathExists(autosavePath() + suffix)) continue;
    fs::rename(autosavePath() + suffix, aside.string() + suffix, ec);
    if (ec) throw std::runtime_error("cannot set aside " + autosavePath() + suffix + ": " + ec.message());
  }
  autosaveUnreadable_ = false;
  inform("the autosave that could not be restored is kept as " + aside.string());
}

void App::answerAutosave(bool restore) {
  if (!offerAutosave_) return;
  offerAutosave_ = false;
  if (restore) restoreAutosave();  // kept on disk until the map is saved or discarded
  else removeAutosave();
}

void App::removeAutosave() {
  settleAutosave();  // a write still running would bring the files back
  if (autosaveUnreadable_) return;  // the user may still want to rescue it by hand
  std::error_code ec;
  fs::remove(autosavePath(), ec);
  fs::remove(autosavePath() + ".info", ec);
  fs::remove(autosavePath() + ".costs", ec);
}

void App::restoreAutosave() {
  try {
    requireRegularFile(autosavePath());
    if (pathExists(autosavePath() + ".info")) requireRegularFile(autosavePath() + ".info");
    std::ifstream in(autosavePath() + ".info");
    std::string line, original;
    Point s{0, 0}, g{0, 0};
    Connectivity conn = Connectivity::Eight;
    bool terrain = false;
    while (std::getline(in, line)) {
      if (line == "terrain=1") terrain = true;
      if (line.rfind("path=", 0) == 0) original = line.substr(5);
      else if (line.rfind("start=", 0) == 0) std::sscanf(line.c_str() + 6, "%d,%d", &s.x, &s.y);
      else if (line.rfind("goal=", 0) == 0) std::sscanf(line.c_str() + 5, "%d,%d", &g.x, &g.y);
      else if (line == "connectivity=4") conn = Connectivity::Four;
    }
    Document d;
    if (terrain) {
      d.costs = loadTerrainCosts(autosavePath() + ".costs");
      d.grid = loadMap(autosavePath(), autosavePath() + ".costs", conn);
    } else {
      d.grid = loadMap(autosavePath(), conn);
    }
    d.start = s;
    d.goal = g;
    placeEndpoints(d.grid, d.start, d.goal);
    d.path = original;
    d.dirty = true;
    resetRun();
    doc_ = std::move(d);
    view_ = {};
    ++editSerial_;
    autosavedSerial_ = editSerial_;  // what is on disk
    inform("restored the unsaved map of the last session" + (original.empty() ? "" : " (" + original + ")"));
  } catch (const std::exception& e) {
    autosaveUnreadable_ = true;
    reportError(std::string("cannot restore the autosave: ") + e.what() + "; it stays in " + configDir_ +
                " (offered again at the next start)");
  }
}

// --- the dialogs -------------------------------------------------------------------------

void App::drawFilePrompts() {
  if (auto chosen = fileDialog_.draw()) {
    switch (std::exchange(fileAction_, FileAction::None)) {
      case FileAction::Open: requestOpen(*chosen); break;
      case FileAction::Save: requestSave(*chosen); break;
      case FileAction::RecordDir: requestRecording(*chosen); break;
      case FileAction::Costs: loadCostsFile(*chosen); break;
      case FileAction::None: break;
    }
  } else if (fileAction_ != FileAction::None && !fileDialog_.isOpen()) {
    // Closed without a choice; a Save As that a quit or open waited for cancels it.
    if (fileAction_ == FileAction::Save && !unsavedPromptOpen_) dropPending("the map was not saved");
    fileAction_ = FileAction::None;
  }

  const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (openUnsavedPopup_) {
    ImGui::OpenPopup(kUnsavedPopup);
    openUnsavedPopup_ = false;
  }
  if (ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", doc_.displayName().c_str());
    if (pending_ == Pending::Open)
      ImGui::Text("Save them before opening %s?", fs::path(pendingPath_).filename().string().c_str());
    else
      ImGui::TextUnformatted("Save them before quitting?");
    if (ImGui::Button("Save") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) answerUnsaved(UnsavedAnswer::Save);
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answerUnsaved(UnsavedAnswer::Discard);
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape) answerUnsaved(UnsavedAnswer::Cancel);
    if (!unsavedPromptOpen_) ImGui::CloseCurrentPopup();  // answered, also through answerUnsaved()
    ImGui::EndPopup();
  } else if (unsavedPromptOpen_) {
    answerUnsaved(UnsavedAnswer::Cancel);  // closed some other way: nothing is lost
  }

  if (openOverwritePopup_) {
    ImGui::OpenPopup(kOverwritePopup);
    openOverwritePopup_ = false;
  }
  if (ImGui::BeginPopupModal(kOverwritePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (overwriteAction_ == FileAction::RecordDir && video::formatForPath(overwriteTarget_) &&
        !fs::is_directory(overwriteTarget_)) {
      ImGui::Text("%s already exists.", overwriteTarget_.c_str());
      ImGui::TextUnformatted("Replace it with a new recording (when the recording stops)?");
    } else if (overwriteAction_ == FileAction::RecordDir) {
      ImGui::Text("%s already holds %d recorded frames.", overwriteTarget_.c_str(), recordedFramesIn(overwriteTarget_));
      ImGui::TextUnformatted("Record over them (from frame_00000.png on)?");
    } else {
      ImGui::Text("%s already exists.", overwriteTarget_.c_str());
      ImGui::TextUnformatted("Replace it (and its start/goal sidecar) with this map?");
    }
    if (ImGui::Button("Overwrite")) answerOverwrite(true);
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape) answerOverwrite(false);
    if (overwriteTarget_.empty()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  } else if (!overwriteTarget_.empty()) {
    answerOverwrite(false);
  }
}

}  // namespace replan::ui
