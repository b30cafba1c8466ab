#include "replan/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "replan/generators.h"
#include "replan/registry.h"

namespace replan {

namespace {

// Plain Dijkstra for the true-world optimum (and the solvability check):
// independent of the planners being measured.
double trueOptimalCost(const Grid& g, Point s, Point t, std::vector<Cell>* path = nullptr) {
  std::unique_ptr<Planner> p = makePlanner("dijkstra");
  Problem problem{&g, s, t, {}};
  p->reset(problem);
  p->run();
  if (p->status() != Status::Found) return kInf;
  if (path) *path = p->path();
  return p->pathCost();
}

// The world's scripted cost changes (StudyConfig::costChanges), seeded.
std::vector<WorldChange> makeCostChanges(const StudyConfig& config, const Grid& grid, const std::vector<Cell>& path,
                                         uint64_t seed) {
  std::vector<WorldChange> changes;
  if (config.costChanges <= 0 || path.size() < 2) return changes;
  Rng rng(seed ^ 0xC057C4A96E5ull);
  const int lastMove = static_cast<int>(path.size()) - 2;  // moves 0..lastMove happen on the shortest path
  for (int i = 0; i < config.costChanges; ++i) {
    WorldChange c;
    c.atMove = static_cast<uint64_t>(rng.below(lastMove + 1));
    const size_t ahead = std::min(path.size() - 1, static_cast<size_t>(c.atMove) + 1 + static_cast<size_t>(rng.below(6)));
    const Point anchor = grid.point(path[ahead]);
    c.cell = anchor;
    for (int attempt = 0; attempt < 8; ++attempt) {
      const Point q{anchor.x + rng.below(5) - 2, anchor.y + rng.below(5) - 2};
      if (grid.inBounds(q) && !grid.blocked(q)) {
        c.cell = q;
        break;
      }
    }
    changes.push_back(c);
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const WorldChange& a, const WorldChange& b) { return a.atMove < b.atMove; });
  // New costs in the order they apply, each different from the cell's cost then.
  std::vector<uint8_t> palette{1};
  for (uint8_t cost : config.terrainBlobs.costs)
    if (std::find(palette.begin(), palette.end(), cost) == palette.end()) palette.push_back(cost);
  Grid now = grid;
  for (WorldChange& c : changes) {
    uint8_t cost = now.cost(c.cell);
    if (palette.size() < 2) palette.push_back(2);
    while (cost == now.cost(c.cell)) cost = palette[static_cast<size_t>(rng.below(static_cast<int>(palette.size())))];
    c.cost = cost;
    c.blocked = false;
    now.setCost(c.cell, cost);
  }
  return changes;
}

// Student's t critical value for a two-sided 95% interval.
double tCritical95(size_t dof) {
  static const double table[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                 2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < std::size(table)) return table[dof];
  if (dof < 60) return 2.000;
  if (dof < 120) return 1.980;
  return 1.960;
}

}  // namespace

StudyWorld makeStudyWorld(const StudyConfig& config, int size, int seedIndex,
                          const std::function<void(uint64_t)>& onFailedAttempt) {
  const Point start{0, 0}, goal{size - 1, size - 1};
  // Seeds are derived from (baseSeed, size, seedIndex, attempt) so adding a
  // size or a seed never changes the other worlds.
  for (uint64_t attempt = 0; attempt < kMaxWorldAttempts; ++attempt) {
    Rng mix(config.baseSeed * 0x100000001B3ull ^ (static_cast<uint64_t>(size) << 32) ^
            (static_cast<uint64_t>(seedIndex) << 12) ^ attempt);
    const uint64_t seed = mix.next();
    Grid g = randomGrid(size, size, config.density, seed, config.connectivity);
    g.setBlocked(start, false);
    g.setBlocked(goal, false);
    if (config.terrain) paintTerrainBlobs(g, seed ^ 0x7E4A1Bull, config.terrainBlobs);
    std::vector<Cell> path;
    const double cost = trueOptimalCost(g, start, goal, &path);
    if (cost < kInf) {
      std::vector<WorldChange> changes = makeCostChanges(config, g, path, seed);
      return {std::move(g), start, goal, seed, cost, std::move(changes)};
    }
    if (onFailedAttempt) onFailedAttempt(attempt + 1);
  }
  char density[32];
  std::snprintf(density, sizeof density, "%g", config.density);
  throw UnsolvableStudyError("no solvable " + std::to_string(size) + "x" + std::to_string(size) + " world at density " +
                             density + " in " + std::to_string(kMaxWorldAttempts) + " random grids (seed index " +
                             std::to_string(seedIndex) +
                             "): above a density of about 0.41 opposite corners are rarely connected, the more rarely "
                             "the larger the grid; use a lower --density or smaller --sizes");
}

std::vector<StudyRun> runStudy(const StudyConfig& config,
                               const std::function<void(uint64_t, uint64_t, const StudyRun&)>& progress) {
  for (const std::string& id : config.planners)
    if (!findPlanner(id)) throw std::invalid_argument("unknown planner '" + id + "'");
  const uint64_t runsPerSize = static_cast<uint64_t>(config.seeds) * config.planners.size();
  uint64_t totalWork = 0, doneWork = 0;
  for (int size : config.sizes) totalWork += runsPerSize * static_cast<uint64_t>(size) * static_cast<uint64_t>(size);
  std::vector<StudyRun> runs;
  runs.reserve(config.sizes.size() * runsPerSize);
  const SearchOptions& search = config.search;
  NavigatorOptions nav;
  nav.sensorRadius = config.sensorRadius;
  nav.knownWorld = config.knownWorld;
  nav.replan = config.replan;
  // One unmeasured run per planner first, so the first measured run does not
  // pay for cold caches and page faults.
  {
    const StudyWorld warm = makeStudyWorld(config, config.sizes.front(), 0);
    for (const std::string& id : config.planners) {
      std::unique_ptr<Planner> planner = makePlanner(id);
      Navigator(warm.grid, warm.start, warm.goal, *planner, search, nav).run();
    }
  }
  for (int size : config.sizes) {
    for (int s = 0; s < config.seeds; ++s) {
      const StudyWorld world = makeStudyWorld(config, size, s);
      for (const std::string& id : config.planners) {
        std::unique_ptr<Planner> planner = makePlanner(id);
        Navigator navigator(world.grid, world.start, world.goal, *planner, search, nav);
        StudyRun run;
        run.planner = id;
        run.size = size;
        run.seedIndex = s;
        run.optimalCost = world.optimalCost;
        WorldChangeScript script(world.costChanges);
        run.costChangesApplied += script.applyDue(navigator).applied;
        // The first plan is complete once the navigator leaves its first Planning phase.
        while (!navigator.done() && navigator.phase() == NavPhase::Planning) navigator.step();
        run.firstPlanCost = planner->pathCost();
        if (script.finished()) {
          run.result = navigator.run();
        } else {
          while (!navigator.done()) {
            navigator.stepMove();
            run.costChangesApplied += script.applyDue(navigator).applied;
          }
          run.result = navigator.result();
        }
        runs.push_back(std::move(run));
        doneWork += static_cast<uint64_t>(size) * static_cast<uint64_t>(size);
        if (progress) progress(doneWork, totalWork, runs.back());
      }
    }
  }
  return runs;
}

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double sq = 0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  const double sd = std::sqrt(sq / static_cast<double>(s.n - 1));
  s.ci95 = tCritical95(s.n - 1) * sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

}  // namespace replan
