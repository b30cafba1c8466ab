#include "replan/session/scene.h"

#include <atomic>
#include <cmath>
#include <cstdio>

namespace replan::session {

uint64_t nextSceneRevision() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

std::string formatValue(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[32];
  const double r = std::round(v);
  if (std::fabs(v) >= 1e6)  // finite but huge (e.g. a sentinel): short, never a wall of digits
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else if (std::fabs(v - r) < 1e-9)
    std::snprintf(buf, sizeof buf, "%.0f", r);
  else
    std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string describeFlags(const Planner& planner, uint8_t flags) { return describeFlags(describe(planner), flags); }

std::string describeFlags(const PlannerInfo* info, uint8_t flags) {
  std::string s;
  auto add = [&](const char* word) {
    if (!s.empty()) s += ' ';
    s += word;
  };
  const bool back = (flags & kReverse) != 0;
  if (flags & kOpen) add(back ? "backward open" : "open");
  if (flags & kClosed) add(back ? "backward closed" : "closed");
  if (flags & kInconsistent) add("inconsistent");
  if (flags & kScanned) add("scanned by a jump");
  if (flags & kMarked) {
    add(info && info->has(kCapBidirectional) ? "meeting cell" : info && info->has(kCapJumps) ? "jump point" : "marked");
  }
  if (flags & kOnPath) add("on-path");
  return s;
}

std::string describeCell(const GridScene& scene, Point p) {
  std::string s = "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
  if (!scene.world || !scene.world->inBounds(p)) return s;
  const Cell c = scene.world->index(p);
  const bool useMask = scene.sensedMask.size() == static_cast<size_t>(scene.world->cellCount());
  const bool sensed = !useMask || scene.sensedMask[static_cast<size_t>(c)] != 0;
  s += scene.world->blocked(c) ? " blocked" : " free";
  if (!scene.world->blocked(c) && !scene.world->unitCosts()) {
    const int k = scene.world->cost(c);
    const char letter = scene.terrainLetters ? scene.terrainLetters->letterFor(k) : '\0';
    s += " cost=" + std::to_string(k);
    if (letter) s += std::string(" '") + letter + "'";
  }
  if (!sensed) s += " (not sensed)";
  else if (scene.belief && scene.belief->inBounds(p) && scene.belief->blocked(c) != scene.world->blocked(c))
    s += scene.belief->blocked(c) ? " (agent believes blocked)" : " (agent believes free)";
  if (!scene.planner || scene.planner->status() == Status::Idle) return s;
  const CellView v = scene.planner->cellView(c);
  for (const CellField& f : cellFieldsOf(*scene.planner)) s += " " + f.label + "=" + formatValue(cellValue(v, f.value));
  if (scene.planner->hasRhs() && (v.flags & kOpen))
    s += " key=[" + formatValue(v.key.k1) + ";" + formatValue(v.key.k2) + "]";
  const std::string flags = describeFlags(*scene.planner, v.flags);
  if (!flags.empty()) s += " " + flags;
  return s;
}

}  // namespace replan::session
