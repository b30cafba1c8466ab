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
  // Walls darker than free cells: then one bright colour each for the plan,
  // the trail and the markers stands out from both (3:1, checked by a test).
  t.freeCell = IM_COL32(0x4A, 0x4E, 0x56, 0xFF);
  t.blockedCell = IM_COL32(0x0B, 0x0C, 0x0E, 0xFF);
  t.unknownFree = IM_COL32(0x30, 0x33, 0x3A, 0xFF);
  t.unknownBlocked = IM_COL32(0x0F, 0x1A, 0x30, 0xFF);  // a wall in the dark: navy, apart from both
  t.gridLine = IM_COL32(0x1E, 0x1F, 0x23, 0xFF);
  t.open = mix(t.freeCell, kSkyBlue, 0.62f);
  t.closed = mix(t.freeCell, kOrange, 0.55f);
  t.inconsistent = mix(t.freeCell, kReddishPurple, 0.75f);
  t.openBackward = mix(t.freeCell, kBluishGreen, 0.62f);
  t.closedBackward = mix(t.freeCell, kReddishPurple, 0.45f);
  t.scanned = mix(t.freeCell, kOrange, 0.2f);
  t.marked = IM_COL32(0xFF, 0x4D, 0xD2, 0xFF);
  t.path = kYellow;
  t.trail = IM_COL32(0xE8, 0xE8, 0xE8, 0xFF);
  // Okabe-Ito bluish green and vermillion, lightened to stand out from the free cells.
  t.start = IM_COL32(0x2F, 0xD3, 0x9A, 0xFF);
  t.goal = IM_COL32(0xFF, 0x8C, 0x4A, 0xFF);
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
  // Black walls on white: the plan, the trail and the markers are mid
  // luminance colours, 3:1 against both (checked by a test).
  t.path = kBlue;
  t.trail = IM_COL32(0x8E, 0x44, 0xAD, 0xFF);  // purple, like the agent that left it
  t.start = kBluishGreen;
  t.goal = kVermillion;
  t.agent = IM_COL32(0x7B, 0x3F, 0xC4, 0xFF);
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

namespace {
float linearChannel(ImU32 c, int shift) {
  const float v = static_cast<float>((c >> shift) & 0xFF) / 255.0f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
}  // namespace

float relativeLuminance(ImU32 c) {
  return 0.2126f * linearChannel(c, IM_COL32_R_SHIFT) + 0.7152f * linearChannel(c, IM_COL32_G_SHIFT) +
         0.0722f * linearChannel(c, IM_COL32_B_SHIFT);
}

float contrastRatio(ImU32 a, ImU32 b) {
  const float la = relativeLuminance(a), lb = relativeLuminance(b);
  return (std::max(la, lb) + 0.05f) / (std::min(la, lb) + 0.05f);
}

ImU32 textColorOn(ImU32 fill) {
  return contrastRatio(fill, IM_COL32(0, 0, 0, 0xFF)) >= contrastRatio(fill, IM_COL32(0xFF, 0xFF, 0xFF, 0xFF))
             ? IM_COL32(0, 0, 0, 0xFF)
             : IM_COL32(0xFF, 0xFF, 0xFF, 0xFF);
}

std::optional<Theme> themeByName(std::string_view name) {
  if (name == "dark") return Theme::dark();
  if (name == "light") return Theme::light();
  return std::nullopt;
}

}  // namespace replan::render
