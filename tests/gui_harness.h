// Drives the real replan::ui::App without a window: an OSMesa context with
// the ImGui OpenGL2 backend (replan_headless), and synthetic input written
// into ImGuiIO before every frame, the way a platform backend would (ImGui
// 1.86 has no input-event queue).
#pragma once

#include <imgui.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app.h"
#include "keys.h"
#include "offscreen.h"
#include "replan/generators.h"

namespace gui_test {

class Harness {
 public:
  // With a config folder the app persists settings and its autosave there;
  // `tweak` may change the other options before the app starts.
  explicit Harness(int width = 1280, int height = 800, const std::string& configDir = "",
                   const std::function<void(replan::ui::AppOptions&)>& tweak = {})
      : ctx_(width, height) {
    ImGuiIO& io = ImGui::GetIO();
    replan::ui::key::installKeyMap(io);
    replan::ui::AppOptions o;
    o.fonts = ctx_.fonts();
    o.largeFonts = ctx_.fonts();
    o.persist = !configDir.empty();
    o.configDir = configDir.empty() ? (std::filesystem::temp_directory_path() / "replan-gui-test-config").string()
                                    : configDir;
    if (tweak) tweak(o);
    app_ = std::make_unique<replan::ui::App>(o);
    for (int i = 0; i < 3; ++i) frame();  // windows exist and are laid out
  }
  ~Harness() { app_.reset(); }

  replan::ui::App& app() { return *app_; }

  // One frame with the current input state.
  void frame() {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = mouse_;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = buttons_[b];
    io.MouseWheel = wheel_;
    io.KeyCtrl = ctrl_;
    io.KeyShift = shift_;
    for (int k : down_) io.KeysDown[k] = true;
    ctx_.beginFrame();
    app_->frame();
    pixels_ = ctx_.endFrame(IM_COL32(0, 0, 0, 255));
    wheel_ = 0.0f;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }

  // Screen position of a cell's centre in pane `pane`, from the last frame.
  ImVec2 cellCenter(replan::Point p, int pane = 0) const { return app_->paneTransform(pane).cellCenter(p); }

  void moveTo(ImVec2 p) {
    mouse_ = p;
    frame();
  }
  void moveToCell(replan::Point p, int pane = 0) { moveTo(cellCenter(p, pane)); }
  void press(int button) {
    buttons_[button] = true;
    frame();
  }
  void release(int button) {
    buttons_[button] = false;
    frame();
  }
  void wheel(float amount) {
    wheel_ = amount;
    frame();
  }
  // Presses a button on `from`, moves cell by cell to `to`, releases.
  void drag(replan::Point from, replan::Point to, int button = 0, int pane = 0) {
    moveToCell(from, pane);
    press(button);
    const int steps = std::max(std::abs(to.x - from.x), std::abs(to.y - from.y));
    for (int i = 1; i <= steps; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(steps);
      const ImVec2 a = cellCenter(from, pane), b = cellCenter(to, pane);
      moveTo(ImVec2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t));
    }
    release(button);
  }
  // A key tap: down for one frame, up the next (with the given modifiers held).
  void key(int code, bool ctrl = false, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    ctrl_ = ctrl;
    shift_ = shift;
    down_ = {code};
    if (ctrl) down_.push_back(replan::ui::key::LeftControl);
    if (shift) down_.push_back(replan::ui::key::LeftShift);
    frame();
    for (int k : down_) io.KeysDown[k] = false;
    down_.clear();
    ctrl_ = shift_ = false;
    frame();
  }

  // Types text into the focused text field, one frame.
  void type(const std::string& text) {
    for (char c : text) ImGui::GetIO().AddInputCharacter(static_cast<unsigned char>(c));
    frame();
  }

  const std::vector<uint8_t>& pixels() const { return pixels_; }
  int width() const { return ctx_.width(); }
  int height() const { return ctx_.height(); }
  uint32_t pixel(ImVec2 p) const {
    const size_t i = (static_cast<size_t>(p.y) * static_cast<size_t>(width()) + static_cast<size_t>(p.x)) * 4;
    return IM_COL32(pixels_[i], pixels_[i + 1], pixels_[i + 2], 255);
  }

 private:
  replan::headless::OffscreenContext ctx_;
  std::unique_ptr<replan::ui::App> app_;
  ImVec2 mouse_{-1, -1};
  bool buttons_[3] = {false, false, false};
  float wheel_ = 0.0f;
  bool ctrl_ = false, shift_ = false;
  std::vector<int> down_;
  std::vector<uint8_t> pixels_;
};

// An empty w x h grid with start and goal where the test wants them, its undo history empty.
inline void emptyGrid(Harness& h, int w, int hh, replan::Point start, replan::Point goal,
                      replan::Connectivity c = replan::Connectivity::Eight) {
  replan::GeneratorParams p;
  p.kind = replan::GeneratorKind::Empty;
  p.width = w;
  p.height = hh;
  p.connectivity = c;
  h.app().newGrid(p);
  h.app().document().start = start;
  h.app().document().goal = goal;
  h.app().document().history.clear();
  h.frames(2);
}

}  // namespace gui_test
