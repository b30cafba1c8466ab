// IDA* (Korf, "Depth-first iterative-deepening: an optimal admissible tree
// search", AIJ 1985): depth-first searches from the start, each cut off where
// f = g + h exceeds a threshold; the next threshold is the smallest f that was
// cut off. With an admissible heuristic the first goal found is optimal, and
// the threshold of the last iteration equals its cost.
//
// Memory is linear in the path: a stack of frames (cell, g, the move that
// entered it, its children within the threshold, best f first), the explicit
// form of the recursion, so step() can stop after every expansion. Per cell
// there are only stamps, no g: the stack position (the "on the current path"
// test that keeps paths simple, and where cellView finds g), the iteration
// that expanded it (kClosed) and a reachability mark.
//
// Two things keep it usable on grids, where many routes reach the same cell
// (transpositions) and plain IDA* is exponential:
// - canonical moves (as jump point search prunes neighbours): after a straight
//   move only straight on, unless the cell beside the previous one is blocked
//   (then the turn and the diagonal are "forced"); after a diagonal only that
//   diagonal and its two straight parts. Every other successor is reached at
//   least as cheaply without this cell (ties: diagonal first; 4-connected:
//   vertical first), so some shortest path survives and open areas hold one
//   route per cell. Back moves are pruned with it.
// - unreachability: exhausting every simple path would take exponential time,
//   so the first step() of a search walks the start's region (a depth-first
//   flood fill that keeps its back-pointers in its stamps, no queue) and
//   answers NoPath when the goal is outside it; otherwise it goes on to the
//   first expansion. (In startSearch it would end searches inside replan(),
//   which the Navigator does not expect of a search that needs steps.)
// It still re-expands cells within and across iterations, and on open maps
// with many distinct f values (8-connected) the iterations add up: that is
// what SearchOptions::maxExpansions bounds (Status::WorkBound).
//
// Weighted terrain (Grid::unitCosts() false) is a second instantiation of
// the loop (W = true): edge costs from the padded copy of the cell costs, h
// scaled by the smallest cost, so the first goal found is still optimal. The
// canonical moves rely on every move of a kind costing the same, so on
// terrain every legal move is tried instead, and transpositions are cut by a
// per-cell g of the iteration: a cell reached again without a smaller g than
// an earlier expansion in this iteration is not searched again. That keeps
// optimality (costs are positive: a visit of a cell on an optimal path with
// its optimal g either happens or is dominated by one that did, and that one
// goes on along the optimal path; an ancestor on the stack never has that
// cell's optimal g) at 8 bytes per cell, allocated only for terrain.
//
// Costs are the engine's exact integers (fixed_cost.h), so thresholds compare
// exactly. Children are tried by smaller f, then smaller h, then (4-connected)
// vertical first, then SearchOptions::order; SearchOptions::tieBreak has no
// meaning here.
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/fixed_cost.h"
#include "engine/legal_moves.h"
#include "engine/padded_grid.h"
#include "engine/stepped_planner.h"
#include "replan/registry.h"

namespace replan {

namespace {

using search::FixedCost;
using search::kFixedInf;

constexpr uint8_t kRootDir = 8;  // the start's frame: no move entered it

// The direction of the unit vector (dx, dy).
constexpr unsigned dirOf(int dx, int dy) {
  for (unsigned d = 0; d < 8; ++d)
    if (kDirDx[d] == dx && kDirDy[d] == dy) return d;
  return 8;
}

class IdaStarPlanner final : public search::SteppedPlanner<IdaStarPlanner> {
  friend class search::SteppedPlanner<IdaStarPlanner>;

 public:
  std::string_view id() const override { return "ida-star"; }

  void reset(const Problem& problem) override {
    if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
    prepareGrid(*problem.grid);
    Planner::reset(problem);
  }

  std::vector<Cell> path() const override { return path_; }

  CellView cellView(Cell c) const override {
    CellView v;
    if (!valid(c)) return v;
    const int32_t p = toPadded(c);
    v.h = hValue(hOf(p));
    if (const uint32_t d = depth_[static_cast<size_t>(p)]) v.g = gValue(stack_[d - 1].g);
    else if (status_ == Status::Found && p == goalP_) v.g = gValue(goalG_);
    v.flags = flagsOf(p);
    return v;
  }

  uint8_t cellFlags(Cell c) const override { return valid(c) ? flagsOf(toPadded(c)) : 0; }

  void allCellFlags(std::span<uint8_t> out) const override {
    if (problem_.grid == nullptr || out.size() != static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height))
      return Planner::allCellFlags(out);
    for (int y = 0; y < grid_.height; ++y)
      for (int x = 0; x < grid_.width; ++x)
        out[static_cast<size_t>(y) * static_cast<size_t>(grid_.width) + static_cast<size_t>(x)] = flagsOf(padded(x, y));
  }

  void cellsChanged(std::span<const Cell> cells) override {
    if (problem_.grid == nullptr) return;
    const Grid& g = *problem_.grid;
    if (g.width() != grid_.width || g.height() != grid_.height) {
      prepareGrid(g);
      return;
    }
    if (g.unitCosts() == grid_.weighted) grid_.buildWeights(g);  // terrain appeared or went
    for (Cell c : cells)
      if (c >= 0 && c < grid_.width * grid_.height) grid_.update(g, c);
    if (grid_.weighted) grid_.minCost = g.minCost();
    sizeBestG();  // a step() may follow without a new search
  }

 protected:
  void startSearch() override {
    if (problem_.grid == nullptr) return;  // replan() before any reset(): stay Idle
    const Grid& grid = *problem_.grid;
    if (grid.width() != grid_.width || grid.height() != grid_.height) prepareGrid(grid);
    ++stats_.searches;
    clearStack();
    path_.clear();
    configure(grid);
    nextIterationTag();  // nothing is closed until this search expands
    searchExpanded_ = 0;
    status_ = Status::Searching;

    const Point s = problem_.start, t = problem_.goal;
    goalX_ = t.x + 1;
    goalY_ = t.y + 1;
    if (!grid.inBounds(s) || !grid.inBounds(t)) {
      emit(EventType::SearchStarted, grid.inBounds(s) ? grid.index(s) : kNoCell);
      return fail();
    }
    startP_ = padded(s.x, s.y);
    goalP_ = padded(t.x, t.y);
    emit(EventType::SearchStarted, grid.index(s));
    if (!grid_.free[static_cast<size_t>(startP_)] || !grid_.free[static_cast<size_t>(goalP_)]) return fail();
    if (startP_ == goalP_) {
      pushFrame(startP_, 0, kRootDir);
      goalG_ = 0;
      return finish();
    }
    regionChecked_ = false;  // the first step() does it, so a search never ends inside replan()
  }

 private:
  struct Frame {
    int32_t cell;  // padded index
    FixedCost g;
    uint8_t inDir;  // the move that entered cell, kRootDir for the start
    uint8_t count = 0, next = 0;
    std::array<uint8_t, 8> children{};  // directions within the threshold, in the order to try
  };

  // Calls f.operator()<H, W>() with the heuristic and whether the grid has
  // terrain costs as constants.
  template <class F>
  void withHeuristic(F&& f) {
    search::withHeuristicConstant(heuristic_, [&]<Heuristic H>() {
      if (grid_.weighted) f.template operator()<H, true>();
      else f.template operator()<H, false>();
    });
  }

  template <bool W>
  FixedCost moveCost(int32_t p, unsigned d) const {
    if constexpr (W) return grid_.terrainMoveCost(p, d);
    else return cost_[d];
  }

  // Terrain: p was expanded in this iteration with a g no larger than g.
  bool dominated(int32_t p, FixedCost g) const {
    return closedStamp_[static_cast<size_t>(p)] == iterationTag_ && bestG_[static_cast<size_t>(p)] <= g;
  }

  // One expansion: the start (a new iteration) or the next child of the top
  // frame. Afterwards the top frame has a child left, or the iteration ended.
  template <Heuristic H, bool W>
  void expandOne() {
    if (!regionChecked_) {
      regionChecked_ = true;
      if (!goalInStartRegion()) return fail();
      nextThreshold_ = hOf(startP_);
      beginIteration();
    }
    int32_t p;
    FixedCost g;
    uint8_t inDir;
    if (stack_.empty()) {
      p = startP_;
      g = 0;
      inDir = kRootDir;
    } else {
      Frame& top = stack_.back();
      inDir = top.children[top.next++];
      p = top.cell + grid_.offset[inDir];
      g = top.g + moveCost<W>(top.cell, inDir);
    }
    Frame& f = pushFrame(p, g, inDir);
    closedStamp_[static_cast<size_t>(p)] = iterationTag_;
    if constexpr (W) bestG_[static_cast<size_t>(p)] = g;  // not dominated: the smallest g so far
    ++stats_.expanded;
    ++searchExpanded_;
    if (recordEvents_) emit(EventType::Expanded, toUser(p), gValue(g), hValue(hOf(p)));
    if (generateChildren<H, W>(f)) return finish();

    unwind<W>();
    if (stack_.empty() && nextThreshold_ == kFixedInf) return fail();  // nothing was cut off
    if (maxExpansions_ > 0 && searchExpanded_ >= maxExpansions_) {
      status_ = Status::WorkBound;
      emit(EventType::WorkBoundReached, toUser(p), gValue(g), hValue(hOf(p)));
      return;
    }
    if (stack_.empty()) beginIteration();
  }

  // Pops the frames with no child left; on terrain also skips the children
  // that an expansion since they were listed has dominated.
  template <bool W>
  void unwind() {
    for (;;) {
      while (!stack_.empty() && stack_.back().next == stack_.back().count) popFrame();
      if constexpr (!W) return;
      if (stack_.empty()) return;
      Frame& top = stack_.back();
      const unsigned d = top.children[top.next];
      if (!dominated(top.cell + grid_.offset[d], top.g + grid_.terrainMoveCost(top.cell, d))) return;
      ++top.next;
    }
  }

  // Lists f's canonical moves (terrain: its legal moves) within the
  // threshold, best f first; true if one of them reaches the goal (the search
  // is then over).
  template <Heuristic H, bool W>
  bool generateChildren(Frame& f) {
    const int32_t p = f.cell;
    const unsigned moves = W ? legalMoves(p) : canonicalMoves(p, f.inDir);
    const int y = p / grid_.stride, x = p - y * grid_.stride;
    std::array<FixedCost, 8> fs{}, hs{};
    std::array<bool, 8> lates{};
    unsigned n = 0;
    for (unsigned i = 0; i < grid_.dirCount; ++i) {
      const unsigned d = order_[i];
      if (!((moves >> d) & 1u)) continue;
      const int32_t q = p + grid_.offset[d];
      if (depth_[static_cast<size_t>(q)]) continue;  // on the path already: a cycle
      const FixedCost g = f.g + moveCost<W>(p, d);
      if constexpr (W) {
        if (dominated(q, g)) continue;
      }
      FixedCost h;
      if constexpr (W) h = search::terrainHeuristic<H>(x + kDirDx[d] - goalX_, y + kDirDy[d] - goalY_) * grid_.minCost;
      else h = search::fixedHeuristic<H>(x + kDirDx[d] - goalX_, y + kDirDy[d] - goalY_);
      const FixedCost fq = g + h;
      if (fq > threshold_) {
        nextThreshold_ = std::min(nextThreshold_, fq);
        continue;
      }
      ++stats_.generated;
      if (recordEvents_) emit(EventType::Generated, toUser(q), gValue(g), hValue(h));
      if (q == goalP_) {
        goalG_ = g;
        return true;
      }
      // Insertion by (f, h, late); equal keys keep the neighbour order.
      const bool late = !grid_.eight && kDirDy[d] == 0;
      unsigned k = n++;
      for (; k > 0 && before(fq, h, late, fs[k - 1], hs[k - 1], lates[k - 1]); --k) {
        fs[k] = fs[k - 1];
        hs[k] = hs[k - 1];
        lates[k] = lates[k - 1];
        f.children[k] = f.children[k - 1];
      }
      fs[k] = fq;
      hs[k] = h;
      lates[k] = late;
      f.children[k] = static_cast<uint8_t>(d);
    }
    f.count = static_cast<uint8_t>(n);
    return false;
  }

  // Children order: smaller f, then smaller h (closer to the goal), then, on
  // 4-connected grids, vertical before horizontal: a horizontal move may not
  // turn afterwards (canonical moves), so trying it first on a tie would walk
  // into dead ends that the vertical one avoids.
  static bool before(FixedCost f, FixedCost h, bool late, FixedCost f2, FixedCost h2, bool late2) {
    if (f != f2) return f < f2;
    if (h != h2) return h < h2;
    return !late && late2;
  }

  // The legal moves out of p that no shortest path can do without, given the
  // move that entered p (see the file comment).
  unsigned canonicalMoves(int32_t p, uint8_t inDir) const {
    const unsigned legal = legalMoves(p);
    if (inDir == kRootDir) return legal;
    if (inDir >= 4) {  // diagonal: itself and its two straight parts
      return legal & ((1u << inDir) | (1u << dirOf(kDirDx[inDir], 0)) | (1u << dirOf(0, kDirDy[inDir])));
    }
    const int32_t prev = p - grid_.offset[inDir];
    const bool horizontal = kDirDy[inDir] == 0;
    unsigned keep = 1u << inDir;
    // 4-connected: a vertical move may always turn (vertical first); 8-connected: never, unless forced.
    if (!grid_.eight && !horizontal) keep |= (1u << static_cast<unsigned>(Dir::Left)) | (1u << static_cast<unsigned>(Dir::Right));
    for (const unsigned side : horizontal ? std::array<unsigned, 2>{0, 2} : std::array<unsigned, 2>{1, 3}) {
      if (grid_.free[static_cast<size_t>(prev + grid_.offset[side])]) continue;  // prev reaches those cells itself
      keep |= 1u << side;
      if (grid_.eight) keep |= 1u << dirOf(kDirDx[inDir] + kDirDx[side], kDirDy[inDir] + kDirDy[side]);
    }
    return legal & keep;
  }

  // Bit d set for every legal move out of p (no corner cutting).
  unsigned legalMoves(int32_t p) const {
    const uint8_t* fr = grid_.free.data() + p;
    unsigned mask = 0;
    for (unsigned d = 0; d < grid_.dirCount; ++d) mask |= unsigned(fr[grid_.offset[d]]) << d;
    return grid_.eight ? kLegalMoves8[mask] : mask;
  }

  // Depth-first flood fill from the start; each reached cell keeps the move
  // that reached it in its stamp's low bits, so backtracking needs no stack.
  bool goalInStartRegion() {
    regionTag_ += 8;
    if (regionTag_ == 0) {  // wrapped: every old stamp could match again
      std::fill(region_.begin(), region_.end(), 0u);
      regionTag_ = 8;
    }
    auto reached = [&](int32_t q) { return (region_[static_cast<size_t>(q)] & ~7u) == regionTag_; };
    int32_t p = startP_;
    region_[static_cast<size_t>(p)] = regionTag_;
    unsigned d = 0;
    for (;;) {
      if (p == goalP_) return true;
      const unsigned legal = legalMoves(p);
      while (d < grid_.dirCount && (!((legal >> d) & 1u) || reached(p + grid_.offset[d]))) ++d;
      if (d < grid_.dirCount) {
        p += grid_.offset[d];
        region_[static_cast<size_t>(p)] = regionTag_ | d;
        d = 0;
        continue;
      }
      if (p == startP_) return false;
      const unsigned back = region_[static_cast<size_t>(p)] & 7u;
      p -= grid_.offset[back];
      d = back + 1;
    }
  }

  void beginIteration() {
    threshold_ = nextThreshold_;
    nextThreshold_ = kFixedInf;
    nextIterationTag();
    emit(EventType::IterationStarted, toUser(startP_), fValue(threshold_));
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, toUser(startP_), 0.0, hValue(hOf(startP_)));
  }

  void nextIterationTag() {
    if (++iterationTag_ == 0) {  // wrapped: every old stamp could match again
      std::fill(closedStamp_.begin(), closedStamp_.end(), 0u);
      iterationTag_ = 1;
    }
  }

  Frame& pushFrame(int32_t p, FixedCost g, uint8_t inDir) {
    stack_.push_back(Frame{p, g, inDir});
    depth_[static_cast<size_t>(p)] = static_cast<uint32_t>(stack_.size());
    return stack_.back();
  }

  void popFrame() {
    depth_[static_cast<size_t>(stack_.back().cell)] = 0;
    stack_.pop_back();
  }

  void clearStack() {
    while (!stack_.empty()) popFrame();
  }

  void fail() {
    clearStack();
    status_ = Status::NoPath;
    emit(EventType::NoPath, kNoCell);
  }

  // The stack is the path to the goal's parent (or the goal itself when it is the start).
  void finish() {
    for (const Frame& f : stack_) path_.push_back(toUser(f.cell));
    if (stack_.back().cell != goalP_) path_.push_back(toUser(goalP_));
    status_ = Status::Found;
    emit(EventType::PathFound, toUser(goalP_), gValue(goalG_), 0.0);
  }

  uint8_t flagsOf(int32_t p) const {
    uint8_t flags = 0;
    const bool onStack = depth_[static_cast<size_t>(p)] != 0;
    if (onStack) flags |= kOpen;
    else if (iterationTag_ != 0 && closedStamp_[static_cast<size_t>(p)] == iterationTag_) flags |= kClosed;
    if (status_ == Status::Found && (onStack || p == goalP_)) flags |= kOnPath;
    return flags;
  }

  FixedCost hOf(int32_t p) const {
    const int y = p / grid_.stride;
    if (grid_.weighted) return search::terrainHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_) * grid_.minCost;
    return search::fixedHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_);
  }
  double hValue(FixedCost h) const {
    return heuristic_ == Heuristic::Euclidean ? search::approxValue(h) : gValue(h);
  }
  double gValue(FixedCost g) const { return grid_.weighted ? search::terrainValue(g) : search::movesValue(g); }
  double fValue(FixedCost f) const { return hValue(f); }  // exact unless h is euclidean

  bool valid(Cell c) const { return problem_.grid != nullptr && c >= 0 && c < grid_.width * grid_.height && !depth_.empty(); }
  int32_t padded(int x, int y) const { return (y + 1) * grid_.stride + (x + 1); }
  int32_t toPadded(Cell c) const { return padded(c % grid_.width, c / grid_.width); }
  Cell toUser(int32_t p) const { return (p / grid_.stride - 1) * grid_.width + (p % grid_.stride - 1); }

  void prepareGrid(const Grid& g) {
    const bool sameSize = g.width() == grid_.width && g.height() == grid_.height && !depth_.empty();
    if (sameSize) clearStack();
    else stack_.clear();  // its indices belong to the old layout
    path_.clear();
    grid_.build(g);
    const size_t n = grid_.cells();
    if (sameSize) return;  // stamps stay valid: their tags only grow
    depth_.assign(n, 0);
    closedStamp_.assign(n, 0);
    region_.assign(n, 0);
    iterationTag_ = 0;
    regionTag_ = 0;
  }

  void configure(const Grid& grid) {
    const SearchOptions& o = problem_.options;
    grid_.eight = grid.connectivity() == Connectivity::Eight;
    grid_.dirCount = grid_.eight ? 8 : 4;
    const std::array<Dir, 8> all = o.order.all();
    for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(all[i]);
    for (size_t d = 0; d < 8; ++d) {
      grid_.offset[d] = kDirDy[d] * grid_.stride + kDirDx[d];
      cost_[d] = d < 4 ? search::kStraight : search::kDiagonal;
    }
    heuristic_ = o.heuristicFor(grid);
    maxExpansions_ = o.maxExpansions;
    sizeBestG();
  }

  // bestG_ is read only where closedStamp_ matches; new entries say "not expanded yet".
  void sizeBestG() {
    if (grid_.weighted && bestG_.size() != grid_.cells()) bestG_.resize(grid_.cells(), kFixedInf);
  }

  // grid copy and move tables
  search::PaddedGrid grid_;
  std::array<FixedCost, 8> cost_{};
  std::array<uint8_t, 8> order_{};
  Heuristic heuristic_ = Heuristic::Zero;
  uint64_t maxExpansions_ = 0;

  // per-cell stamps (no g: that lives in the frames)
  std::vector<uint32_t> depth_;        // 1 + position on the stack, 0 = not on it
  std::vector<uint32_t> closedStamp_;  // == iterationTag_: expanded in this iteration
  std::vector<uint32_t> region_;       // high bits == regionTag_: in the start's region; low 3: back-pointer
  std::vector<FixedCost> bestG_;       // terrain: the smallest g this iteration expanded a cell with (where closedStamp_ matches)
  uint32_t iterationTag_ = 0, regionTag_ = 0;

  // search state
  std::vector<Frame> stack_;
  FixedCost threshold_ = 0, nextThreshold_ = kFixedInf, goalG_ = 0;
  uint64_t searchExpanded_ = 0;
  bool regionChecked_ = true;
  int32_t startP_ = -1, goalP_ = -1;
  int goalX_ = 0, goalY_ = 0;
  std::vector<Cell> path_;
};

}  // namespace

PlannerInfo describeIdaStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "ida-star";
  info.name = "IDA*";
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapTerrain;
  info.summary =
      "depth-first iterations under a rising f threshold; memory linear in the path, but transpositions make it "
      "exponential on open maps, hence its work bound";
  info.params = {maxExpansionsParam()};
  PseudoCodeBuilder b("IDA*");
  b.line("procedure IDA*(start, goal)")
      .line("  t <- h(start)", {K::SearchStarted})
      .line("  if goal is not in start's region: return no path   // flood fill", {K::NoPath})
      .line("  loop")
      .line("    t' <- inf; path <- [start]", {K::IterationStarted})
      .line("    if DFS(start, 0) = found: return path", {K::PathFound})
      .line("    if t' = inf: return no path")
      .line("    t <- t'")
      .line("")
      .line("procedure DFS(s, g)   // recursion kept as a stack of frames")
      .line("  expand s; CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("  if expansions = max-expansions: give up", {K::WorkBoundReached})
      .line("  for each canonical neighbour s' of s not on path, smallest f first")
      .line("    // terrain: every legal neighbour, but none expanded this iteration with a g no larger")
      .line("    f <- g + c(s,s') + h(s')")
      .line("    if f > t: t' <- min(t', f); skip s'")
      .line("    push s' onto path", {K::Generated})
      .line("    if s' = goal or DFS(s', g + c(s,s')) = found: return found")
      .line("    pop s' from path")
      .line("  return not found")
      .agentLoop("path <- IDA*(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<IdaStarPlanner>(); };
  return info;
}

}  // namespace replan
