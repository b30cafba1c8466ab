// GridRenderer: cell colours into one texture drawn as one quad; lines, text
// and markers on top, limited to the visible cells.
#include <GL/gl.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "replan/render/draw.h"
#include "replan/render/plan_line.h"
#include "replan/registry.h"

namespace replan::render {
namespace {

ImU32 mixColor(ImU32 base, ImU32 over, float t) {
  auto ch = [&](int shift) {
    const float a = static_cast<float>((base >> shift) & 0xFF), b = static_cast<float>((over >> shift) & 0xFF);
    return static_cast<ImU32>(a + (b - a) * t + 0.5f) << shift;
  };
  return ch(IM_COL32_R_SHIFT) | ch(IM_COL32_G_SHIFT) | ch(IM_COL32_B_SHIFT) | IM_COL32_A_MASK;
}

ImVec2 snap(ImVec2 p) { return {std::floor(p.x + 0.5f), std::floor(p.y + 0.5f)}; }

// What a cell's flags show, one colour each; the strongest wins: marked,
// inconsistent, open, closed (the backward search's with kReverse), scanned.
enum CellState : uint8_t {
  kStateNone,
  kStateScanned,
  kStateClosed,
  kStateOpen,
  kStateClosedBackward,
  kStateOpenBackward,
  kStateInconsistent,
  kStateMarked,
  kStateCount
};
constexpr uint8_t kStateFlagMask = kOpen | kClosed | kInconsistent | kOnPath | kScanned | kReverse | kMarked;

constexpr uint8_t stateOfFlags(unsigned f) {
  if (f & kMarked) return kStateMarked;
  if (f & kInconsistent) return kStateInconsistent;
  const bool back = (f & kReverse) != 0;
  if (f & kOpen) return back ? kStateOpenBackward : kStateOpen;
  if (f & kClosed) return back ? kStateClosedBackward : kStateClosed;
  if (f & kScanned) return kStateScanned;
  return kStateNone;
}

// stateOfFlags for every flag byte (the mask keeps the index below 128).
struct StateTable {
  uint8_t of[kStateFlagMask + 1] = {};
  constexpr StateTable() {
    for (unsigned f = 0; f <= kStateFlagMask; ++f) of[f] = stateOfFlags(f);
  }
};
constexpr StateTable kStateTable;

// The planner's per-cell state is only meaningful on a grid of the same shape.
bool plannerMatches(const GridScene& s) {
  if (!s.planner || s.planner->status() == Status::Idle) return false;
  const Grid* g = s.planner->problem().grid;
  return g && g->width() == s.world->width() && g->height() == s.world->height();
}

constexpr size_t kPolylinePiece = 4096;

// The centres of `cells` as a polyline.
void addCellPolyline(ImDrawList* dl, const GridTransform& xf, const Grid& grid, std::span<const Cell> cells,
                     ImU32 col, float thickness) {
  if (cells.size() < 2) return;
  std::vector<ImVec2> pts;
  pts.reserve(cells.size());
  for (Cell c : cells) {
    if (c < 0 || c >= grid.cellCount()) continue;
    pts.push_back(xf.cellCenter(grid.point(c)));
  }
  // One AddPolyline reserves all its vertices at once (4 per point when thick
  // and anti-aliased), which must stay within one 16-bit index range: a long
  // plan or trail goes as pieces sharing their end points.
  for (size_t from = 0; from + 1 < pts.size(); from += kPolylinePiece - 1) {
    const size_t count = std::min(kPolylinePiece, pts.size() - from);
    dl->AddPolyline(pts.data() + from, static_cast<int>(count), col, ImDrawFlags_None, thickness);
  }
}

// How much of a cell the block of numbers may take: height and width.
constexpr float kTextFillH = 0.86f, kTextFillW = 0.88f;

// Start and goal: a filled square at least minMarkerPx across (with a letter
// when it is big enough to read); a thick frame in cells that show numbers.
void addMarker(ImDrawList* dl, const GridTransform& xf, Point p, ImU32 col, const char* letter, const DrawStyle& st,
               bool numbers) {
  const float cs = xf.cellSize;
  const ImVec2 c = xf.cellCenter(p);
  if (numbers) {
    // Cells with numbers: a thick frame, so the numbers stay readable.
    const float t = std::max(2.0f * st.scale, std::floor(cs * 0.09f));
    const ImVec2 a = xf.cellMin(p), b = xf.cellMax(p);
    dl->AddRect({a.x + t * 0.5f + 1.0f, a.y + t * 0.5f + 1.0f}, {b.x - t * 0.5f, b.y - t * 0.5f}, col, 0.0f,
                ImDrawFlags_None, t);
    return;
  }
  const float side = std::max(cs * 0.8f, st.minMarkerPx * st.scale);
  const ImVec2 a = snap({c.x - side * 0.5f, c.y - side * 0.5f}), b = snap({c.x + side * 0.5f, c.y + side * 0.5f});
  // A background-coloured ring keeps a marker that overflows its cell apart from the cells around it.
  const float ring = std::max(1.0f, std::floor(side * 0.08f));
  dl->AddRectFilled({a.x - ring, a.y - ring}, {b.x + ring, b.y + ring}, st.theme.background);
  dl->AddRectFilled(a, b, col);
  if (side >= 13.0f) {
    ImFont* font = st.uiFont ? st.uiFont : ImGui::GetFont();
    const float size = std::floor(std::min(side * 0.78f, st.uiFontSize * 1.6f * st.scale));
    const ImVec2 ts = font->CalcTextSizeA(size, FLT_MAX, 0.0f, letter);
    dl->AddText(font, size, snap({c.x - ts.x * 0.5f, c.y - ts.y * 0.5f}), textColorOn(col), letter);
  }
}

float widestLine(ImFont* font, float size, std::span<const std::string> lines) {
  float w = 0.0f;
  for (const std::string& l : lines) w = std::max(w, font->CalcTextSizeA(size, FLT_MAX, 0.0f, l.c_str()).x);
  return w;
}

}  // namespace

CellTextFit fitCellText(const DrawStyle& st, float cs, std::span<const std::string> lines) {
  CellTextFit out;
  if (lines.empty()) return out;
  const int rows = static_cast<int>(lines.size());
  const std::vector<ImFont*>& sizes = st.cellFontSizes;
  ImFont* big = st.cellFont ? st.cellFont : (st.uiFont ? st.uiFont : ImGui::GetFont());
  if (!sizes.empty()) big = sizes.back();
  const float ref = big->FontSize > 0.0f ? big->FontSize : 20.0f;
  const float perPx = widestLine(big, ref, lines) / ref;  // text width per pixel of font size
  float want = std::min({st.maxCellTextPx * st.scale, cs * kTextFillH / static_cast<float>(rows),
                         perPx > 0.0f ? cs * kTextFillW / perPx : FLT_MAX});
  const float minimum = st.minCellTextPx;
  if (want < minimum) return out;
  if (!sizes.empty() && want <= sizes.back()->FontSize + 0.25f) {
    // The largest native raster no larger than wanted that fits the width
    // (hinting makes the rasters' widths differ a little from scaling).
    for (size_t k = sizes.size(); k > 0; --k) {
      ImFont* f = sizes[k - 1];
      if (f->FontSize > want + 0.25f) continue;
      if (f->FontSize < minimum - 0.01f) break;
      if (widestLine(f, f->FontSize, lines) <= cs * kTextFillW) return {f, f->FontSize};
    }
    return out;
  }
  // Above the largest raster (or without the TTF): scale it.
  want = std::floor(want);
  if (want < minimum) return out;
  return {big, want};
}

GridRenderer::~GridRenderer() { releaseTexture(); }

GridRenderer::GridRenderer(GridRenderer&& o) noexcept { *this = std::move(o); }

GridRenderer& GridRenderer::operator=(GridRenderer&& o) noexcept {
  if (this != &o) {
    releaseTexture();
    texture_ = o.texture_;
    texW_ = o.texW_;
    texH_ = o.texH_;
    colors_ = std::move(o.colors_);
    uploaded_ = std::move(o.uploaded_);
    flags_ = std::move(o.flags_);
    marked_ = std::move(o.marked_);
    colorKey_ = o.colorKey_;
    uploads_ = o.uploads_;
    o.colorKey_ = {};
    o.texture_ = 0;
    o.texW_ = o.texH_ = 0;
  }
  return *this;
}

void GridRenderer::releaseTexture() {
  if (texture_) {
    GLuint t = texture_;
    glDeleteTextures(1, &t);
  }
  texture_ = 0;
  texW_ = texH_ = 0;
  uploaded_.clear();
  colorKey_ = {};
}

// Cells show the true world; the agent's view of a cell is "known" when it
// has sensed it and its belief agrees with the world. Unknown cells are dimmed.
void GridRenderer::recolor(const GridScene& scene, const Theme& th, bool dim, bool beliefOk, bool mask, bool usePlanner,
                           bool tintUpdated) {
  const Grid& world = *scene.world;
  const int n = world.cellCount();
  colors_.resize(static_cast<size_t>(n));
  flags_.resize(usePlanner ? static_cast<size_t>(n) : 0);  // allCellFlags writes every cell
  if (usePlanner) scene.planner->allCellFlags(flags_);
  // colour = table[blocked | known << 1 | CellState << 2] (kStateTable maps
  // the flags to the strongest state): a branch-free loop over a million cells.
  ImU32 byState[kStateCount];
  byState[kStateNone] = th.freeCell;
  byState[kStateScanned] = th.scanned;
  byState[kStateClosed] = th.closed;
  byState[kStateOpen] = th.open;
  byState[kStateClosedBackward] = th.closedBackward;
  byState[kStateOpenBackward] = th.openBackward;
  byState[kStateInconsistent] = th.inconsistent;
  byState[kStateMarked] = th.marked;
  ImU32 table[4 * kStateCount];
  for (int fs = 0; fs < kStateCount; ++fs) {
    table[fs << 2 | 0] = fs ? mixColor(byState[fs], th.unknownFree, 0.4f) : th.unknownFree;
    table[fs << 2 | 1] = th.unknownBlocked;
    table[fs << 2 | 2] = byState[fs];
    table[fs << 2 | 3] = th.blockedCell;
  }
  const uint8_t* stateOf = kStateTable.of;
  const uint8_t* blockedBits = world.blockedBits().data();
  const uint8_t* beliefBits = dim && beliefOk ? scene.belief->blockedBits().data() : nullptr;
  const uint8_t* sensedBits = dim && mask ? scene.sensedMask.data() : nullptr;
  const uint8_t* flagBits = usePlanner ? flags_.data() : nullptr;
  unsigned anyFlags = 0;
  for (Cell c = 0; c < n; ++c) {
    const size_t i = static_cast<size_t>(c);
    const unsigned blocked = blockedBits[i] != 0;
    unsigned known = sensedBits ? sensedBits[i] != 0 : 1;
    if (beliefBits) known &= static_cast<unsigned>((beliefBits[i] != 0) == (blocked != 0));
    const unsigned f = flagBits ? flagBits[i] : 0;
    anyFlags |= f;
    colors_[i] = table[blocked | known << 1 | static_cast<unsigned>(stateOf[f & kStateFlagMask]) << 2];
  }
  if (!world.unitCosts()) recolorTerrain(scene, th, beliefBits != nullptr, sensedBits, flagBits);
  marked_.clear();
  if (anyFlags & kMarked)  // usually one cell (the meeting cell): found in a second pass, not in the loop above
    for (Cell c = 0; c < n; ++c)
      if (flagBits[static_cast<size_t>(c)] & kMarked) marked_.push_back(c);
  if (tintUpdated)
    for (Cell c : scene.updated)
      if (c >= 0 && c < n) colors_[static_cast<size_t>(c)] = mixColor(colors_[static_cast<size_t>(c)], th.updated, 0.6f);
}

// Weighted terrain: passable cells costing more than 1 that no search state
// colours get the theme's terrain ramp over the grid's cost range (dimmed
// like a free cell when the agent has not sensed it or believes another cost).
void GridRenderer::recolorTerrain(const GridScene& scene, const Theme& th, bool useBelief, const uint8_t* sensedBits,
                                  const uint8_t* flagBits) {
  const Grid& world = *scene.world;
  const std::vector<uint8_t>& costs = world.costs();
  int lo = 256, hi = 0;
  for (uint8_t k : costs)
    if (k > 1) {
      lo = std::min<int>(lo, k);
      hi = std::max<int>(hi, k);
    }
  if (hi == 0) return;
  ImU32 known[256], unknown[256];
  for (int k = 2; k < 256; ++k) {
    known[k] = terrainColor(th, k, lo, hi);
    unknown[k] = mixColor(known[k], th.unknownFree, 0.6f);
  }
  const std::vector<uint8_t>* beliefCosts = useBelief ? &scene.belief->costs() : nullptr;
  for (size_t i = 0; i < costs.size(); ++i) {
    const uint8_t k = costs[i];
    if (k <= 1) continue;
    if (flagBits && kStateTable.of[flagBits[i] & kStateFlagMask] != kStateNone) continue;
    const bool isKnown = (!sensedBits || sensedBits[i]) && (!beliefCosts || (*beliefCosts)[i] == k);
    colors_[i] = isKnown ? known[k] : unknown[k];
  }
}

// Sends colors_ to the texture: all of it for a new size, else only the band
// of rows that differ from what the texture holds.
void GridRenderer::upload(int w, int h) {
  const bool fresh = !texture_ || w != texW_ || h != texH_ || uploaded_.size() != colors_.size();
  int first = 0, last = h - 1;
  if (!fresh) {
    const size_t rowBytes = static_cast<size_t>(w) * sizeof(uint32_t);
    auto rowDiffers = [&](int y) {
      const size_t at = static_cast<size_t>(y) * static_cast<size_t>(w);
      return std::memcmp(colors_.data() + at, uploaded_.data() + at, rowBytes) != 0;
    };
    while (first < h && !rowDiffers(first)) ++first;
    if (first == h) return;  // nothing changed
    while (last > first && !rowDiffers(last)) --last;
  }
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  if (!texture_) {
    GLuint t = 0;
    glGenTextures(1, &t);
    texture_ = t;
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  const size_t at = static_cast<size_t>(first) * static_cast<size_t>(w);
  if (fresh) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, colors_.data());
    texW_ = w;
    texH_ = h;
    uploaded_ = colors_;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, first, w, last - first + 1, GL_RGBA, GL_UNSIGNED_BYTE, colors_.data() + at);
    std::copy(colors_.begin() + static_cast<std::ptrdiff_t>(at),
              colors_.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(last + 1) * static_cast<size_t>(w)),
              uploaded_.begin() + static_cast<std::ptrdiff_t>(at));
  }
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  ++uploads_;
}

void GridRenderer::drawGrid(ImDrawList* dl, const Rect& clipIn, const GridScene& scene, const GridTransform& xf,
                            const DrawStyle& st) {
  if (!scene.world || scene.world->cellCount() == 0) return;
  const Grid& world = *scene.world;
  const Theme& th = st.theme;
  const int w = world.width(), h = world.height(), n = world.cellCount();
  const float cs = xf.cellSize;
  const bool usePlanner = plannerMatches(scene);
  const bool beliefOk = scene.belief && scene.belief->width() == w && scene.belief->height() == h;
  const bool tintUpdated = st.showUpdated && cs < 4.0f;

  const bool mask = scene.sensedMask.size() == static_cast<size_t>(n);
  const bool dim = st.dimUnknown && (mask || beliefOk);

  // --- cell colours -> texture -------------------------------------------------
  // Skipped when the client promises nothing changed (scene.revision) and the
  // style draws the same colours: a big grid then costs nothing per frame.
  const ColorKey key{scene.revision, scene.world, scene.belief, usePlanner ? scene.planner : nullptr,
                     w, h, dim, tintUpdated, th.freeCell, th.blockedCell, th.unknownFree, th.unknownBlocked,
                     th.open, th.closed, th.inconsistent, th.updated, th.openBackward, th.closedBackward,
                     th.scanned, th.marked, th.terrainLight, th.terrainMid, th.terrainHeavy};
  if (scene.revision == 0 || !(key == colorKey_) || colors_.size() != static_cast<size_t>(n)) {
    colorKey_ = key;
    recolor(scene, th, dim, beliefOk, mask, usePlanner, tintUpdated);
    upload(w, h);
  }

  Rect clip = clipIn;
  dl->PushClipRect(clip.min, clip.max, true);
  const Rect g = xf.gridRect();
  // The cell colours are opaque: draw them without blending (the largest
  // primitive; measured ~6% of a headless frame saved under llvmpipe).
  dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), g.min, g.max);
  dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);

  int x0, y0, x1, y1;
  xf.visibleCells(clip, x0, y0, x1, y1);
  const bool anyVisible = x0 <= x1;

  // --- grid lines ----------------------------------------------------------------
  if (anyVisible && st.showGridLines && cs >= st.minGridLinePx) {
    const float top = std::max(g.min.y, clip.min.y), bottom = std::min(g.max.y, clip.max.y);
    const float left = std::max(g.min.x, clip.min.x), right = std::min(g.max.x, clip.max.x);
    for (int x = x0; x <= x1 + 1; ++x) {
      const float px = std::floor(xf.origin.x + static_cast<float>(x) * cs);
      dl->AddRectFilled({px, top}, {px + 1.0f, bottom}, th.gridLine);
    }
    for (int y = y0; y <= y1 + 1; ++y) {
      const float py = std::floor(xf.origin.y + static_cast<float>(y) * cs);
      dl->AddRectFilled({left, py}, {right, py + 1.0f}, th.gridLine);
    }
  }

  // --- trail and plan, under the numbers (thin where numbers show) -----------------
  std::vector<CellField> fields;
  if (usePlanner) fields = cellFieldsOf(*scene.planner);
  if (fields.size() > 4) fields.resize(4);
  const int rows = std::max(1, static_cast<int>(fields.size()));
  // Numbers show where a block of `rows` lines of the readable minimum fits a cell.
  const bool numbers = usePlanner && st.showCellText && cs >= st.minTextCellPx &&
                       cs * kTextFillH / static_cast<float>(rows) >= st.minCellTextPx - 0.01f;
  const float sc = st.scale;
  if (st.showTrail)
    addCellPolyline(dl, xf, world, scene.trail, th.trail,
                    numbers ? 2.0f * sc : std::clamp(cs * 0.10f, 1.5f * sc, 4.0f * sc));
  const float planT = numbers ? 3.0f * sc : std::clamp(cs * 0.16f, 2.0f * sc, 6.0f * sc);
  if (st.showPlan && scene.plan.size() < 2 && scene.previousPlan.size() >= 2) {
    // The last plan while the planner repairs: dimmed, so the class still sees where the agent was heading.
    const ImU32 dim = (th.path & ~IM_COL32_A_MASK) | (ImU32(110) << IM_COL32_A_SHIFT);
    addCellPolyline(dl, xf, world, scene.previousPlan, dim, planT);
  }
  if (st.showPlan && scene.plan.size() >= 2) {
    // Straight segments of jump and any-angle paths show as lines, not as
    // the staircase the agent walks (unregistered planners: checked too).
    const PlannerInfo* info = usePlanner ? describe(*scene.planner) : nullptr;
    const bool segments = usePlanner && (!info || info->has(kCapAnyAngle) || info->has(kCapJumps));
    if (segments) {
      const std::vector<Cell> path = scene.planner->path();
      const std::vector<Cell> line = planPolyline(w, scene.plan, path);
      addCellPolyline(dl, xf, world, line, th.path, planT);
    } else {
      addCellPolyline(dl, xf, world, scene.plan, th.path, planT);
    }
  }

  // --- per-cell numbers: the planner's fields top to bottom (f, g, [rhs,] h) ------
  // One block of lines centred in the cell, as large as fits (fitCellText).
  if (anyVisible && numbers) {
    std::string lines[4];
    const size_t nLines = fields.size();
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Cell c = world.index(x, y);
        if (world.blocked(c)) continue;
        const CellView v = scene.planner->cellView(c);
        if (v.flags == 0 && !std::isfinite(v.g) && !std::isfinite(v.rhs)) continue;
        for (size_t r = 0; r < nLines; ++r) lines[r] = formatValue(cellValue(v, fields[r].value));
        const CellTextFit fit = fitCellText(st, cs, std::span<const std::string>(lines, nLines));
        if (!fit.font) continue;
        // On terrain the cell's shade varies: black or white numbers, whichever reads better on it.
        const ImU32 textCol = world.cost(c) > 1 ? textColorOn(colors_[static_cast<size_t>(c)]) : th.cellText;
        const ImVec2 cmin = xf.cellMin({x, y});
        const float lineH = fit.size;
        const float top = cmin.y + (cs - lineH * static_cast<float>(nLines)) * 0.5f;
        for (size_t r = 0; r < nLines; ++r) {
          const char* txt = lines[r].c_str();
          const ImVec2 ts = fit.font->CalcTextSizeA(fit.size, FLT_MAX, 0.0f, txt);
          dl->AddText(fit.font, fit.size, snap({cmin.x + (cs - ts.x) * 0.5f, top + lineH * static_cast<float>(r)}),
                      textCol, txt);
        }
      }
  }

  // --- updated cells, markers -------------------------------------------------------
  if (st.showUpdated && !tintUpdated && anyVisible) {
    const float t = cs >= 12.0f ? 2.0f : 1.0f;
    for (Cell c : scene.updated) {
      if (c < 0 || c >= n) continue;
      const Point p = world.point(c);
      if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) continue;
      const ImVec2 a = xf.cellMin(p), b = xf.cellMax(p);
      dl->AddRect({a.x + t * 0.5f + 0.5f, a.y + t * 0.5f + 0.5f}, {b.x - t * 0.5f + 0.5f, b.y - t * 0.5f + 0.5f},
                  th.updated, 0.0f, ImDrawFlags_None, t);
    }
  }
  // Marked cells (the meeting cell) are filled with theme.marked; while
  // cells are too small to find one, a few of them also get a ring.
  if (usePlanner && anyVisible && cs < st.minGridLinePx && !marked_.empty() && marked_.size() <= kMaxMarkedRings)
    for (Cell c : marked_) {
      const ImVec2 p = xf.cellCenter(world.point(c));
      const float r = std::max(cs * 1.5f, 5.0f);
      dl->AddCircle(p, r + 1.0f, th.background, 24, 3.5f);
      dl->AddCircle(p, r, th.marked, 24, 2.0f);
    }
  if (scene.start && world.inBounds(*scene.start)) addMarker(dl, xf, *scene.start, th.start, "S", st, numbers);
  if (scene.goal && world.inBounds(*scene.goal)) addMarker(dl, xf, *scene.goal, th.goal, "G", st, numbers);
  if (scene.agent && world.inBounds(*scene.agent)) {
    const ImVec2 c = xf.cellCenter(*scene.agent);
    if (numbers) {  // a ring around the numbers
      const float r = cs * 0.5f - 2.0f, t = std::max(2.0f * sc, std::floor(cs * 0.08f));
      dl->AddCircle(c, r, th.background, 32, t + 2.0f);
      dl->AddCircle(c, r, th.agent, 32, t);
    } else {
      const float r = std::max(cs * 0.3f, st.minMarkerPx * sc * 0.45f);
      dl->AddCircleFilled(c, r, th.agent, 24);
      dl->AddCircle(c, r, th.background, 24, std::max(1.0f, r * 0.2f));
    }
  }
  dl->PopClipRect();
}

}  // namespace replan::render
