// A small ImGui file picker (there is no native dialog in GLFW): a folder
// listing to click through and a path field. Modal; draw() every frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace replan::ui {

class FileDialog {
 public:
  enum class Mode { Open, Save, Folder };

  // `start` may be a file (its folder is listed, its name prefilled) or a folder.
  // Open lists files ending in `extension` or one of `alsoListed`.
  void open(Mode mode, std::string title, const std::string& start, std::string extension = ".map",
            std::vector<std::string> alsoListed = {});
  bool isOpen() const { return visible_; }
  // Draws the dialog when open; returns the chosen path on the frame it is confirmed.
  std::optional<std::string> draw();

 private:
  void list(const std::string& dir);

  Mode mode_ = Mode::Open;
  std::string title_;
  std::string extension_;
  std::vector<std::string> alsoListed_;
  std::string dir_;
  std::string name_;
  std::string error_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is folder
  bool visible_ = false;
  bool pendingOpen_ = false;
};

}  // namespace replan::ui
