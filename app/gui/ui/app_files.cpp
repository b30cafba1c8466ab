// Everything that touches the user's files: opening and saving maps, what the
// prompts that keep unsaved changes and other files from being lost decide
// (panel_prompts.cpp draws them), the autosave's restore offer (autosave.h
// writes and reads its files), the settings file, and quitting.
#include <filesystem>
#include <utility>

#include "app.h"
#include "replan/map_io.h"

namespace fs = std::filesystem;

namespace replan::ui {

namespace {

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

}  // namespace

std::string App::settingsPath() const { return configDir_ + "/settings.ini"; }

// --- opening and saving --------------------------------------------------------

bool App::openFile(const std::string& path) {
  if (const fs::path ext = fs::path(path).extension(); ext == ".lesson" || ext == ".run") return openLesson(path);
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
    editor_.replaced();
    autosave_.markSaved(editor_.serial());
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
    if (options_.persist) autosave_.remove();
    autosave_.markSaved(editor_.serial());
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
  panels_.chooseFile(FileAction::Save, FileDialog::Mode::Save, "Save map as", start);
}

void App::requestSave(const std::string& path) {
  if (!samePath(path, doc_.path) &&
      (pathExists(path) || pathExists(sidecarPath(path)) || (doc_.hasTerrain() && pathExists(costsSidecarPath(path))))) {
    overwriteTarget_ = path;
    overwriteRecording_ = false;
    panels_.openOverwritePopup = true;
    return;
  }
  if (saveFile(path)) continuePending();
  else dropPending("the map was not saved");
}

void App::requestRecording(const std::string& dir) {
  if (Recorder::wouldOverwrite(dir)) {
    overwriteTarget_ = dir;
    overwriteRecording_ = true;
    panels_.openOverwritePopup = true;
    return;
  }
  startRecording(dir);
}

void App::answerOverwrite(bool overwrite) {
  if (overwriteTarget_.empty()) return;
  const std::string target = std::exchange(overwriteTarget_, std::string());
  const bool recording = std::exchange(overwriteRecording_, false);
  const bool run = std::exchange(overwriteRun_, false);
  if (!overwrite) {
    setMessage(target + " was left as it is");
    dropPending("the map was not saved");
    return;
  }
  if (recording) {
    startRecording(target);
  } else if (run) {
    saveRunFile(target);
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
  panels_.openUnsavedPopup = true;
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
        autosave_.remove();  // the discarded changes' autosave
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
      if (!autosave_.writeNow(doc_, editor_.serial())) {
        reportError("not quitting: the unsaved changes could not be autosaved (" + autosave_.lastError() +
                    "); use File > Save as (e.g. on another disk), or quit and choose Discard");
        return false;
      }
    } else if (!offerAutosave_) {  // an autosave not yet answered stays for the next start
      autosave_.remove();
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
  autosave_.settle();
  if (options_.persist && !persisted_) {
    // Nobody can be asked any more (the host ended without requestQuit, or a
    // test): unsaved changes go to the autosave; failures reach stderr.
    if (doc_.dirty) autosave_.writeNow(doc_, editor_.serial());
    else if (!offerAutosave_) autosave_.remove();
    writeSettingsFile();
  }
  for (auto& v : views_) v->renderer.releaseTexture();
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

void App::answerAutosave(bool restore) {
  if (!offerAutosave_) return;
  offerAutosave_ = false;
  if (restore) restoreAutosave();  // kept on disk until the map is saved or discarded
  else autosave_.remove();
}

void App::restoreAutosave() {
  std::optional<Document> d = autosave_.restore();  // kept on disk until the map is saved or discarded
  if (!d) return;
  const std::string original = d->path;
  resetRun();
  doc_ = std::move(*d);
  view_ = {};
  editor_.replaced();
  autosave_.markSaved(editor_.serial());  // what is on disk
  inform("restored the unsaved map of the last session" + (original.empty() ? "" : " (" + original + ")"));
}

// --- the file dialog's answer --------------------------------------------------------

void App::fileChosen(FileAction action, const std::string& path) {
  switch (action) {
    case FileAction::Open: requestOpen(path); break;
    case FileAction::Save: requestSave(path); break;
    case FileAction::SaveRun: requestSaveRun(path); break;
    case FileAction::RecordDir: requestRecording(path); break;
    case FileAction::Costs: loadCostsFile(path); break;
    case FileAction::None: break;
  }
}

void App::fileDialogCancelled(FileAction action) {
  // A Save As that a quit or open waited for cancels it.
  if (action == FileAction::Save && !unsavedPromptOpen_) dropPending("the map was not saved");
}

}  // namespace replan::ui
