// Small pieces several panels draw the same way.
#pragma once

#include <string>

#include "video_writer.h"

#include <imgui.h>

#include "replan/render/view.h"

namespace replan::ui {

// A folder gets PNG frames; a typed file name ending in .mp4, .webm or .gif gets one video.
inline const std::string kRecordDialogTitle =
    "Record frames into a folder, or into a " + video::videoExtensions() + " file";

// A window fixed at `r` (the side panels); the caller ends it.
inline void fixedWindow(const char* name, const render::Rect& r) {
  ImGui::SetNextWindowPos(r.min);
  ImGui::SetNextWindowSize(ImVec2(r.width(), r.height()));
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
}

// A "(?)" after the last item; hovering shows `text`, wrapped.
inline void helpMarker(const char* text) {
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

}  // namespace replan::ui
