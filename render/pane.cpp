// A pane (title bar + grid), the legend, and a whole frame of panes.
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include "replan/render/draw.h"

namespace replan::render {
namespace {

ImFont* uiFontOf(const DrawStyle& st) { return st.uiFont ? st.uiFont : ImGui::GetFont(); }

float textWidth(const DrawStyle& st, const std::string& s) {
  return uiFontOf(st)->CalcTextSizeA(st.uiFontSize, FLT_MAX, 0.0f, s.c_str()).x;
}

// The counters in the title bar: at `level` 0 in full, 1 with short labels,
// 2..4 dropping cost, moves and searches (the comparison table has them all).
std::string countersText(const Counters& c, int level) {
  const auto n = [](uint64_t v) { return std::to_string(v); };
  if (level == 0)
    return "exp " + n(c.expansions) + "   searches " + n(c.searches) + "   moves " + n(c.moves) + "   cost " +
           formatValue(c.cost);
  std::string t = "exp " + n(c.expansions);
  if (level <= 3) t += "  srch " + n(c.searches);
  if (level <= 2) t += "  mv " + n(c.moves);
  if (level <= 1) t += "  cost " + formatValue(c.cost);
  return t;
}

}  // namespace

void DrawStyle::setFonts(const Fonts& fonts) {
  uiFont = fonts.ui;
  cellFont = fonts.cell;
  cellFontSizes = fonts.cellSizes;
  uiFontSize = fonts.uiPx;
}

float paneTitleHeight(const DrawStyle& style) { return std::ceil(style.uiFontSize * 1.25f + 8.0f); }

PaneResult drawPane(ImDrawList* dl, const Rect& pane, const GridScene& scene, const ViewState& view,
                    GridRenderer& renderer, const DrawStyle& st) {
  const Theme& th = st.theme;
  ImFont* font = uiFontOf(st);
  const float titleH = paneTitleHeight(st);
  const float pad = 4.0f;

  dl->PushClipRect(pane.min, pane.max, true);
  dl->AddRectFilled(pane.min, {pane.max.x, pane.min.y + titleH}, th.paneTitleBg);
  const float ty = std::floor(pane.min.y + (titleH - st.uiFontSize) * 0.5f);
  float x = pane.min.x + 8.0f;
  if (!scene.title.empty()) {
    dl->AddText(font, st.uiFontSize, {x, ty}, th.text, scene.title.c_str());
    x += textWidth(st, scene.title) + 14.0f;
  }
  const float statusW = scene.status.empty() ? 0.0f : textWidth(st, scene.status) + 14.0f;
  if (scene.counters) {
    // Shorter labels, then fewer counters, when the pane is narrow, so the
    // status stays visible; none when not even the expansions fit.
    std::string c;
    for (int level = 0; level <= 4; ++level) {
      c = countersText(*scene.counters, level);
      if (x + textWidth(st, c) + statusW <= pane.max.x - 8.0f) break;
      if (level == 4) c.clear();
    }
    if (!c.empty()) {
      dl->AddText(font, st.uiFontSize, {x, ty}, th.textMuted, c.c_str());
      x += textWidth(st, c) + 14.0f;
    }
  }
  if (!scene.status.empty()) {
    // Right-aligned, unless that would overlap the counters.
    const float sw = statusW - 14.0f;
    dl->AddText(font, st.uiFontSize, {std::max(x, pane.max.x - 8.0f - sw), ty}, th.text, scene.status.c_str());
  }
  dl->PopClipRect();

  PaneResult out;
  out.gridArea = {{pane.min.x + pad, pane.min.y + titleH + pad}, {pane.max.x - pad, pane.max.y - pad}};
  const Rect body{{pane.min.x, pane.min.y + titleH}, pane.max};
  if (!scene.world) {
    if (st.fillBackground) dl->AddRectFilled(body.min, body.max, th.background);
    return out;
  }
  out.transform = GridTransform::fit(out.gridArea, scene.world->width(), scene.world->height(), view);
  // Background only around the grid: every covered pixel costs fill rate
  // (a software rasteriser in the headless export).
  const Rect g = out.transform.gridRect();
  if (st.fillBackground) {
  const float gx0 = std::clamp(g.min.x, body.min.x, body.max.x), gx1 = std::clamp(g.max.x, body.min.x, body.max.x);
  const float gy0 = std::clamp(g.min.y, body.min.y, body.max.y), gy1 = std::clamp(g.max.y, body.min.y, body.max.y);
  if (gy0 > body.min.y) dl->AddRectFilled(body.min, {body.max.x, gy0}, th.background);
  if (gy1 < body.max.y) dl->AddRectFilled({body.min.x, gy1}, body.max, th.background);
  if (gx0 > body.min.x) dl->AddRectFilled({body.min.x, gy0}, {gx0, gy1}, th.background);
  if (gx1 < body.max.x) dl->AddRectFilled({gx1, gy0}, {body.max.x, gy1}, th.background);
  }
  renderer.drawGrid(dl, out.gridArea, scene, out.transform, st);
  return out;
}

void LegendKeys::add(const PlannerInfo& info) {
  rhs = rhs || info.has(kCapHasRhs);
  inconsistent = inconsistent || info.has(kCapHasRhs) || info.has(kCapAnytime);
  backward = backward || info.has(kCapBidirectional);
  jumps = jumps || info.has(kCapJumps);
  const std::string labels = fieldLabels(info.fields());
  if (std::find(cells.begin(), cells.end(), labels) == cells.end()) cells.push_back(labels);
}

void LegendKeys::add(const Planner* planner) {
  if (!planner) return;
  if (const PlannerInfo* info = describe(*planner)) add(*info);
  else {
    rhs = rhs || planner->hasRhs();
    inconsistent = inconsistent || planner->hasRhs();
  }
}

void LegendKeys::addTerrain(const Grid& grid, const TerrainCosts* letters) {
  terrain.clear();
  terrainLo = terrainHi = 0;
  if (grid.unitCosts()) return;
  std::array<bool, 256> present{};
  for (uint8_t k : grid.costs()) present[k] = true;
  TerrainCosts fallback;
  if (!letters) {
    fallback = lettersForGrid(grid);
    letters = &fallback;
  }
  for (int k = 2; k < 256; ++k) {
    if (!present[static_cast<size_t>(k)]) continue;
    const char letter = letters->letterFor(k);
    terrain.push_back({letter ? letter : '?', k});
    if (!terrainLo) terrainLo = k;
    terrainHi = k;
  }
}

std::vector<LegendEntry> legendEntries(const Theme& th, const LegendKeys& keys) {
  using Kind = LegendEntry::Kind;
  std::vector<LegendEntry> entries = {
      {Kind::Fill, th.freeCell, "free"},      {Kind::Fill, th.blockedCell, "blocked"},
      {Kind::Fill, th.unknownFree, "not sensed"}, {Kind::Fill, th.open, keys.backward ? "forward open" : "open"},
      {Kind::Fill, th.closed, keys.backward ? "forward closed" : "closed"},
  };
  if (!keys.terrain.empty()) {
    // After "blocked": the terrain letters with their costs, "terrain: g 2  s 3 ...".
    std::vector<LegendEntry> t = {{Kind::Text, th.text, "terrain:"}};
    for (const LegendKeys::TerrainKey& k : keys.terrain)
      t.push_back({Kind::Fill, terrainColor(th, k.cost, keys.terrainLo, keys.terrainHi),
                   std::string(1, k.letter) + " " + std::to_string(k.cost)});
    entries.insert(entries.begin() + 2, t.begin(), t.end());
  }
  if (keys.backward) {
    entries.push_back({Kind::Fill, th.openBackward, "backward open"});
    entries.push_back({Kind::Fill, th.closedBackward, "backward closed"});
    entries.push_back({Kind::Fill, th.marked, "meeting cell"});
  }
  if (keys.jumps) {
    entries.push_back({Kind::Fill, th.scanned, "scanned by a jump"});
    if (!keys.backward) entries.push_back({Kind::Fill, th.marked, "jump point"});
  }
  if (keys.inconsistent) entries.push_back({Kind::Fill, th.inconsistent, "inconsistent"});
  entries.push_back({Kind::Line, th.path, "plan"});
  entries.push_back({Kind::Line, th.trail, "trail"});
  entries.push_back({Kind::Fill, th.start, "start"});
  entries.push_back({Kind::Fill, th.goal, "goal"});
  entries.push_back({Kind::Circle, th.agent, "agent"});
  entries.push_back({Kind::Outline, th.updated, "changed"});
  std::string cellKey;
  for (const std::string& labels : keys.cells) cellKey += (cellKey.empty() ? "" : " | ") + labels;
  if (cellKey.empty()) cellKey = keys.rhs ? "f / g / rhs / h" : "f / g / h";
  entries.push_back({Kind::Text, th.text, "cell: " + cellKey});
  return entries;
}

ImVec2 drawLegend(ImDrawList* dl, ImVec2 topLeft, float maxWidth, const DrawStyle& st, const LegendKeys& keys) {
  const Theme& th = st.theme;
  ImFont* font = uiFontOf(st);
  using Kind = LegendEntry::Kind;
  using Entry = LegendEntry;
  const std::vector<Entry> entries = legendEntries(th, keys);

  const float pad = 6.0f, sw = std::floor(st.uiFontSize * 0.9f), gap = 14.0f;
  const float rowH = std::ceil(st.uiFontSize * 1.25f + 4.0f);
  float x = topLeft.x + pad, y = topLeft.y + pad, widest = 0.0f;
  struct Placed {
    const Entry* e;
    ImVec2 at;
  };
  std::vector<Placed> placed;
  for (const Entry& e : entries) {
    const float w = (e.kind == Kind::Text ? 0.0f : sw + 5.0f) +
                    font->CalcTextSizeA(st.uiFontSize, FLT_MAX, 0.0f, e.label.c_str()).x;
    if (x > topLeft.x + pad && x + w > topLeft.x + maxWidth - pad) {
      x = topLeft.x + pad;
      y += rowH;
    }
    placed.push_back({&e, {x, y}});
    x += w + gap;
    widest = std::max(widest, x - gap + pad - topLeft.x);
  }
  const ImVec2 size{std::min(maxWidth, widest), y + rowH + pad - topLeft.y};
  if (!dl) return size;

  dl->AddRectFilled(topLeft, {topLeft.x + size.x, topLeft.y + size.y}, th.legendBg);
  for (const Placed& p : placed) {
    const Entry& e = *p.e;
    const float cy = p.at.y + rowH * 0.5f;
    const ImVec2 a{p.at.x, std::floor(cy - sw * 0.5f)}, b{p.at.x + sw, std::floor(cy - sw * 0.5f) + sw};
    float tx = p.at.x + sw + 5.0f;
    switch (e.kind) {
      case Kind::Fill:
        dl->AddRectFilled(a, b, e.col);
        dl->AddRect(a, b, th.gridLine);
        break;
      case Kind::Line: dl->AddLine({a.x, cy}, {b.x, cy}, e.col, 3.0f); break;
      case Kind::Outline: dl->AddRect(a, b, e.col, 0.0f, ImDrawFlags_None, 2.0f); break;
      case Kind::Circle:
        dl->AddCircleFilled({(a.x + b.x) * 0.5f, cy}, sw * 0.4f, e.col, 16);
        dl->AddCircle({(a.x + b.x) * 0.5f, cy}, sw * 0.4f, th.gridLine, 16);
        break;
      case Kind::Text: tx = p.at.x; break;
    }
    dl->AddText(font, st.uiFontSize, {tx, std::floor(cy - st.uiFontSize * 0.5f)}, th.text, e.label.c_str());
  }
  return size;
}

std::vector<PaneResult> drawFrame(ImDrawList* dl, const Rect& area, std::span<const PaneInput> panes,
                                  const DrawStyle& st, bool legend) {
  if (st.fillBackground) dl->AddRectFilled(area.min, area.max, st.theme.background);
  LegendKeys keys;
  for (const PaneInput& p : panes)
    if (p.scene) keys.add(p.scene->planner);
  for (const PaneInput& p : panes)
    if (p.scene && p.scene->world && !p.scene->world->unitCosts()) {
      keys.addTerrain(*p.scene->world, p.scene->terrainLetters);
      break;
    }
  Rect panesArea = area;
  if (legend) {
    const ImVec2 ls = drawLegend(nullptr, area.min, area.width(), st, keys);
    if (ls.y <= area.height() * 0.4f) {  // in a small image the grid matters more than its key
      const ImVec2 at{area.min.x, area.max.y - ls.y};
      drawLegend(dl, at, area.width(), st, keys);
      panesArea.max.y = at.y;
    }
  }
  // The area is filled (or cleared by the caller): panes need not fill again.
  DrawStyle paneStyle = st;
  paneStyle.fillBackground = false;
  std::vector<PaneResult> out;
  const std::vector<Rect> rects = layoutPanes(panesArea, static_cast<int>(panes.size()));
  for (size_t i = 0; i < panes.size() && i < rects.size(); ++i)
    if (panes[i].scene && panes[i].renderer)
      out.push_back(drawPane(dl, rects[i], *panes[i].scene, panes[i].view, *panes[i].renderer, paneStyle));
  return out;
}

}  // namespace replan::render
