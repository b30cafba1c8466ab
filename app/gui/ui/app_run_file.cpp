// Run files: File > Save run... writes what the GUI runs now (the map with
// its terrain, start and goal, the panes' planners and parameters, the run
// options, an open lesson's title, timeline, speed and play_by) as a
// session::RunSpec's text; File > Open reads it back (app_lesson.cpp), and
// `replan-cli render --spec FILE` exports it.
#include <filesystem>

#include "app.h"

namespace fs = std::filesystem;

namespace replan::ui {

void App::saveRunAs() {
  const fs::path folder = settings_.recentFiles.empty() ? fs::path() : fs::path(settings_.recentFiles.front()).parent_path();
  const std::string stem = doc_.path.empty() ? "untitled" : fs::path(doc_.path).stem().string();
  panels_.chooseFile(FileAction::SaveRun, FileDialog::Mode::Save, "Save run as", (folder / (stem + ".run")).string(),
                     ".run");
}

void App::requestSaveRun(const std::string& path) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) {
    overwriteTarget_ = path;
    overwriteRecording_ = false;
    overwriteRun_ = true;
    panels_.openOverwritePopup = true;
    return;
  }
  saveRunFile(path);
}

bool App::saveRunFile(const std::string& path) {
  try {
    session::RunSpec spec = scheduler_.spec();
    if (!lesson()) spec.speed = speed();  // a plain run keeps the speed it was watched at
    session::saveRunSpec(path, spec);
    settings_.addRecent(fs::absolute(path).lexically_normal().string());
    inform("saved run " + path + " (File > Open opens it again; replan-cli render --spec exports it)");
    return true;
  } catch (const std::exception& e) {
    reportError(std::string("cannot save the run: ") + e.what() + " (the file on disk is unchanged)");
    return false;
  }
}

}  // namespace replan::ui
