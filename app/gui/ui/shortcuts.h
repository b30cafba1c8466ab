// The keyboard bindings, listed once: the dispatcher (App::handleShortcuts),
// the menus' shortcut column and the Help window all read this table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keys.h"

namespace replan::ui {

// What a key does; App::runCommand carries it out.
enum class Command : uint8_t {
  PlayPause,
  StepExpansion,
  StepMove,
  RunToEnd,
  Reset,
  NextPlanner,
  PreviousPlanner,
  Faster,
  Slower,
  ToggleWorld,
  Undo,
  Redo,
  NewGrid,
  Open,
  Save,
  SaveAs,
  Quit,
  WallTool,
  EraseTool,
  TerrainTool,
  SmallerBrush,
  LargerBrush,
  Fit,
  ZoomIn,
  ZoomOut,
  Compare,
  Theme,
  Presentation,
  ToggleControls,
  ToggleAlgorithm,
  Help,
  Screenshot,
  Cancel,
};

// None: Ctrl up, Shift either way (+ is Shift+= on many keyboards).
enum class Mods : uint8_t { None, Ctrl, CtrlShift };

struct Chord {
  int key = 0;  // 0: no chord
  Mods mods = Mods::None;
};

// KeyBinding::flags
inline constexpr uint8_t kRepeat = 1;       // acts again while the key is held
inline constexpr uint8_t kWhileTyping = 2;  // also while a text field has the keyboard (it does not use the chord)
inline constexpr uint8_t kOnRelease = 4;    // acts when released, unless the key was held to pan with the mouse

struct KeyBinding {
  Command command;
  Chord chords[2];
  const char* action;
  uint8_t flags = 0;
};

inline constexpr KeyBinding kKeyBindings[] = {
    {Command::PlayPause, {{key::Space}}, "Play / pause (a lesson: starts it from its title card; at its end R replays it)",
     kOnRelease},
    {Command::StepExpansion, {{'N'}, {key::Right}}, "Step one expansion", kRepeat},
    {Command::StepMove, {{'M'}}, "Step one agent move", kRepeat},
    {Command::RunToEnd, {{key::End}}, "Run to the end"},
    {Command::Reset, {{'R'}}, "Reset the run (a lesson: back to its title card)"},
    {Command::NextPlanner, {{key::PageDown}},
     "A lesson: its next pause. Otherwise the next planner in the selected pane (skips those this grid cannot run)",
     kRepeat},
    {Command::PreviousPlanner, {{key::PageUp}},
     "A lesson: its previous pause (or its title card). Otherwise the previous planner in the selected pane", kRepeat},
    {Command::Faster, {{key::Period}}, "Faster: double the speed", kRepeat},
    {Command::Slower, {{key::Comma}}, "Slower: halve the speed", kRepeat},
    {Command::ToggleWorld, {{'K'}}, "Known / unknown world"},
    {Command::Undo, {{'Z', Mods::Ctrl}}, "Undo (also during a run)", kRepeat},
    {Command::Redo, {{'Y', Mods::Ctrl}, {'Z', Mods::CtrlShift}}, "Redo", kRepeat},
    {Command::NewGrid, {{'N', Mods::Ctrl}}, "New grid / generator", kWhileTyping},
    {Command::Open, {{'O', Mods::Ctrl}}, "Open a .map", kWhileTyping},
    {Command::Save, {{'S', Mods::Ctrl}}, "Save", kWhileTyping},
    {Command::SaveAs, {{'S', Mods::CtrlShift}}, "Save as", kWhileTyping},
    {Command::Quit, {{'Q', Mods::Ctrl}}, "Quit", kWhileTyping},
    {Command::WallTool, {{'B'}}, "Wall tool"},
    {Command::EraseTool, {{'E'}}, "Erase tool"},
    {Command::TerrainTool, {{'H'}}, "Terrain brush; again: its next letter (File > Terrain costs: the table)"},
    {Command::SmallerBrush, {{key::LeftBracket}}, "Smaller brush", kRepeat},
    {Command::LargerBrush, {{key::RightBracket}}, "Larger brush", kRepeat},
    {Command::Fit, {{'F'}}, "Fit the grid to the window"},
    {Command::ZoomIn, {{key::Equal}, {key::KeypadAdd}}, "Zoom in", kRepeat},
    {Command::ZoomOut, {{key::Minus}, {key::KeypadSubtract}}, "Zoom out", kRepeat},
    {Command::Compare, {{'C'}}, "Compare mode on / off"},
    {Command::Theme, {{'T'}}, "Dark / light theme"},
    {Command::Presentation, {{'P'}}, "Presentation mode"},
    {Command::ToggleControls, {{key::Tab}}, "Show / hide the controls panel"},
    {Command::ToggleAlgorithm, {{'A'}}, "Show / hide the algorithm panel"},
    {Command::Help, {{key::F1}}, "This help"},
    {Command::Screenshot, {{key::F12}}, "Screenshot (PNG)"},
    {Command::Cancel, {{key::Escape}},
     "Close the open menu or dialog (= Cancel), else this help or the run summary, else stop recording"},
};

// Shown in Help below the keys; the grid window handles these itself.
struct MouseHint {
  const char* input;
  const char* action;
};

inline constexpr MouseHint kMouseHints[] = {
    {"Left drag", "Paint with the tool (drag S or G to move them)"},
    {"Right drag", "Erase (walls and terrain back to plain ground)"},
    {"Wheel", "Zoom around the cursor"},
    {"Middle drag or Space+drag", "Pan"},
};

std::string keyName(int key);            // "PageDown", "Q", "+", ". (period)"
std::string chordText(const Chord& c);   // "Ctrl+Shift+S"
std::string keysText(const KeyBinding& b);  // its chords, "N or Right"
// The binding of a command, and its keys as the menus show them (static storage).
const KeyBinding& bindingOf(Command c);
const char* shortcutText(Command c);

struct HelpRow {
  std::string keys, action;
};
// The Help window's rows: every key binding, then the mouse hints.
const std::vector<HelpRow>& helpRows();

}  // namespace replan::ui
