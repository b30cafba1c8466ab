// Pictures of the panes: the frame the recorder and the screenshot take (the
// panes as laid out on screen, a lesson's caption, the legend), drawn
// offscreen through the same render/ path.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "app.h"
#include "capture.h"
#include "png.h"
#include "replan/render/caption.h"

namespace fs = std::filesystem;

namespace replan::ui {

void App::writePanesPng(const std::string& path) {
  int w = 0, h = 0;
  const std::vector<uint8_t> rgba = capturePanes(w, h);
  frames::writePng(path, rgba.data(), w, h, 6, true);  // through a temporary file: whole or not at all
}

std::vector<uint8_t> App::capturePanes(int& width, int& height) {
  // What the grid window shows, at its size (or 800x600 before the first
  // frame): a lesson's caption strip, the panes laid out as on screen, the
  // legend. The size follows the window only, so the frames of a recording
  // keep theirs when a lesson opens or closes.
  syncPaneViews();
  const render::DrawStyle style = drawStyle();
  render::LegendKeys legendKeys;
  for (int i = 0; i < paneCount(); ++i)  // the selected planners, also before a run starts
    if (const PlannerInfo* info = pane(i).info()) legendKeys.add(*info);
  legendKeys.addTerrain(doc_.grid, &doc_.costs);
  const float pad = 6.0f;
  const auto legendHeight = [&](int w) {
    return render::drawLegend(nullptr, ImVec2(0, 0), static_cast<float>(w) - 2 * pad, style, legendKeys).y;
  };
  render::Rect area = captureArea_;
  int w = width, h = height;
  if (w >= 64 && h >= 64) {  // a size asked for (a recording's): the panes fit into it
    area = {{0, 0}, {static_cast<float>(w) - 2 * pad, std::max(16.0f, static_cast<float>(h) - legendHeight(w) - 3 * pad)}};
  } else {
    if (area.width() < 16 || area.height() < 16) area = {{0, 0}, {800, 600}};
    w = std::max(64, static_cast<int>(area.width() + 2 * pad));
    h = std::max(64, static_cast<int>(area.height() + legendHeight(w) + 3 * pad));
  }
  const session::Playback* player = lessonPlayback();
  // The caption takes the top of the panes' area, as drawLessonCaption does on screen.
  const float captionH = lesson() ? render::captionHeight(style) + 4.0f : 0.0f;
  const render::Rect panesRect{{pad, pad + captionH}, {pad + area.width(), pad + area.height()}};
  const std::vector<render::Rect> rects = render::layoutPanes(panesRect, paneCount());
  while (captureRenderers_.size() < rects.size()) captureRenderers_.push_back(std::make_unique<render::GridRenderer>());
  const auto rgba = captureDrawing(w, h, style.theme.background, [&](ImDrawList* dl) {
    dl->AddRectFilled(ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)), style.theme.background);
    if (lesson())
      render::drawCaption(dl, {{0, 0}, {static_cast<float>(w), pad + captionH - 4.0f}},
                          !player ? "" : atTitleCard() ? player->spec().title : player->caption(), style);
    for (size_t i = 0; i < rects.size(); ++i)
      render::drawPane(dl, rects[i], sceneFor(static_cast<int>(i)), view_, *captureRenderers_[i], style);
    drawLessonTitleCard(dl, panesRect, style, false);
    render::drawLegend(dl, ImVec2(pad, area.height() + 2 * pad), static_cast<float>(w) - 2 * pad, style, legendKeys);
  });
  width = w;
  height = h;
  return rgba;
}

void App::captureRecordingFrame() {
  if (recorder_.active() && !views_.empty()) recorder_.captureFrame();
}

void App::startRecording(const std::string& dir) {
  const int fps = std::clamp(static_cast<int>(std::lround(speed())), video::VideoWriter::kMinFps,
                             video::VideoWriter::kMaxGifFps);  // a video plays at the speed it was watched
  if (recorder_.start(dir, fps)) settings_.recordDir = recorder_.folder();
}

void App::stopRecording() { recorder_.stop(); }

std::string App::screenshot(const std::string& pathIn) {
  std::string path = pathIn;
  if (path.empty()) {
    char stamp[64];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "replan-%Y%m%d-%H%M%S", std::localtime(&t));
    // Two screenshots in one second get their own files.
    std::error_code ec;
    for (int i = 1; i == 1 || fs::exists(path, ec); ++i)
      path = (fs::path(settings_.screenshotDir) / (stamp + (i > 1 ? "-" + std::to_string(i) : "") + ".png")).string();
  }
  try {
    writePanesPng(path);
    inform("screenshot: " + path);
    return path;
  } catch (const std::exception& e) {
    reportError(std::string("screenshot failed: ") + e.what());
    return "";
  }
}

}  // namespace replan::ui
