// The paper's evaluation as a reusable experiment: for each grid size and
// seed, one random world (start and goal in opposite corners, regenerated
// until the true world has a start-goal path), and every planner navigating
// it from an unknown (or known) start. Clients (replan-cli bench, tests)
// format the per-run records.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "replan/generators.h"
#include "replan/grid.h"
#include "replan/navigator.h"
#include "replan/world_changes.h"

namespace replan {

struct StudyConfig {
  std::vector<int> sizes = {10, 20, 50, 100};
  double density = 0.25;
  int seeds = 20;
  uint64_t baseSeed = 1;
  Connectivity connectivity = Connectivity::Four;
  int sensorRadius = 1;
  bool knownWorld = false;
  NavigatorOptions::Replan replan = NavigatorOptions::Replan::WhenInvalidated;
  SearchOptions search;  // heuristic, tie-break, neighbour order, lookahead (rtaa, lrta)
  std::vector<std::string> planners = {"forward-astar", "rtaa", "lrta", "lpa", "dstar-lite"};
  // Weighted terrain: blobs of terrainBlobs.costs painted over the free cells
  // of every world (paintTerrainBlobs, seeded from the world's seed).
  bool terrain = false;
  TerrainBlobOptions terrainBlobs;
  // Per world this many cost changes of the true world during each run, the
  // same for every planner: each at a random move, on a cell near the point
  // the shortest path reaches a few moves later, to a new cost among 1 and
  // terrainBlobs.costs (never blocked).
  int costChanges = 0;
};

struct StudyWorld {
  Grid grid;
  Point start;
  Point goal;
  uint64_t seed = 0;      // the seed that produced this grid
  double optimalCost = 0; // true-world shortest path cost (before any cost change)
  std::vector<WorldChange> costChanges;  // sorted by atMove; each changes the cell's cost when applied in order
};

// No solvable world within kMaxWorldAttempts: the density is too high for the
// grid size. Bad input (the CLI exits 2), so an std::invalid_argument.
class UnsolvableStudyError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Random worlds tried per (size, seed index) before giving up.
inline constexpr uint64_t kMaxWorldAttempts = 10'000;

// The world for (size, seed index): deterministic, solvable. Tries up to
// kMaxWorldAttempts random grids; onFailedAttempt(n) is called after the n-th
// unsolvable one (for progress). Throws UnsolvableStudyError when none is
// solvable: above a density of about 0.41 (the site percolation threshold of
// the square lattice, 1 - 0.5927) opposite corners are almost never connected
// on large grids.
StudyWorld makeStudyWorld(const StudyConfig& config, int size, int seedIndex,
                          const std::function<void(uint64_t failedAttempts)>& onFailedAttempt = {});

struct StudyRun {
  std::string planner;
  int size = 0;
  int seedIndex = 0;
  NavigationResult result;
  double optimalCost = 0;    // true world
  double firstPlanCost = 0;  // cost of the planner's first plan, on the agent's initial knowledge
  uint64_t costChangesApplied = 0;  // of the world's costChanges, those the run lived to see
};

// Runs everything; after each run progress(done, total, last) with work
// measured in grid cells (a 1024x1024 run weighs 100 times a 102x102 one, so
// an estimate of the time left holds up). May be empty.
std::vector<StudyRun> runStudy(const StudyConfig& config,
                               const std::function<void(uint64_t done, uint64_t total, const StudyRun& last)>&
                                   progress = {});

// Mean and the half-width of its 95% confidence interval (Student's t).
struct Summary {
  double mean = 0;
  double ci95 = 0;
  size_t n = 0;
};
Summary summarize(const std::vector<double>& values);

}  // namespace replan
