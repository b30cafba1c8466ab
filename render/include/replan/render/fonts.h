// Fonts for the grid view: DejaVu Sans (fonts-dejavu-core) when present,
// ImGui's built-in font otherwise. Call before the atlas is built (before the
// backend creates its font texture).
#pragma once

#include <imgui.h>

#include <vector>

namespace replan::render {

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The sizes (pixels) the cell font is rasterised at, ascending.
inline constexpr float kCellFontSizes[] = {8, 9, 10, 11, 12, 13, 14, 16, 18, 20, 22, 24, 27, 30, 34, 38, 43, 48, 54, 60};

struct Fonts {
  ImFont* ui = nullptr;    // titles, counters, legend
  ImFont* cell = nullptr;  // the largest of cellSizes (drawn scaled above its size)
  // The cell font (digits and what formatValue prints) at kCellFontSizes:
  // numbers are drawn at the largest native size that fits their cell, which
  // stays crisp where a scaled raster blurs. Empty without the TTF.
  std::vector<ImFont*> cellSizes;
  bool fromTtf = false;    // false: the TTF was missing, all are ImGui's default font
  float uiPx = 13.0f;      // size of `ui` in pixels (ImFont::FontSize is 0 until the atlas is built)
};

// Adds the fonts to `atlas`. `ttfPath` null = kDefaultFontPath.
Fonts addFonts(ImFontAtlas& atlas, float uiPx = 15.0f, const char* ttfPath = nullptr);

}  // namespace replan::render
