// What the GUI remembers between runs: a plain struct saved as key=value
// lines to <config dir>/settings.ini (atomic write). Unknown keys are ignored
// and bad values keep the default, so an old or hand-edited file never stops
// the app from starting.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "replan/registry.h"

namespace replan::ui {

struct Settings {
  std::string theme = "dark";  // "dark" or "light"
  bool presentation = false;   // larger fonts, cell numbers and markers; starts in the light theme
  int windowWidth = 1400;
  int windowHeight = 900;
  float speed = 20.0f;         // expansions (or moves) per second
  int brush = 1;
  std::string plannerId = defaultPlanner().id;
  bool knownWorld = true;
  int sensorRadius = 1;
  bool showNumbers = true;
  bool showControls = true;   // the left panel
  bool showAlgorithm = true;  // the right panel: pseudo-code and log
  std::vector<std::string> recentFiles;  // newest first
  std::string recordDir = "frames";
  std::string screenshotDir = ".";

  static constexpr size_t kMaxRecent = 8;
  void addRecent(const std::string& path);
};

// REPLAN_CONFIG_DIR if set, else $XDG_CONFIG_HOME/replan, else ~/.config/replan.
std::string defaultConfigDir();

std::string formatSettings(const Settings& s);
// Read with the maps' bounded line reader: lines of at most 4096 bytes, at
// most kMaxSettingsLines of them (bounded work even on /dev/zero or a huge
// file); unknown keys and bad values are skipped. MapError on binary data,
// an overlong line or too many lines.
inline constexpr int kMaxSettingsLines = 1000;
Settings readSettings(std::istream& in, const std::string& name);
// readSettings on a string; defaults if it is not a settings text.
Settings parseSettings(const std::string& text);
// A missing file gives the defaults silently; one that cannot be read
// (not a regular file, binary, too long) gives the defaults and, in
// *problem, "FILE:LINE: reason; using the default settings".
Settings loadSettings(const std::string& path, std::string* problem = nullptr);
// Creates the folder if needed; throws std::runtime_error on failure.
void saveSettings(const std::string& path, const Settings& s);

}  // namespace replan::ui
