// ARA* (Likhachev, Gordon & Thrun, "ARA*: Anytime A* with Provable Bounds on
// Sub-Optimality", NIPS 2003): a series of weighted A* searches (episodes),
// f = g + epsilon * h, with epsilon lowered by SearchOptions::epsilonStep after
// each one down to 1. Each episode ends with a path costing at most epsilon x
// the shortest and reuses the g values of the ones before: a cell is expanded
// at most once per episode, and a closed cell whose g drops waits in INCONS
// for the next episode instead of being reopened (the paper's ImprovePath).
// Between episodes OPEN <- OPEN u INCONS is re-keyed by the new epsilon and
// CLOSED emptied; every cell that enters OPEN then, or whose f changes, counts
// as generated (planner.h's rule), so `generated` includes the re-keying.
//
// Protocol: reset() runs the first episode at SearchOptions::epsilon;
// replan() with nothing changed runs the next one (one more search). ARA* is
// not incremental: after moveStart()/cellsChanged() the next replan() searches
// afresh from the current start, at the next epsilon of the schedule (the
// schedule is not restarted, so an agent's plan keeps improving while it
// walks; moveGoal() resets it). improvable() holds while a solution exists
// and epsilon > 1.
//
// Costs are the engines' exact integers (fixed_cost.h). The inflated term is
// rounded down, f = g + floor(epsilon * h) in units of 2^-32 of a move, so
// epsilon 1 is exactly A*'s f; the bound then holds to within one unit per
// move of the path. The published path follows the parents from the goal and
// costs at most g(goal) (a cell's g only falls after cells took it as their
// parent); if an earlier episode's path is cheaper, that one stays, so
// solutions never get worse within a run.
//
// Weighted terrain (Grid::unitCosts() false) is a second instantiation of
// the episode loop (W = true), as in the best-first engine: edge costs from
// the padded copy of the cell costs, h scaled by the smallest cost, so h stays
// consistent and every episode's bound (and INCONS's reuse of g) holds as on
// unit grids. A cost change, like a wall, makes the next replan() a fresh run.
//
// The per-cell view shows g, the uninflated h, kOpen, kClosed (this episode),
// kInconsistent (in INCONS) and kOnPath.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/fixed_cost.h"
#include "engine/legal_moves.h"
#include "engine/open_list.h"
#include "engine/padded_grid.h"
#include "engine/stepped_planner.h"
#include "engine/prefault_allocator.h"
#include "replan/registry.h"

namespace replan {

namespace {

using search::FixedCost;
using search::kFixedInf;

// Node::meta = run number << kRunShift | parent direction << kDirShift | flags.
// A run is everything since the last fresh search; g is valid only where the
// run number matches, so nothing is cleared when a run begins.
constexpr uint32_t kFlagBits = kOpen | kClosed | kInconsistent | kOnPath;
constexpr unsigned kDirShift = 4, kRunShift = 8;
constexpr uint32_t kDirMask = uint32_t{7} << kDirShift;
constexpr uint32_t kMaxRun = (1u << (32 - kRunShift)) - 1;

struct Node {
  FixedCost g;
  int32_t heapIndex;  // IndexedHeap keeps it
  uint32_t meta;
};

// "2.0", "2.25", "1.333": at least one decimal, at most three.
std::string epsilonText(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", e);
  std::string s = buf;
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

class AraStarPlanner final : public search::SteppedPlanner<AraStarPlanner> {
  friend class search::SteppedPlanner<AraStarPlanner>;

 public:
  std::string_view id() const override { return "ara-star"; }

  bool improvable() const override { return status_ == Status::Found && epsilon_ > 1.0; }

  std::string liveText() const override {
    if (problem_.grid == nullptr) return {};
    std::string s = "epsilon " + epsilonText(epsilon_);
    if (status_ == Status::Found)
      s += epsilon_ > 1.0 ? ", path within " + epsilonText(epsilon_) + " x optimal" : ", path optimal";
    return s;
  }

  void reset(const Problem& problem) override {
    if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
    prepareGrid(*problem.grid);
    epsilon_ = std::max(1.0, problem.options.epsilon);
    Planner::reset(problem);
  }

  std::vector<Cell> path() const override { return path_; }

  CellView cellView(Cell c) const override {
    CellView v;
    if (!valid(c)) return v;
    const int32_t p = grid_.toPadded(c);
    v.h = hValue(hOf(p));
    if (touched(p)) {
      const Node& n = nodes_[static_cast<size_t>(p)];
      v.g = gValue(n.g);
      v.flags = static_cast<uint8_t>(n.meta & kFlagBits);
    }
    return v;
  }

  uint8_t cellFlags(Cell c) const override { return valid(c) ? flagsOf(grid_.toPadded(c)) : 0; }

  void allCellFlags(std::span<uint8_t> out) const override {
    if (problem_.grid == nullptr || out.size() != static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height))
      return Planner::allCellFlags(out);
    for (int y = 0; y < grid_.height; ++y) {
      uint8_t* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(grid_.width);
      for (int x = 0; x < grid_.width; ++x) dst[x] = flagsOf(grid_.padded(x, y));
    }
  }

  void moveStart(Point s) override {
    if (!(s == problem_.start)) changed_ = true;
    Planner::moveStart(s);
  }

  void cellsChanged(std::span<const Cell> cells) override {
    if (problem_.grid == nullptr) return;
    const Grid& g = *problem_.grid;
    if (g.width() != grid_.width || g.height() != grid_.height) {
      prepareGrid(g);
      changed_ = true;
      return;
    }
    if (g.unitCosts() == grid_.weighted) {  // terrain appeared or went
      grid_.buildWeights(g);
      changed_ = true;
    }
    for (Cell c : cells) {
      if (!grid_.inside(c)) continue;
      const size_t p = static_cast<size_t>(grid_.toPadded(c));
      const uint8_t was = grid_.free[p], wasCost = grid_.weighted ? grid_.weight[p] : 0;
      grid_.update(g, c);
      changed_ = changed_ || grid_.free[p] != was || (grid_.weighted && grid_.weight[p] != wasCost);
    }
    if (grid_.weighted) grid_.minCost = g.minCost();
  }

  // The next episode: with nothing changed since a solution, the next epsilon
  // reusing every g; otherwise a fresh search (see the file comment).
  void replan() override {
    if (problem_.grid == nullptr) return;  // before any reset(): stay Idle
    const bool solved = status_ == Status::Found;
    if (solved) epsilon_ = nextEpsilon();
    if (solved && !changed_ && grid_.sameShape(*problem_.grid)) improvePath();
    else startSearch();
  }

 protected:
  // A fresh run: forget every g, OPEN <- {start}.
  void startSearch() override {
    if (problem_.grid == nullptr) return;
    const Grid& grid = *problem_.grid;
    if (grid.width() != grid_.width || grid.height() != grid_.height) prepareGrid(grid);
    ++stats_.searches;
    nextRun();
    heap_.clear();
    closed_.clear();
    incons_.clear();
    path_.clear();
    best_.clear();
    haveBest_ = false;
    changed_ = false;
    configure(grid);
    status_ = Status::Searching;

    const Point s = problem_.start, t = problem_.goal;
    goalX_ = t.x + 1;
    goalY_ = t.y + 1;
    if (!grid.inBounds(s) || !grid.inBounds(t)) {
      emit(EventType::SearchStarted, grid.inBounds(s) ? grid.index(s) : kNoCell);
      return fail();
    }
    startP_ = grid_.padded(s.x, s.y);
    goalP_ = grid_.padded(t.x, t.y);
    emit(EventType::SearchStarted, grid.index(s));
    if (!grid_.free[static_cast<size_t>(startP_)] || !grid_.free[static_cast<size_t>(goalP_)]) return fail();
    Node& n = nodes_[static_cast<size_t>(startP_)];
    n.g = 0;
    n.meta = runTag_ | kOpen;
    const FixedCost h = hOf(startP_);
    heap_.push(entryFor(startP_, 0, h), nodes_.data());
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, grid.index(s), 0.0, hValue(h));
    checkDone();
  }

 private:
  // Calls f.operator()<H, W>() with the heuristic and whether the grid has
  // terrain costs as constants.
  template <class F>
  void withHeuristic(F&& f) {
    search::withHeuristicConstant(heuristic_, [&]<Heuristic H>() {
      if (grid_.weighted) f.template operator()<H, true>();
      else f.template operator()<H, false>();
    });
  }

  double nextEpsilon() const {
    const double step = problem_.options.epsilonStep;
    const double e = step > 0 ? epsilon_ - step : 1.0;
    return e < 1.0 + 1e-9 ? 1.0 : e;  // 2.5 - 0.3 - ... must not leave 1 + 1 ulp
  }

  // The next episode of the run: CLOSED <- {}, OPEN <- OPEN u INCONS keyed by
  // the new epsilon, then ImprovePath (step()/run()).
  void improvePath() {
    ++stats_.searches;
    status_ = Status::Searching;
    for (Cell c : path_) nodes_[static_cast<size_t>(grid_.toPadded(c))].meta &= ~uint32_t{kOnPath};
    path_.clear();
    emit(EventType::SearchStarted, grid_.toUser(startP_));
    for (int32_t p : closed_) nodes_[static_cast<size_t>(p)].meta &= ~uint32_t{kClosed};
    closed_.clear();

    // Re-key in insertion order, so FIFO ties keep their order.
    std::vector<search::OpenEntry> open = heap_.entries();
    std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) { return a.seq < b.seq; });
    heap_.clear();
    for (const search::OpenEntry& old : open) {
      const Node& n = nodes_[static_cast<size_t>(old.cell)];
      const FixedCost h = hOf(old.cell);
      const search::OpenEntry e = entryFor(old.cell, n.g, h);
      heap_.push(e, nodes_.data());
      if (e.f != old.f) generated(old.cell, n.g, h);
    }
    for (int32_t p : incons_) {
      Node& n = nodes_[static_cast<size_t>(p)];
      n.meta = (n.meta & ~uint32_t{kInconsistent}) | kOpen;
      const FixedCost h = hOf(p);
      heap_.push(entryFor(p, n.g, h), nodes_.data());
      generated(p, n.g, h);
    }
    incons_.clear();
    checkDone();
  }

  // One expansion of ImprovePath: the smallest f leaves OPEN for CLOSED. W:
  // the grid has terrain costs.
  template <Heuristic H, bool W>
  void expandOne() {
    Node* const nodes = nodes_.data();
    const int32_t p = heap_.top().cell;
    heap_.pop(nodes);
    Node& n = nodes[p];
    n.meta = (n.meta & ~uint32_t{kOpen}) | kClosed;
    closed_.push_back(p);
    ++stats_.expanded;
    if (recordEvents_) emit(EventType::Expanded, grid_.toUser(p), gValue(n.g), hValue(hOf(p)));

    const int y = grid_.rowOf(p), x = p - y * grid_.stride;
    const unsigned legal = legalMoves(p);
    const FixedCost g0 = n.g;
    for (unsigned i = 0; i < grid_.dirCount; ++i) {
      const unsigned d = order_[i];
      if (!((legal >> d) & 1u)) continue;
      const int32_t q = p + grid_.offset[d];
      Node& m = nodes[q];
      const bool fresh = (m.meta & ~0xFFu) != runTag_;
      FixedCost ng;
      if constexpr (W) ng = g0 + grid_.terrainMoveCost(p, d);
      else ng = g0 + cost_[d];
      if (!fresh && ng >= m.g) continue;
      m.g = ng;
      const uint32_t was = fresh ? runTag_ : m.meta;
      const uint32_t meta = (was & ~kDirMask) | (d << kDirShift);
      if (was & kClosed) {  // expanded in this episode: INCONS, for the next one
        m.meta = meta | kInconsistent;
        if (!(was & kInconsistent)) incons_.push_back(q);
        continue;
      }
      m.meta = meta | kOpen;
      FixedCost h;
      if constexpr (W) h = search::terrainHeuristic<H>(x + kDirDx[d] - goalX_, y + kDirDy[d] - goalY_) * grid_.minCost;
      else h = search::fixedHeuristic<H>(x + kDirDx[d] - goalX_, y + kDirDy[d] - goalY_);
      if (was & kOpen) heap_.update(entryFor(q, ng, h), nodes);
      else heap_.push(entryFor(q, ng, h), nodes);
      generated(q, ng, h);
    }
    checkDone();
  }

  void generated(int32_t p, FixedCost g, FixedCost h) {
    ++stats_.generated;
    if (recordEvents_) reportGenerated(p, g, h);
  }
  // Out of line: inlined, it made the unit-cost loop ~2% slower.
  [[gnu::noinline]] void reportGenerated(int32_t p, FixedCost g, FixedCost h) {
    emit(EventType::Generated, grid_.toUser(p), gValue(g), hValue(h));
  }

  // f = g + floor(epsilon * h); ties as the engines break them.
  search::OpenEntry entryFor(int32_t p, FixedCost g, FixedCost h) {
    const FixedCost inflated = epsilon_ == 1.0 ? h : static_cast<FixedCost>(epsilon_ * static_cast<double>(h));
    const uint64_t tie = largerG_ ? ~static_cast<uint64_t>(g) : static_cast<uint64_t>(g);
    return {static_cast<uint64_t>(g + inflated), tie, seq_++, p};
  }

  // ImprovePath's loop condition: go on while fvalue(goal) = g(goal) exceeds
  // the smallest f in OPEN.
  void checkDone() {
    const FixedCost goalG = touched(goalP_) ? nodes_[static_cast<size_t>(goalP_)].g : kFixedInf;
    if (goalG != kFixedInf && (heap_.empty() || static_cast<uint64_t>(goalG) <= heap_.top().f)) return finish();
    if (heap_.empty()) fail();
  }

  void fail() {
    status_ = Status::NoPath;
    emit(EventType::NoPath, kNoCell);
  }

  // Publishes the parents' path from the goal, or the run's cheaper earlier one.
  void finish() {
    std::vector<Cell> chain;
    FixedCost cost = 0;
    for (int32_t p = goalP_;; p = parentOf(p)) {
      chain.push_back(grid_.toUser(p));
      if (p == startP_) break;
      const unsigned d = (nodes_[static_cast<size_t>(p)].meta & kDirMask) >> kDirShift;
      cost += grid_.weighted ? grid_.terrainMoveCost(parentOf(p), d) : cost_[d];
    }
    std::reverse(chain.begin(), chain.end());
    const bool improved = !haveBest_ || cost < bestCost_ || epsilon_ < bestEpsilon_;
    if (!haveBest_ || cost <= bestCost_) {
      best_ = std::move(chain);
      bestCost_ = cost;
    }
    haveBest_ = true;
    bestEpsilon_ = epsilon_;
    path_ = best_;
    for (Cell c : path_) nodes_[static_cast<size_t>(grid_.toPadded(c))].meta |= kOnPath;
    status_ = Status::Found;
    const Cell goal = grid_.toUser(goalP_);
    if (improved) emit(EventType::SolutionImproved, goal, gValue(bestCost_), epsilon_);
    emit(EventType::PathFound, goal, gValue(bestCost_), 0.0);
  }

  int32_t parentOf(int32_t p) const {
    return p - grid_.offset[(nodes_[static_cast<size_t>(p)].meta & kDirMask) >> kDirShift];
  }

  unsigned legalMoves(int32_t p) const {
    const uint8_t* fr = grid_.free.data() + p;
    unsigned mask = 0;
    for (unsigned d = 0; d < grid_.dirCount; ++d) mask |= unsigned(fr[grid_.offset[d]]) << d;
    return grid_.eight ? kLegalMoves8[mask] : mask;
  }

  bool touched(int32_t p) const { return (nodes_[static_cast<size_t>(p)].meta & ~0xFFu) == runTag_; }
  uint8_t flagsOf(int32_t p) const {
    return touched(p) ? static_cast<uint8_t>(nodes_[static_cast<size_t>(p)].meta & kFlagBits) : 0;
  }
  bool valid(Cell c) const { return problem_.grid != nullptr && grid_.inside(c) && !nodes_.empty(); }

  FixedCost hOf(int32_t p) const {
    if (grid_.weighted) [[unlikely]] return terrainH(p);
    const int y = grid_.rowOf(p);
    return search::fixedHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_);
  }
  // Out of line, so hOf inlines into the unit-cost loop as it did before terrain.
  [[gnu::noinline]] FixedCost terrainH(int32_t p) const {
    const int y = grid_.rowOf(p);
    return search::terrainHeuristic(heuristic_, p - y * grid_.stride - goalX_, y - goalY_) * grid_.minCost;
  }
  double hValue(FixedCost h) const { return heuristic_ == Heuristic::Euclidean ? search::approxValue(h) : gValue(h); }
  double gValue(FixedCost g) const { return grid_.weighted ? search::terrainValue(g) : search::movesValue(g); }

  void prepareGrid(const Grid& g) {
    if (grid_.build(g) || nodes_.size() != grid_.cells()) {
      nodes_.assign(grid_.cells(), Node{kFixedInf, -1, 0});
      runId_ = 0;
      runTag_ = 0;
      heap_.clear();
      closed_.clear();
      incons_.clear();
      path_.clear();  // cells of the old layout
      best_.clear();
      haveBest_ = false;
    }
  }

  void nextRun() {
    if (++runId_ > kMaxRun) {  // wrapped: make every old stamp invalid
      for (Node& n : nodes_) n.meta = 0;
      runId_ = 1;
    }
    runTag_ = runId_ << kRunShift;
  }

  void configure(const Grid& grid) {
    const SearchOptions& o = problem_.options;
    grid_.eight = grid.connectivity() == Connectivity::Eight;
    grid_.dirCount = grid_.eight ? 8 : 4;
    const std::array<Dir, 8> all = o.order.all();
    for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(all[i]);
    for (size_t d = 0; d < 8; ++d) cost_[d] = d < 4 ? search::kStraight : search::kDiagonal;
    heuristic_ = o.heuristicFor(grid);
    largerG_ = o.tieBreak == TieBreak::LargerG;
  }

  // grid copy and move tables
  search::PaddedGrid grid_;
  std::array<FixedCost, 8> cost_{};
  std::array<uint8_t, 8> order_{};
  Heuristic heuristic_ = Heuristic::Zero;
  bool largerG_ = true;

  // search state: g persists over the episodes of a run
  search::GridVector<Node> nodes_;
  search::IndexedHeap heap_;
  std::vector<int32_t> closed_;  // CLOSED of this episode (each cell once)
  std::vector<int32_t> incons_;  // INCONS: closed this episode, g fell since
  uint32_t runId_ = 0, runTag_ = 0;
  uint32_t seq_ = 0;
  double epsilon_ = 1.0;
  bool changed_ = false;  // the start or the grid changed since the run began
  int32_t startP_ = -1, goalP_ = -1;
  int goalX_ = 0, goalY_ = 0;

  // solutions of this run
  std::vector<Cell> path_;  // published: the best, once an episode found it
  std::vector<Cell> best_;
  FixedCost bestCost_ = kFixedInf;
  double bestEpsilon_ = 0;
  bool haveBest_ = false;
};

}  // namespace

PlannerInfo describeAraStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "ara-star";
  info.name = "ARA*";
  info.optimality = Optimality::Bounded;
  info.optimalityBound = "epsilon";
  info.capabilities = kCapAnytime | kCapTerrain;
  info.summary =
      "anytime: weighted A* searches with epsilon lowered each time down to 1, reusing g values; every solution "
      "costs at most epsilon x the shortest";
  info.params = {epsilonParam(), epsilonStepParam()};
  PseudoCodeBuilder b("ARA*");
  b.line("procedure ARA*(start, goal)")
      .line("  g(start) <- 0; OPEN <- {start}; INCONS <- {}; eps <- epsilon")
      .line("  loop   // one search episode per eps")
      .line("    CLOSED <- {}; ImprovePath()", {K::SearchStarted})
      .line("    if g(goal) = inf: return no path", {K::NoPath})
      .line("    publish path via parents, cost <= eps * optimal", {K::SolutionImproved})
      .line("    if eps = 1: return   // optimal")
      .line("    eps <- max(1, eps - epsilon-step)")
      .line("    OPEN <- OPEN + INCONS; INCONS <- {}; re-key OPEN by fvalue")
      .line("")
      .line("procedure fvalue(s)")
      .line("  return g(s) + eps * h(s)")
      .line("")
      .line("procedure ImprovePath()")
      .line("  while fvalue(goal) > min of fvalue over OPEN")
      .line("    s <- OPEN.pop(); CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s' of s")
      .line("      if g(s) + c(s,s') < g(s'): g(s') <- g(s) + c(s,s'); parent(s') <- s")
      .line("        if s' not in CLOSED: OPEN.insert(s', fvalue(s'))", {K::Generated})
      .line("        else: INCONS <- INCONS + {s'}   // expanded again next episode")
      .line("  return   // g(goal) <= eps * optimal", {K::PathFound})
      .agentLoop("path <- ARA*(agent, goal)   // afresh after a move, eps not reset");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<AraStarPlanner>(); };
  return info;
}

}  // namespace replan
