// Jump Point Search (Harabor & Grastien, AAAI 2011; block-based jumps after
// "Improving Jump Point Search", ICAPS 2014) for 8-connected grids under the
// MovingAI rule (no corner cutting). A* over jump points: an expanded cell
// keeps only the directions an optimal path through it can continue in
// (pruned by the direction it was reached from), and jumps along each until
// the goal, a cell with a forced neighbour, or a wall.
//
// Without corner cutting, forced neighbours arise only on straight moves: a
// side cell that is free where the side cell one step back is blocked. A
// diagonal jump has none of its own; a cell from which one of its two
// straight parts reaches a jump point is one, testing both at every step.
// Such intermediate jump points are expanded on the spot rather than opened
// (Harabor & Grastien 2014), so the diagonal goes on past them.
// Straight scans test 63 cells per word on bit rows (horizontal) and on a
// transposed copy, bit columns (vertical), kept in sync by cellsChanged().
//
// On a 4-connected grid (the descriptor says 8 only) it expands like A*.
//
// Weighted terrain (Grid::cost): the pruning rules compare path lengths
// inside a cell's 3x3 neighbourhood, and the swaps that make a path
// diagonal-first move it by one cell, so they hold wherever those cells cost
// the same. A free cell is uniform when every free cell of its 3x3 costs
// what it costs; a jump crosses uniform cells only: one that reaches a
// non-uniform cell (a stop) ends there with a jump point, as at the goal, and
// a stop is expanded in all 8 directions, as the start is. Between stops a
// jump moves over cells of one cost c, so a straight jump of n > 1 cells costs
// c x n straight moves (one cell: the move's own cost) and a diagonal one sums
// its moves. Stops are a third pair of bit lines the scans also test (kept in
// sync by cellsChanged() for the 3x3 around a changed cell); unit-cost grids
// run the scans without them.
#include <algorithm>
#include <cstring>

#include "engine/best_first_search.h"
#include "jps_lines.h"
#include "replan/registry.h"

namespace replan {

namespace {

using search::BitLines;
using search::FixedCost;
using search::ScanStop;

// Dir for a step (dx, dy), indexed [dy + 1][dx + 1]; 8 for (0, 0).
constexpr unsigned kDirOf[3][3] = {{4, 0, 7}, {1, 8, 3}, {5, 2, 6}};
constexpr unsigned dirBit(int dx, int dy) { return 1u << kDirOf[dy + 1][dx + 1]; }
constexpr int sign(int v) { return (v > 0) - (v < 0); }

struct JpsPolicy {
  static constexpr bool kFifo = false, kUseG = true, kUseH = true, kReopen = true, kLearned = false,
                        kBudget = false;
  static constexpr bool kCustomExpand = true, kFarParents = true, kExtraFlags = true;

  template <class S>
  void onGridPrepared(const S& s) {
    const int w = s.stride(), h = s.height() + 2;
    rows_.reset(h, w);
    cols_.reset(w, h);
    const uint8_t* fr = s.freeCells();
    for (int y = 0; y < h; ++y) {
      rows_.fillLine(y, fr + y * w, w);
      cols_.fillAcross(y, fr + y * w, w);
    }
    stamps_.clear();  // another layout: allocated again when a recorded jump needs it
    stopsBuilt_ = false;
    if (s.weightedTerrain()) buildStops(s);
  }

  template <class S>
  void onCellChanged(const S& s, int32_t p) {
    const int y = s.rowOf(p), x = p - y * s.stride();
    const bool free = s.freeCells()[p] != 0;
    rows_.set(y, x, free);
    cols_.set(x, y, free);
    if (!s.weightedTerrain()) {
      stopsBuilt_ = false;
    } else if (!stopsBuilt_) {
      buildStops(s);  // terrain came: every cell's cost is new
    } else {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) setStop(s, p + dy * s.stride() + dx);
    }
  }

  template <class S>
  void onSearchStarted(const S& s) {
    if (s.weightedTerrain() && !stopsBuilt_) buildStops(s);
    if (s.searchId() < stampedSearch_) std::fill(stamps_.begin(), stamps_.end(), 0u);  // ids wrapped
    stampedSearch_ = s.searchId();
    goal_ = s.goalCell();
    goalY_ = s.rowOf(goal_);
    goalX_ = goal_ - goalY_ * s.stride();
  }

  // kScanned: passed over by a recorded jump; kMarked: an intermediate jump
  // point (settled, never on the open list).
  template <class S>
  uint8_t extraFlags(const S& s, int32_t p) const {
    const bool scanned = s.searchId() == stampedSearch_ && !stamps_.empty() && stamps_[static_cast<size_t>(p)] == stampedSearch_;
    return (scanned ? kScanned : 0) | (s.settled(p) ? kMarked : 0);
  }

  template <Heuristic H, class S>
  void expand(S& s, int32_t p) {
    if (!s.eightConnected()) return expandMoves<H>(s, p);
    const bool w = s.weightedTerrain();
    if (s.recording()) {
      if (stamps_.size() != s.nodeCount()) stamps_.assign(s.nodeCount(), 0u);
      if (w) expandJumps<H, true, true>(s, p);
      else expandJumps<H, true, false>(s, p);
    } else {
      if (w) expandJumps<H, false, true>(s, p);
      else expandJumps<H, false, false>(s, p);
    }
  }

 private:
  template <Heuristic H, class S>
  void expandMoves(S& s, int32_t p) {
    const unsigned legal = s.legalMoves(p);
    const FixedCost g = s.gOf(p);
    for (unsigned i = 0; i < s.dirCount(); ++i) {
      const unsigned d = s.dirAt(i);
      if ((legal >> d) & 1u) s.template relax<H>(p + s.offset(d), g + s.edgeCost(p, d), p);
    }
  }

  // W: weighted terrain (jumps end at stops too).
  template <Heuristic H, bool Rec, bool W, class S>
  void expandJumps(S& s, int32_t p) {
    const int w = s.stride();
    const int y = s.rowOf(p), x = p - y * w;
    const int32_t parent = s.parentOf(p);
    const bool all = parent == p || (W && stop_[static_cast<size_t>(p)]);
    const unsigned dirs = all ? 0xFFu : pruned(s.freeCells(), p, w, x - s.columnOf(parent), y - s.rowOf(parent));
    for (unsigned i = 0; i < 8; ++i) {
      const unsigned d = s.dirAt(i);
      if (!((dirs >> d) & 1u)) continue;
      switch (static_cast<Dir>(d)) {
        case Dir::Up: straight<H, Rec, W, 0, -1>(s, p, x, y); break;
        case Dir::Left: straight<H, Rec, W, -1, 0>(s, p, x, y); break;
        case Dir::Down: straight<H, Rec, W, 0, 1>(s, p, x, y); break;
        case Dir::Right: straight<H, Rec, W, 1, 0>(s, p, x, y); break;
        case Dir::UpLeft: diagonal<H, Rec, W, -1, -1>(s, p, x, y); break;
        case Dir::DownLeft: diagonal<H, Rec, W, -1, 1>(s, p, x, y); break;
        case Dir::DownRight: diagonal<H, Rec, W, 1, 1>(s, p, x, y); break;
        case Dir::UpRight: diagonal<H, Rec, W, 1, -1>(s, p, x, y); break;
      }
    }
  }

  // --- stops: free cells whose 3x3 holds a free cell of another cost ------
  template <class S>
  void buildStops(const S& s) {
    const int w = s.stride(), h = s.height() + 2;
    stop_.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
    for (int y = 1; y <= s.height(); ++y)
      for (int x = 1; x <= s.width(); ++x) stop_[static_cast<size_t>(y * w + x)] = nonUniform(s, y * w + x);
    rowStops_.reset(h, w);
    colStops_.reset(w, h);
    for (int y = 0; y < h; ++y) {
      rowStops_.fillLine(y, stop_.data() + y * w, w);
      colStops_.fillAcross(y, stop_.data() + y * w, w);
    }
    stopsBuilt_ = true;
  }

  template <class S>
  static uint8_t nonUniform(const S& s, int32_t p) {
    const uint8_t* cost = s.cellCosts();
    const uint8_t c = cost[p];
    if (c == 0) return 0;
    const int32_t w = s.stride();
    for (int32_t q : {p - w - 1, p - w, p - w + 1, p - 1, p + 1, p + w - 1, p + w, p + w + 1})
      if (cost[q] != 0 && cost[q] != c) return 1;
    return 0;
  }

  template <class S>
  void setStop(const S& s, int32_t p) {
    const int y = s.rowOf(p), x = p - y * s.stride();
    if (y < 1 || y > s.height() || x < 1 || x > s.width()) return;  // the border never stops
    const uint8_t b = nonUniform(s, p);
    stop_[static_cast<size_t>(p)] = b;
    rowStops_.set(y, x, b != 0);
    colStops_.set(x, y, b != 0);
  }

  // The cost of the straight jump of n cells from p in direction d: one move,
  // or n moves over cells of one cost (the first cell's) on terrain.
  template <bool W, class S>
  static FixedCost straightCost(const S& s, int32_t p, unsigned d, int n) {
    if constexpr (!W) {
      return FixedCost{n} * search::kStraight;
    } else {
      if (n == 1) return s.edgeCost(p, d);
      return FixedCost{s.cellCosts()[p + s.offset(d)]} * n * search::kStraight;
    }
  }

  // The directions worth following out of p, reached moving by (ex, ey)
  // (any length; only the signs count).
  static unsigned pruned(const uint8_t* fr, int32_t p, int w, int ex, int ey) {
    const int dx = sign(ex), dy = sign(ey);
    if (dx != 0 && dy != 0) return dirBit(dx, 0) | dirBit(0, dy) | dirBit(dx, dy);
    unsigned dirs = dirBit(dx, dy);
    if (dy == 0) {
      for (int t = -1; t <= 1; t += 2)
        if (fr[p + t * w] && !fr[p - dx + t * w]) dirs |= dirBit(0, t) | dirBit(dx, t);
    } else {
      for (int t = -1; t <= 1; t += 2)
        if (fr[p + t] && !fr[p + t - dy * w]) dirs |= dirBit(t, 0) | dirBit(t, dy);
    }
    return dirs;
  }

  // The straight jump from p = (x, y), offered to the open list with parent p.
  template <Heuristic H, bool Rec, bool W, int DX, int DY, class S>
  void straight(S& s, int32_t p, int x, int y) {
    const int32_t j = jumpStraight<Rec, W, DX, DY>(s, x, y);
    if (j < 0) return;
    const int32_t n = DY == 0 ? (j - p) * DX : (j - p) / s.stride() * DY;  // cells along the line
    s.template relax<H>(j, s.gOf(p) + straightCost<W>(s, p, kDirOf[DY + 1][DX + 1], n), p);
  }

  // From (x, y) along its row (DY == 0) or column: the jump point, or -1.
  template <bool Rec, bool W, int DX, int DY, class S>
  int32_t jumpStraight(S& s, int x, int y) {
    const int w = s.stride();
    if constexpr (DY == 0) {
      const int goal = y == goalY_ ? goalX_ : search::kNoGoal;
      const ScanStop st = DX > 0 ? rows_.forward<W>(y, x, goal, &rowStops_) : rows_.backward<W>(y, x, goal, &rowStops_);
      if constexpr (Rec)
        for (int c = x + DX; c != st.pos; c += DX) mark(s, y * w + c);
      return st.found ? y * w + st.pos : -1;
    } else {
      const int goal = x == goalX_ ? goalY_ : search::kNoGoal;
      const ScanStop st = DY > 0 ? cols_.forward<W>(x, y, goal, &colStops_) : cols_.backward<W>(x, y, goal, &colStops_);
      if constexpr (Rec)
        for (int c = y + DY; c != st.pos; c += DY) mark(s, c * w + x);
      return st.found ? st.pos * w + x : -1;
    }
  }

  // The diagonal jump from p = (x, y). A cell from which a straight part
  // reaches a jump point is itself one; instead of opening it, it is
  // expanded on the spot (settle): its straight jump points are offered with
  // it as their parent, and the diagonal goes on from it (Harabor & Grastien
  // 2014, pruning intermediate jump points). Where it already has a cost as
  // good, or is open, it is offered to the open list as plain JPS does.
  template <Heuristic H, bool Rec, bool W, int DX, int DY, class S>
  void diagonal(S& s, int32_t p, int x, int y) {
    const uint8_t* fr = s.freeCells();
    const int32_t sx = DX, sy = DY * s.stride();
    constexpr unsigned kDiag = kDirOf[DY + 1][DX + 1], kSide = kDirOf[1][DX + 1], kUpDown = kDirOf[DY + 1][1];
    int32_t from = p;
    FixedCost g = s.gOf(p);
    for (int32_t c = p;;) {
      if (!fr[c + sx] || !fr[c + sy] || !fr[c + sx + sy]) return;  // no corner cutting
      // g(from) + the diagonal from `from` to c
      if constexpr (W) g += s.edgeCost(c, kDiag);
      else g += search::kDiagonal;
      c += sx + sy;
      x += DX;
      y += DY;
      if (c == goal_) return s.template relax<H>(c, g, from);
      if constexpr (W) {
        if (stop_[static_cast<size_t>(c)]) return s.template relax<H>(c, g, from);
      }
      const int32_t h = jumpStraight<Rec, W, DX, 0>(s, x, y);
      const int32_t v = jumpStraight<Rec, W, 0, DY>(s, x, y);
      if (h < 0 && v < 0) {
        if constexpr (Rec) mark(s, c);
        continue;
      }
      if (!s.settle(c, g, from)) return s.template relax<H>(c, g, from);
      if (h >= 0) s.template relax<H>(h, g + straightCost<W>(s, c, kSide, (h - c) * DX), c);
      if (v >= 0) s.template relax<H>(v, g + straightCost<W>(s, c, kUpDown, (v - c) / s.stride() * DY), c);
      from = c;
    }
  }

  // Recording only: a cell a jump passed over, reported once per search.
  template <class S>
  void mark(S& s, int32_t p) {
    uint32_t& stamp = stamps_[static_cast<size_t>(p)];
    if (stamp == stampedSearch_) return;
    stamp = stampedSearch_;
    s.scanned(p);
  }

  BitLines rows_, cols_;          // free cells of the padded grid, by row and by column
  // Weighted terrain: 1 where a free cell is not uniform (a stop), as bytes and bit lines.
  search::GridVector<uint8_t> stop_;
  BitLines rowStops_, colStops_;
  bool stopsBuilt_ = false;
  std::vector<uint32_t> stamps_;  // = search id where a recorded jump scanned the cell
  uint32_t stampedSearch_ = 0;    // the search the stamps belong to
  int32_t goal_ = -1;
  int goalX_ = 0, goalY_ = 0;
};

// A search needs the padded grid and the bit lines of the grid it is given;
// rebuilding them for every reset() would cost more than most searches, so
// reset() keeps them when the padded copy already holds the grid's content
// (cellsChanged() keeps both in step).
class JpsPlanner final : public search::BestFirstPlanner<JpsPolicy> {
  using Base = search::BestFirstPlanner<JpsPolicy>;

 public:
  JpsPlanner() : Base("jps") {}

  void reset(const Problem& problem) override {
    if (problem.grid != nullptr && holds(*problem.grid)) return Planner::reset(problem);
    Base::reset(problem);
  }

 private:
  bool holds(const Grid& g) const {
    if (g.width() != width() || g.height() != height()) return false;
    if (g.unitCosts() == weightedTerrain()) return false;
    if (weightedTerrain())
      for (int y = 0; y < height(); ++y)
        if (std::memcmp(g.costs().data() + static_cast<size_t>(y) * static_cast<size_t>(width()), cellCosts() + padded(0, y),
                        static_cast<size_t>(width())) != 0)
          return false;
    const uint8_t* blocked = g.blockedBits().data();
    const uint8_t* fr = freeCells();
    for (int y = 0; y < height(); ++y) {
      const uint8_t* row = blocked + static_cast<size_t>(y) * static_cast<size_t>(width());
      const uint8_t* copy = fr + padded(0, y);
      // Blocked and free are 0/1 and must disagree; 16 cells per step.
      using Block = uint8_t __attribute__((vector_size(16)));
      Block differ{};
      int x = 0;
      for (; x + 16 <= width(); x += 16) {
        Block a, b;
        std::memcpy(&a, row + x, 16);
        std::memcpy(&b, copy + x, 16);
        differ |= a ^ b ^ 1;
      }
      unsigned rest = 0;
      for (; x < width(); ++x) rest |= (row[x] ^ copy[x]) ^ 1u;
      uint64_t halves[2];
      std::memcpy(halves, &differ, 16);
      if (rest | halves[0] | halves[1]) return false;
    }
    return true;
  }
};

}  // namespace

PlannerInfo describeJps() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "jps";
  info.name = "Jump Point Search";
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapJumps | kCapEightOnly | kCapTerrain;
  info.summary =
      "A* over jump points: prunes symmetric paths, scans rows and columns 64 cells per word; on terrain jumps "
      "stop at cells whose neighbours cost otherwise";
  PseudoCodeBuilder b("JPS");
  b.line("procedure JPS(start, goal)")
      .line("  g(start) <- 0; OPEN <- {start}", {K::SearchStarted})
      .line("  while OPEN is not empty")
      .line("    s <- OPEN.pop()   // smallest f = g + h")
      .line("    if s = goal: return path joining the jump points", {K::PathFound})
      .line("    CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each direction d in prune(parent(s), s)")
      .line("      for each jump point j that jump(s, d) reaches from r (s, or a cell on its diagonal)")
      .line("        if g(r) + dist(r, j) < g(j)")
      .line("          g(j) <- g(r) + dist(r, j); parent(j) <- r; OPEN.insert(j)", {K::Generated})
      .line("  return no path", {K::NoPath})
      .line("")
      .line("function prune(p, s)   // d = direction from p to s; all 8 at the start")
      .line("  straight d: d, and for each side t: if t free and t - d blocked (forced): t, d + t")
      .line("  diagonal d: d and its two straight parts (no corner cutting: nothing forced)")
      .line("")
      .line("function jump(s, d)")
      .line("  repeat")
      .line("    if the move s -> s + d is not legal (no corner cutting): stop")
      .line("    s <- s + d   // passed over", {K::Scanned})
      .line("    if s = goal or (d straight and s has a forced neighbour): report s; stop")
      .line("    terrain: if a free neighbour of s costs other than s: report s; stop (expanded in all 8 directions)")
      .line("    if d diagonal and jump(s, horizontal(d)), jump(s, vertical(d)) reach jump points J:")
      .line("      if s is open or has g as good: report s; stop")
      .line("      g(s), parent(s) <- via this diagonal   // expanded on the spot, never on OPEN")
      .line("      report J from s; go on from s")
      .line("  // straight jumps test 63 cells per word of bit rows / bit columns")
      .agentLoop("path <- JPS(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<JpsPlanner>(); };
  return info;
}

}  // namespace replan
