#include "replan/render/theme.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace replan::render {
namespace {

// Okabe & Ito (2008), "Color Universal Design".
constexpr ImU32 kOrange = IM_COL32(0xE6, 0x9F, 0x00, 0xFF);
constexpr ImU32 kSkyBlue = IM_COL32(0x56, 0xB4, 0xE9, 0xFF);
constexpr ImU32 kBluishGreen = IM_COL32(0x00, 0x9E, 0x73, 0xFF);
constexpr ImU32 kYellow = IM_COL32(0xF0, 0xE4, 0x42, 0xFF);
constexpr ImU32 kBlue = IM_COL32(0x00, 0x72, 0xB2, 0xFF);
constexpr ImU32 kVermillion = IM_COL32(0xD5, 0x5E, 0x00, 0xFF);
constexpr ImU32 kReddishPurple = IM_COL32(0xCC, 0x79, 0xA7, 0xFF);

// Opaque mix: t of `over` on `base`.
ImU32 mix(ImU32 base, ImU32 over, float t) {
  auto ch = [&](int shift) {
    const float a = static_cast<float>((base >> shift) & 0xFF), b = static_cast<float>((over >> shift) & 0xFF);
    return static_cast<ImU32>(a + (b - a) * t + 0.5f) << shift;
  };
  return ch(IM_COL32_R_SHIFT) | ch(IM_COL32_G_SHIFT) | ch(IM_COL32_B_SHIFT) | IM_COL32_A_MASK;
}

}  // namespace

Theme Theme::dark() {
  Theme t;
  t.name = "dark";
  t.background = IM_COL32(0x16, 0x17, 0x1A, 0xFF);
  t.paneTitleBg = IM_COL32(0x2A, 0x2C, 0x33, 0xFF);
  t.text = IM_COL32(0xEE, 0xEE, 0xEE, 0xFF);
  t.textMuted = IM_COL32(0xA8, 0xAC, 0xB4, 0xFF);
  t.freeCell = IM_COL32(0x42, 0x46, 0x4E, 0xFF);
  t.blockedCell = IM_COL32(0xC9, 0xCB, 0xCF, 0xFF);
  t.unknownFree = IM_COL32(0x28, 0x2A, 0x2F, 0xFF);
  t.unknownBlocked = IM_COL32(0x62, 0x64, 0x6A, 0xFF);
  t.gridLine = IM_COL32(0x1E, 0x1F, 0x23, 0xFF);
  t.open = mix(t.freeCell, kSkyBlue, 0.62f);
  t.closed = mix(t.freeCell, kOrange, 0.55f);
  t.inconsistent = mix(t.freeCell, kReddishPurple, 0.75f);
  t.openBackward = mix(t.freeCell, kBluishGreen, 0.62f);
  t.closedBackward = mix(t.freeCell, kReddishPurple, 0.45f);
  t.scanned = mix(t.freeCell, kOrange, 0.2f);
  t.marked = IM_COL32(0xFF, 0x4D, 0xD2, 0xFF);
  t.path = kYellow;
  t.trail = IM_COL32(0xFF, 0xFF, 0xFF, 0xC0);
  t.start = kBluishGreen;
  t.goal = kVermillion;
  t.agent = IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
  t.updated = IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
  t.cellText = IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
  t.cellTextBg = IM_COL32(0x00, 0x00, 0x00, 0x60);
  t.legendBg = IM_COL32(0x24, 0x26, 0x2B, 0xFF);
  t.terrainLight = IM_COL32(0x4C, 0x60, 0x44, 0xFF);
  t.terrainMid = IM_COL32(0x5C, 0x74, 0x4A, 0xFF);
  t.terrainHeavy = IM_COL32(0x70, 0x8A, 0x50, 0xFF);
  return t;
}

Theme Theme::light() {
  Theme t;
  t.name = "light";
  t.background = IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
  t.paneTitleBg = IM_COL32(0xE4, 0xE4, 0xE4, 0xFF);
  t.text = IM_COL32(0x00, 0x00, 0x00, 0xFF);
  t.textMuted = IM_COL32(0x30, 0x30, 0x30, 0xFF);
  t.freeCell = IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
  t.blockedCell = IM_COL32(0x00, 0x00, 0x00, 0xFF);
  t.unknownFree = IM_COL32(0xDC, 0xDC, 0xDC, 0xFF);
  t.unknownBlocked = IM_COL32(0x78, 0x78, 0x78, 0xFF);
  t.gridLine = IM_COL32(0x9A, 0x9A, 0x9A, 0xFF);
  t.open = mix(t.freeCell, kSkyBlue, 0.55f);
  t.closed = mix(t.freeCell, kOrange, 0.55f);
  t.inconsistent = mix(t.freeCell, kReddishPurple, 0.70f);
  t.openBackward = mix(t.freeCell, kBluishGreen, 0.55f);
  t.closedBackward = mix(t.freeCell, kReddishPurple, 0.5f);
  t.scanned = mix(t.freeCell, kOrange, 0.2f);
  t.marked = IM_COL32(0xC8, 0x00, 0x8C, 0xFF);
  t.path = kBlue;
  t.trail = IM_COL32(0x00, 0x00, 0x00, 0xC0);
  t.start = kBluishGreen;
  t.goal = kVermillion;
  t.agent = IM_COL32(0x00, 0x00, 0x00, 0xFF);
  t.updated = IM_COL32(0x00, 0x00, 0x00, 0xFF);
  t.cellText = IM_COL32(0x00, 0x00, 0x00, 0xFF);
  t.cellTextBg = IM_COL32(0xFF, 0xFF, 0xFF, 0x80);
  t.legendBg = IM_COL32(0xF2, 0xF2, 0xF2, 0xFF);
  t.terrainLight = IM_COL32(0xE6, 0xEF, 0xD2, 0xFF);
  t.terrainMid = IM_COL32(0xC9, 0xDA, 0xA8, 0xFF);
  t.terrainHeavy = IM_COL32(0xA4, 0xBF, 0x7C, 0xFF);
  return t;
}

ImU32 terrainColor(const Theme& th, int cost, int lo, int hi) {
  if (cost <= 1) return th.freeCell;
  const float t = hi > lo ? std::clamp(static_cast<float>(cost - lo) / static_cast<float>(hi - lo), 0.0f, 1.0f) : 0.0f;
  return t < 0.5f ? mix(th.terrainLight, th.terrainMid, t * 2.0f) : mix(th.terrainMid, th.terrainHeavy, t * 2.0f - 1.0f);
}

ImU32 textColorOn(ImU32 bg) {
  auto lin = [&](int shift) {
    const float c = static_cast<float>((bg >> shift) & 0xFF) / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  const float l = 0.2126f * lin(IM_COL32_R_SHIFT) + 0.7152f * lin(IM_COL32_G_SHIFT) + 0.0722f * lin(IM_COL32_B_SHIFT);
  // Contrast with white (1.05 / (l + 0.05)) against black ((l + 0.05) / 0.05): equal at l ~ 0.18.
  return l > 0.179f ? IM_COL32(0x00, 0x00, 0x00, 0xFF) : IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
}

std::optional<Theme> themeByName(std::string_view name) {
  if (name == "dark") return Theme::dark();
  if (name == "light") return Theme::light();
  return std::nullopt;
}

}  // namespace replan::render
