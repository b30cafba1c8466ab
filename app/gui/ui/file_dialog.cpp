#include "file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace replan::ui {

void FileDialog::open(Mode mode, std::string title, const std::string& start, std::string extension,
                      std::vector<std::string> alsoListed) {
  mode_ = mode;
  title_ = std::move(title);
  extension_ = std::move(extension);
  alsoListed_ = std::move(alsoListed);
  error_.clear();
  std::error_code ec;
  fs::path p = start.empty() ? fs::current_path(ec) : fs::path(start);
  if (fs::is_directory(p, ec)) {
    dir_ = fs::absolute(p, ec).lexically_normal().string();
    name_.clear();
  } else {
    fs::path parent = p.parent_path();
    if (parent.empty()) parent = fs::current_path(ec);
    dir_ = fs::absolute(parent, ec).lexically_normal().string();
    name_ = mode == Mode::Folder ? std::string() : p.filename().string();
  }
  if (mode == Mode::Folder && name_.empty()) name_ = dir_;
  list(dir_);
  visible_ = true;
  pendingOpen_ = true;
}

void FileDialog::list(const std::string& dir) {
  entries_.clear();
  std::error_code ec;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const bool isDir = it->is_directory(ec);
    const std::string ext = it->path().extension().string();
    const bool listed = ext == extension_ || std::find(alsoListed_.begin(), alsoListed_.end(), ext) != alsoListed_.end();
    if (!isDir && (mode_ == Mode::Folder || !listed)) continue;
    entries_.push_back({name, isDir});
  }
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second : a.first < b.first;
  });
}

std::optional<std::string> FileDialog::draw() {
  if (!visible_) return std::nullopt;
  if (pendingOpen_) {
    ImGui::OpenPopup(title_.c_str());
    pendingOpen_ = false;
  }
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal(title_.c_str(), nullptr)) {
    ImGui::TextWrapped("%s", dir_.c_str());
    if (ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2.2f), true)) {
      if (ImGui::Selectable("../", false, ImGuiSelectableFlags_DontClosePopups)) {
        dir_ = fs::path(dir_).parent_path().string();
        if (dir_.empty()) dir_ = "/";
        list(dir_);
      }
      std::string enter;
      for (const auto& [name, isDir] : entries_) {
        const std::string label = isDir ? name + "/" : name;
        if (ImGui::Selectable(label.c_str(), !isDir && name == name_,
                              ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
          if (isDir) enter = name;
          else {
            name_ = name;
            if (ImGui::IsMouseDoubleClicked(0)) chosen = (fs::path(dir_) / name_).string();
          }
        }
      }
      if (!enter.empty()) {
        dir_ = (fs::path(dir_) / enter).string();
        if (mode_ == Mode::Folder) name_ = dir_;
        list(dir_);
      }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();  // type a name at once
    const bool enterPressed =
        ImGui::InputText("##name", &name_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());
    const char* ok = mode_ == Mode::Open ? "Open" : mode_ == Mode::Save ? "Save" : "Choose";
    if (ImGui::Button(ok) || enterPressed) {
      if (name_.empty()) error_ = "type a name";
      else {
        fs::path p(name_);
        if (p.is_relative() && mode_ != Mode::Folder) p = fs::path(dir_) / p;
        if (mode_ == Mode::Save && p.extension().empty()) p += extension_;
        chosen = p.string();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      visible_ = false;
      ImGui::CloseCurrentPopup();
    }
    if (chosen) {
      visible_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  } else if (!pendingOpen_) {
    visible_ = false;
  }
  return chosen;
}

}  // namespace replan::ui
