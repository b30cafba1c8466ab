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
#include "replan/render/caption.h"

namespace fs = std::filesystem;

namespace replan::ui {

void App::writePanesPng(const std::string& path) {
  int w = 0, h = 0;
  const std::vector<uint8_t> rgba = capturePanes(w, h);
  writePngFile(path, rgba, w, h);
}

std::vector<uint8_t> App::capturePanes(int& width, int& height) {
  // The panes as laid out on screen (or 800x600 before the first frame), with the legend below.
  const render::DrawStyle style = drawStyle();
  render::Rect area = panesArea_;
  if (area.width() < 16 || area.height() < 16) area = {{0, 0}, {800, 600}};
  render::LegendKeys legendKeys;
  for (int i = 0; i < paneCount(); ++i)  // the selected planners, also before a run starts
    if (const PlannerInfo* info = pane(i).info()) legendKeys.add(*info);
  const float pad = 6.0f;
  const int w = std::max(64, static_cast<int>(area.width() + 2 * pad));
  const float legendH = render::drawLegend(nullptr, ImVec2(0, 0), static_cast<float>(w) - 2 * pad, style, legendKeys).y;
  const render::LessonPlayer* player = lessonPlayer();
  const float captionH = lesson() ? render::captionHeight(style) : 0.0f;  // a lesson's caption on top
  const int h = std::max(64, static_cast<int>(captionH + area.height() + legendH + 3 * pad));
  while (captureRenderers_.size() < views_.size()) captureRenderers_.push_back(std::make_unique<render::GridRenderer>());
  std::vector<render::Rect> rects;
  if (views_[0]->rect.width() > 16) {
    for (const auto& v : views_) rects.push_back(v->rect);
  } else {
    rects = render::layoutPanes(area, paneCount());
  }
  const ImVec2 shift(pad - area.min.x, captionH + pad - area.min.y);
  const auto rgba = captureDrawing(w, h, style.theme.background, [&](ImDrawList* dl) {
    dl->AddRectFilled(ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)), style.theme.background);
    if (lesson())
      render::drawCaption(dl, {{0, 0}, {static_cast<float>(w), captionH}}, player ? player->caption() : "", style);
    for (size_t i = 0; i < views_.size(); ++i) {
      const render::GridScene scene = sceneFor(static_cast<int>(i));
      const render::Rect r{{rects[i].min.x + shift.x, rects[i].min.y + shift.y},
                           {rects[i].max.x + shift.x, rects[i].max.y + shift.y}};
      render::drawPane(dl, r, scene, view_, *captureRenderers_[i], style);
    }
    render::drawLegend(dl, ImVec2(pad, captionH + area.height() + 2 * pad), static_cast<float>(w) - 2 * pad, style,
                       legendKeys);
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
