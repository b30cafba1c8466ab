// Anytime Dynamic A* (Likhachev, Ferguson, Gordon, Stentz & Thrun, ICAPS 2005,
// "Anytime Dynamic A*: An Anytime, Replanning Algorithm"): ARA*'s shrinking
// inflation of the heuristic on top of D* Lite's repairs. Rooted at the goal,
// searching towards the agent like D* Lite, with
//   key(s) = [rhs(s) + eps * h(s_start, s) + k_m; rhs(s)]  if g(s) > rhs(s)
//            [g(s) + h(s_start, s) + k_m; g(s)]            otherwise.
// Only overconsistent states get the inflated h, so a state whose g is too
// low (underconsistent) is repaired before anything relying on it is
// expanded. In one search (ComputeOrImprovePath) an overconsistent state is
// expanded once: it joins CLOSED, and if it turns inconsistent again it waits
// in INCONS for the next search. A search thus expands a state at most twice,
// and its path costs at most eps x the shortest.
//
// Protocol (planner.h): reset() runs the first search at
// eps = SearchOptions::epsilon. Every replan() is one turn of the paper's main
// loop: if the changes since the last search were significant eps goes back
// to SearchOptions::epsilon, otherwise (no change included) it drops by
// epsilonStep, down to 1; then OPEN <- OPEN u INCONS, OPEN is re-keyed for the
// new eps, CLOSED <- {} and the next search runs. Every search that finds a
// path publishes it (SolutionImproved: g = its cost, h = eps; then PathFound).
// improvable() holds while the last search found a path with eps > 1, so the
// Navigator replans after every move until the plan is optimal, and again
// after every sensed change.
//
// Significant changes (the paper leaves the test open: "if significant edge
// cost changes were observed, increase eps or replan from scratch"): since
// the last search a cell became blocked on its path (or on a corner that one
// of its diagonal moves passes), the terrain made that path dearer than eps0
// times what it cost (eps0 = SearchOptions::epsilon), or more than
// max(32, cells / 64) cells changed. The old solution is then gone, or as
// good as gone (outside even the loosest bound the schedule starts from), and
// the repair may have to search widely; a large eps keeps that search short,
// and the schedule improves the detour again as the agent walks on. A smaller
// rise on the path, or any cheaper cell, is not significant: the repair runs
// at the current eps, whose bound it keeps (a navigator on terrain it has not
// sensed finds cells dearer than believed all the time; resetting eps for
// each would keep AD* at eps0).
//
// Weighted terrain (Grid::cost): edge costs from the padded copy of the cell
// costs (fixed_cost.h), h scaled by hScale_, the smallest cell cost seen since
// initialize(); a change that makes a cheaper cell lowers it, sets k_m = 0 and
// re-keys OPEN, so the keys stay lower bounds (states in INCONS get keys when
// they are merged). A cost change updates the edges it touches as a wall does.
//
// The moving agent, as in D* Lite (the paper's version for a moving robot):
// moveStart() records the new start; the next search or change adds
// eps * h(s_last, s_start) to k_m, so the keys in OPEN stay lower bounds and
// are refreshed when they reach the top (the states are still expanded in
// key order). "Update the priorities of all s in OPEN" is therefore needed
// only where keys fall: when eps is lowered, for the overconsistent states.
// A raised eps only raises keys, which stay lower bounds the same way.
// Re-keyed entries and refreshed tops count as generated (planner.h).
//
// Representation after the D* Lite engine (engine/incremental_search.h),
// written out here so that engine stays AD*-free: exact integer costs
// (fixed_cost.h; eps * h rounded down), the padded grid with legal-move
// masks, per-cell state valid where its stamp matches the epoch, CLOSED as a
// per-cell stamp of the search episode, and the path walked lazily along g.
// Ties on k1 follow SearchOptions::tieBreak like that engine: SmallerG is the
// paper's smaller k2 first; LargerG puts underconsistent states first, then
// overconsistent ones with larger k2 (deeper), then FIFO.
//
// The bound needs a consistent heuristic: an inadmissible one (manhattan on
// an 8-connected grid) is replaced by h = 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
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

using search::FixedCost;
using search::kFixedInf;

// a + b where a may be infinite (b never is).
inline FixedCost plus(FixedCost a, FixedCost b) { return a == kFixedInf ? kFixedInf : a + b; }

// The open list and per-cell state of the D* Lite engine (engine/incremental_heap.h).
using Priority = incremental::HeapKey;
using Node = incremental::CellState;
using OpenList = incremental::IndexedHeap<incremental::WideKeys>;
using incremental::kAbsent;
inline constexpr Priority kInfinitePriority{uint64_t(kFixedInf), uint64_t(kFixedInf)};

class AdStarPlanner final : public Planner {
 public:
  std::string_view id() const override { return "ad-star"; }
  bool incremental() const override { return true; }
  bool hasRhs() const override { return true; }
  bool improvable() const override { return status_ == Status::Found && eps_ > 1.0; }
  std::string liveText() const override;

  void reset(const Problem& problem) override;
  Status step() override;
  Status run() override;
  std::vector<Cell> path() const override;
  Cell nextCell() const override;
  CellView cellView(Cell c) const override;
  uint8_t cellFlags(Cell c) const override;
  void allCellFlags(std::span<uint8_t> out) const override;

  void moveStart(Point s) override;
  void cellsChanged(std::span<const Cell> cells) override;
  void replan() override;

 protected:
  void startSearch() override;

 private:
  static constexpr uint8_t kInIncons = 128;  // flags_ bit: listed in incons_ (never shown)

  void initialize();
  void noProblem();
  // Status Searching, SearchStarted, and the end if there is nothing to do.
  void beginEpisode();
  void newClosedSet();
  double firstEpsilon() const { return std::max(1.0, problem_.options.epsilon); }
  double nextEpsilon() const;
  void syncStart();
  bool searchDone() const;
  void stepOnce();
  // W: weighted terrain (a constant: the unit-cost loop has no terrain test).
  template <bool W>
  void expand(uint32_t u);
  [[gnu::noinline]] void expandWeighted(uint32_t u) { expand<true>(u); }
  void updateState(uint32_t s);
  void mergeIncons();
  void rekeyOpen(bool overOnly);
  void finish();
  FixedCost walkCost(const std::vector<Cell>& cells) const;
  template <bool W>
  FixedCost lowestRhs(uint32_t s) const;
  FixedCost lowestRhsAny(uint32_t s) const { return grid_.weighted ? lowestRhs<true>(s) : lowestRhs<false>(s); }
  Priority keyOf(uint32_t p) const;
  FixedCost hOf(uint32_t p) const;  // to s_last, the start the keys were computed for
  FixedCost inflate(FixedCost h) const {
    return eps_ == 1.0 ? h : static_cast<FixedCost>(std::floor(static_cast<double>(h) * eps_));
  }
  double hView(uint32_t p) const;  // to the current start
  double value(FixedCost c) const {
    return euclidean_ ? search::approxValue(c) : grid_.weighted ? search::terrainValue(c) : search::movesValue(c);
  }
  // The heuristic for an offset in the grid's units (scaled by hScale_ on terrain).
  FixedCost hBetween(int dx, int dy) const {
    if (grid_.weighted) return search::terrainHeuristic(heuristic_, dx, dy) * hScale_;
    return search::fixedHeuristic(heuristic_, dx, dy);
  }
  // k1 holds eps * h and k_m, sums of no fixed numbers of moves: shown approximately.
  static double keyValue(uint64_t k1) { return search::approxValue(FixedCost(k1)); }
  void generated(uint32_t p, Priority k);
  void ensurePath() const;
  uint32_t bestNeighbour(uint32_t cur, FixedCost& best) const;
  void forgetPath();
  uint8_t flagsOf(uint32_t p) const;

  unsigned legalMoves(uint32_t p) const {
    if (!grid_.free[p]) return 0;
    const uint8_t* fr = grid_.free.data() + p;
    unsigned mask = 0;
    for (unsigned d = 0; d < grid_.dirCount; ++d) mask |= unsigned(fr[grid_.offset[d]]) << d;
    return grid_.eight ? kLegalMoves8[mask] : mask;
  }
  // The cost of the legal move p -> p + offset[d].
  FixedCost moveCost(uint32_t p, unsigned d) const {
    return grid_.weighted ? moveCostOn<true>(p, d) : moveCostOn<false>(p, d);
  }
  template <bool W>
  FixedCost moveCostOn(uint32_t p, unsigned d) const {
    if constexpr (W) return grid_.terrainMoveCost(static_cast<int32_t>(p), d);
    else return d < 4 ? search::kStraight : search::kDiagonal;
  }

  FixedCost g(uint32_t p) const { return st_[p].stamp == epoch_ ? st_[p].g : kFixedInf; }
  FixedCost rhs(uint32_t p) const { return st_[p].stamp == epoch_ ? st_[p].rhs : kFixedInf; }
  Node& touch(uint32_t p) {
    Node& n = st_[p];
    if (n.stamp != epoch_) n = {kFixedInf, kFixedInf, kAbsent, epoch_};
    return n;
  }
  bool inOpen(uint32_t p) const { return st_[p].stamp == epoch_ && st_[p].heapPos != kAbsent; }
  bool closed(uint32_t p) const { return closedIn_[p] == episode_; }

  uint32_t padded(Point q) const { return static_cast<uint32_t>(grid_.padded(q.x, q.y)); }
  uint32_t toPadded(Cell c) const { return static_cast<uint32_t>(grid_.toPadded(c)); }
  Cell toUser(uint32_t p) const { return grid_.toUser(static_cast<int32_t>(p)); }

  search::PaddedGrid grid_;
  std::array<uint8_t, 8> order_{};  // SearchOptions::order as Dir indices
  Heuristic heuristic_ = Heuristic::Octile;
  int hScale_ = 1;  // weighted grids: h is scaled by this lower bound on every cell's cost
  bool euclidean_ = false;
  bool deep_ = true;  // SearchOptions::tieBreak == LargerG
  std::vector<Node> st_;
  uint32_t epoch_ = 0;
  std::vector<uint32_t> closedIn_;  // CLOSED: the cells whose entry equals episode_
  uint32_t episode_ = 0;
  mutable std::vector<uint8_t> flags_;  // kOnPath, kInIncons
  std::vector<uint32_t> incons_;
  OpenList open_;

  bool outside_ = false;  // the problem's start or goal is outside the grid
  uint32_t goalP_ = 0, startP_ = 0;
  Point keyedStart_;  // s_last
  FixedCost km_ = 0;
  double eps_ = 1.0;
  bool significant_ = false;     // since the last search
  size_t changedSinceSearch_ = 0;

  // path(): the walk from the start along c + g, built on demand and cut at
  // the front as the agent follows it.
  mutable std::vector<Cell> walk_;
  mutable size_t walkBegin_ = 0;
  mutable bool walkFresh_ = false;
};

void requireInside(const Grid& g, Point p, const char* what) {
  if (!g.inBounds(p))
    throw std::invalid_argument(std::string(what) + " (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                                ") is outside the grid");
}

// "epsilon 2.0", "epsilon 2.25", "epsilon 1.333": one to three decimals.
std::string AdStarPlanner::liveText() const {
  if (status_ == Status::Idle) return {};
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", eps_);
  std::string s = text;
  while (s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return "epsilon " + s;
}

void AdStarPlanner::reset(const Problem& problem) {
  if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
  outside_ = !problem.grid->inBounds(problem.start) || !problem.grid->inBounds(problem.goal);
  Planner::reset(problem);
}

void AdStarPlanner::startSearch() {
  ++stats_.searches;
  if (outside_) return noProblem();
  initialize();
  beginEpisode();
}

void AdStarPlanner::noProblem() {
  forgetPath();
  grid_.width = grid_.height = 0;
  status_ = Status::NoPath;
  emit(EventType::SearchStarted, kNoCell);
  emit(EventType::NoPath, kNoCell);
}

// Main() up to the first search: every g and rhs infinite, rhs(goal) = 0,
// eps = eps0, OPEN = CLOSED = INCONS = {}, the goal in OPEN.
void AdStarPlanner::initialize() {
  const Grid& grid = *problem_.grid;
  forgetPath();
  for (uint32_t p : incons_) flags_[p] &= static_cast<uint8_t>(~kInIncons);
  incons_.clear();
  grid_.build(grid);
  const auto order = problem_.options.order.all();
  for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(order[i]);
  heuristic_ = problem_.options.heuristicFor(grid);
  if (!isAdmissible(heuristic_, grid.connectivity())) heuristic_ = Heuristic::Zero;
  euclidean_ = heuristic_ == Heuristic::Euclidean;
  hScale_ = grid_.minCost;
  deep_ = problem_.options.tieBreak == TieBreak::LargerG;

  const size_t n = grid_.cells();
  if (st_.size() != n) {
    st_.assign(n, Node{kFixedInf, kFixedInf, kAbsent, 0});
    closedIn_.assign(n, 0);
    flags_.assign(n, 0);
    epoch_ = episode_ = 0;
  }
  if (++epoch_ == 0) {  // wrapped: make every old stamp invalid
    for (Node& s : st_) s.stamp = 0;
    epoch_ = 1;
  }
  newClosedSet();
  open_.reset(deep_);
  km_ = 0;
  keyedStart_ = problem_.start;
  startP_ = padded(problem_.start);
  goalP_ = padded(problem_.goal);
  eps_ = firstEpsilon();
  significant_ = false;
  changedSinceSearch_ = 0;
  touch(goalP_).rhs = 0;
  updateState(goalP_);
}

void AdStarPlanner::newClosedSet() {
  if (++episode_ == 0) {
    std::fill(closedIn_.begin(), closedIn_.end(), 0u);
    episode_ = 1;
  }
}

void AdStarPlanner::beginEpisode() {
  status_ = Status::Searching;
  emit(EventType::SearchStarted, toUser(goalP_));
  if (!grid_.free[goalP_] || !grid_.free[startP_]) {
    // Nothing to search; the state stays valid for a repair once the cell is freed.
    status_ = Status::NoPath;
    emit(EventType::NoPath, kNoCell);
    return;
  }
  if (searchDone()) finish();
}

double AdStarPlanner::nextEpsilon() const {
  if (significant_) return firstEpsilon();
  const double step = problem_.options.epsilonStep;
  const double next = step > 0 ? eps_ - step : 1.0;
  return next < 1.0 + 1e-9 ? 1.0 : next;
}

// s_last <- s_start with k_m += eps * h(s_last, s_start): keys in OPEN stay
// lower bounds (h is consistent, and only ever inflated by eps).
void AdStarPlanner::syncStart() {
  const Point s = problem_.start;
  if (s == keyedStart_) return;
  km_ += inflate(hBetween(s.x - keyedStart_.x, s.y - keyedStart_.y));
  keyedStart_ = s;
  startP_ = padded(s);
  if (km_ > kFixedInf / 8) {  // far from overflowing, but never closer
    km_ = 0;
    rekeyOpen(false);
  }
}

FixedCost AdStarPlanner::hOf(uint32_t p) const {
  const int y = grid_.rowOf(static_cast<int32_t>(p)), x = int(p) - y * grid_.stride;
  return hBetween(x - 1 - keyedStart_.x, y - 1 - keyedStart_.y);
}

double AdStarPlanner::hView(uint32_t p) const {
  const int y = grid_.rowOf(static_cast<int32_t>(p)), x = int(p) - y * grid_.stride;
  if (grid_.weighted) return value(hBetween(x - 1 - problem_.start.x, y - 1 - problem_.start.y));
  return heuristicValue(heuristic_, x - 1 - problem_.start.x, y - 1 - problem_.start.y);
}

Priority AdStarPlanner::keyOf(uint32_t p) const {
  const FixedCost gp = g(p), rp = rhs(p);
  if (gp > rp) return {uint64_t(rp + inflate(hOf(p)) + km_), uint64_t(rp)};
  if (gp == kFixedInf) return kInfinitePriority;
  return {uint64_t(gp + hOf(p) + km_), uint64_t(gp)};
}

void AdStarPlanner::generated(uint32_t p, Priority k) {
  ++stats_.generated;
  if (recordEvents_) emit(EventType::Generated, toUser(p), value(FixedCost(k.k2)), hView(p));
}

// UpdateState(s) of the paper, rhs(s) already recomputed by the caller.
void AdStarPlanner::updateState(uint32_t s) {
  Node& n = touch(s);
  if (n.g == n.rhs) {
    if (n.heapPos != kAbsent) open_.remove(st_.data(), s);
    return;
  }
  if (closed(s)) {
    if (!(flags_[s] & kInIncons)) {
      flags_[s] |= kInIncons;
      incons_.push_back(s);
    }
    return;
  }
  const Priority k = keyOf(s);
  const bool over = n.rhs < n.g;
  if (n.heapPos != kAbsent) {
    if (open_.holds(n.heapPos, k, over)) return;
    open_.update(st_.data(), s, k, over);
  } else {
    open_.push(st_.data(), s, k, over);
  }
  generated(s, k);
}

template <bool W>
FixedCost AdStarPlanner::lowestRhs(uint32_t s) const {
  const unsigned legal = legalMoves(s);
  FixedCost best = kFixedInf;
  for (unsigned d = 0; d < grid_.dirCount; ++d)
    if ((legal >> d) & 1u) best = std::min(best, plus(g(s + uint32_t(grid_.offset[d])), moveCostOn<W>(s, d)));
  return best;
}

// The loop condition of ComputeOrImprovePath, negated: s_start consistent
// and no key in OPEN below key(s_start). In deep order, on a tie in k1 only
// an underconsistent top keeps the search going: the bound needs no more
// (at eps = 1 an overconsistent top reaches s_start at >= g(s_start)), and
// underconsistent states come first among equal k1.
bool AdStarPlanner::searchDone() const {
  if (open_.empty()) return true;
  if (g(startP_) != rhs(startP_)) return false;
  const Priority kt = keyOf(startP_);
  const OpenList::Entry& top = open_.topEntry();
  if (top.k1 != kt.k1) return top.k1 > kt.k1;
  if (deep_) return top.over;
  return open_.keyOf(top).k2 >= kt.k2;
}

Status AdStarPlanner::step() {
  if (status_ != Status::Searching) return status_;
  syncStart();
  stepOnce();
  return status_;
}

Status AdStarPlanner::run() {
  if (status_ != Status::Searching) return status_;
  syncStart();
  while (status_ == Status::Searching) stepOnce();
  return status_;
}

// One expansion, after refreshing the keys that reach the top with a value
// from before k_m grew.
void AdStarPlanner::stepOnce() {
  for (;;) {
    if (searchDone()) return finish();
    const uint32_t u = open_.top();
    const Priority k = keyOf(u);
    if (open_.topEntry().k1 < k.k1) {
      open_.update(st_.data(), u, k, st_[u].rhs < st_[u].g);
      generated(u, k);
      continue;
    }
    if (grid_.weighted) expandWeighted(u);
    else expand<false>(u);
    break;
  }
  if (searchDone()) finish();
}

template <bool W>
void AdStarPlanner::expand(uint32_t u) {
  ++stats_.expanded;
  forgetPath();
  open_.remove(st_.data(), u);
  Node& n = st_[u];  // was in OPEN, so current
  const unsigned legal = legalMoves(u);
  if (n.rhs < n.g) {
    // Overconsistent: g <- rhs, CLOSED <- CLOSED u {u}, lower the predecessors' rhs.
    n.g = n.rhs;
    closedIn_[u] = episode_;
    if (recordEvents_) emit(EventType::Expanded, toUser(u), value(n.g), hView(u));
    const FixedCost gu = n.g;
    for (unsigned i = 0; i < grid_.dirCount; ++i) {
      const unsigned d = order_[i];
      if (!((legal >> d) & 1u)) continue;
      const uint32_t s = u + uint32_t(grid_.offset[d]);
      if (s == goalP_) continue;
      Node& ns = touch(s);
      const FixedCost via = gu + moveCostOn<W>(u, d);
      if (via < ns.rhs) {
        ns.rhs = via;
        updateState(s);
      }
    }
  } else {
    // Underconsistent: g <- inf; predecessors whose rhs came through u look again.
    const FixedCost gOld = n.g;
    n.g = kFixedInf;
    if (recordEvents_) emit(EventType::Expanded, toUser(u), kInf, hView(u));
    for (unsigned i = 0; i < grid_.dirCount; ++i) {
      const unsigned d = order_[i];
      if (!((legal >> d) & 1u)) continue;
      const uint32_t s = u + uint32_t(grid_.offset[d]);
      if (s == goalP_ || rhs(s) != gOld + moveCostOn<W>(u, d)) continue;
      touch(s).rhs = lowestRhs<W>(s);
      updateState(s);
    }
    updateState(u);
  }
}

void AdStarPlanner::finish() {
  const bool found = grid_.free[startP_] && grid_.free[goalP_] && rhs(startP_) != kFixedInf;
  status_ = found ? Status::Found : Status::NoPath;
  forgetPath();
  if (!found) return emit(EventType::NoPath, kNoCell);
  if (!recordEvents_) return;
  ensurePath();
  const double c = walk_.empty() ? kInf : value(walkCost({walk_.begin() + std::ptrdiff_t(walkBegin_), walk_.end()}));
  emit(EventType::SolutionImproved, toUser(goalP_), c, eps_);
  emit(EventType::PathFound, toUser(goalP_), c);
}

void AdStarPlanner::mergeIncons() {
  for (uint32_t p : incons_) {
    flags_[p] &= static_cast<uint8_t>(~kInIncons);
    updateState(p);  // CLOSED is empty now: inconsistent states enter OPEN
  }
  incons_.clear();
}

void AdStarPlanner::rekeyOpen(bool overOnly) {
  stats_.generated += open_.rekeyAll(
      st_.data(), [this](uint32_t p) { return keyOf(p); },
      [this](uint32_t p, Priority k) {
        if (recordEvents_) emit(EventType::Generated, toUser(p), value(FixedCost(k.k2)), hView(p));
      },
      overOnly);
}

void AdStarPlanner::replan() {
  if (status_ == Status::Idle || problem_.grid == nullptr) return;
  ++stats_.searches;
  if (outside_) return noProblem();
  if (!grid_.sameShape(*problem_.grid)) {
    initialize();
  } else {
    const double next = nextEpsilon();
    syncStart();
    forgetPath();
    newClosedSet();
    // A smaller eps lowers the keys of the overconsistent states in OPEN: they
    // are computed again. A larger one only raises keys, which then stay lower
    // bounds, as after a move, and are refreshed when they reach the top.
    const bool lower = next < eps_;
    eps_ = next;
    if (lower) rekeyOpen(true);
    mergeIncons();
  }
  significant_ = false;
  changedSinceSearch_ = 0;
  beginEpisode();
}

// The walk of path() from the start: always to the successor s' minimising
// c(s, s') + g(s') (the first in SearchOptions::order on ties), g falling
// strictly, which rules out cycles through stale values. Marks kOnPath.
void AdStarPlanner::ensurePath() const {
  if (walkFresh_) return;
  walkFresh_ = true;
  walk_.clear();
  walkBegin_ = 0;
  if (status_ != Status::Found) return;
  uint32_t cur = padded(problem_.start);
  if (!grid_.free[cur]) return;
  walk_.push_back(toUser(cur));
  FixedCost bound = rhs(cur);
  while (cur != goalP_) {
    FixedCost best;
    const uint32_t next = bestNeighbour(cur, best);
    if (best == kFixedInf || !(g(next) < bound)) {  // not (yet) repaired around here
      walk_.clear();
      return;
    }
    bound = g(next);
    cur = next;
    walk_.push_back(toUser(cur));
  }
  for (Cell c : walk_) flags_[toPadded(c)] |= kOnPath;
}

uint32_t AdStarPlanner::bestNeighbour(uint32_t cur, FixedCost& best) const {
  const unsigned legal = legalMoves(cur);
  best = kFixedInf;
  uint32_t next = cur;
  for (unsigned i = 0; i < grid_.dirCount; ++i) {
    const unsigned d = order_[i];
    if (!((legal >> d) & 1u)) continue;
    const FixedCost c = plus(g(cur + uint32_t(grid_.offset[d])), moveCost(cur, d));
    if (c < best) {
      best = c;
      next = cur + uint32_t(grid_.offset[d]);
    }
  }
  return next;
}

void AdStarPlanner::forgetPath() {
  if (!walkFresh_) return;
  for (size_t k = walkBegin_; k < walk_.size(); ++k) flags_[toPadded(walk_[k])] &= static_cast<uint8_t>(~kOnPath);
  walk_.clear();
  walkBegin_ = 0;
  walkFresh_ = false;
}

std::vector<Cell> AdStarPlanner::path() const {
  if (status_ != Status::Found || problem_.grid == nullptr) return {};
  ensurePath();
  return {walk_.begin() + static_cast<std::ptrdiff_t>(walkBegin_), walk_.end()};
}

Cell AdStarPlanner::nextCell() const {
  if (status_ != Status::Found || problem_.grid == nullptr) return kNoCell;
  if (walkFresh_) return walkBegin_ + 1 < walk_.size() ? walk_[walkBegin_ + 1] : kNoCell;
  const uint32_t cur = padded(problem_.start);
  if (cur == goalP_ || !grid_.free[cur]) return kNoCell;
  FixedCost best;
  const uint32_t next = bestNeighbour(cur, best);
  return best != kFixedInf && g(next) < rhs(cur) ? toUser(next) : kNoCell;
}

uint8_t AdStarPlanner::flagsOf(uint32_t p) const {
  uint8_t f = flags_[p] & kOnPath;
  if (closed(p)) f |= kClosed;
  const Node& n = st_[p];
  if (n.stamp == epoch_) {
    if (n.heapPos != kAbsent) f |= kOpen;
    if (n.g != n.rhs) f |= kInconsistent;
  }
  return f;
}

CellView AdStarPlanner::cellView(Cell c) const {
  CellView v;
  if (status_ == Status::Idle || problem_.grid == nullptr || !grid_.inside(c)) return v;
  const uint32_t p = toPadded(c);
  v.g = value(g(p));
  v.rhs = value(rhs(p));
  v.h = hView(p);
  if (inOpen(p)) {
    const OpenList::Entry& e = open_.entryAt(st_[p].heapPos);
    v.key = {keyValue(e.k1), value(FixedCost(open_.keyOf(e).k2))};
  }
  ensurePath();
  v.flags = flagsOf(p);
  return v;
}

uint8_t AdStarPlanner::cellFlags(Cell c) const {
  if (status_ == Status::Idle || problem_.grid == nullptr || !grid_.inside(c)) return 0;
  ensurePath();
  return flagsOf(toPadded(c));
}

void AdStarPlanner::allCellFlags(std::span<uint8_t> out) const {
  if (status_ == Status::Idle || problem_.grid == nullptr ||
      out.size() != static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height))
    return Planner::allCellFlags(out);
  ensurePath();
  for (int y = 0; y < grid_.height; ++y) {
    uint8_t* row = out.data() + static_cast<size_t>(y) * static_cast<size_t>(grid_.width);
    const uint32_t p0 = static_cast<uint32_t>(grid_.padded(0, y));
    for (int x = 0; x < grid_.width; ++x) row[x] = flagsOf(p0 + uint32_t(x));
  }
}

void AdStarPlanner::moveStart(Point s) {
  if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return Planner::moveStart(s);
  requireInside(*problem_.grid, s, "start");
  problem_.start = s;
  if (status_ != Status::Found || !walkFresh_) return forgetPath();
  // The agent usually steps along path(): the walk from there is the rest of it.
  const Cell c = problem_.grid->index(s);
  for (size_t k = walkBegin_; k < walk_.size() && k < walkBegin_ + 8; ++k) {
    if (walk_[k] != c) continue;
    for (size_t j = walkBegin_; j < k; ++j) flags_[toPadded(walk_[j])] &= static_cast<uint8_t>(~kOnPath);
    walkBegin_ = k;
    return;
  }
  forgetPath();
}

// The cost of a chain of moves on our copy of the grid; infinite if a move
// is not legal (a cell blocked on it, or on a corner a diagonal passes).
FixedCost AdStarPlanner::walkCost(const std::vector<Cell>& cells) const {
  FixedCost total = 0;
  for (size_t k = 0; k < cells.size(); ++k) {
    const uint32_t b = toPadded(cells[k]);
    if (!grid_.free[b]) return kFixedInf;
    if (k == 0) continue;
    const uint32_t a = toPadded(cells[k - 1]);
    const unsigned legal = legalMoves(a);
    unsigned d = 0;
    while (d < grid_.dirCount && !(a + uint32_t(grid_.offset[d]) == b && ((legal >> d) & 1u))) ++d;
    if (d == grid_.dirCount) return kFixedInf;
    total += moveCost(a, d);
  }
  return total;
}

// The edge updates of the main loop: UpdateState(u) for every u whose edges
// changed, i.e. a flipped cell and its neighbours (8-connected these include
// both ends of each diagonal passing a flipped cell's corner).
void AdStarPlanner::cellsChanged(std::span<const Cell> cells) {
  if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return;
  const Grid& grid = *problem_.grid;
  if (!grid_.sameShape(grid) || grid.unitCosts() == grid_.weighted) {  // a new map, or terrain came or went: start over at eps0
    initialize();
    status_ = Status::Searching;
    significant_ = true;
    return;
  }
  syncStart();
  std::vector<uint32_t> flipped;
  for (Cell c : cells) {
    if (!grid_.inside(c)) continue;
    const uint32_t p = toPadded(c);
    if (grid_.free[p] != (grid.blocked(c) ? 0 : 1) || (grid_.weighted && grid_.weight[p] != grid.cost(c)))
      flipped.push_back(p);
  }
  if (flipped.empty()) return;
  std::sort(flipped.begin(), flipped.end());
  flipped.erase(std::unique(flipped.begin(), flipped.end()), flipped.end());

  const std::vector<Cell> oldPath = status_ == Status::Found ? path() : std::vector<Cell>{};
  const FixedCost before = walkCost(oldPath);
  forgetPath();
  for (uint32_t p : flipped) grid_.update(grid, toUser(p));
  changedSinceSearch_ += flipped.size();
  const size_t many = std::max<size_t>(32, static_cast<size_t>(grid_.width) * static_cast<size_t>(grid_.height) / 64);
  if (!oldPath.empty() && before != kFixedInf) {
    const FixedCost after = walkCost(oldPath);
    if (after == kFixedInf || static_cast<double>(after) > firstEpsilon() * static_cast<double>(before)) significant_ = true;
  }
  if (changedSinceSearch_ > many) significant_ = true;
  if (grid_.weighted) {
    // A heuristic scaled by more than the new smallest cost would overestimate:
    // lower the scale and re-key OPEN (k_m restarts at 0 with the new keys).
    grid_.minCost = grid.minCost();
    if (grid_.minCost < hScale_) {
      hScale_ = grid_.minCost;
      km_ = 0;
      rekeyOpen(false);
    }
  }

  std::vector<uint32_t> affected;
  for (uint32_t p : flipped) {
    affected.push_back(p);
    for (unsigned d = 0; d < grid_.dirCount; ++d) affected.push_back(p + uint32_t(grid_.offset[d]));
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  for (uint32_t u : affected) {
    if (u == goalP_ || (g(u) == kFixedInf && rhs(u) == kFixedInf && !grid_.free[u])) continue;  // border, walls
    touch(u).rhs = lowestRhsAny(u);
    updateState(u);
  }
}

}  // namespace

PlannerInfo describeAdStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "ad-star";
  info.name = "AD*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::Bounded;
  info.optimalityBound = "epsilon";
  info.capabilities = kCapIncremental | kCapHasRhs | kCapAnytime | kCapTerrain;
  info.summary = "anytime D* Lite: an eps-bounded path at once, improved as the agent moves; eps rises again after big changes";
  info.params = {epsilonParam(), epsilonStepParam()};
  PseudoCodeBuilder b("AD*");
  b.line("procedure key(s)")
      .line("  if g(s) > rhs(s): return [rhs(s) + eps * h(s_start, s) + km; rhs(s)]")
      .line("  else: return [g(s) + h(s_start, s) + km; g(s)]")
      .line("procedure UpdateState(s)")
      .line("  if s != goal: rhs(s) <- min over s' in succ(s) of c(s,s') + g(s')")
      .line("  if s in OPEN: remove s from OPEN")
      .line("  if g(s) != rhs(s) and s not in CLOSED: insert s into OPEN with key(s)", {K::Generated})
      .line("  else if g(s) != rhs(s): insert s into INCONS")
      .line("procedure ComputeOrImprovePath()")
      .line("  while min key in OPEN < key(s_start) or rhs(s_start) != g(s_start)")
      .line("    remove s with the smallest key from OPEN (stale after km grew: insert with key(s))", {K::Expanded})
      .line("    if g(s) > rhs(s): g(s) <- rhs(s); CLOSED <- CLOSED u {s}; UpdateState(s') for s' in pred(s)")
      .line("    else: g(s) <- inf; UpdateState(s') for s' in pred(s) u {s}")
      .line("procedure Main()")
      .line("  g(s) = rhs(s) <- inf for all s; rhs(goal) <- 0; eps <- eps0; km <- 0")
      .line("  OPEN = CLOSED = INCONS <- {}; insert goal into OPEN with key(goal)", {K::SearchStarted})
      .line("  ComputeOrImprovePath()")
      .line("  if rhs(s_start) = inf: no path", {K::NoPath})
      .line("  publish the eps-suboptimal path: from s_start along min c + g", {K::SolutionImproved, K::PathFound})
      .line("  forever")
      .line("    s_start <- argmin over s' in succ(s_start) of c(s_start,s') + g(s'); move there", {K::Moved})
      .line("    km <- km + eps * h(s_last, s_start); s_last <- s_start")
      .line("    for each changed edge (u,v): update c(u,v); UpdateState(u)", {K::WorldChanged})
      .line("    if the changes were significant: eps <- eps0")
      .line("    else if eps > 1: eps <- max(1, eps - step)")
      .line("    move the states of INCONS into OPEN; if eps changed: key(s) for all s in OPEN")
      .line("    CLOSED <- {}; ComputeOrImprovePath(); publish the eps-suboptimal path")
      .line("    if eps = 1: wait for changed edge costs (moves follow the path)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<AdStarPlanner>(); };
  return info;
}

}  // namespace replan
