// Theta* (Nash, Daniel, Koenig & Felner, "Theta*: Any-Angle Path Planning on
// Grids", AAAI 2007): A* whose parent pointers may skip cells. Expanding s,
// a neighbour s' that parent(s) can see gets parent(s) as its parent, at the
// cost of the straight line; otherwise s, as in A*. Paths join cell centres
// by straight segments that pass no wall and cut no corner (grid_geometry.h).
//
// The heuristic is always euclidean, whatever SearchOptions asks: it is the
// one that never overestimates a straight line, and it is consistent with the
// moves, which is what the cost guarantee below needs.
//
// Costs are fixed_cost.h integers: a segment along one of the 8 directions is
// exact, any other its euclidean length rounded down (segmentCost). In exact
// arithmetic the line through parent(s) never costs more than the route
// through s (triangle inequality); rounding could make it a few 2^-32 units
// more (never seen on the test grids, but one comparison rules it out), and
// then s is taken. Relaxing with the smaller of the two keeps the
// argument that bounds the result: every cell is expanded with g at most its
// shortest grid distance, up to a few units of rounding in the euclidean h
// (the route through s is A*'s relaxation, and that h is consistent with the
// moves), so the path never costs more than the octile (or 4-connected)
// optimum, and never less than the straight line.
//
// Weighted terrain (Grid::cost): moves cost what grid.h says, and a segment
// between cell centres is allowed only when every cell the wall test above
// looks at (the cells it passes through, and both cells beside a corner it
// passes exactly through) is passable and has one same cost c; it then costs
// c times its euclidean length. Where the cells differ Theta* keeps the grid
// edge through s. The heuristic is the euclidean distance times the smallest
// cell cost, consistent with both, so the argument above still bounds the
// path by the weighted grid's optimum; it is no optimum of its own (a cheaper
// segment across cells of different costs is never considered).
#include <cstdlib>

#include "engine/best_first_search.h"
#include "theta_star_sight.h"
#include "replan/registry.h"

namespace replan {

namespace {

// A line-of-sight segment on weighted terrain whose cells all cost c: c times
// the segment's length, exact along the 8 directions (the same integers as
// the chain of grid moves it replaces, fixed_cost.h), else c times the
// euclidean length rounded down.
inline search::FixedCost uniformSegmentCost(int c, int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  if (dx == 0 || dy == 0) return search::FixedCost{c} * (dx + dy) * search::kStraight;
  if (dx == dy) return search::FixedCost{c} * dx * 4 * search::kTerrainDiagonalQuarter;
  return search::FixedCost{c} * search::fixedHeuristic<Heuristic::Euclidean>(dx, dy);
}

struct ThetaStarPolicy {
  static constexpr bool kFifo = false, kUseG = true, kUseH = true, kReopen = false, kLearned = false,
                        kBudget = false, kCustomExpand = true, kFarParents = true, kEuclideanCosts = true;

  template <Heuristic H, class Search>
  void expand(Search& s, int32_t p) const {
    if (s.weightedTerrain()) expandOn<H, true>(s, p);
    else expandOn<H, false>(s, p);
  }

 private:
  // W: weighted terrain (grid.h's edge costs, uniform-cost segments only).
  template <Heuristic H, bool W, class Search>
  void expandOn(Search& s, int32_t p) const {
    const int32_t stride = s.stride();
    const int32_t pp = s.parentOf(p);
    const search::FixedCost gs = s.gOf(p), gpp = s.gOf(pp);
    const int ppy = s.rowOf(pp), ppx = pp - ppy * stride;
    const unsigned legal = s.legalMoves(p);
    for (unsigned i = 0; i < s.dirCount(); ++i) {
      const unsigned d = s.dirAt(i);
      if (!((legal >> d) & 1u)) continue;
      const int32_t q = p + s.offset(d);
      if (s.closed(q)) continue;
      search::FixedCost throughS;
      if constexpr (W) throughS = gs + s.edgeCost(p, d);
      else throughS = gs + s.moveCost(d);
      if (pp != p) {
        const int qy = s.rowOf(q), qx = q - qy * stride;
        search::FixedCost straight = search::kFixedInf;
        if constexpr (W) {
          if (const int c = search::paddedUniformSight(s.cellCosts(), stride, ppx, ppy, qx, qy); c > 0)
            straight = gpp + uniformSegmentCost(c, qx - ppx, qy - ppy);
        } else if (search::paddedLineOfSight(s.freeCells(), stride, ppx, ppy, qx, qy)) {
          straight = gpp + search::segmentCost(qx - ppx, qy - ppy);
        }
        if (straight <= throughS) {
          s.template relax<H>(q, straight, pp);
          continue;
        }
      }
      s.template relax<H>(q, throughS, p);
    }
  }
};

class ThetaStarPlanner final : public search::BestFirstPlanner<ThetaStarPolicy> {
 public:
  ThetaStarPlanner() : BestFirstPlanner("theta-star") {}

  void reset(const Problem& problem) override {
    Problem euclidean = problem;
    euclidean.options.heuristic = Heuristic::Euclidean;
    BestFirstPlanner::reset(euclidean);
  }
};

}  // namespace

PlannerInfo describeThetaStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "theta-star";
  info.name = "Theta*";
  info.optimality = Optimality::None;
  info.capabilities = kCapAnyAngle | kCapTerrain;
  info.summary =
      "any-angle A*: a cell takes its parent's parent when in sight; paths no longer than the grid's "
      "shortest, h always euclidean; on terrain a segment only over cells of one cost c, costing c x its length";
  PseudoCodeBuilder b("Theta*");
  b.line("procedure Theta*(start, goal)")
      .line("  g(start) <- 0; parent(start) <- start; OPEN <- {start}", {K::SearchStarted})
      .line("  while OPEN is not empty")
      .line("    s <- OPEN.pop()   // smallest f = g + h, h euclidean")
      .line("    if s = goal: return path via parents (straight segments)", {K::PathFound})
      .line("    CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s' of s not in CLOSED")
      .line("      if lineOfSight(parent(s), s') and g(parent(s)) + |parent(s) s'| <= g(s) + c(s,s')")
      .line("         (terrain: only over cells of one cost c; |parent(s) s'| is then c x the length)")
      .line("        g' <- g(parent(s)) + |parent(s) s'|; p' <- parent(s)   // skip s")
      .line("      else g' <- g(s) + c(s,s'); p' <- s                        // as A*")
      .line("      if g' < g(s'): g(s') <- g'; parent(s') <- p'; OPEN.insert(s')", {K::Generated})
      .line("  return no path", {K::NoPath})
      .agentLoop("path <- Theta*(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<ThetaStarPlanner>(); };
  return info;
}

}  // namespace replan
