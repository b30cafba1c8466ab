#include "replan/render/caption.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace replan::render {
namespace {

constexpr float kPadX = 10.0f, kMinScale = 0.7f;

ImFont* fontOf(const DrawStyle& st) { return st.uiFont ? st.uiFont : ImGui::GetFont(); }

float widthOf(const DrawStyle& st, float size, const std::string& s) {
  return fontOf(st)->CalcTextSizeA(size, FLT_MAX, 0.0f, s.c_str()).x;
}

}  // namespace

float captionHeight(const DrawStyle& style) { return std::ceil(style.uiFontSize * 1.5f + 10.0f); }

std::string fitCaption(const std::string& text, float width, const DrawStyle& style, float fontSize) {
  if (widthOf(style, fontSize, text) <= width) return text;
  size_t lo = 0, hi = text.size();  // the longest prefix that fits with "..."
  while (lo < hi) {
    const size_t mid = (lo + hi + 1) / 2;
    if (widthOf(style, fontSize, text.substr(0, mid) + "...") <= width) lo = mid;
    else hi = mid - 1;
  }
  std::string cut = text.substr(0, lo);
  while (!cut.empty() && cut.back() == ' ') cut.pop_back();
  return cut + "...";
}

float drawCaption(ImDrawList* dl, const Rect& strip, const std::string& text, const DrawStyle& style) {
  const Theme& th = style.theme;
  dl->AddRectFilled(strip.min, strip.max, th.paneTitleBg);
  if (text.empty()) return 0.0f;
  const float avail = std::max(0.0f, strip.max.x - strip.min.x - 2 * kPadX);
  float size = style.uiFontSize * 1.15f;
  const float wanted = widthOf(style, size, text);
  if (wanted > avail) size = std::max(style.uiFontSize * kMinScale, std::floor(size * avail / wanted));
  const std::string line = fitCaption(text, avail, style, size);
  const float w = widthOf(style, size, line);
  const float x = std::floor(strip.min.x + std::max(kPadX, (strip.max.x - strip.min.x - w) * 0.5f));
  const float y = std::floor(strip.min.y + (strip.max.y - strip.min.y - size) * 0.5f);
  dl->AddText(fontOf(style), size, {x, y}, th.text, line.c_str());
  return size;
}

}  // namespace replan::render
