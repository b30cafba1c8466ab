#include "replan/render/title_card.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace replan::render {

namespace {

struct Line {
  std::string text;
  float size;
  ImU32 colour;
  float gapBefore;
};

}  // namespace

Rect drawTitleCard(ImDrawList* dl, const Rect& area, const session::TitleCard& card, const DrawStyle& style) {
  const Theme& th = style.theme;
  ImFont* font = style.uiFont ? style.uiFont : ImGui::GetFont();
  const float base = style.uiFontSize;
  std::vector<Line> lines;
  lines.push_back({card.title, std::floor(base * 1.6f), th.text, 0.0f});
  for (size_t i = 0; i < card.lines.size(); ++i) lines.push_back({card.lines[i], base, th.text, i == 0 ? base : 0.0f});
  if (!card.caption.empty()) lines.push_back({card.caption, std::floor(base * 1.15f), th.text, base});
  if (!card.hint.empty()) lines.push_back({card.hint, base, th.textMuted, base});

  const float pad = std::floor(base * 1.2f);
  const float maxW = std::max(40.0f, (area.max.x - area.min.x) * 0.8f - 2 * pad);
  float w = 0.0f, h = 0.0f;
  for (const Line& l : lines) {
    const ImVec2 s = font->CalcTextSizeA(l.size, FLT_MAX, maxW, l.text.c_str());
    w = std::max(w, s.x);
    h += l.gapBefore + s.y + 4.0f;
  }
  const ImVec2 centre((area.min.x + area.max.x) * 0.5f, (area.min.y + area.max.y) * 0.5f);
  const Rect box{{std::floor(centre.x - w * 0.5f - pad), std::floor(centre.y - h * 0.5f - pad)},
                 {std::ceil(centre.x + w * 0.5f + pad), std::ceil(centre.y + h * 0.5f + pad)}};
  dl->AddRectFilled(box.min, box.max, th.paneTitleBg, 6.0f);
  dl->AddRect(box.min, box.max, th.textMuted, 6.0f, 0, 2.0f);
  float y = box.min.y + pad;
  for (const Line& l : lines) {
    y += l.gapBefore;
    const ImVec2 s = font->CalcTextSizeA(l.size, FLT_MAX, maxW, l.text.c_str());
    // Wrapped lines start at the box's left; a single line is centred.
    const float x = s.x < maxW ? std::floor(centre.x - s.x * 0.5f) : box.min.x + pad;
    dl->AddText(font, l.size, ImVec2(x, y), l.colour, l.text.c_str(), nullptr, maxW);
    y += s.y + 4.0f;
  }
  return box;
}

}  // namespace replan::render
