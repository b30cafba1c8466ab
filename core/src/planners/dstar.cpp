// D* (Stentz 1994, "Optimal and Efficient Path Planning for Partially-Known
// Environments", ICRA): the original, unfocussed D*, the planner D* Lite
// simplifies. A search rooted at the goal: every state X has a tag t(X)
// (NEW, OPEN or CLOSED), a path cost to the goal h(X), a key k(X) (the least
// h(X) since X was last put on OPEN) and a back-pointer b(X), its next state
// towards the goal; the agent follows the back-pointers.
//
// PROCESS-STATE takes the state with the least k off OPEN. When k < h it is a
// RAISE state (its cost went up): it first tries to lower h through a
// neighbour whose h is at most k, then passes the raise on to the states
// pointing at it. When k == h it is a LOWER state and passes its cost on, as
// Dijkstra's algorithm does. When cells change, MODIFY-COST puts the CLOSED
// ends of every changed edge back on OPEN with their h, and PROCESS-STATE
// runs until k_min >= h(agent): then the back-pointer path from the agent is
// optimal. The first search runs until the agent's state is CLOSED.
//
// Representation: a padded copy of the grid (engine/padded_grid.h), exact
// integer costs (engine/fixed_cost.h), and per cell the engines' CellState
// (incremental_heap.h) with g holding D*'s h and rhs holding k, a heap
// position and an epoch stamp (a stale stamp means NEW, so reset() reuses the
// arrays on grids of the same size), plus b(X) as a direction. OPEN is the
// engines' indexed binary heap, ordered by k, then by h (SearchOptions::
// tieBreak: LargerG puts RAISE states, whose h exceeds k, before LOWER states
// of the same k; SmallerG the other way round), then FIFO; on the first
// search every state is LOWER, so ties are FIFO. There is no heuristic.
//
// A move that is not legal (a blocked cell, a cut corner, the border) costs
// infinity: PROCESS-STATE looks at every neighbour, so states pointing
// through a newly blocked cell see their cost become infinite (RAISE). A NEW
// state is not put on OPEN with an infinite cost (NEW already means "no
// path known"), and a RAISE state puts itself back on OPEN at most once per
// expansion (the paper's repeated INSERT(X, h(X)) changes nothing).
//
// Weighted terrain (Grid::cost): the edge costs of grid.h, exact integers
// from the padded copy of the cell costs (fixed_cost.h). D* has no heuristic,
// so a cost change is only a changed edge: MODIFY-COST puts the CLOSED ends
// of every edge whose cost went up or down back on OPEN, as for a wall (a
// dearer edge reaches the states pointing through it as a RAISE, a cheaper
// one spreads as a LOWER). A grid that gains or loses terrain starts again.
//
// Counting (planner.h): every PROCESS-STATE is one expansion and one step();
// every INSERT is one generation. Events: Expanded and Generated carry the
// state's h as g (and h = 0: there is no heuristic).
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/fixed_cost.h"
#include "engine/incremental_heap.h"
#include "engine/legal_moves.h"
#include "engine/padded_grid.h"
#include "replan/registry.h"

namespace replan {

namespace {

using incremental::CellState;
using incremental::HeapKey;
using IndexedHeap = incremental::IndexedHeap<incremental::WideKeys>;
using search::FixedCost;
using search::kFixedInf;

constexpr uint8_t kNoBack = 8;  // b(X) unset: the goal

// a + b where either may be infinite.
inline FixedCost plus(FixedCost a, FixedCost b) { return a == kFixedInf || b == kFixedInf ? kFixedInf : a + b; }

// The direction back from a neighbour reached in direction d.
constexpr uint8_t opposite(unsigned d) { return static_cast<uint8_t>(d < 4 ? d ^ 2u : 4 + ((d - 4) ^ 2u)); }

class DStarPlanner final : public Planner {
 public:
  std::string_view id() const override { return "dstar"; }
  bool incremental() const override { return true; }

  void reset(const Problem& problem) override {
    if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
    outside_ = !problem.grid->inBounds(problem.start) || !problem.grid->inBounds(problem.goal);
    Planner::reset(problem);
  }

  Status step() override {
    if (status_ != Status::Searching) return status_;
    processState();
    if (searchDone()) finish();
    return status_;
  }

  std::vector<Cell> path() const override {
    if (status_ != Status::Found || problem_.grid == nullptr) return {};
    ensurePath();
    return {walk_.begin() + static_cast<std::ptrdiff_t>(walkBegin_), walk_.end()};
  }

  // b(agent), without building the path.
  Cell nextCell() const override {
    if (status_ != Status::Found || problem_.grid == nullptr) return kNoCell;
    const uint32_t s = startP();
    if (s == goalP_ || isNew(s) || h(s) == kFixedInf || back_[s] == kNoBack) return kNoCell;
    return toUser(s + grid_.offset[back_[s]]);
  }

  CellView cellView(Cell c) const override {
    CellView v;
    if (!viewable(c)) return v;
    const uint32_t p = toPadded(c);
    v.h = 0;
    if (!isNew(p)) {
      v.g = value(st_[p].g);
      v.key.k1 = value(st_[p].rhs);
    }
    v.flags = flagsAt(p);
    return v;
  }

  uint8_t cellFlags(Cell c) const override { return viewable(c) ? flagsAt(toPadded(c)) : 0; }

  void allCellFlags(std::span<uint8_t> out) const override {
    if (status_ == Status::Idle || problem_.grid == nullptr ||
        out.size() != static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height))
      return Planner::allCellFlags(out);
    ensurePath();
    for (int y = 0; y < grid_.height; ++y) {
      uint8_t* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(grid_.width);
      const uint32_t row = padded(0, y);
      for (uint32_t x = 0; x < static_cast<uint32_t>(grid_.width); ++x) dst[x] = tagFlags(row + x) | onPath_[row + x];
    }
  }

  // D* needs no key change when the agent moves: the next repair stops on
  // the agent's h. On the path the agent follows, the walk is cut at the front.
  void moveStart(Point s) override {
    if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return Planner::moveStart(s);
    if (!problem_.grid->inBounds(s))
      throw std::invalid_argument("start (" + std::to_string(s.x) + "," + std::to_string(s.y) + ") is outside the grid");
    problem_.start = s;
    if (!walkFresh_) return;
    const Cell c = problem_.grid->index(s);
    for (size_t k = walkBegin_; k < walk_.size(); ++k) {
      if (walk_[k] != c) continue;
      for (size_t j = walkBegin_; j < k; ++j) onPath_[toPadded(walk_[j])] = 0;
      walkBegin_ = k;
      return;
    }
    forgetPath();
  }

  // MODIFY-COST for every edge whose cost changed: a cell turning blocked or
  // free, or changing its terrain cost, changes the edges touching it and,
  // 8-connected, the diagonals between its orthogonal neighbours, which pass
  // its corner or cross its 2x2 squares (their ends are ends of changed edges
  // touching the cell too, so they put no further state on OPEN). Old costs
  // come from our copy of the grid before it is updated.
  void cellsChanged(std::span<const Cell> cells) override {
    if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return;
    const Grid& grid = *problem_.grid;
    if (!grid_.sameShape(grid) || grid.unitCosts() == grid_.weighted) {
      initialize();
      seedGoal();
      status_ = Status::Searching;
      return;
    }
    std::vector<uint32_t> flipped;
    for (Cell c : cells) {
      if (!grid_.inside(c)) continue;
      const uint32_t p = toPadded(c);
      if (grid_.free[p] != (grid.blocked(c) ? 0 : 1) || (grid_.weighted && grid_.weight[p] != grid.cost(c)))
        flipped.push_back(p);
    }
    if (flipped.empty()) return;
    forgetPath();
    std::sort(flipped.begin(), flipped.end());
    flipped.erase(std::unique(flipped.begin(), flipped.end()), flipped.end());

    std::vector<std::pair<uint32_t, uint32_t>> edges;  // (lower, higher) padded index
    auto add = [&](uint32_t a, uint32_t b) { edges.emplace_back(std::min(a, b), std::max(a, b)); };
    for (uint32_t p : flipped) {
      for (unsigned d = 0; d < grid_.dirCount; ++d) add(p, p + grid_.offset[d]);
      if (grid_.eight) {
        const uint32_t l = p - 1, r = p + 1, t = p - grid_.stride, b = p + grid_.stride;
        add(l, t);
        add(t, r);
        add(r, b);
        add(b, l);
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<FixedCost> before(edges.size());
    for (size_t i = 0; i < edges.size(); ++i) before[i] = edgeCost(edges[i].first, edges[i].second);
    for (uint32_t p : flipped) grid_.update(grid, toUser(p));
    for (size_t i = 0; i < edges.size(); ++i) {
      if (edgeCost(edges[i].first, edges[i].second) == before[i]) continue;
      modifyCost(edges[i].first);
      modifyCost(edges[i].second);
    }
  }

  // The repair: PROCESS-STATE until k_min >= h(agent).
  void replan() override {
    if (status_ == Status::Idle || problem_.grid == nullptr) return;
    ++stats_.searches;
    if (outside_) return noProblem();
    status_ = Status::Searching;
    forgetPath();
    if (!grid_.sameShape(*problem_.grid) || problem_.grid->unitCosts() == grid_.weighted) {
      initialize();
      emit(EventType::SearchStarted, toUser(goalP_));
      seedGoal();
    } else {
      firstSearch_ = false;
      emit(EventType::SearchStarted, toUser(goalP_));
    }
    begin();
  }

 protected:
  void startSearch() override {
    ++stats_.searches;
    if (outside_) return noProblem();
    status_ = Status::Searching;
    initialize();
    emit(EventType::SearchStarted, toUser(goalP_));
    seedGoal();
    begin();
  }

 private:
  // Every state NEW, OPEN empty (the goal goes on OPEN next).
  void initialize() {
    const Grid& grid = *problem_.grid;
    forgetPath();
    grid_.build(grid);
    const auto order = problem_.options.order.all();
    for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(order[i]);
    const size_t n = grid_.cells();
    if (st_.size() != n) {
      st_.assign(n, CellState{kFixedInf, kFixedInf, IndexedHeap::kAbsent, 0});
      back_.assign(n, kNoBack);
      onPath_.assign(n, 0);
      epoch_ = 0;
    }
    if (++epoch_ == 0) {  // wrapped: make every old stamp invalid
      for (CellState& s : st_) s.stamp = 0;
      epoch_ = 1;
    }
    open_.reset(false);
    larger_ = problem_.options.tieBreak == TieBreak::LargerG;
    goalP_ = padded(problem_.goal.x, problem_.goal.y);
    firstSearch_ = true;
  }

  void seedGoal() {
    back_[goalP_] = kNoBack;
    insert(goalP_, 0);
  }

  // A blocked start or goal has no path (as for every planner); the state
  // stays valid for a repair once the cell is freed.
  void begin() {
    if (!grid_.free[startP()] || !grid_.free[goalP_]) {
      status_ = Status::NoPath;
      emit(EventType::NoPath, kNoCell);
      return;
    }
    if (searchDone()) finish();
  }

  // A start or goal outside the grid: NoPath and no state.
  void noProblem() {
    forgetPath();
    grid_.width = grid_.height = 0;
    status_ = Status::NoPath;
    emit(EventType::SearchStarted, kNoCell);
    emit(EventType::NoPath, kNoCell);
  }

  // The first search: until the agent's state is CLOSED. A repair: until
  // k_min >= h(agent), a NEW agent counting as h = infinity.
  bool searchDone() const {
    if (open_.empty()) return true;
    const uint32_t s = startP();
    if (firstSearch_) return !isNew(s) && !isOpen(s);
    const FixedCost hs = isNew(s) ? kFixedInf : h(s);
    return FixedCost(open_.topEntry().k1) >= hs;
  }

  void finish() {
    const uint32_t s = startP();
    const bool found = grid_.free[s] && grid_.free[goalP_] && !isNew(s) && h(s) != kFixedInf;
    status_ = found ? Status::Found : Status::NoPath;
    forgetPath();
    if (found) emit(EventType::PathFound, toUser(goalP_), value(h(s)), 0);
    else emit(EventType::NoPath, kNoCell);
  }

  // INSERT(X, h_new) of the paper.
  void insert(uint32_t x, FixedCost hNew) {
    CellState& s = st_[x];
    FixedCost k;
    const bool open = isOpen(x);
    if (isNew(x)) {  // the caller has set b(X)
      s = {kFixedInf, kFixedInf, IndexedHeap::kAbsent, epoch_};
      k = hNew;
    } else {
      k = std::min(open ? s.rhs : s.g, hNew);
    }
    s.g = hNew;
    s.rhs = k;
    const HeapKey key{uint64_t(k), larger_ ? ~uint64_t(hNew) : uint64_t(hNew)};
    if (open) open_.update(st_.data(), x, key, false);
    else open_.push(st_.data(), x, key, false);
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, toUser(x), value(hNew), 0);
  }

  // MODIFY-COST(X, Y, c): the cost itself lives in the grid copy.
  void modifyCost(uint32_t x) {
    if (!isNew(x) && !isOpen(x)) insert(x, h(x));
  }

  // PROCESS-STATE of the paper, one expansion. W: weighted terrain (a
  // constant, so unit-cost grids run the loop as before; the weighted one
  // is kept out of line).
  void processState() {
    if (grid_.weighted) processWeighted();
    else processStateOn<false>();
  }
  [[gnu::noinline]] void processWeighted() { processStateOn<true>(); }

  template <bool W>
  void processStateOn() {
    ++stats_.expanded;
    forgetPath();
    const uint32_t x = open_.top();
    const FixedCost kOld = st_[x].rhs;
    open_.popTop(st_.data());  // t(X) = CLOSED
    const unsigned legal = legalMoves(x);
    auto cost = [&](unsigned d) {
      if constexpr (W) return (legal >> d) & 1u ? grid_.terrainMoveCost(static_cast<int32_t>(x), d) : kFixedInf;
      else return (legal >> d) & 1u ? unitMoveCost(d) : kFixedInf;
    };

    if (kOld < h(x)) {
      // RAISE: a neighbour whose h is not above k_old may offer a cheaper route.
      for (unsigned i = 0; i < grid_.dirCount; ++i) {
        const unsigned d = order_[i];
        const uint32_t y = x + grid_.offset[d];
        if (isNew(y)) continue;
        const FixedCost via = plus(h(y), cost(d));
        if (h(y) <= kOld && via < h(x)) {
          back_[x] = static_cast<uint8_t>(d);
          st_[x].g = via;
        }
      }
    }
    const FixedCost hx = h(x);
    if (recordEvents_) emit(EventType::Expanded, toUser(x), value(hx), 0);
    if (kOld == hx) {
      // LOWER: pass h(X) on to every neighbour it improves or that points at X.
      for (unsigned i = 0; i < grid_.dirCount; ++i) {
        const unsigned d = order_[i];
        const uint32_t y = x + grid_.offset[d];
        const FixedCost via = plus(hx, cost(d));
        const uint8_t toX = opposite(d);
        if (isNew(y)) {
          if (via == kFixedInf) continue;
        } else if (!(back_[y] == toX ? h(y) != via : h(y) > via)) {
          continue;
        }
        back_[y] = toX;
        insert(y, via);
      }
      return;
    }
    // RAISE, still above k_old: pass the raise on to the states pointing at
    // X; reopen X for a neighbour it could improve later, and a CLOSED
    // neighbour that could improve X once its own h is final.
    bool reopened = false;
    for (unsigned i = 0; i < grid_.dirCount; ++i) {
      const unsigned d = order_[i];
      const uint32_t y = x + grid_.offset[d];
      const FixedCost c = cost(d), via = plus(hx, c);
      const uint8_t toX = opposite(d);
      if (isNew(y)) {
        if (via == kFixedInf) continue;
        back_[y] = toX;
        insert(y, via);
      } else if (back_[y] == toX && h(y) != via) {
        insert(y, via);
      } else if (back_[y] != toX && h(y) > via) {
        if (!reopened) insert(x, hx);
        reopened = true;
      } else if (back_[y] != toX && hx > plus(h(y), c) && !isOpen(y) && h(y) > kOld) {
        insert(y, h(y));
      }
    }
  }

  // path(): b from the agent to the goal. h falls strictly along it (costs
  // are positive), which also rules out cycles; else the walk is empty.
  void ensurePath() const {
    if (walkFresh_) return;
    walkFresh_ = true;
    walk_.clear();
    walkBegin_ = 0;
    if (status_ != Status::Found) return;
    uint32_t cur = startP();
    if (isNew(cur) || h(cur) == kFixedInf) return;
    walk_.push_back(toUser(cur));
    for (size_t guard = 0; cur != goalP_; ++guard) {
      if (back_[cur] == kNoBack || guard > grid_.cells()) return walk_.clear();
      const uint32_t next = cur + grid_.offset[back_[cur]];
      if (isNew(next) || !(h(next) < h(cur))) return walk_.clear();
      cur = next;
      walk_.push_back(toUser(cur));
    }
    for (Cell c : walk_) onPath_[toPadded(c)] = kOnPath;
  }

  void forgetPath() {
    if (!walkFresh_) return;
    for (size_t k = walkBegin_; k < walk_.size(); ++k) onPath_[toPadded(walk_[k])] = 0;
    walk_.clear();
    walkBegin_ = 0;
    walkFresh_ = false;
  }

  bool viewable(Cell c) const {
    return status_ != Status::Idle && problem_.grid != nullptr && c >= 0 && c < grid_.width * grid_.height;
  }
  uint8_t tagFlags(uint32_t p) const { return isNew(p) ? 0 : isOpen(p) ? kOpen : kClosed; }
  uint8_t flagsAt(uint32_t p) const {
    ensurePath();
    return tagFlags(p) | onPath_[p];
  }

  // The cost of the edge between adjacent cells (infinite if not a legal move).
  FixedCost edgeCost(uint32_t a, uint32_t b) const {
    const int32_t delta = int32_t(b) - int32_t(a);
    const unsigned legal = legalMoves(a);
    for (unsigned d = 0; d < grid_.dirCount; ++d)
      if (grid_.offset[d] == delta) return (legal >> d) & 1u ? moveCost(a, d) : kFixedInf;
    return kFixedInf;
  }
  unsigned legalMoves(uint32_t p) const {
    if (!grid_.free[p]) return 0;
    const uint8_t* fr = grid_.free.data() + p;
    unsigned mask = 0;
    for (unsigned d = 0; d < grid_.dirCount; ++d) mask |= unsigned(fr[grid_.offset[d]]) << d;
    return grid_.eight ? kLegalMoves8[mask] : mask;
  }
  // The cost of the legal move p -> p + offset[d].
  FixedCost moveCost(uint32_t p, unsigned d) const {
    return grid_.weighted ? grid_.terrainMoveCost(static_cast<int32_t>(p), d) : unitMoveCost(d);
  }
  static FixedCost unitMoveCost(unsigned d) { return d < 4 ? search::kStraight : search::kDiagonal; }
  double value(FixedCost c) const { return grid_.weighted ? search::terrainValue(c) : search::movesValue(c); }

  bool isNew(uint32_t p) const { return st_[p].stamp != epoch_; }
  bool isOpen(uint32_t p) const { return !isNew(p) && st_[p].heapPos != IndexedHeap::kAbsent; }
  FixedCost h(uint32_t p) const { return st_[p].g; }  // valid when not NEW

  uint32_t padded(int x, int y) const { return static_cast<uint32_t>(grid_.padded(x, y)); }
  uint32_t toPadded(Cell c) const { return static_cast<uint32_t>(grid_.toPadded(c)); }
  Cell toUser(uint32_t p) const { return grid_.toUser(static_cast<int32_t>(p)); }
  uint32_t startP() const { return padded(problem_.start.x, problem_.start.y); }

  search::PaddedGrid grid_;
  std::array<uint8_t, 8> order_{};  // SearchOptions::order as Dir indices
  std::vector<CellState> st_;       // g = h(X), rhs = k(X); stamp != epoch_ means NEW
  std::vector<uint8_t> back_;       // b(X) as the direction from X, kNoBack for none
  uint32_t epoch_ = 0;
  IndexedHeap open_;
  bool larger_ = true;  // SearchOptions::tieBreak == LargerG
  bool firstSearch_ = true;
  bool outside_ = false;  // the problem's start or goal is outside the grid
  uint32_t goalP_ = 0;
  // path(), built on demand and cut at the front as the agent follows it.
  mutable std::vector<uint8_t> onPath_;  // kOnPath or 0, by padded cell
  mutable std::vector<Cell> walk_;
  mutable size_t walkBegin_ = 0;
  mutable bool walkFresh_ = false;
};

}  // namespace

PlannerInfo describeDStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "dstar";
  info.name = "D*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapIncremental | kCapTerrain;
  info.summary =
      "Stentz's original D*: search from the goal; RAISE and LOWER waves repair h (cost to the goal) and the "
      "back-pointers after wall and terrain cost changes; tag: NEW (untouched) / OPEN / CLOSED";
  info.cellFields = {{CellValue::G, "h"}, {CellValue::KeyK1, "k"}};
  PseudoCodeBuilder b("D* (Stentz 1994)");
  b.line("tag t(X): NEW (untouched), OPEN (on the OPEN list) or CLOSED (taken off it)")
      .line("h(X): path cost to the goal; k(X): least h(X) since X was put on OPEN; b(X): next state")
      .line("procedure INSERT(X, h_new)")
      .line("  k(X) <- h_new if NEW, min(k(X), h_new) if OPEN, min(h(X), h_new) if CLOSED", {K::Generated})
      .line("  h(X) <- h_new; t(X) <- OPEN")
      .line("procedure PROCESS-STATE()")
      .line("  X <- the state with the least k on OPEN; if none: return -1")
      .line("  k_old <- k(X); take X off OPEN; t(X) <- CLOSED", {K::Expanded})
      .line("  if k_old < h(X):  RAISE: for each neighbour Y with h(Y) <= k_old")
      .line("      if h(X) > h(Y) + c(Y,X): b(X) <- Y; h(X) <- h(Y) + c(Y,X)")
      .line("  if k_old = h(X):  LOWER: for each neighbour Y")
      .line("      if t(Y) = NEW or (b(Y) = X and h(Y) != h(X) + c(X,Y))")
      .line("         or (b(Y) != X and h(Y) > h(X) + c(X,Y)): b(Y) <- X; INSERT(Y, h(X) + c(X,Y))")
      .line("  else:             RAISE: for each neighbour Y")
      .line("      if t(Y) = NEW or (b(Y) = X and h(Y) != h(X) + c(X,Y)): b(Y) <- X; INSERT(Y, h(X) + c(X,Y))")
      .line("      else if b(Y) != X and h(Y) > h(X) + c(X,Y): INSERT(X, h(X))")
      .line("      else if b(Y) != X and h(X) > h(Y) + c(Y,X), t(Y) = CLOSED, h(Y) > k_old: INSERT(Y, h(Y))")
      .line("  return k_min, the least k on OPEN (-1 if empty)")
      .line("procedure MODIFY-COST(X, Y, c_new)")
      .line("  c(X,Y) <- c_new; if t(X) = CLOSED: INSERT(X, h(X))")
      .line("procedure Main()")
      .line("  t(X) <- NEW for all X; INSERT(goal, 0)", {K::SearchStarted})
      .line("  repeat PROCESS-STATE() until t(agent) = CLOSED or OPEN is empty")
      .line("  if h(agent) = inf: no path", {K::NoPath})
      .line("  else: path from the agent along b to the goal", {K::PathFound})
      .agentLoop("path <- agent, b(agent), b(b(agent)), ..., goal")
      .line("      MODIFY-COST(X, Y, c(X,Y)) for both ends of every edge a changed cell touches", {K::WorldChanged})
      .line("      repeat PROCESS-STATE() until k_min >= h(agent) or OPEN is empty");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<DStarPlanner>(); };
  return info;
}

}  // namespace replan
