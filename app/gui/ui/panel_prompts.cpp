// The file dialog and the questions that guard the user's files: unsaved
// changes before quitting or opening another file, overwriting a file that is
// not the document's own, and restoring the last session's autosave. The
// answers go to the App's answer functions (tests call the same).
#include <imgui.h>

#include <filesystem>

#include "app.h"
#include "panels.h"

namespace fs = std::filesystem;

namespace replan::ui {

namespace {

constexpr const char* kUnsavedPopup = "Unsaved changes";
constexpr const char* kOverwritePopup = "Overwrite?";
constexpr const char* kAutosavePopup = "Restore unsaved map?";

bool enterPressed() { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)); }

void drawUnsavedPrompt(App& app, bool escape) {
  PanelState& ui = app.panels();
  if (std::exchange(ui.openUnsavedPopup, false)) ImGui::OpenPopup(kUnsavedPopup);
  if (ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", app.document().displayName().c_str());
    if (app.pendingOpen())
      ImGui::Text("Save them before opening %s?", fs::path(app.pendingPath()).filename().string().c_str());
    else
      ImGui::TextUnformatted("Save them before quitting?");
    if (ImGui::Button("Save") || enterPressed()) app.answerUnsaved(UnsavedAnswer::Save);
    ImGui::SameLine();
    if (ImGui::Button("Discard")) app.answerUnsaved(UnsavedAnswer::Discard);
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape) app.answerUnsaved(UnsavedAnswer::Cancel);
    if (!app.unsavedPromptOpen()) ImGui::CloseCurrentPopup();  // answered, also through answerUnsaved()
    ImGui::EndPopup();
  } else if (app.unsavedPromptOpen()) {
    app.answerUnsaved(UnsavedAnswer::Cancel);  // closed some other way: nothing is lost
  }
}

void drawOverwritePrompt(App& app, bool escape) {
  PanelState& ui = app.panels();
  if (std::exchange(ui.openOverwritePopup, false)) ImGui::OpenPopup(kOverwritePopup);
  if (ImGui::BeginPopupModal(kOverwritePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string& target = app.overwriteTarget();
    if (app.overwriteIsRecording() && Recorder::isVideoFile(target)) {
      ImGui::Text("%s already exists.", target.c_str());
      ImGui::TextUnformatted("Replace it with a new recording (when the recording stops)?");
    } else if (app.overwriteIsRecording()) {
      ImGui::Text("%s already holds %d recorded frames.", target.c_str(), Recorder::framesIn(target));
      ImGui::TextUnformatted("Record over them (from frame_00000.png on)?");
    } else if (app.overwriteIsRun()) {
      ImGui::Text("%s already exists.", target.c_str());
      ImGui::TextUnformatted("Replace it with this run?");
    } else {
      ImGui::Text("%s already exists.", target.c_str());
      ImGui::TextUnformatted("Replace it (and its start/goal sidecar) with this map?");
    }
    if (ImGui::Button("Overwrite")) app.answerOverwrite(true);
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || escape) app.answerOverwrite(false);
    if (!app.overwritePromptOpen()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  } else if (app.overwritePromptOpen()) {
    app.answerOverwrite(false);
  }
}

void drawAutosavePrompt(App& app) {
  if (std::exchange(app.panels().openAutosavePopup, false)) ImGui::OpenPopup(kAutosavePopup);
  if (ImGui::BeginPopupModal(kAutosavePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The last session ended with unsaved changes.\nRestore that map?");
    if (!app.autosaveOffered()) ImGui::CloseCurrentPopup();  // answered, also through answerAutosave()
    if (ImGui::Button("Restore")) app.answerAutosave(true);
    ImGui::SameLine();
    if (ImGui::Button("Discard")) app.answerAutosave(false);
    ImGui::EndPopup();
  }
}

}  // namespace

void drawFilePrompts(App& app) {
  PanelState& ui = app.panels();
  if (auto chosen = ui.fileDialog.draw()) {
    app.fileChosen(std::exchange(ui.fileAction, FileAction::None), *chosen);
  } else if (ui.fileAction != FileAction::None && !ui.fileDialog.isOpen()) {
    app.fileDialogCancelled(std::exchange(ui.fileAction, FileAction::None));
  }
  const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  drawUnsavedPrompt(app, escape);
  drawOverwritePrompt(app, escape);
  drawAutosavePrompt(app);
}

}  // namespace replan::ui
