#include "replan/render/fonts.h"

#include <cstdio>

namespace replan::render {
namespace {

// What formatValue() prints: digits, sign, point, exponent, inf, nan. Baking
// only these keeps a dozen sizes of the cell font in a small atlas.
constexpr ImWchar kCellGlyphs[] = {0x20, 0x20, '+', '+', '-', '.', '0', '9', 'a', 'a', 'e', 'f', 'i', 'i', 'n', 'n', 0};

}  // namespace

Fonts addFonts(ImFontAtlas& atlas, float uiPx, const char* ttfPath) {
  Fonts f;
  const char* path = ttfPath ? ttfPath : kDefaultFontPath;
  if (std::FILE* probe = std::fopen(path, "rb")) {
    std::fclose(probe);
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 2;
    f.ui = atlas.AddFontFromFileTTF(path, uiPx, &cfg);
    // Cell numbers follow the zoom: each is drawn at the largest native size
    // that fits its cell (crisp at every zoom), the largest one scaled above that.
    for (float px : kCellFontSizes) {
      ImFontConfig small;
      small.OversampleH = px <= 24.0f ? 2 : 1;
      small.OversampleV = 1;
      if (ImFont* font = atlas.AddFontFromFileTTF(path, px, &small, kCellGlyphs)) f.cellSizes.push_back(font);
    }
    f.cell = f.cellSizes.empty() ? nullptr : f.cellSizes.back();
    f.fromTtf = f.ui && f.cell;
    f.uiPx = uiPx;
  }
  if (!f.fromTtf) {
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f;
    f.ui = f.cell = atlas.AddFontDefault(&cfg);
    f.cellSizes.clear();
    f.uiPx = 13.0f;
  }
  return f;
}

}  // namespace replan::render
