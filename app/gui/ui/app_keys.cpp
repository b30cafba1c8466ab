// The keyboard: App::handleShortcuts reads the key table (shortcuts.h) once a
// frame and runCommand carries the bindings out; the menus call runCommand too.
#include <imgui.h>
#include <imgui_internal.h>  // GetTopMostPopupModal, ClosePopupsExceptModals (1.86 has no public form)

#include <algorithm>
#include <cstdio>

#include "app.h"

namespace replan::ui {

namespace {

bool modsHeld(Mods m, const ImGuiIO& io) {
  switch (m) {
    case Mods::None: return !io.KeyCtrl;
    case Mods::Ctrl: return io.KeyCtrl && !io.KeyShift;
    case Mods::CtrlShift: return io.KeyCtrl && io.KeyShift;
  }
  return false;
}

}  // namespace

// Who gets a key: an open dialog (a modal popup) answers its own keys (Enter,
// Esc = Cancel) and nothing acts behind it. A text field keeps the keys it
// uses; only bindings marked kWhileTyping (Ctrl+Q, Ctrl+S, ...) reach the app
// then. A menu or combo box does not take the keyboard: Esc closes it, and any
// other binding closes it and then acts.
void App::handleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::GetTopMostPopupModal()) {
    spaceDown_ = false;
    return;
  }
  const bool menuOpen = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  const bool typing = io.WantTextInput;
  if (typing) spaceDown_ = false;

  Command fired[std::size(kKeyBindings) + 1];
  size_t nFired = 0;
  bool keyUsed = false;
  for (const KeyBinding& b : kKeyBindings) {
    if (typing && !(b.flags & kWhileTyping)) continue;
    for (const Chord& c : b.chords) {
      if (!c.key || !modsHeld(c.mods, io)) continue;
      if (b.flags & kOnRelease) {
        // Space: held, it turns a left drag into panning; released without panning, it acts.
        if (ImGui::IsKeyPressed(c.key, false)) {
          spaceDown_ = true;
          spacePanned_ = false;
          releaseKey_ = c.key;
          keyUsed = true;
        }
      } else if (ImGui::IsKeyPressed(c.key, (b.flags & kRepeat) != 0)) {
        fired[nFired++] = b.command;
        keyUsed = true;
        break;
      }
    }
  }
  if (spaceDown_ && !ImGui::IsKeyDown(releaseKey_)) {
    spaceDown_ = false;
    if (!spacePanned_)
      for (const KeyBinding& b : kKeyBindings)
        if ((b.flags & kOnRelease) && (b.chords[0].key == releaseKey_ || b.chords[1].key == releaseKey_))
          fired[nFired++] = b.command;
  }
  if (menuOpen && keyUsed) ImGui::ClosePopupsExceptModals();
  for (size_t i = 0; i < nFired; ++i) {
    if (menuOpen && fired[i] == Command::Cancel) continue;  // that Esc closed the menu
    runCommand(fired[i]);
  }
}

void App::runCommand(Command c) {
  switch (c) {
    case Command::PlayPause: togglePlay(); break;
    case Command::StepExpansion: stepOnce(Granularity::Expansion); break;
    case Command::StepMove: stepOnce(Granularity::Move); break;
    case Command::RunToEnd: runToEnd(); break;
    case Command::Reset: resetRun(); break;
    case Command::NextPlanner:  // in a lesson, which another planner would close, the pauses (a clicker's keys)
      if (lesson()) scheduler_.nextPause();
      else cyclePlanner(+1);
      break;
    case Command::PreviousPlanner:
      if (lesson()) scheduler_.previousPause();
      else cyclePlanner(-1);
      break;
    case Command::Faster: scaleSpeed(2.0f); break;
    case Command::Slower: scaleSpeed(0.5f); break;
    case Command::ToggleWorld: {
      const bool wasActive = anyActive();
      const bool known = !pane(0).config().knownWorld;
      setKnownWorld(known);
      setMessage(std::string(known ? "known world: the agent knows every wall"
                                   : "unknown world: the agent senses walls within radius " +
                                         std::to_string(pane(0).config().sensorRadius)) +
                 (wasActive && !anyActive() ? "; the run was reset" : ""));
      break;
    }
    case Command::Undo: undo(); break;
    case Command::Redo: redo(); break;
    case Command::NewGrid: panels_.openNewGridPopup = true; break;
    case Command::Open: openFileDialogForMap(); break;
    case Command::Save: save(); break;
    case Command::SaveAs: saveAs(); break;
    case Command::Quit: requestQuit(); break;
    case Command::WallTool: tool_ = Tool::Wall; break;
    case Command::EraseTool: tool_ = Tool::Erase; break;
    case Command::TerrainTool: cycleTerrainLetter(); break;
    case Command::SmallerBrush: setBrush(settings_.brush - 1); break;
    case Command::LargerBrush: setBrush(settings_.brush + 1); break;
    case Command::Fit: view_ = {}; break;
    case Command::ZoomIn: zoomCentre(1.25f); break;
    case Command::ZoomOut: zoomCentre(0.8f); break;
    case Command::Compare: setPaneCount(paneCount() == 1 ? 2 : 1); break;
    case Command::Theme: setTheme(settings_.theme == "light" ? "dark" : "light"); break;
    case Command::Presentation: setPresentation(!settings_.presentation); break;
    case Command::ToggleControls: settings_.showControls = !settings_.showControls; break;
    case Command::ToggleAlgorithm: settings_.showAlgorithm = !settings_.showAlgorithm; break;
    case Command::Help: panels_.showHelp = !panels_.showHelp; break;
    case Command::Screenshot: screenshot(); break;
    case Command::Cancel:  // what is open closes first; only then does Esc stop a recording
      if (panels_.showHelp) panels_.showHelp = false;
      else if (panels_.showSummary) panels_.showSummary = false;
      else if (recorder_.active()) stopRecording();
      break;
  }
}

void App::openFileDialogForMap() {
  panels_.chooseFile(FileAction::Open, FileDialog::Mode::Open, "Open map", doc_.path, ".map", {".lesson", ".run"});
}

void App::zoomCentre(float factor) {
  if (views_.empty()) return;
  const render::Rect& a = views_[0]->gridArea;
  render::zoomAt(view_, a, doc_.grid.width(), doc_.grid.height(),
                 ImVec2((a.min.x + a.max.x) * 0.5f, (a.min.y + a.max.y) * 0.5f), factor);
}

void App::scaleSpeed(float factor) {
  setSpeed(std::clamp(speed() * factor, kMinSpeed, kMaxSpeed));
  char text[64];
  std::snprintf(text, sizeof text, "speed: %.0f %s/s", static_cast<double>(speed()), stepUnit());
  setMessage(text);
}

void App::cyclePlanner(int direction) {
  const std::vector<const PlannerInfo*> order = plannersInMenuOrder();
  const int n = static_cast<int>(order.size());
  if (n == 0) return;
  direction = direction < 0 ? -1 : 1;
  const std::string current = pane(selected_).config().plannerId;
  int at = direction > 0 ? -1 : 0;  // a planner not in the list: start from either end
  for (int i = 0; i < n; ++i)
    if (order[static_cast<size_t>(i)]->id == current) at = i;
  const Connectivity conn = doc_.grid.connectivity();
  for (int k = 1; k <= n; ++k) {
    const PlannerInfo& info = *order[static_cast<size_t>(((at + direction * k) % n + n) % n)];
    if (!info.supports(conn)) continue;
    const std::string where = paneCount() > 1 ? "pane " + std::to_string(selected_ + 1) + ": " : "planner: ";
    if (info.id == current) {
      setMessage(where + "no other planner runs on this grid");
      return;
    }
    const bool wasActive = anyActive();
    setPanePlanner(selected_, info.id);
    setMessage(where + info.name + (wasActive ? " (the run was reset)" : ""));
    return;
  }
}

}  // namespace replan::ui
