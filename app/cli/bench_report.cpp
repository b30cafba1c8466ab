#include "bench_report.h"

#include <cstdio>
#include <thread>

#include "replan/registry.h"

namespace replan::cli {

namespace {

std::string fmt(const char* format, double a, double b = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// Enough significant digits for the magnitude, so 0.0123 ms and 155443
// expansions both read well.
std::string number(double v) {
  if (v == 0) return "0";
  if (std::abs(v) >= 1000) return fmt("%.0f", v);
  if (std::abs(v) >= 10) return fmt("%.1f", v);
  if (std::abs(v) >= 1) return fmt("%.2f", v);
  return fmt("%.3g", v);
}

std::string displayName(const std::string& id) {
  const PlannerInfo* info = findPlanner(id);
  return info ? info->name : id;
}

void writeConditions(std::ostream& out, const StudyConfig& c, const std::vector<StudyRun>& runs) {
  out << "Seeds: " << c.seeds << " per size (base seed " << c.baseSeed << "), obstacle density " << c.density << ", "
      << static_cast<int>(c.connectivity) << "-connected, sensor radius " << c.sensorRadius << ", "
      << (c.knownWorld ? "known" : "unknown") << " world, start and goal in opposite corners";
  if (c.terrain) {
    out << ", terrain blobs of costs";
    for (size_t i = 0; i < c.terrainBlobs.costs.size(); ++i)
      out << (i ? "," : " ") << static_cast<int>(c.terrainBlobs.costs[i]);
    out << " over about " << static_cast<int>(c.terrainBlobs.coverage * 100 + 0.5) << "% of the free cells";
    if (c.costChanges > 0) {
      uint64_t applied = 0;
      for (const StudyRun& r : runs) applied += r.costChangesApplied;
      out << ", " << c.costChanges << " cost changes per world during each run (" << applied << " applied in "
          << runs.size() << " runs; a run that ends early misses the later ones)";
    }
  }
  if (c.replan == NavigatorOptions::Replan::EveryChange) out << ", replanning after every sensed change";
  if (c.search.lookahead > 0) out << ", lookahead " << c.search.lookahead;
  if (c.search.heuristic) out << ", heuristic " << heuristicName(*c.search.heuristic);
  out << ", ties to " << (c.search.tieBreak == TieBreak::LargerG ? "larger" : "smaller") << " g, neighbours "
      << c.search.order.str();
  out << "; machine: " << std::thread::hardware_concurrency() << " cores. Cells: mean ± 95% CI.\n";
}

}  // namespace

const std::vector<Metric>& benchMetrics() {
  static const std::vector<Metric> metrics = {
      {"millis", "Planning time (ms)", [](const StudyRun& r) { return r.result.planningMillis; }},
      {"expanded", "Expanded nodes", [](const StudyRun& r) { return static_cast<double>(r.result.expanded); }},
      {"cost", "Trajectory cost", [](const StudyRun& r) { return r.result.cost; }},
      {"searches", "Searches (first plan + replans)", [](const StudyRun& r) { return static_cast<double>(r.result.searches); }},
      {"moves", "Moves", [](const StudyRun& r) { return static_cast<double>(r.result.moves); }},
      {"generated", "Generated nodes", [](const StudyRun& r) { return static_cast<double>(r.result.generated); }},
  };
  return metrics;
}

Summary summarizeCell(const std::vector<StudyRun>& runs, const std::string& planner, int size, const Metric& m) {
  std::vector<double> values;
  for (const StudyRun& r : runs)
    if (r.planner == planner && r.size == size) values.push_back(m.value(r));
  return summarize(values);
}

void writeMarkdown(std::ostream& out, const StudyConfig& config, const std::vector<StudyRun>& runs) {
  const auto& metrics = benchMetrics();
  for (size_t mi = 0; mi < metrics.size(); ++mi) {
    const Metric& m = metrics[mi];
    if (mi == 3) out << "Also measured:\n\n";
    out << "### " << m.title << "\n\n| planner |";
    for (int size : config.sizes) out << " " << size << "x" << size << " |";
    out << "\n|---|";
    for (size_t i = 0; i < config.sizes.size(); ++i) out << "---:|";
    out << "\n";
    for (const std::string& id : config.planners) {
      out << "| " << displayName(id) << " |";
      for (int size : config.sizes) {
        const Summary s = summarizeCell(runs, id, size, m);
        out << " " << number(s.mean) << " ± " << number(s.ci95) << " |";
      }
      out << "\n";
    }
    out << "\n";
  }
  // Ratios of means against Forward A*, the paper's baseline.
  const std::string base = studyBaseline().id;
  bool haveBase = false;
  for (const std::string& id : config.planners) haveBase = haveBase || id == base;
  if (haveBase && config.planners.size() > 1) {
    out << "### Ratio to " << studyBaseline().name << " (expanded nodes / planning time)\n\n| planner |";
    for (int size : config.sizes) out << " " << size << "x" << size << " |";
    out << "\n|---|";
    for (size_t i = 0; i < config.sizes.size(); ++i) out << "---:|";
    out << "\n";
    for (const std::string& id : config.planners) {
      if (id == base) continue;
      out << "| " << displayName(id) << " |";
      for (int size : config.sizes) {
        const double e = summarizeCell(runs, id, size, metrics[1]).mean / summarizeCell(runs, base, size, metrics[1]).mean;
        const double t = summarizeCell(runs, id, size, metrics[0]).mean / summarizeCell(runs, base, size, metrics[0]).mean;
        out << " " << fmt("%.2fx / %.2fx", e, t) << " |";
      }
      out << "\n";
    }
    out << "\n";
  }
  writeConditions(out, config, runs);
}

void writeTsv(std::ostream& out, const StudyConfig& config, const std::vector<StudyRun>& runs) {
  out << "planner\tsize\tmetric\tmean\tci95\tn\n";
  for (const std::string& id : config.planners)
    for (int size : config.sizes)
      for (const Metric& m : benchMetrics()) {
        const Summary s = summarizeCell(runs, id, size, m);
        out << id << "\t" << size << "\t" << m.id << "\t" << fmt("%.6f", s.mean) << "\t" << fmt("%.6f", s.ci95) << "\t"
            << s.n << "\n";
      }
}

}  // namespace replan::cli
