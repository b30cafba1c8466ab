// The engine behind every single-frontier search (BFS, DFS, Dijkstra, Greedy
// Best-First, A*, weighted A*, Forward A*, RTAA*, LRTA*, JPS, Theta*): one
// best-first search, templated on a policy that fixes how the open list is
// ordered and, optionally, how successors are generated (as warthog's
// expansion policies do), so the inner loop has no virtual calls and
// allocates nothing once the vectors have grown.
//
// Speed notes (this loop is what "A* expansions per second" measures):
// - nodes are indexed by the cell of a copy of the grid padded with a
//   blocked border, so neighbour tests need no bounds checks and every
//   direction is a constant index offset;
// - a node is 16 bytes (g, heap position, and one word holding the search
//   number, the direction to the parent and the flags); its state is valid
//   only when the search number matches, so nothing is cleared per search;
// - the legal moves out of a cell come from one table lookup on the 8-bit
//   mask of its free neighbours (corner-cutting rule included);
// - the heuristic is a template parameter, dispatched once per step()/run(),
//   and computed from coordinates when a cell is (re)generated;
// - costs are exact integers (fixed_cost.h), so heap keys compare as integers
//   and equal-cost routes tie exactly.
// - weighted terrain (Grid::unitCosts() false) is a second instantiation of
//   the loop (W = true), chosen once per step()/run() like the heuristic: edge
//   costs from the padded copy of the cell costs, h scaled by the smallest
//   cost (fixed_cost.h); unit-cost grids run the W = false loop unchanged.
//   Policies with their own expansion read edgeCost() / cellCosts() there
//   (Theta*); JPS stays unit-cost only.
//
// A search stops as soon as the goal, or a cell the policy knows an optimal
// path to the goal from (kEarlyGoal), is at the top of the open list (it
// would be expanded next: Found), when the lookahead budget is used up (Partial,
// RTAA*/LRTA*), or when the open list is empty (NoPath). That check runs after
// every expansion, so every step() is exactly one expansion.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fixed_cost.h"
#include "padded_grid.h"
#include "prefault_allocator.h"
#include "open_list.h"
#include "legal_moves.h"
#include "engine/stepped_planner.h"
#include "replan/planner.h"

namespace replan::search {

// Node::meta = search number << kIdShift | parent direction << kDirShift | flags.
// Flags are the public CellFlag bits plus two internal ones (kInconsistent's
// bit is free here: these planners have no rhs).
inline constexpr uint32_t kMark = kInconsistent;  // scratch bit for the learning updates
inline constexpr uint32_t kListed = 16;           // in closedList() of this search
inline constexpr uint32_t kFlagBits = 31;
inline constexpr uint32_t kPublicFlags = kOpen | kClosed | kOnPath;
inline constexpr unsigned kDirShift = 5, kIdShift = 8;
inline constexpr uint32_t kMaxSearchId = (1u << (32 - kIdShift)) - 1;

struct Node {
  FixedCost g;
  int32_t heapIndex;
  uint32_t meta;
  uint32_t flags() const { return meta & kFlagBits; }
  unsigned parentDir() const { return (meta >> kDirShift) & 7u; }
};
static_assert(sizeof(Node) == 16);

// What a planner's policy struct provides (all static constexpr bool):
//   kFifo     open list is a FIFO queue (BFS); a cell is generated once
//   kUseG     g counts in the priority (f = g + h, or f = g)
//   kUseH     h counts in the priority and is shown in cellView
//   kReopen   a closed cell reached more cheaply is opened again
//   kLearned  h comes from a per-cell learned table (RTAA*, LRTA*)
//   kBudget   SearchOptions::lookahead limits expansions per search
// and may provide (absent means false):
//   kLifo          open list is a stack (DFS); a cell is generated once
//   kWeighted      priority g + SearchOptions::weight * h (weighted A*)
//   kFarParents    a parent may be any cell, not just a neighbour (jumps,
//                  any-angle): parents live in a per-cell array, and path()
//                  joins them with straight segments
//   kCustomExpand  the policy generates the successors, with a member
//                    template <Heuristic H, class Search> void expand(Search& s, int32_t p)
//                  that calls s.relax<H>(q, g, parent) for each (the engine
//                  has popped p, marked it closed and counted it, and checks
//                  for the end afterwards, as for every policy)
//   kExtraFlags    the policy adds per-cell flags (e.g. kScanned) with a member
//                    uint8_t extraFlags(const Search& s, int32_t p) const
//   kEuclideanCosts g holds straight-line lengths (euclideanCost), shown
//                  approximately instead of as a + b*sqrt(2)
//   kEarlyGoal     the search may also end at a cell from which the policy
//                  knows an optimal path on to the goal (MPGAA*'s reused
//                  paths), with a member
//                    template <class Search> bool reachesGoal(Search& s, int32_t p)
//                  asked for the open list's top p (not the goal) before it is
//                  expanded; true ends the search Found with path() from the
//                  start to p (the planner appends the rest) and PathFound
//                  reporting the goal with g = g(p) + h(p), the whole cost
// Policy objects are members of the engine (a JPS policy keeps bit rows) and
// may define these hooks, each called with the engine:
//   void onGridPrepared(const Search&)             the padded copy was (re)built
//   void onCellChanged(const Search&, int32_t p)   cellsChanged set free(p)
//   void onSearchStarted(const Search&)            before the start is opened
// The engine befriends its policy; the members a policy uses are grouped
// under "for policies" below.
namespace traits {
template <class P> inline constexpr bool kLifo = requires { requires P::kLifo; };
template <class P> inline constexpr bool kWeighted = requires { requires P::kWeighted; };
template <class P> inline constexpr bool kFarParents = requires { requires P::kFarParents; };
template <class P> inline constexpr bool kCustomExpand = requires { requires P::kCustomExpand; };
template <class P> inline constexpr bool kExtraFlags = requires { requires P::kExtraFlags; };
template <class P> inline constexpr bool kEuclideanCosts = requires { requires P::kEuclideanCosts; };
template <class P> inline constexpr bool kEarlyGoal = requires { requires P::kEarlyGoal; };
}  // namespace traits

template <class Policy>
class BestFirstPlanner : public SteppedPlanner<BestFirstPlanner<Policy>> {
  friend class search::SteppedPlanner<BestFirstPlanner<Policy>>;
  // Planner's members, through the dependent base.
 protected:
  using Planner::emit;
  using Planner::events_;
  using Planner::problem_;
  using Planner::recordEvents_;
  using Planner::stats_;
  using Planner::status_;


  static constexpr bool kHeuristicPolicy = Policy::kUseH || Policy::kLearned;
  static constexpr bool kLifo = traits::kLifo<Policy>;
  static constexpr bool kOnce = Policy::kFifo || kLifo;  // a cell is generated once per search
  static constexpr bool kWeighted = traits::kWeighted<Policy>;
  static constexpr bool kFarParents = traits::kFarParents<Policy>;
  static constexpr bool kCustomExpand = traits::kCustomExpand<Policy>;
  static constexpr bool kExtraFlags = traits::kExtraFlags<Policy>;
  static constexpr bool kEuclideanCosts = traits::kEuclideanCosts<Policy>;
  static constexpr bool kEarlyGoal = traits::kEarlyGoal<Policy>;
  friend Policy;

 public:
  explicit BestFirstPlanner(std::string_view id) : id_(id) {}

  std::string_view id() const override { return id_; }

  void reset(const Problem& problem) override {
    if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
    prepareGrid(*problem.grid);
    forgetLearned();
    Planner::reset(problem);
  }

  std::vector<Cell> path() const override { return path_; }

  CellView cellView(Cell c) const override {
    CellView v;
    if (problem_.grid == nullptr || c < 0 || c >= grid_.width * grid_.height) return v;
    const int32_t p = toPadded(c);
    v.h = hValue(runtimeH(p));
    if (touched(p)) {
      const Node& n = nodes_[static_cast<size_t>(p)];
      v.g = gValue(n.g);
      v.flags = static_cast<uint8_t>(n.meta & kPublicFlags);
    }
    if constexpr (kExtraFlags) v.flags |= policy_.extraFlags(*this, p);
    return v;
  }

  uint8_t cellFlags(Cell c) const override {
    if (problem_.grid == nullptr || c < 0 || c >= grid_.width * grid_.height) return 0;
    const int32_t p = toPadded(c);
    uint8_t flags = touched(p) ? static_cast<uint8_t>(nodes_[static_cast<size_t>(p)].meta & kPublicFlags) : 0;
    if constexpr (kExtraFlags) flags |= policy_.extraFlags(*this, p);
    return flags;
  }

  void allCellFlags(std::span<uint8_t> out) const override {
    if (problem_.grid == nullptr || out.size() != static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height))
      return Planner::allCellFlags(out);
    for (int y = 0; y < grid_.height; ++y) {
      const Node* row = nodes_.data() + padded(0, y);
      uint8_t* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(grid_.width);
      for (int x = 0; x < grid_.width; ++x) {
        const uint32_t meta = row[x].meta;
        dst[x] = (meta & ~0xFFu) == sidTag_ ? static_cast<uint8_t>(meta & kPublicFlags) : 0;
      }
      if constexpr (kExtraFlags)
        for (int x = 0; x < grid_.width; ++x) dst[x] |= policy_.extraFlags(*this, padded(x, y));
    }
  }

  void cellsChanged(std::span<const Cell> cells) override {
    if (problem_.grid == nullptr) return;
    const Grid& g = *problem_.grid;
    if (g.width() != grid_.width || g.height() != grid_.height) {
      resized(g);
      return;
    }
    if (g.unitCosts() == grid_.weighted) grid_.buildWeights(g);  // terrain appeared or went
    for (Cell c : cells) {
      if (c < 0 || c >= grid_.width * grid_.height) continue;
      const int32_t p = toPadded(c);
      grid_.update(g, c);
      if constexpr (requires { policy_.onCellChanged(*this, p); }) policy_.onCellChanged(*this, p);
    }
    if (grid_.weighted) grid_.minCost = g.minCost();
  }

 protected:
  void startSearch() override {
    if (problem_.grid == nullptr) return;  // replan() before any reset(): stay Idle
    const Grid& grid = *problem_.grid;
    if (grid.width() != grid_.width || grid.height() != grid_.height) resized(grid);
    ++stats_.searches;
    nextSearchId();
    heap_.clear();
    fifo_.clear();
    lifo_.clear();
    seq_ = 0;
    searchExpanded_ = 0;
    path_.clear();
    closed_.clear();
    configure(grid);
    status_ = Status::Searching;

    const Point s = problem_.start, t = problem_.goal;
    goalX_ = t.x + 1;
    goalY_ = t.y + 1;
    if (!grid.inBounds(s) || !grid.inBounds(t)) {
      emit(EventType::SearchStarted, grid.inBounds(s) ? grid.index(s) : kNoCell);
      fail();
      return;
    }
    startP_ = padded(s.x, s.y);
    goalP_ = padded(t.x, t.y);
    emit(EventType::SearchStarted, grid.index(s));
    if (!grid_.free[static_cast<size_t>(startP_)] || !grid_.free[static_cast<size_t>(goalP_)]) {
      fail();
      return;
    }
    if constexpr (requires { policy_.onSearchStarted(*this); }) policy_.onSearchStarted(*this);
    Node& n = nodes_[static_cast<size_t>(startP_)];
    n.g = 0;
    n.meta = sidTag_ | kOpen;
    if constexpr (kFarParents) parent_[static_cast<size_t>(startP_)] = startP_;
    if constexpr (Policy::kFifo) fifo_.push(startP_);
    else if constexpr (kLifo) lifo_.push(startP_);
    else heap_.push(entryFor(startP_, 0, runtimeH(startP_)), nodes_.data());
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, grid.index(s), 0.0, hValue(runtimeH(startP_)));
    checkDone();
  }

  // Called once when a search ends in Found or Partial, before PathFound is
  // emitted; `best` is the goal or the frontier cell the path leads to.
  virtual void onSearchFinished(int32_t /*best*/) {}

  // --- for the learning planners (padded cell indices) -------------------
  size_t nodeCount() const { return nodes_.size(); }
  const std::vector<int32_t>& closedList() const { return closed_; }  // expanded this search
  Node& node(int32_t p) { return nodes_[static_cast<size_t>(p)]; }
  bool touched(int32_t p) const { return (nodes_[static_cast<size_t>(p)].meta & ~0xFFu) == sidTag_; }

  template <class F>
  void forEachOpen(F&& f) const {
    if constexpr (Policy::kFifo) {
      for (int32_t p : fifo_) f(p);
    } else if constexpr (kLifo) {
      for (int32_t p : lifo_) f(p);
    } else {
      for (const OpenEntry& e : heap_.entries()) f(e.cell);
    }
  }

  // f(neighbour, cost) for every legal move out of p (moves are symmetric).
  template <class F>
  void forEachMove(int32_t p, F&& f) const {
    const unsigned legal = legalMoves(p);
    for (unsigned d = 0; d < 8; ++d)
      if ((legal >> d) & 1u) f(p + grid_.offset[d], grid_.weighted ? grid_.terrainMoveCost(p, d) : cost_[d]);
  }

  // The h a search uses for p: learned (RTAA*, LRTA*), the heuristic, or 0.
  FixedCost runtimeH(int32_t p) const {
    if constexpr (Policy::kLearned) {
      if (learnedStamp_[static_cast<size_t>(p)] == learnEpoch_) return learned_[static_cast<size_t>(p)];
    }
    if constexpr (kHeuristicPolicy) {
      const int y = rowOf(p);  // the loop's division; cellView tests check it this way
      if (grid_.weighted)
        return terrainHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_) * grid_.minCost;
      return fixedHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_);
    }
    return 0;
  }

  // A cost as a double: a + b * sqrt(2) exactly as LPA*/D* Lite show it,
  // approximately for values containing a euclidean distance.
  double hValue(FixedCost h) const {
    return heuristic_ == Heuristic::Euclidean ? approxValue(h) : grid_.weighted ? terrainValue(h) : movesValue(h);
  }
  double gValue(FixedCost g) const {
    return kEuclideanCosts ? approxValue(g) : grid_.weighted ? terrainValue(g) : movesValue(g);
  }

  // Raises the learned h of p to h if that is higher; counts and reports it.
  void raiseH(int32_t p, FixedCost h) {
    if (h <= runtimeH(p)) return;
    setLearnedH(p, h);
    ++stats_.heuristicUpdates;
    if (recordEvents_)
      emit(EventType::HeuristicUpdated, toUser(p), gValue(nodes_[static_cast<size_t>(p)].g), hValue(h));
  }

  // Sets the learned h of p, also lower (MPGAA*'s consistency repair); neither counted nor reported.
  void setLearnedH(int32_t p, FixedCost h) {
    learned_[static_cast<size_t>(p)] = h;
    learnedStamp_[static_cast<size_t>(p)] = learnEpoch_;
  }

  Cell toUser(int32_t p) const { return (p / grid_.stride - 1) * grid_.width + (p % grid_.stride - 1); }

  // Drops every learned h (MPGAA* when the heuristic's scale fell under it).
  void forgetLearnedH() { forgetLearned(); }

 public:
  // --- for policies (padded cell indices) ----------------------------------
  // The padded copy of the grid: 1 = free, with a blocked border.
  const uint8_t* freeCells() const { return grid_.free.data(); }
  int32_t stride() const { return grid_.stride; }
  int width() const { return grid_.width; }
  int height() const { return grid_.height; }
  int32_t offset(unsigned d) const { return grid_.offset[d]; }
  FixedCost moveCost(unsigned d) const { return cost_[d]; }  // unit-cost grids only
  // True when the grid has terrain costs (edgeCost, not moveCost, then).
  bool weightedTerrain() const { return grid_.weighted; }
  // The padded copy of the cell costs (0 = blocked or border); weighted grids only.
  const uint8_t* cellCosts() const { return grid_.weight.data(); }
  FixedCost edgeCost(int32_t p, unsigned d) const { return grid_.weighted ? grid_.terrainMoveCost(p, d) : cost_[d]; }
  // The cost of cell p in the copy: its terrain cost, or 1 free / 0 blocked
  // on a unit-cost grid; and the smallest one, which scales h.
  int cellCost(int32_t p) const {
    return grid_.weighted ? grid_.weight[static_cast<size_t>(p)] : grid_.free[static_cast<size_t>(p)];
  }
  int minCellCost() const { return grid_.minCost; }
  bool eightConnected() const { return grid_.eight; }
  // Directions in SearchOptions::order (the first dirCount() of them).
  unsigned dirAt(unsigned i) const { return order_[i]; }
  unsigned dirCount() const { return grid_.dirCount; }
  // Bit d set for every legal move out of p (no corner cutting).
  unsigned legalMoves(int32_t p) const {
    const uint8_t* fr = grid_.free.data() + p;
    unsigned mask = 0;
    for (unsigned d = 0; d < grid_.dirCount; ++d) mask |= unsigned(fr[grid_.offset[d]]) << d;
    return grid_.eight ? kLegalMoves8[mask] : mask;
  }
  int32_t startCell() const { return startP_; }
  int32_t goalCell() const { return goalP_; }
  int32_t padded(int x, int y) const { return (y + 1) * grid_.stride + (x + 1); }
  // p / stride() by multiply and shift (exact for p < 2^27, see prepareGrid).
  int rowOf(int32_t p) const { return grid_.rowOf(p); }
  int columnOf(int32_t p) const { return p - rowOf(p) * grid_.stride; }
  FixedCost gOf(int32_t p) const { return nodes_[static_cast<size_t>(p)].g; }
  bool closed(int32_t p) const { return touched(p) && (nodes_[static_cast<size_t>(p)].meta & kClosed); }
  int32_t parentOf(int32_t p) const {
    if constexpr (kFarParents) return parent_[static_cast<size_t>(p)];
    else return p - grid_.offset[nodes_[static_cast<size_t>(p)].parentDir()];
  }
  uint32_t searchId() const { return searchId_; }
  bool recording() const { return recordEvents_; }
  // Reports a cell a jump passed over (only while events are recorded).
  void scanned(int32_t p) {
    if (recordEvents_) emit(EventType::Scanned, toUser(p));
  }

  // Offers q the cost g with the given parent: opens it, or lowers its g, if
  // g beats what it has (a closed cell only where the policy reopens). What
  // the built-in neighbour loop does for each neighbour, for kCustomExpand
  // policies; parent must be p itself or, with kFarParents, any cell.
  template <Heuristic H>
  void relax(int32_t q, FixedCost g, int32_t parent) {
    Node& m = nodes_[static_cast<size_t>(q)];
    const uint32_t meta = m.meta;
    const bool fresh = (meta & ~0xFFu) != sidTag_;
    if constexpr (kOnce) {
      if (!fresh) return;
    } else if constexpr (!Policy::kReopen) {
      if (!fresh && (meta & kClosed)) return;
    }
    if (g >= (fresh ? kFixedInf : m.g)) return;
    m.g = g;
    const uint32_t was = fresh ? sidTag_ : meta;
    unsigned dir = 0;
    if constexpr (!kFarParents) {
      while (dir < 8 && parent + grid_.offset[dir] != q) ++dir;
    }
    m.meta = (was & ~(uint32_t{7} << kDirShift) & ~uint32_t{kClosed}) | ((dir & 7u) << kDirShift) | kOpen;
    if constexpr (kFarParents) parent_[static_cast<size_t>(q)] = parent;
    FixedCost h = 0;
    if constexpr (kHeuristicPolicy) {
      const int y = rowOf(q);
      h = grid_.weighted ? hAt<H, true>(q, q - y * grid_.stride, y) : hAt<H, false>(q, q - y * grid_.stride, y);
    }
    if constexpr (Policy::kFifo) fifo_.push(q);
    else if constexpr (kLifo) lifo_.push(q);
    else if (was & kOpen) heap_.update(entryFor(q, g, h), nodes_.data());
    else heap_.push(entryFor(q, g, h), nodes_.data());
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, toUser(q), gValue(g), hValue(h));
  }

  // kFarParents: gives q the cost g and the parent without opening it, for a
  // cell the policy expands on the spot (JPS's intermediate jump points, Harabor
  // & Grastien 2014), if q is not open and g beats what it has; true if it
  // did. q is then neither open nor closed (settled()); nothing is counted,
  // and a later relax() that lowers g opens it as usual.
  bool settle(int32_t q, FixedCost g, int32_t parent) requires kFarParents {
    Node& m = nodes_[static_cast<size_t>(q)];
    const bool fresh = (m.meta & ~0xFFu) != sidTag_;
    if (!fresh && ((m.meta & kOpen) || g >= m.g)) return false;
    m.g = g;
    m.meta = sidTag_;
    parent_[static_cast<size_t>(q)] = parent;
    return true;
  }
  // Given a cost in this search by settle() and not opened since.
  bool settled(int32_t p) const { return touched(p) && !(nodes_[static_cast<size_t>(p)].meta & (kOpen | kClosed)); }

 private:
  // Calls f.operator()<H, W>() with the search's heuristic and whether the
  // grid has terrain costs as constants.
  template <class F>
  void withHeuristic(F&& f) {
    auto terrain = [&]<Heuristic H>() {
      if (grid_.weighted) f.template operator()<H, true>();
      else f.template operator()<H, false>();
    };
    if constexpr (!kHeuristicPolicy) terrain.template operator()<Heuristic::Zero>();
    else withHeuristicConstant(heuristic_, terrain);
  }

  // One expansion; the open list's top is valid and not the goal. W: the
  // grid has terrain costs.
  template <Heuristic H, bool W>
  [[gnu::always_inline]] inline void expandOne() {
    Node* const nodes = nodes_.data();
    int32_t p;
    if constexpr (Policy::kFifo) {
      p = fifo_.top();
      fifo_.pop();
    } else if constexpr (kLifo) {
      p = lifo_.top();
      lifo_.pop();
    } else {
      p = heap_.top().cell;
      heap_.pop(nodes);
    }
    Node& n = nodes[p];
    n.meta = (n.meta & ~uint32_t{kOpen}) | kClosed;
    if constexpr (Policy::kLearned) {
      if (!(n.meta & kListed)) {
        n.meta |= kListed;
        closed_.push_back(p);
      }
    }
    ++stats_.expanded;
    ++searchExpanded_;
    if (recordEvents_) emit(EventType::Expanded, toUser(p), gValue(n.g), hValue(runtimeH(p)));
    if constexpr (kCustomExpand) {
      policy_.template expand<H>(*this, p);
      checkDone();
      return;
    }

    constexpr bool kCoords = kHeuristicPolicy && H != Heuristic::Zero;
    int x = 0, y = 0;
    if constexpr (kCoords) {
      y = rowOf(p);
      x = p - y * grid_.stride;
    }
    const unsigned legal = legalMoves(p);
    const FixedCost g0 = n.g;
    const uint32_t tag = sidTag_;
    std::array<FixedCost, 8> terrainCost;
    if constexpr (W) {
      terrainCost = terrainMoveCosts(p);
      // The loads of the neighbours' nodes miss the cache most of the time (a
      // third of weighted A*'s time on a 530x481 map); the open list's next
      // top is usually the next cell expanded, so its neighbourhood is
      // fetched while this one is worked on.
      if constexpr (!Policy::kFifo && !kLifo) {
        if (!heap_.empty()) prefetchNeighbourhood(heap_.top().cell);
      }
    }
    for (unsigned k = 0; k < grid_.dirCount; ++k) {
      // A stack pops the last push first: push in reverse so the first
      // neighbour in SearchOptions::order is explored first.
      const unsigned i = kLifo ? grid_.dirCount - 1 - k : k;
      const unsigned d = order_[i];
      if (!((legal >> d) & 1u)) continue;
      const int32_t q = p + grid_.offset[d];
      Node& m = nodes[q];
      // Untouched in this search means g = inf; selects instead of a branch,
      // which would mispredict often.
      const uint32_t meta = m.meta;
      const bool fresh = (meta & ~0xFFu) != tag;
      if constexpr (kOnce) {
        if (!fresh) continue;  // generated before
      } else if constexpr (!Policy::kReopen) {
        if (!fresh & ((meta & kClosed) != 0)) continue;
      }
      FixedCost ng;
      if constexpr (W) ng = g0 + terrainCost[d];
      else ng = g0 + cost_[d];
      if (ng >= (fresh ? kFixedInf : m.g)) continue;
      m.g = ng;
      const uint32_t was = fresh ? tag : meta;
      m.meta = (was & ~(uint32_t{7} << kDirShift) & ~uint32_t{kClosed}) | (d << kDirShift) | kOpen;
      if constexpr (kFarParents) parent_[static_cast<size_t>(q)] = p;
      FixedCost h = 0;
      if constexpr (kHeuristicPolicy) h = hAt<H, W>(q, x + kDirDx[d], y + kDirDy[d]);
      if constexpr (Policy::kFifo) {
        fifo_.push(q);
      } else if constexpr (kLifo) {
        lifo_.push(q);
      } else if (was & kOpen) {
        heap_.update(entryFor(q, ng, h), nodes);
      } else {
        heap_.push(entryFor(q, ng, h), nodes);
      }
      ++stats_.generated;
      if (recordEvents_) emit(EventType::Generated, toUser(q), gValue(ng), hValue(h));
    }
    checkDone();
  }

  OpenEntry entryFor(int32_t p, FixedCost g, FixedCost h) {
    FixedCost f = 0;
    if constexpr (Policy::kUseG) f += g;
    if constexpr (kWeighted) f += static_cast<FixedCost>(weight_ * static_cast<double>(h));
    else if constexpr (kHeuristicPolicy) f += h;
    return {static_cast<uint64_t>(f), tieKey(g), seq_++, p};
  }
  // Smaller first; costs are non-negative.
  uint64_t tieKey(FixedCost g) const { return largerG_ ? ~static_cast<uint64_t>(g) : static_cast<uint64_t>(g); }

  // Ends the search if the goal is next, the budget is spent or nothing is open.
  void checkDone() {
    int32_t top;
    if constexpr (Policy::kFifo) {
      if (fifo_.empty()) return fail();
      top = fifo_.top();
    } else if constexpr (kLifo) {
      if (lifo_.empty()) return fail();
      top = lifo_.top();
    } else {
      if (heap_.empty()) return fail();
      top = heap_.top().cell;
    }
    if (top == goalP_) finish(Status::Found, top);
    else if (budget_ > 0 && searchExpanded_ >= budget_) finish(Status::Partial, top);
    else if constexpr (kEarlyGoal) {
      if (policy_.reachesGoal(*this, top)) finish(Status::Found, top);
    }
  }

  void fail() {
    status_ = Status::NoPath;
    emit(EventType::NoPath, kNoCell);
  }

  void finish(Status s, int32_t end) {
    for (int32_t p = end;; p = parentOf(p)) {
      nodes_[static_cast<size_t>(p)].meta |= kOnPath;
      path_.push_back(toUser(p));
      if (p == startP_) break;
    }
    std::reverse(path_.begin(), path_.end());
    onSearchFinished(end);
    status_ = s;
    if constexpr (kEarlyGoal)
      emit(EventType::PathFound, toUser(goalP_), gValue(nodes_[static_cast<size_t>(end)].g + runtimeH(end)), 0.0);
    else
      emit(EventType::PathFound, toUser(end), gValue(nodes_[static_cast<size_t>(end)].g), hValue(runtimeH(end)));
  }

  template <Heuristic H, bool W>
  FixedCost hAt(int32_t p, int x, int y) const {
    if constexpr (Policy::kLearned) {
      if (learnedStamp_[static_cast<size_t>(p)] == learnEpoch_) return learned_[static_cast<size_t>(p)];
    }
    if constexpr (W) {
      if constexpr (H == Heuristic::Octile) {  // terrainHeuristic<Octile> * minCost, with the products per search
        const int dx = std::abs(x - goalX_), dy = std::abs(y - goalY_);
        const int lo = dx < dy ? dx : dy, hi = dx < dy ? dy : dx;
        return FixedCost{hi - lo} * terrainHStraight_ + FixedCost{lo} * terrainHDiagonal_;
      }
      return terrainHeuristic<H>(x - goalX_, y - goalY_) * grid_.minCost;
    } else {
      return fixedHeuristic<H>(x - goalX_, y - goalY_);
    }
  }

  // Asks the cache for the nodes and cell bytes around p.
  void prefetchNeighbourhood(int32_t p) const {
    const int32_t s = grid_.stride;
    for (const int32_t row : {p - s, p, p + s}) {
      __builtin_prefetch(nodes_.data() + row - 1, 1);
      __builtin_prefetch(nodes_.data() + row + 1, 1);
      __builtin_prefetch(grid_.free.data() + row - 1);
      __builtin_prefetch(grid_.weight.data() + row - 1);
    }
  }

  // The costs of the 8 moves out of p on a weighted grid (PaddedGrid::terrainMoveCost),
  // from its 3x3 neighbourhood read once: a diagonal's two side cells are the
  // neighbours of the cardinal moves. Entries of illegal moves are garbage.
  std::array<FixedCost, 8> terrainMoveCosts(int32_t p) const {
    const uint8_t* w = grid_.weight.data() + p;
    const std::array<int32_t, 8>& o = grid_.offset;
    const int c = w[0], up = w[o[0]], left = w[o[1]], down = w[o[2]], right = w[o[3]];
    static_assert(kDirDx[4] == -1 && kDirDy[4] == -1 && kDirDx[5] == -1 && kDirDy[5] == 1 && kDirDx[6] == 1 &&
                  kDirDy[6] == 1 && kDirDx[7] == 1 && kDirDy[7] == -1 && kDirDy[0] == -1 && kDirDx[1] == -1 &&
                  kDirDy[2] == 1 && kDirDx[3] == 1);
    return {FixedCost{c + up} * kTerrainHalf,
            FixedCost{c + left} * kTerrainHalf,
            FixedCost{c + down} * kTerrainHalf,
            FixedCost{c + right} * kTerrainHalf,
            FixedCost{c + w[o[4]] + left + up} * kTerrainDiagonalQuarter,
            FixedCost{c + w[o[5]] + left + down} * kTerrainDiagonalQuarter,
            FixedCost{c + w[o[6]] + right + down} * kTerrainDiagonalQuarter,
            FixedCost{c + w[o[7]] + right + up} * kTerrainDiagonalQuarter};
  }

  int32_t toPadded(Cell c) const { return padded(c % grid_.width, c / grid_.width); }

  void prepareGrid(const Grid& g) {
    grid_.build(g);
    const size_t n = grid_.cells();
    if constexpr (kFarParents) parent_.resize(n, -1);
    if (nodes_.size() != n) {
      nodes_.assign(n, Node{kFixedInf, -1, 0});
      searchId_ = 0;
      sidTag_ = 0;
      if constexpr (Policy::kLearned) {
        learned_.assign(n, 0);
        learnedStamp_.assign(n, 0);
        learnEpoch_ = 0;
      }
    }
    if constexpr (requires { policy_.onGridPrepared(*this); }) policy_.onGridPrepared(*this);
  }

  // The grid object changed size behind the planner's back: learned values
  // belong to the old layout.
  void resized(const Grid& g) {
    prepareGrid(g);
    forgetLearned();
  }

  void nextSearchId() {
    if (++searchId_ > kMaxSearchId) {  // wrapped: make every old stamp invalid
      for (Node& n : nodes_) n.meta = 0;
      searchId_ = 1;
    }
    sidTag_ = searchId_ << kIdShift;
  }

  void forgetLearned() {
    if constexpr (Policy::kLearned) {
      if (++learnEpoch_ == 0) {
        std::fill(learnedStamp_.begin(), learnedStamp_.end(), 0u);
        learnEpoch_ = 1;
      }
    }
  }

  void configure(const Grid& grid) {
    const SearchOptions& o = problem_.options;
    grid_.eight = grid.connectivity() == Connectivity::Eight;
    grid_.dirCount = grid_.eight ? 8 : 4;
    const std::array<Dir, 8> all = o.order.all();
    for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(all[i]);
    for (size_t d = 0; d < 8; ++d) {
      grid_.offset[d] = kDirDy[d] * grid_.stride + kDirDx[d];
      cost_[d] = d < 4 ? kStraight : kDiagonal;
    }
    heuristic_ = kHeuristicPolicy ? o.heuristicFor(grid) : Heuristic::Zero;
    weight_ = o.weight;
    largerG_ = o.tieBreak == TieBreak::LargerG;
    budget_ = Policy::kBudget && o.lookahead > 0 ? static_cast<uint64_t>(o.lookahead) : 0;
    terrainHStraight_ = kStraight * grid_.minCost;
    terrainHDiagonal_ = 4 * kTerrainDiagonalQuarter * grid_.minCost;
  }

  std::string_view id_;

  // grid copy and move tables
  PaddedGrid grid_;
  std::array<FixedCost, 8> cost_{};
  std::array<uint8_t, 8> order_{};  // directions in the neighbour order

  // search state
  GridVector<Node> nodes_;
  IndexedHeap heap_;
  FifoQueue fifo_;
  LifoStack lifo_;
  GridVector<int32_t> parent_;  // kFarParents: the parent of every touched cell
  Policy policy_;
  uint32_t searchId_ = 0, sidTag_ = 0;
  uint32_t seq_ = 0;
  uint64_t searchExpanded_ = 0;
  uint64_t budget_ = 0;
  Heuristic heuristic_ = Heuristic::Zero;
  double weight_ = 1.0;
  bool largerG_ = true;
  FixedCost terrainHStraight_ = kStraight, terrainHDiagonal_ = 4 * kTerrainDiagonalQuarter;  // weighted octile h
  int32_t startP_ = -1, goalP_ = -1;
  int goalX_ = 0, goalY_ = 0;
  std::vector<Cell> path_;
  std::vector<int32_t> closed_;

  // learned heuristic (RTAA*, LRTA*): valid where learnedStamp_ == learnEpoch_
  std::vector<FixedCost> learned_;
  std::vector<uint32_t> learnedStamp_;
  uint32_t learnEpoch_ = 0;
};

}  // namespace replan::search
