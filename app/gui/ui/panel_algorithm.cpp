// The algorithm panel: the planner's pseudo-code with the last step's line
// lit, the session's file messages, and the run's narration.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "replan/pseudo_code.h"

#include "app.h"
#include "panel_widgets.h"
#include "panels.h"

namespace replan::ui {

namespace {

void drawPseudoCode(const RunController& run) {
  const PlannerInfo* info = findPlanner(run.config().plannerId);
  if (!info) return;
  const PseudoCode& code = info->pseudo;
  ImGui::TextDisabled("%s", code.title.c_str());
  const int hl = run.hasLastStep() ? code.line(run.lastStep()) : -1;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 hlColor = ImGui::GetColorU32(ImGuiCol_Header);
  for (int i = 0; i < static_cast<int>(code.lines.size()); ++i) {
    const std::string& line = code.lines[static_cast<size_t>(i)];
    if (i == hl) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      const float wrap = std::max(1.0f, ImGui::GetContentRegionAvail().x);
      const ImVec2 size = ImGui::CalcTextSize(line.empty() ? " " : line.c_str(), nullptr, false, wrap);
      dl->AddRectFilled(ImVec2(p.x - 2, p.y), ImVec2(p.x + std::max(size.x, ImGui::GetContentRegionAvail().x), p.y + size.y),
                        hlColor);
      if (run.stepsTaken() != 0 && ImGui::GetScrollMaxY() > 0) ImGui::SetScrollHereY(0.5f);
    }
    ImGui::TextUnformatted(line.empty() ? " " : line.c_str());
  }
}

void drawLog(const RunController& run) {
  const bool atBottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2.0f;
  if (run.log().empty()) ImGui::TextDisabled("Press Space to run, N to step one expansion.");
  // Wrapped lines differ in height, which a list clipper cannot skip over:
  // every line is laid out (the log keeps at most kMaxLogLines).
  for (const std::string& line : run.log()) ImGui::TextUnformatted(line.c_str());
  if (atBottom) ImGui::SetScrollHereY(1.0f);
}

}  // namespace

void drawSidePanel(App& app, const render::Rect& area) {
  fixedWindow("Algorithm", area);
  const RunController& run = app.pane(app.selectedPane());
  const float avail = ImGui::GetContentRegionAvail().y;
  // Long lines wrap at the panel's edge (nothing is cut off on a small screen).
  ImGui::BeginChild("code", ImVec2(0, avail * 0.55f), true);
  ImGui::PushTextWrapPos(0.0f);
  drawPseudoCode(run);
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  if (!app.messages().empty()) {
    // Files and errors, in full (the status line clips them).
    ImGui::TextUnformatted("Messages");
    const float lineH = ImGui::GetTextLineHeightWithSpacing();
    const float h = std::min(static_cast<float>(app.messages().size()), 4.0f) * lineH + lineH * 0.6f;
    ImGui::BeginChild("messages", ImVec2(0, h), true);
    for (const AppMessage& m : app.messages()) {
      if (m.error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
      ImGui::TextWrapped("%s", m.text.c_str());
      if (m.error) ImGui::PopStyleColor();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2.0f) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
  }
  ImGui::TextUnformatted("Log");
  ImGui::BeginChild("log", ImVec2(0, 0), true);
  ImGui::PushTextWrapPos(0.0f);
  drawLog(run);
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace replan::ui
