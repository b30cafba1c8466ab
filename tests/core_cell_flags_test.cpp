// Planner::allCellFlags (the renderer's one call per frame) against
// cellFlags / cellView cell by cell, for every planner, mid-search, after
// searches and after world changes and start moves.
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "replan/generators.h"
#include "replan/registry.h"

using namespace replan;

namespace {

// Every cell: the bulk flags equal cellFlags(c) and cellView(c).flags.
int flagged = 0;  // cells with some flag set, over all checks: the states compared are not trivial

void requireSameFlags(const Planner& p, const Grid& grid, const std::string& when) {
  std::vector<uint8_t> bulk(static_cast<size_t>(grid.cellCount()), 0xFF);
  p.allCellFlags(bulk);
  for (Cell c = 0; c < grid.cellCount(); ++c) {
    const uint8_t one = p.cellFlags(c);
    flagged += one != 0;
    if (bulk[static_cast<size_t>(c)] != one || one != p.cellView(c).flags) {
      INFO(p.id() << " " << when << ": cell " << c << " bulk " << int(bulk[static_cast<size_t>(c)]) << " cellFlags "
                  << int(one) << " cellView " << int(p.cellView(c).flags));
      REQUIRE(false);
    }
  }
}

}  // namespace

TEST_CASE("allCellFlags equals cellFlags on every cell, for every planner and state") {
  Rng rng(20261213);
  int checks = 0;
  for (const PlannerInfo& info : plannerRegistry()) {
    for (int round = 0; round < 40; ++round) {
      const int w = 1 + rng.below(25), h = 1 + rng.below(25);
      Grid grid = randomGrid(w, h, 0.3 * rng.uniform(), 77 + static_cast<uint64_t>(round),
                             round % 2 ? Connectivity::Eight : Connectivity::Four);
      const Point start{rng.below(w), rng.below(h)}, goal{rng.below(w), rng.below(h)};
      grid.setBlocked(start, false);
      grid.setBlocked(goal, false);
      std::unique_ptr<Planner> p = info.make();
      requireSameFlags(*p, grid, "before reset");
      SearchOptions o;
      if (info.id == "rtaa" || info.id == "lrta") o.lookahead = 1 + rng.below(20);
      p->reset({&grid, start, goal, o});
      for (int i = rng.below(30); i > 0 && !isDone(p->status()); --i) p->step();
      requireSameFlags(*p, grid, "mid-search");
      p->run();
      requireSameFlags(*p, grid, "after the search");
      // A few world changes and a start move, then the next search.
      std::vector<Cell> changed;
      for (int k = 0; k < 4; ++k) {
        const Point q{rng.below(w), rng.below(h)};
        if (q == start || q == goal) continue;
        grid.setBlocked(q, !grid.blocked(q));
        changed.push_back(grid.index(q));
      }
      p->cellsChanged(changed);
      requireSameFlags(*p, grid, "after cellsChanged");
      const std::vector<Cell> path = p->path();
      if (path.size() > 1 && !grid.blocked(path[1])) p->moveStart(grid.point(path[1]));
      p->replan();
      for (int i = rng.below(10); i > 0 && !isDone(p->status()); --i) p->step();
      requireSameFlags(*p, grid, "mid-replan");
      p->run();
      requireSameFlags(*p, grid, "after the replan");
      ++checks;
    }
  }
  REQUIRE(checks == 40 * static_cast<int>(plannerRegistry().size()));
  REQUIRE(flagged > 10000);
}
