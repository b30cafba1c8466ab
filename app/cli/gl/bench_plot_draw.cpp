// The drawing half of `replan-cli bench --plot` (OpenGL through OSMesa), in
// replan-cli-render only; the path checks are in ../bench_plot.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench_plot.h"
#include "bench_report.h"
#include "offscreen.h"
#include "output.h"
#include "png.h"
#include "replan/map_io.h"
#include "replan/registry.h"

namespace replan::cli {

namespace {

// Okabe-Ito, distinguishable with the common colour-vision deficiencies.
constexpr ImU32 kSeriesColors[] = {IM_COL32(0, 114, 178, 255),  IM_COL32(213, 94, 0, 255),
                                   IM_COL32(0, 158, 115, 255),  IM_COL32(204, 121, 167, 255),
                                   IM_COL32(230, 159, 0, 255),  IM_COL32(86, 180, 233, 255),
                                   IM_COL32(0, 0, 0, 255),      IM_COL32(240, 228, 66, 255)};
constexpr ImU32 kInk = IM_COL32(20, 20, 20, 255);
constexpr ImU32 kGridInk = IM_COL32(215, 215, 215, 255);

std::string label(double v) {
  char buf[32];
  if (v >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3gM", v / 1e6);
  else if (v >= 1e3)
    std::snprintf(buf, sizeof buf, "%.3gk", v / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Axis {
  double lo, hi;
  bool log;
  double map(double v, double a, double b) const {  // value -> pixel between a and b
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
};

// 1, 2 or 5 times a power of ten, about a fifth of `range`.
double niceStep(double range) {
  const double raw = range / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

// Round the range out to decades (log) or nice steps (linear).
Axis makeAxis(double lo, double hi, bool log) {
  if (log) {
    lo = std::pow(10.0, std::floor(std::log10(std::max(lo, 1e-6))));
    hi = std::pow(10.0, std::ceil(std::log10(std::max(hi, lo * 10))));
    if (hi <= lo) hi = lo * 10;
  } else {
    lo = 0;
    if (hi <= 0) hi = 1;
    hi = niceStep(hi) * std::ceil(hi / niceStep(hi));
  }
  return {lo, hi, log};
}

void drawPanel(ImDrawList* dl, ImFont* font, float fontPx, ImVec2 p0, ImVec2 p1, const Metric& m, bool logY,
               const StudyConfig& config, const std::vector<StudyRun>& runs) {
  const float left = p0.x + 70, right = p1.x - 15, top = p0.y + 30, bottom = p1.y - 40;
  dl->AddText(font, fontPx * 1.1f, ImVec2(p0.x + 70, p0.y + 4), kInk, m.title);
  double lo = INFINITY, hi = 0;
  for (const std::string& id : config.planners)
    for (int size : config.sizes) {
      const Summary s = summarizeCell(runs, id, size, m);
      lo = std::min(lo, std::max(s.mean - s.ci95, s.mean * 0.5));
      hi = std::max(hi, s.mean + s.ci95);
    }
  if (!(lo > 0)) lo = 1e-3;
  const Axis y = makeAxis(lo, hi, logY);
  const Axis x{double(config.sizes.front()), double(config.sizes.back()), true};
  const bool oneSize = config.sizes.size() == 1;
  auto px = [&](int size) {
    return oneSize ? (left + right) / 2 : static_cast<float>(x.map(size, left, right));
  };
  auto py = [&](double v) { return static_cast<float>(y.map(std::clamp(v, y.lo, y.hi), bottom, top)); };

  // Gridlines and tick labels.
  std::vector<double> ticks;
  if (logY)
    for (double v = y.lo; v <= y.hi * 1.0001; v *= 10) ticks.push_back(v);
  else
    for (double v = y.lo, step = niceStep(y.hi - y.lo); v <= y.hi * 1.0001; v += step) ticks.push_back(v);
  for (double v : ticks) {
    dl->AddLine(ImVec2(left, py(v)), ImVec2(right, py(v)), kGridInk);
    const std::string t = label(v);
    const ImVec2 ts = font->CalcTextSizeA(fontPx, 1e9f, 0, t.c_str());
    dl->AddText(font, fontPx, ImVec2(left - ts.x - 6, py(v) - ts.y / 2), kInk, t.c_str());
  }
  for (int size : config.sizes) {
    dl->AddLine(ImVec2(px(size), top), ImVec2(px(size), bottom), kGridInk);
    const std::string t = std::to_string(size);
    const ImVec2 ts = font->CalcTextSizeA(fontPx, 1e9f, 0, t.c_str());
    dl->AddText(font, fontPx, ImVec2(px(size) - ts.x / 2, bottom + 4), kInk, t.c_str());
  }
  dl->AddRect(ImVec2(left, top), ImVec2(right, bottom), kInk);
  const char* xTitle = "grid side (log scale)";
  dl->AddText(font, fontPx, ImVec2((left + right) / 2 - 70, bottom + 20), kInk, xTitle);
  if (logY) dl->AddText(font, fontPx * 0.9f, ImVec2(right - 60, top - 18), kInk, "log scale");

  // One line per planner with its 95% interval as whiskers. Earlier series
  // are drawn wider, so planners with identical values show as nested stripes.
  const size_t n = config.planners.size();
  for (size_t i = 0; i < n; ++i) {
    const ImU32 color = kSeriesColors[i % std::size(kSeriesColors)];
    const float width = 2.0f + 2.0f * static_cast<float>(n - 1 - i);
    ImVec2 prev;
    for (size_t k = 0; k < config.sizes.size(); ++k) {
      const Summary s = summarizeCell(runs, config.planners[i], config.sizes[k], m);
      const ImVec2 pt(px(config.sizes[k]), py(s.mean));
      dl->AddLine(ImVec2(pt.x, py(s.mean - s.ci95)), ImVec2(pt.x, py(s.mean + s.ci95)), color, 1.5f);
      dl->AddCircleFilled(pt, 2.0f + width, color);
      if (k > 0) dl->AddLine(prev, pt, color, width);
      prev = pt;
    }
  }
}

}  // namespace

void writeBenchPlot(const std::string& path, PlotSize size, const StudyConfig& config,
                    const std::vector<StudyRun>& runs) {
  headless::OffscreenContext ctx(size.width, size.height);
  ImDrawList* dl = ctx.beginFrame();
  ImFont* font = ctx.fonts().ui;
  const float fontPx = std::max(13.0f, size.height / 60.0f);
  const auto& metrics = benchMetrics();
  const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
  // Three panels in a 2x2 layout; the fourth cell holds the legend.
  const ImVec2 cells[4][2] = {{{0, 0}, {w / 2, h / 2}},
                              {{w / 2, 0}, {w, h / 2}},
                              {{0, h / 2}, {w / 2, h}},
                              {{w / 2, h / 2}, {w, h}}};
  for (int i = 0; i < 3; ++i)
    drawPanel(dl, font, fontPx, cells[i][0], cells[i][1], metrics[static_cast<size_t>(i)], i < 2, config, runs);

  ImVec2 at(cells[3][0].x + 70, cells[3][0].y + 40);
  dl->AddText(font, fontPx * 1.1f, at, kInk, "Planners");
  at.y += fontPx * 1.8f;
  for (size_t i = 0; i < config.planners.size(); ++i) {
    const ImU32 color = kSeriesColors[i % std::size(kSeriesColors)];
    dl->AddLine(ImVec2(at.x, at.y + fontPx / 2), ImVec2(at.x + 36, at.y + fontPx / 2), color, 3.0f);
    dl->AddCircleFilled(ImVec2(at.x + 18, at.y + fontPx / 2), 4.0f, color);
    const PlannerInfo* info = findPlanner(config.planners[i]);
    dl->AddText(font, fontPx, ImVec2(at.x + 46, at.y), kInk, info ? info->name.c_str() : config.planners[i].c_str());
    at.y += fontPx * 1.6f;
  }
  char conditions[256];
  std::snprintf(conditions, sizeof conditions, "%d seeds, density %.2f, %d-connected, sensor %d, %s world",
                config.seeds, config.density, static_cast<int>(config.connectivity), config.sensorRadius,
                config.knownWorld ? "known" : "unknown");
  at.y += fontPx;
  dl->AddText(font, fontPx * 0.9f, at, kInk, conditions);
  dl->AddText(font, fontPx * 0.9f, ImVec2(at.x, at.y + fontPx * 1.4f), kInk, "points: mean; whiskers: 95% CI");
  const std::vector<uint8_t>& pixels = ctx.endFrame(IM_COL32(255, 255, 255, 255));
  const std::vector<uint8_t> png = frames::encodePng(pixels.data(), size.width, size.height, 6);
  try {
    writeFileAtomically(path, std::string(png.begin(), png.end()));
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string("writing ") + e.what());  // "PATH: reason"
  }
}

}  // namespace replan::cli
